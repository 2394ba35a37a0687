// The adaptive loss deadline: floor while fast, factor x the slowest recent
// step under load, bounded by the ceiling, shrinking as slow steps leave the
// window; bad configuration and latencies are rejected.
#include "core/loss_deadline.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

LossDeadlineConfig Config(double floor_s, double factor, double ceiling_s, std::size_t window) {
  LossDeadlineConfig c;
  c.floor_s = floor_s;
  c.factor = factor;
  c.ceiling_s = ceiling_s;
  c.window_steps = window;
  return c;
}

TEST(LossDeadline, IsTheFloorBeforeAnyStepAndWhileStepsAreFast) {
  LossDeadline d(Config(1.5, 10.0, 60.0, 64));
  EXPECT_EQ(d.deadline_s(), 1.5);
  for (int i = 0; i < 1000; ++i) d.Observe(0.002);  // 500 steps/s
  EXPECT_EQ(d.deadline_s(), 1.5);
  EXPECT_EQ(d.slowest_recent_s(), 0.002);
}

TEST(LossDeadline, GrowsAtOnceWithASlowStep) {
  LossDeadline d(Config(1.5, 10.0, 60.0, 64));
  for (int i = 0; i < 10; ++i) d.Observe(0.01);
  d.Observe(1.25);  // the baseline's 64 agents: 0.8 steps/s
  EXPECT_DOUBLE_EQ(d.deadline_s(), 12.5);
  d.Observe(0.01);
  EXPECT_DOUBLE_EQ(d.deadline_s(), 12.5);  // the max, not the latest
}

TEST(LossDeadline, IsBoundedByTheCeiling) {
  LossDeadline d(Config(1.5, 10.0, 60.0, 64));
  d.Observe(30.0);
  EXPECT_EQ(d.deadline_s(), 60.0);
}

TEST(LossDeadline, ShrinksBackWhenSlowStepsLeaveTheWindow) {
  LossDeadline d(Config(1.0, 4.0, 100.0, 3));
  d.Observe(2.0);
  d.Observe(0.5);
  d.Observe(0.1);
  EXPECT_DOUBLE_EQ(d.deadline_s(), 8.0);
  d.Observe(0.1);  // 2.0 leaves: slowest 0.5
  EXPECT_DOUBLE_EQ(d.deadline_s(), 2.0);
  d.Observe(0.1);  // 0.5 leaves: slowest 0.1 -> floor
  EXPECT_DOUBLE_EQ(d.deadline_s(), 1.0);
}

TEST(LossDeadline, WindowMaxEqualsABruteForceMaxOnRandomLatencies) {
  std::mt19937_64 gen(11);
  std::lognormal_distribution<double> lat(-4.0, 1.5);
  for (std::size_t window : {1u, 2u, 7u, 64u}) {
    LossDeadline d(Config(0.5, 3.0, 1e9, window));
    std::vector<double> seen;
    for (int i = 0; i < 5000; ++i) {
      const double x = lat(gen);
      d.Observe(x);
      seen.push_back(x);
      double want = 0.0;
      for (std::size_t j = seen.size() > window ? seen.size() - window : 0; j < seen.size(); ++j) {
        want = std::max(want, seen[j]);
      }
      ASSERT_EQ(d.slowest_recent_s(), want) << "window " << window << " step " << i;
      ASSERT_EQ(d.deadline_s(), std::max(0.5, 3.0 * want));
    }
  }
}

TEST(LossDeadline, RejectsBadConfigurationAndLatencies) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(LossDeadline(Config(0.0, 10.0, 60.0, 64)), std::invalid_argument);
  EXPECT_THROW(LossDeadline(Config(nan, 10.0, 60.0, 64)), std::invalid_argument);
  EXPECT_THROW(LossDeadline(Config(1.5, 0.5, 60.0, 64)), std::invalid_argument);
  EXPECT_THROW(LossDeadline(Config(1.5, 10.0, 1.0, 64)), std::invalid_argument);
  EXPECT_THROW(LossDeadline(Config(1.5, 10.0, INFINITY, 64)), std::invalid_argument);
  EXPECT_THROW(LossDeadline(Config(1.5, 10.0, 60.0, 0)), std::invalid_argument);
  LossDeadline d(Config(1.5, 10.0, 60.0, 64));
  EXPECT_THROW(d.Observe(-0.001), std::invalid_argument);
  EXPECT_THROW(d.Observe(nan), std::invalid_argument);
  EXPECT_THROW(d.Observe(INFINITY), std::invalid_argument);
  try {
    d.Observe(-2.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-2.0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uavsim::core
