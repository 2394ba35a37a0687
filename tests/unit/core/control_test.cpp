// The PD flight controller (paper Eq. 17) with the saturation of Table I.
#include "core/control.hpp"

#include <random>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

TEST(PdCommand, Eq17WithTableISaturation) {
  ControlConfig c;  // kd 10, limits 0.2 rad/s^2
  c.kp = 0.3;       // Table I (the default preset's is 0.6, see core/config.hpp)
  const Eigen::Vector3d small = PdCommand({0.1, -0.2}, {0.1, -0.2}, c);
  EXPECT_NEAR(small.y(), 0.03, 1e-12);  // kp * e
  EXPECT_NEAR(small.z(), -0.06, 1e-12);
  EXPECT_DOUBLE_EQ(small.x(), 0.0);  // roll held
  const Eigen::Vector3d damped = PdCommand({0.1, 0.0}, {0.105, 0.0}, c);
  EXPECT_NEAR(damped.y(), 0.03 - 0.05, 1e-12);  // + kd * (e - e_prev)
  const Eigen::Vector3d big = PdCommand({2.0, -2.0}, {0.0, 0.0}, c);
  EXPECT_DOUBLE_EQ(big.y(), 0.2);
  EXPECT_DOUBLE_EQ(big.z(), -0.2);
}

TEST(PdCommand, PitchAndYawHaveTheirOwnLimits) {
  ControlConfig c;
  c.max_pitch_accel_radps2 = 0.05;
  c.max_yaw_accel_radps2 = 0.5;
  const Eigen::Vector3d a = PdCommand({1.0, 1.0}, {0.0, 0.0}, c);  // raw 10.3 on both
  EXPECT_DOUBLE_EQ(a.y(), 0.05);
  EXPECT_DOUBLE_EQ(a.z(), 0.5);
  const Eigen::Vector3d b = PdCommand({-1.0, -1.0}, {0.0, 0.0}, c);
  EXPECT_DOUBLE_EQ(b.y(), -0.05);
  EXPECT_DOUBLE_EQ(b.z(), -0.5);
}

// Property: inside the limits the command is exactly kp e + kd (e - e_prev);
// outside it is the limit with the sign of that value.
TEST(PdCommand, SaturatedLinearLaw) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  ControlConfig c;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector2d e(u(gen), u(gen));
    const Eigen::Vector2d prev(u(gen), u(gen));
    const Eigen::Vector3d a = PdCommand(e, prev, c);
    const Eigen::Vector2d raw = c.kp * e + c.kd * (e - prev);
    const double limits[2] = {c.max_pitch_accel_radps2, c.max_yaw_accel_radps2};
    for (int k = 0; k < 2; ++k) {
      const double want = std::fabs(raw[k]) <= limits[k] ? raw[k] : std::copysign(limits[k], raw[k]);
      EXPECT_DOUBLE_EQ(a[k + 1], want);
    }
    EXPECT_EQ(a.x(), 0.0);
  }
}

}  // namespace
}  // namespace uavsim::core
