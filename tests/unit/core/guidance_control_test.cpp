// Way-point guidance (Eqs. 12-16), the PD controller with saturation
// (Eq. 17, Table I) and the constant-speed dynamics.
#include <cmath>

#include <gtest/gtest.h>

#include "core/control.hpp"
#include "core/dynamics.hpp"
#include "core/guidance.hpp"

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(WaypointError, HeadingSignIsCounterClockwisePositive) {
  const Eigen::Vector3d east(18, 0, 0);
  EXPECT_NEAR(WaypointError({0, 100, 0}, east).heading_rad, kPi / 2, 1e-12);   // north: turn left
  EXPECT_NEAR(WaypointError({0, -100, 0}, east).heading_rad, -kPi / 2, 1e-12); // south: turn right
  EXPECT_NEAR(std::fabs(WaypointError({-100, 0, 0}, east).heading_rad), kPi, 1e-12);
  EXPECT_NEAR(WaypointError({100, 0, 0}, east).heading_rad, 0.0, 1e-12);
}

TEST(WaypointError, ElevationIsTargetElevationMinusFlightPathAngle) {
  EXPECT_NEAR(WaypointError({100, 0, 100}, {18, 0, 0}).elevation_rad, kPi / 4, 1e-12);  // Eq. 13
  const Eigen::Vector3d climbing = 18.0 * FlightDirection(0.1, 0.0);
  EXPECT_NEAR(WaypointError({100, 0, 0}, climbing).elevation_rad, -0.1, 1e-12);
}

TEST(PdCommand, Eq17WithTableISaturation) {
  ControlConfig c;  // kp 0.3, kd 10, limits 0.2 rad/s^2
  const Eigen::Vector3d small = PdCommand({0.1, -0.2}, {0.1, -0.2}, c);
  EXPECT_NEAR(small.y(), 0.03, 1e-12);   // kp * e
  EXPECT_NEAR(small.z(), -0.06, 1e-12);
  EXPECT_DOUBLE_EQ(small.x(), 0.0);      // roll held
  const Eigen::Vector3d damped = PdCommand({0.1, 0.0}, {0.105, 0.0}, c);
  EXPECT_NEAR(damped.y(), 0.03 - 0.05, 1e-12);  // + kd * (e - e_prev)
  const Eigen::Vector3d big = PdCommand({2.0, -2.0}, {0.0, 0.0}, c);
  EXPECT_DOUBLE_EQ(big.y(), 0.2);
  EXPECT_DOUBLE_EQ(big.z(), -0.2);
}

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

TEST(WrapAngle, HalfOpenRange) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 0.0);
}

}  // namespace
}  // namespace uavsim::core
