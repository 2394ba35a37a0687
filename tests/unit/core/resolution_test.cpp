// Algorithm 1: priority order, greedy intersection with stop/skip, in vector
// and in angle space.
#include "core/resolution.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ToAngles, RelativeToTheFlightDirection) {
  // Flying north (yaw pi/2); a point ahead and to the left (west) by 45 deg.
  const AngleBox a = ToAngles(IVec3(Eigen::Vector3d(-10, 10, 0)), kPi / 2, 0.0);
  EXPECT_NEAR(a.heading_rad.Mid(), kPi / 4, 1e-12);
  EXPECT_NEAR(a.elevation_rad.Mid(), 0.0, 1e-12);
  const AngleBox up = ToAngles(IVec3(Eigen::Vector3d(10, 0, 10)), 0.0, 0.0);
  EXPECT_NEAR(up.elevation_rad.Mid(), kPi / 4, 1e-12);
}

std::vector<AvoidanceSet> ThreeSets() {
  // Flying east. Set 0 is far, asks 10..20 deg left; set 1 is nearest, asks
  // 5..15 deg left; set 2 is middle and asks right (disjoint from both).
  auto box = [](double lo_deg, double hi_deg) {
    const double lo = lo_deg * kPi / 180, hi = hi_deg * kPi / 180;
    return IVec3(Interval(50, 60), Interval(60 * std::tan(lo), 50 * std::tan(hi)), Interval(-0.1, 0.1));
  };
  return {{0, 1.0 / 200, box(10, 20)}, {1, 1.0 / 50, box(5, 15)}, {2, 1.0 / 100, box(-20, -10)}};
}

TEST(Resolve, NearestFirstAndSkipContinuesPastAnEmptyIntersection) {
  AvoidanceConfig c;
  c.intersection_space = IntersectionSpace::kAngle;
  c.empty_policy = EmptyIntersectionPolicy::kSkip;
  const auto r = Resolve(ThreeSets(), 0.0, 0.0, c);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->used.size(), 2u);
  EXPECT_EQ(r->used[0], 1u);  // nearest first
  EXPECT_EQ(r->used[1], 0u);  // set 2 skipped, set 0 intersected
  EXPECT_GT(r->heading_change_rad, 5 * kPi / 180);
  EXPECT_LT(r->heading_change_rad, 20 * kPi / 180);
}

TEST(Resolve, StopPolicyEndsAtTheFirstEmptyIntersection) {
  AvoidanceConfig c;
  c.intersection_space = IntersectionSpace::kAngle;
  c.empty_policy = EmptyIntersectionPolicy::kStop;
  const auto r = Resolve(ThreeSets(), 0.0, 0.0, c);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->used.size(), 1u);
  EXPECT_EQ(r->used[0], 1u);
}

TEST(Resolve, VectorSpaceIntersectsBoxes) {
  AvoidanceConfig c;
  c.intersection_space = IntersectionSpace::kVector;
  std::vector<AvoidanceSet> sets{{0, 0.01, IVec3(Interval(40, 60), Interval(0, 10), Interval(0))},
                                 {1, 0.02, IVec3(Interval(50, 70), Interval(5, 20), Interval(0))}};
  const auto r = Resolve(sets, 0.0, 0.0, c);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->used.size(), 2u);
  // Intersection [50, 60] x [5, 10]: heading mid of atan2 over that box.
  const double lo = std::atan2(5.0, 60.0), hi = std::atan2(10.0, 50.0);
  EXPECT_NEAR(r->heading_change_rad, 0.5 * (lo + hi), 1e-9);
}

TEST(Resolve, NoSetsNoResolution) { EXPECT_FALSE(Resolve({}, 0.0, 0.0, AvoidanceConfig{}).has_value()); }

}  // namespace
}  // namespace uavsim::core
