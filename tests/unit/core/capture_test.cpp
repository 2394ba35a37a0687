// Way-point capture (ControlConfig::capture): the turn-circle law's rates,
// and the orbit of the paper's PD law that it is meant to remove.
#include <cmath>

#include <gtest/gtest.h>

#include "core/agent_controller.hpp"
#include "core/dynamics.hpp"
#include "core/guidance.hpp"

namespace uavsim::core {
namespace {

const Eigen::Vector3d kEast(18, 0, 0);

TEST(CaptureYawRate, OutsideTheCaptureRadiusIsLeftToThePdLaw) {
  ControlConfig c;  // 4 turn radii of 18 / (pi/3) = 17.2 m: 68.8 m
  EXPECT_FALSE(CaptureYawRate({100, 0, 0}, kEast, c).has_value());
  EXPECT_TRUE(CaptureYawRate({60, 0, 0}, kEast, c).has_value());
}

TEST(CaptureYawRate, AheadFliesTheArcThroughTheWayPoint) {
  ControlConfig c;
  const Eigen::Vector3d to(50, 10, 0);
  const double e = std::atan2(10.0, 50.0);
  const double rate = *CaptureYawRate(to, kEast, c);
  EXPECT_NEAR(rate, 2.0 * 18.0 * std::sin(e) / to.norm(), 1e-12);
  EXPECT_GT(rate, 0.0);  // left (counter-clockwise)
  // The arc of that rate, tangent to the velocity, passes through the way-point.
  const double radius = 18.0 / rate;
  EXPECT_NEAR((to - Eigen::Vector3d(0, radius, 0)).norm(), radius, 1e-9);
}

TEST(CaptureYawRate, InsideTheTurnCircleFliesStraightAndBehindTurnsHard) {
  ControlConfig c;
  EXPECT_EQ(*CaptureYawRate({0, 10, 0}, kEast, c), 0.0);  // abeam, 10 m: unreachable now
  const double w = c.capture_rate_fraction * c.max_rate_radps;
  EXPECT_NEAR(*CaptureYawRate({-60, -5, 0}, kEast, c), -w, 1e-12);  // behind, right
}

// Flies one agent with no obstacles from `start` (heading east) to `wp` and
// returns the number of steps to reach it, or -1 within `max_steps`.
int StepsToReach(WaypointCapture capture, const Eigen::Vector3d& wp, int max_steps) {
  AlgorithmConfig a;
  a.avoidance.mode = AvoidanceMode::kOff;
  a.control.capture = capture;
  a.sensor.airspeed_sigma_mps = 0.0;
  a.sensor.position_sigma_m = 0.0;
  AgentSpec spec;
  spec.name = "A1";
  spec.waypoints_enu_m = {wp};
  AgentController ctl(0, spec, a, 0.25, 2.0, 1);
  AgentState s;
  s.velocity_enu_mps = kEast;
  for (int k = 0; k < max_steps; ++k) {
    s = ctl.Step(s, {}).next;
    if (!s.IsActive()) return k + 1;
  }
  return -1;
}

TEST(WaypointCapture, PaperPdOrbitsAWayPointInsideItsTurnCircle) {
  // The failure issue 12 describes, reproduced: a way-point 12 m abeam is
  // inside the minimum turn circle; Eq. 17 turns at the rate limit and
  // circles it for the whole 120 s. (The turn-circle law does not fix this
  // closed loop yet: with the 0.2 rad/s^2 yaw acceleration limit the rate
  // lags its command by seconds; see docs/RESULTS.md. Not asserted here.)
  EXPECT_EQ(StepsToReach(WaypointCapture::kPd, {0, 12, 0}, 480), -1);
  // A way-point straight ahead is reached by both.
  EXPECT_GT(StepsToReach(WaypointCapture::kPd, {200, 0, 0}, 480), 0);
  EXPECT_GT(StepsToReach(WaypointCapture::kTurnCircle, {200, 0, 0}, 480), 0);
}

}  // namespace
}  // namespace uavsim::core
