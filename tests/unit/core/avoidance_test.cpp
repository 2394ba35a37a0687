// Per-obstacle avoidance: Eqs. 4, 5, 7, 10 and 11 by hand, the trigger, and
// the head-on symmetry breaking.
#include "core/avoidance.hpp"

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

AvoidanceConfig PointConfig(double sf = 1.2) {
  AvoidanceConfig c;
  c.mode = AvoidanceMode::kPoint;
  c.safety_factor = sf;
  return c;
}

TEST(TimeToClosestApproach, Eq5HeadOn) {
  const Interval tau = TimeToClosestApproach(IVec3(Eigen::Vector3d(0, 100, 0)), IVec3(Eigen::Vector3d(0, -36, 0)));
  EXPECT_TRUE(tau.Contains(100.0 / 36.0));
  EXPECT_LT(tau.Width(), 1e-12);
}

TEST(TimeToClosestApproach, Eq5IntervalEnclosesEveryPointCombination) {
  const IVec3 s = IVec3::Around({5, 100, 0}, 1.5);
  const IVec3 c = IVec3::Around({0, -36, 0}, 3.0);
  const Interval tau = TimeToClosestApproach(s, c);
  for (double sx : {3.5, 6.5})
    for (double sy : {98.5, 101.5})
      for (double cy : {-39.0, -33.0})
        for (double cx : {-3.0, 3.0}) {
          const double t = -(sx * cx + sy * cy) / (cx * cx + cy * cy);
          EXPECT_TRUE(tau.Contains(t)) << t << " not in " << tau.ToString();
        }
}

TEST(EvaluateObstacle, Eqs4To11ByHand) {
  // Obstacle 100 m ahead, 3 m to the right, closing head-on at 36 m/s; both fly 18 m/s.
  ObstacleInput ob{IVec3(Eigen::Vector3d(3, 100, 0)), IVec3(Eigen::Vector3d(0, -36, 0)), Interval(2.5)};
  OwnInput own{IVec3(Eigen::Vector3d(0, 18, 0)), 2.5};
  const AvoidanceResult r = EvaluateObstacle(ob, own, PointConfig());
  EXPECT_NEAR(r.tau_s.Mid(), 100.0 / 36.0, 1e-12);  // Eq. 5
  EXPECT_NEAR(r.miss_m.x.Mid(), 3.0, 1e-12);        // Eq. 4: r_m = S + c tau
  EXPECT_NEAR(r.miss_m.y.Mid(), 0.0, 1e-12);
  EXPECT_NEAR(r.r_safe_m.Mid(), 2.5 + 1.2 * 2.5, 1e-12);  // Eq. 6
  EXPECT_NEAR(r.r_res_m.Mid(), 5.5 - 3.0, 1e-12);         // Eq. 7
  EXPECT_TRUE(r.threat);
  EXPECT_TRUE(r.conflict);
  EXPECT_FALSE(r.head_on);  // |r_m| = 3 >= 0.5 * 5.5
  // Eq. 10: share = 18 / (18 + 18); r_vsa = 0.5 * 2.5 * (-x) = (-1.25, 0, 0)
  EXPECT_NEAR(r.correction_m.x.Mid(), -1.25, 1e-12);
  EXPECT_NEAR(r.correction_m.y.Mid(), 0.0, 1e-12);
  // Eq. 11: U = v_a tau + r_vsa = (-1.25, 50, 0)
  EXPECT_NEAR(r.avoidance_m.x.Mid(), -1.25, 1e-12);
  EXPECT_NEAR(r.avoidance_m.y.Mid(), 50.0, 1e-9);
}

TEST(EvaluateObstacle, VectorSharingGivesTheFasterAgentTheLargerPart) {
  // Obstacle at rest (v_b = 0 absolute): the agent takes the whole correction.
  ObstacleInput ob{IVec3(Eigen::Vector3d(3, 100, 0)), IVec3(Eigen::Vector3d(0, -18, 0)), Interval(2.5)};
  OwnInput own{IVec3(Eigen::Vector3d(0, 18, 0)), 2.5};
  const AvoidanceResult r = EvaluateObstacle(ob, own, PointConfig());
  EXPECT_NEAR(r.correction_m.x.Mid(), -2.5 * (0.0 / 18.0), 1e-12);  // share = |v_b| / (|v_a|+|v_b|) = 0
  // Obstacle twice as fast as the agent (v_b = -36): share 2/3.
  ObstacleInput fast{IVec3(Eigen::Vector3d(3, 100, 0)), IVec3(Eigen::Vector3d(0, -54, 0)), Interval(2.5)};
  const AvoidanceResult f = EvaluateObstacle(fast, own, PointConfig());
  EXPECT_NEAR(f.correction_m.x.Mid(), -(2.0 / 3.0) * 2.5, 1e-12);
}

TEST(EvaluateObstacle, NoConflictWhenTheMissDistanceExceedsRsafe) {
  ObstacleInput ob{IVec3(Eigen::Vector3d(10, 100, 0)), IVec3(Eigen::Vector3d(0, -36, 0)), Interval(2.5)};
  OwnInput own{IVec3(Eigen::Vector3d(0, 18, 0)), 2.5};
  const AvoidanceResult r = EvaluateObstacle(ob, own, PointConfig());
  EXPECT_TRUE(r.threat);
  EXPECT_NEAR(r.r_res_m.Mid(), 5.5 - 10.0, 1e-12);
  EXPECT_FALSE(r.conflict);
}

