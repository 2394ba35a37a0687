// The interval-paper preset's equations in their paper form (docs/PAPER.md):
// Eq. 4 as c x (S x c) with intervals against points (containment), tau < 0
// ("upon completion of the avoidance routine"), an unbounded or backward [U]
// giving no set, the midpoint-difference reading of Eq. 3 and Eq. 19's
// process noise w_k.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/avoidance.hpp"
#include "core/config.hpp"
#include "core/dynamics.hpp"
#include "core/resolution.hpp"
#include "core/velocity_estimator.hpp"

namespace uavsim::core {
namespace {

AvoidanceConfig PaperAvoidance() { return PresetConfig("interval-paper")->avoidance; }

Eigen::Vector3d PointMiss(const Eigen::Vector3d& s, const Eigen::Vector3d& c) {
  return c.cross(s.cross(c)) / c.squaredNorm();  // Eq. 4 on points, in metres
}

Eigen::Vector3d Draw(const IVec3& box, std::mt19937_64& gen) {
  const auto u = [&gen](const Interval& i) { return std::uniform_real_distribution<double>(i.lo(), i.hi())(gen); };
  return {u(box.x), u(box.y), u(box.z)};
}

TEST(PaperEq4, PointFormIsTheProjectionOfSNormalToC) {
  const Eigen::Vector3d s(3, 100, 2), c(0.5, -36, 0.2);
  const Eigen::Vector3d rm = PointMiss(s, c);
  EXPECT_NEAR(rm.dot(c), 0.0, 1e-9);  // v_b . r_m = 0 (text under Eq. 4)
  const double tau = -s.dot(c) / c.squaredNorm();
  EXPECT_NEAR((rm - (s + c * tau)).norm(), 0.0, 1e-9);  // Eq. 5's first line
}

TEST(PaperEq4, DegenerateBoxesGiveThePointResult) {
  const Eigen::Vector3d s(3, 100, 2), c(0.5, -36, 0.2);
  const IVec3 rm = MissVector(IVec3(s), IVec3(c));
  const Eigen::Vector3d p = PointMiss(s, c);
  EXPECT_TRUE(rm.Contains(p));
  EXPECT_LT(rm.MaxWidth(), 1e-9);
}

// Containment: for random points in the boxes, the point result lies in
// the interval result. Boxes as the sensors make them: a 3 m range box, a
// velocity box up to 24 m/s wide (Table II's two-sample difference), some
// containing zero.
TEST(PaperEq4, IntervalResultContainsEveryPointResult) {
  std::mt19937_64 gen(15);
  std::uniform_real_distribution<double> pos(-200.0, 200.0), vel(-30.0, 30.0), wide(0.0, 12.0);
  for (int trial = 0; trial < 400; ++trial) {
    const IVec3 s = IVec3::Around({pos(gen), pos(gen), 0.1 * pos(gen)}, 1.5);
    const IVec3 c = IVec3::Around({vel(gen), vel(gen), 0.1 * vel(gen)}, wide(gen));
    const IVec3 rm = MissVector(s, c);
    ASSERT_FALSE(rm.IsEmpty());
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d sp = Draw(s, gen), cp = Draw(c, gen);
      if (cp.squaredNorm() < 1e-12) continue;
      const Eigen::Vector3d p = PointMiss(sp, cp);
      ASSERT_TRUE(rm.Contains(p)) << "trial " << trial << ": (" << p.transpose() << ") not in [" << rm.x.ToString()
                                  << ", " << rm.y.ToString() << ", " << rm.z.ToString() << "]";
    }
  }
}

TEST(PaperEq4, CrossProductFormIsTighterThanTheSumForm) {
  // A typical S1 geometry (true miss vector (20, 20, 0)): S + c tau has [c]
  // twice and [tau] wide. Eq. 4's form is narrower on every axis, and with
  // a 2.4 m/s wide velocity box it excludes the origin.
  const IVec3 s = IVec3::Around({-20, 60, 0}, 1.5);
  for (double half_width : {0.6, 1.2, 2.4, 6.0}) {
    const IVec3 c = IVec3::Around({9.7, -9.7, 0}, half_width);
    const IVec3 cross = MissVector(s, c);
    const IVec3 sum = s + c * TimeToClosestApproach(s, c);
    EXPECT_TRUE(cross.Contains(Eigen::Vector3d(20, 20, 0)));
    EXPECT_LT(cross.x.Width(), sum.x.Width()) << half_width;
    EXPECT_LT(cross.y.Width(), sum.y.Width()) << half_width;
    if (half_width <= 1.2) {
      EXPECT_GT(cross.x.lo(), 0.0) << half_width;
    }
  }
}

TEST(PaperEq4, BoundedEvenIfTheVelocityBoxContainsZero) {
  const IVec3 s = IVec3::Around({0, 100, 0}, 1.5);
  const IVec3 c = IVec3::Around({0, -5, 0}, 12.0);
  const IVec3 rm = MissVector(s, c);
  EXPECT_TRUE(rm.IsBounded());  // |r_m| <= |S|: the sphere on the diameter 0..S
  for (const Interval* i : {&rm.x, &rm.y, &rm.z}) EXPECT_LE(i->Mag(), Norm(s).hi() + 1e-9);
}

// Eq. 10's direction [r_m] / |[r_m]|, enclosed as one function.
TEST(PaperEq10, UnitVectorContainsEveryPointResultAndStaysInTheUnitBox) {
  std::mt19937_64 gen(10);
  std::uniform_real_distribution<double> pos(-20.0, 20.0), wide(0.0, 8.0);
  for (int trial = 0; trial < 400; ++trial) {
    const IVec3 r = IVec3::Around({pos(gen), pos(gen), 0.2 * pos(gen)}, wide(gen));
    const IVec3 u = UnitVector(r);
    for (const Interval* i : {&u.x, &u.y, &u.z}) {
      ASSERT_GE(i->lo(), -1.0);
      ASSERT_LE(i->hi(), 1.0);
    }
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d p = Draw(r, gen);
      if (p.norm() < 1e-9) continue;
      ASSERT_TRUE(u.Contains(p.normalized())) << "trial " << trial << ": " << p.normalized().transpose();
    }
  }
  // A box away from the origin: much tighter than [r] / |[r]|.
  const IVec3 r = IVec3::Around({3, 0, 0}, 1.5);
  const IVec3 u = UnitVector(r);
  EXPECT_NEAR(u.x.lo(), 1.5 / std::sqrt(3 * 1.5 * 1.5), 1e-12);  // the corner (1.5, 1.5, 1.5)
  EXPECT_EQ(u.x.hi(), 1.0);                                      // (4.5, 0, 0)
  EXPECT_LT(u.x.Width(), (r / Norm(r)).x.Width());
}

