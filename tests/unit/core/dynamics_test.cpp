// Constant-speed particle dynamics (paper §IV-D): forward Euler position,
// rate and pitch limits, wrapped angles.
#include "core/dynamics.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Integrate, StraightFlightAdvancesByVelocityTimesDt) {
  AgentState s;
  s.attitude_rad = {0, 0, kPi / 2};
  s.velocity_enu_mps = {0, 18, 0};
  const AgentState n = Integrate(s, Eigen::Vector3d::Zero(), 18.0, 0.25, ControlConfig{});
  EXPECT_NEAR(n.position_enu_m.y(), 4.5, 1e-12);
  EXPECT_NEAR(n.velocity_enu_mps.norm(), 18.0, 1e-12);
  EXPECT_NEAR(n.velocity_enu_mps.y(), 18.0, 1e-12);
}

TEST(Integrate, RatesAreLimitedAndYawWraps) {
  ControlConfig c;
  AgentState s;
  s.attitude_rad = {0, 0, kPi - 0.01};
  s.rates_radps = {0, 0, c.max_rate_radps};
  const AgentState n = Integrate(s, {0, 0, 0.2}, 18.0, 0.25, c);
  EXPECT_DOUBLE_EQ(n.rates_radps.z(), c.max_rate_radps);
  EXPECT_LT(n.attitude_rad.z(), 0.0);  // wrapped past +pi to the negative side
  EXPECT_NEAR(n.attitude_rad.z(), kPi - 0.01 + c.max_rate_radps * 0.25 - 2 * kPi, 1e-12);
  EXPECT_NEAR(n.velocity_enu_mps.norm(), 18.0, 1e-12);  // constant speed
}

TEST(Integrate, SemiImplicitAttitudeUsesTheNewRate) {
  // yaw rate 0 -> 0.1 * 0.5 = 0.05 rad/s within the step; yaw += 0.05 * 0.5.
  AgentState s;
  s.velocity_enu_mps = {10, 0, 0};
  const AgentState n = Integrate(s, {0, 0, 0.1}, 10.0, 0.5, ControlConfig{});
  EXPECT_DOUBLE_EQ(n.rates_radps.z(), 0.05);
  EXPECT_DOUBLE_EQ(n.attitude_rad.z(), 0.025);
  EXPECT_DOUBLE_EQ(n.position_enu_m.x(), 5.0);  // the velocity of step k, not k+1
  EXPECT_NEAR(n.velocity_enu_mps.x(), 10.0 * std::cos(0.025), 1e-12);
  EXPECT_NEAR(n.velocity_enu_mps.y(), 10.0 * std::sin(0.025), 1e-12);
}

TEST(Integrate, PitchIsHeldAtItsLimitAndItsRateStopped) {
  ControlConfig c;
  c.max_pitch_rad = 0.3;
  AgentState s;
  s.attitude_rad = {0, 0.29, 0};
  s.rates_radps = {0, 0.5, 0};
  const AgentState n = Integrate(s, Eigen::Vector3d::Zero(), 18.0, 0.25, c);
  EXPECT_DOUBLE_EQ(n.attitude_rad.y(), 0.3);
  EXPECT_EQ(n.rates_radps.y(), 0.0);
  EXPECT_NEAR(n.velocity_enu_mps.z(), 18.0 * std::sin(0.3), 1e-12);
  s.attitude_rad.y() = -0.29;
  s.rates_radps.y() = -0.5;
  EXPECT_DOUBLE_EQ(Integrate(s, Eigen::Vector3d::Zero(), 18.0, 0.25, c).attitude_rad.y(), -0.3);
}

// Properties over random states and commands: the speed is the cruise
// speed, the angles stay in range and the rates within their limit.
TEST(Integrate, InvariantsHoldForRandomInputs) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ControlConfig c;
  for (int i = 0; i < 5000; ++i) {
    AgentState s;
    s.attitude_rad = {kPi * u(gen), c.max_pitch_rad * u(gen), kPi * u(gen)};
    s.rates_radps = {c.max_rate_radps * u(gen), c.max_rate_radps * u(gen), c.max_rate_radps * u(gen)};
    s.velocity_enu_mps = 18.0 * FlightDirection(s.attitude_rad.y(), s.attitude_rad.z());
    const Eigen::Vector3d cmd(5 * u(gen), 5 * u(gen), 5 * u(gen));
    const AgentState n = Integrate(s, cmd, 18.0, 0.25, c);
    EXPECT_NEAR(n.velocity_enu_mps.norm(), 18.0, 1e-9);
    EXPECT_LE(std::fabs(n.attitude_rad.y()), c.max_pitch_rad);
    EXPECT_GT(n.attitude_rad.z(), -kPi);
    EXPECT_LE(n.attitude_rad.z(), kPi);
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::fabs(n.rates_radps[k]), c.max_rate_radps);
    EXPECT_TRUE(((n.position_enu_m - s.position_enu_m) - s.velocity_enu_mps * 0.25).isZero(1e-12));
  }
}

TEST(WrapAngle, HalfOpenRange) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 0.0);
  EXPECT_NEAR(WrapAngle(-7.0), -7.0 + 2 * kPi, 1e-12);
}

TEST(FlightDirection, UnitVectorOfPitchAndYaw) {
  EXPECT_TRUE(FlightDirection(0, 0).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(FlightDirection(0, kPi / 2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(FlightDirection(kPi / 2, 0).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  const Eigen::Vector3d d = FlightDirection(0.3, -2.0);
  EXPECT_NEAR(d.norm(), 1.0, 1e-15);
  EXPECT_NEAR(std::asin(d.z()), 0.3, 1e-12);
  EXPECT_NEAR(std::atan2(d.y(), d.x()), -2.0, 1e-12);
}

}  // namespace
}  // namespace uavsim::core