TEST(EvaluateObstacle, NoThreatOnceTheClosestApproachIsPast) {
  ObstacleInput ob{IVec3(Eigen::Vector3d(1, -50, 0)), IVec3(Eigen::Vector3d(0, -36, 0)), Interval(2.5)};
  OwnInput own{IVec3(Eigen::Vector3d(0, 18, 0)), 2.5};
  const AvoidanceResult r = EvaluateObstacle(ob, own, PointConfig());
  EXPECT_LT(r.tau_s.hi(), 0.0);
  EXPECT_FALSE(r.threat);
  EXPECT_FALSE(r.conflict);
}

TEST(EvaluateObstacle, TriggerOnSupMidOrInf) {
  // tau interval straddling zero: sup triggers, inf does not.
  ObstacleInput ob{IVec3::Around({0, 2, 0}, 3.0), IVec3(Eigen::Vector3d(0, -36, 0)), Interval(2.5)};
  OwnInput own{IVec3(Eigen::Vector3d(0, 18, 0)), 2.5};
  AvoidanceConfig c;
  c.trigger = ThreatTrigger::kSup;
  EXPECT_TRUE(EvaluateObstacle(ob, own, c).threat);
  c.trigger = ThreatTrigger::kInf;
  EXPECT_FALSE(EvaluateObstacle(ob, own, c).threat);
}

TEST(EvaluateObstacle, ExactHeadOnBothAgentsTurnToTheirOwnRight) {
  AvoidanceConfig c = PointConfig();
  // Agent A flies north, B flies south, 200 m apart on the same line.
  const AvoidanceResult a =
      EvaluateObstacle({IVec3(Eigen::Vector3d(0, 200, 0)), IVec3(Eigen::Vector3d(0, -36, 0)), Interval(2.5)},
                       {IVec3(Eigen::Vector3d(0, 18, 0)), 2.5}, c);
  const AvoidanceResult b =
      EvaluateObstacle({IVec3(Eigen::Vector3d(0, -200, 0)), IVec3(Eigen::Vector3d(0, 36, 0)), Interval(2.5)},
                       {IVec3(Eigen::Vector3d(0, -18, 0)), 2.5}, c);
  ASSERT_TRUE(a.conflict && b.conflict);
  EXPECT_TRUE(a.head_on && b.head_on);
  EXPECT_GT(a.correction_m.x.Mid(), 0.0);  // north-bound turns east
  EXPECT_LT(b.correction_m.x.Mid(), 0.0);  // south-bound turns west
  EXPECT_NEAR(a.correction_m.x.Mid(), 0.5 * 5.5, 1e-12);
}

TEST(EvaluateObstacle, IntervalModeEnclosesThePointResultAndIsConservative) {
  ObstacleInput ob{IVec3::Around({4, 120, 0}, 1.5), IVec3::Around({0, -36, 0}, 2.0), Interval(2.4, 2.6)};
  OwnInput own{IVec3::Around({0, 18, 0}, 1.5), 2.5};
  AvoidanceConfig ci;
  ci.safety_factor = 1.2;
  const AvoidanceResult ri = EvaluateObstacle(ob, own, ci);
  const AvoidanceResult rp = EvaluateObstacle(ob, own, PointConfig());
  EXPECT_TRUE(ri.tau_s.Contains(rp.tau_s));
  EXPECT_TRUE(ri.r_res_m.Contains(rp.r_res_m));
  EXPECT_TRUE(ri.miss_m.Contains(rp.miss_m.Mid()));
  ASSERT_TRUE(ri.conflict);
  // The conservative correction uses sup r_res: at least the point one.
  EXPECT_LE(ri.correction_m.x.Mid(), rp.correction_m.x.Mid() + 1e-12);
}

TEST(EvaluateObstacle, ClassificationScopeGivesTheFullScopesClassification) {
  // The free-heading resolution asks for the classification only; it must be
  // the same bits as the full evaluation's, in every correction form, and
  // leave the correction at its default (zero).
  AvoidanceConfig conservative;
  AvoidanceConfig literal = conservative;
  literal.correction = CorrectionForm::kLiteral;
  literal.miss_form = MissForm::kCrossProduct;
  const AvoidanceConfig point = PointConfig(2.0);
  const OwnInput own{IVec3::Around({0, 18, 0}, 1.5), 2.5};
  int conflicts = 0, head_ons = 0;
  for (const AvoidanceConfig& c : {conservative, literal, point}) {
    for (double x : {-20.0, -3.0, 0.0, 0.5, 4.0, 12.0}) {
      for (double y : {8.0, 60.0, 150.0}) {
        const ObstacleInput ob{IVec3::Around({x, y, 1.0}, 1.5), IVec3::Around({0.5, -36, 0}, 2.0), Interval(2.4, 2.6)};
        const AvoidanceResult full = EvaluateObstacle(ob, own, c, EvaluationScope::kFull);
        const AvoidanceResult cls = EvaluateObstacle(ob, own, c, EvaluationScope::kClassification);
        EXPECT_EQ(cls.tau_s.lo(), full.tau_s.lo());
        EXPECT_EQ(cls.tau_s.hi(), full.tau_s.hi());
        EXPECT_EQ(cls.r_safe_m.hi(), full.r_safe_m.hi());
        EXPECT_EQ(cls.r_res_m.lo(), full.r_res_m.lo());
        EXPECT_EQ(cls.r_res_m.hi(), full.r_res_m.hi());
        EXPECT_EQ(cls.threat, full.threat);
        EXPECT_EQ(cls.conflict, full.conflict);
        EXPECT_EQ(cls.head_on, full.head_on);
        EXPECT_EQ(cls.correction_m.Mid().norm(), 0.0);
        EXPECT_EQ(cls.avoidance_m.Mid().norm(), 0.0);
        conflicts += full.conflict;
        head_ons += full.head_on;
      }
    }
  }
  EXPECT_GT(conflicts, 10);
  EXPECT_GT(head_ons, 2);
}

}  // namespace
}  // namespace uavsim::core