TEST(PaperEq10, CorrectionPointsAwayFromTheClosestApproach) {
  // Obstacle ahead and 3 m to the right (east) of a north-bound agent,
  // closing head-on: the agent's correction is to the left (west), and its
  // avoidance set gives a left turn (positive heading change).
  const AvoidanceResult r =
      EvaluateObstacle({IVec3::Around({3, 100, 0}, 0.5), IVec3::Around({0, -36, 0}, 0.5), Interval(2.4, 2.6)},
                       {IVec3::Around({0, 18, 0}, 0.5), 2.5}, PaperAvoidance());
  ASSERT_TRUE(r.conflict);
  EXPECT_LT(r.correction_m.x.Mid(), 0.0);
  ASSERT_TRUE(UsableSet(r.avoidance_m, M_PI / 2, 0.0));
  EXPECT_GT(ToAngles(r.avoidance_m, M_PI / 2, 0.0).heading_rad.Mid(), 0.0);
}

TEST(PaperTau, NegativeTauMeansAvoidanceCompleteNoCorrection) {
  // The obstacle has passed (S.c > 0): tau < 0, no threat and no set.
  AvoidanceConfig cfg = PaperAvoidance();
  const AvoidanceResult r =
      EvaluateObstacle({IVec3::Around({2, -60, 0}, 1.5), IVec3::Around({0, -36, 0}, 1.0), Interval(2.4, 2.6)},
                       {IVec3::Around({0, 18, 0}, 1.5), 2.5}, cfg);
  EXPECT_LT(r.tau_s.hi(), 0.0);
  EXPECT_FALSE(r.threat);
  EXPECT_FALSE(r.conflict);
}

TEST(PaperTau, ClippedTauKeepsTheAvoidanceBoxAheadOfTheAgent) {
  // tau straddles zero (closest approach now): kClip uses [0, sup tau], so
  // [v_a][tau] never reaches behind the agent; kKeep does.
  const ObstacleInput ob{IVec3::Around({4, 0.5, 0}, 1.0), IVec3::Around({0, -36, 0}, 2.0), Interval(2.4, 2.6)};
  const OwnInput own{IVec3::Around({0, 18, 0}, 1.5), 2.5};
  AvoidanceConfig clip = PaperAvoidance();
  const AvoidanceResult rc = EvaluateObstacle(ob, own, clip);
  ASSERT_LT(rc.tau_s.lo(), 0.0);
  ASSERT_GT(rc.tau_s.hi(), 0.0);
  ASSERT_TRUE(rc.conflict);
  AvoidanceConfig keep = clip;
  keep.negative_tau = NegativeTau::kKeep;
  const AvoidanceResult rk = EvaluateObstacle(ob, own, keep);
  ASSERT_TRUE(rk.conflict);
  ASSERT_TRUE(rc.avoidance_m.IsBounded() && rk.avoidance_m.IsBounded());
  // [U] - [r_vsa] = [v_a][tau]: from 0 ahead with kClip, from behind with kKeep.
  EXPECT_GE(rc.avoidance_m.y.lo() - rc.correction_m.y.lo(), -1e-9);
  EXPECT_LT(rk.avoidance_m.y.lo() - rk.correction_m.y.lo(), -0.1);
  EXPECT_LT(rk.avoidance_m.y.lo(), rc.avoidance_m.y.lo());
}

TEST(PaperUnboundedU, UnboundedOrBackwardBoxGivesNoSet) {
  // Flight direction +y (yaw pi/2, pitch 0).
  const double yaw = M_PI / 2, pitch = 0.0;
  EXPECT_TRUE(UsableSet(IVec3::Around({-10, 50, 0}, 3.0), yaw, pitch));
  EXPECT_FALSE(UsableSet(IVec3(Interval(-1, 1), Interval(10, INFINITY), Interval(0)), yaw, pitch));  // unbounded
  EXPECT_FALSE(UsableSet(IVec3::Around({0, 5, 0}, 6.0), yaw, pitch));     // touches the origin
  EXPECT_FALSE(UsableSet(IVec3::Around({0, -40, 0}, 5.0), yaw, pitch));   // straddles the backward axis
  EXPECT_TRUE(UsableSet(IVec3::Around({-10, -40, 0}, 5.0), yaw, pitch));  // behind, on one side: a hard turn
}

TEST(PaperUnboundedU, ZeroInTheVelocityBoxGivesAnUnusableSet) {
  // Table II's two-sample box can contain zero: tau is unbounded and, with
  // no horizon, [U] = [v_a][tau] + [r_vsa] is unbounded: no set.
  const AvoidanceResult r =
      EvaluateObstacle({IVec3::Around({2, 100, 0}, 1.5), IVec3::Around({0, -5, 0}, 12.0), Interval(2.4, 2.6)},
                       {IVec3::Around({0, 18, 0}, 1.5), 2.5}, PaperAvoidance());
  EXPECT_FALSE(r.tau_s.IsBounded());
  ASSERT_TRUE(r.conflict);
  EXPECT_FALSE(r.avoidance_m.IsBounded());
  EXPECT_FALSE(UsableSet(r.avoidance_m, M_PI / 2, 0.0));
}

TEST(PaperEq3, MidpointDifferenceIsHalfAsWideAndCentredLikeTheIntervalOne) {
  EstimatorConfig paper;
  paper.mode = VelocityEstimatorMode::kPaperDifference;
  EstimatorConfig mid = paper;
  mid.mode = VelocityEstimatorMode::kMidpointDifference;
  VelocityEstimator a(paper, 0.25), b(mid, 0.25);
  const IVec3 s0 = IVec3::Around({0, 100, 0}, 1.5), s1 = IVec3::Around({0, 91, 0}, 1.5);
  EXPECT_FALSE(a.Update(s0));
  EXPECT_FALSE(b.Update(s0));
  const IVec3 ca = *a.Update(s1), cb = *b.Update(s1);
  EXPECT_NEAR(ca.y.Width(), 24.0, 1e-9);
  EXPECT_NEAR(cb.y.Width(), 12.0, 1e-9);
  EXPECT_NEAR(ca.y.Mid(), -36.0, 1e-9);
  EXPECT_NEAR(cb.y.Mid(), -36.0, 1e-9);
}

TEST(PaperEq19, ProcessNoiseMovesTheStateAndKeepsTheSpeed) {
  AgentState s;
  s.position_enu_m = {0, 0, 0};
  s.attitude_rad = {0, 0, M_PI / 2};
  s.velocity_enu_mps = {0, 18, 0};
  ProcessNoiseConfig w;
  w.position_sigma_m = 0.5;
  w.attitude_sigma_rad = 0.01;
  Rng r1(7), r2(7);
  AgentState a = s, b = s;
  AddProcessNoise(a, 18.0, w, r1);
  AddProcessNoise(b, 18.0, w, r2);
  EXPECT_EQ(a, b);  // deterministic from the generator
  EXPECT_NE(a.position_enu_m, s.position_enu_m);
  EXPECT_NE(a.attitude_rad, s.attitude_rad);
  EXPECT_NEAR(a.velocity_enu_mps.norm(), 18.0, 1e-12);
  EXPECT_NEAR((a.velocity_enu_mps - 18.0 * FlightDirection(a.attitude_rad.y(), a.attitude_rad.z())).norm(), 0.0, 1e-12);
  EXPECT_FALSE(ProcessNoiseConfig{}.Enabled());
}

}  // namespace
}  // namespace uavsim::core
