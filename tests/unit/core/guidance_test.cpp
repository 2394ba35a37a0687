// Way-point guidance (paper Eqs. 12-16): heading and elevation errors.
#include "core/guidance.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/dynamics.hpp"

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(WaypointError, HeadingSignIsCounterClockwisePositive) {
  const Eigen::Vector3d east(18, 0, 0);
  EXPECT_NEAR(WaypointError({0, 100, 0}, east).heading_rad, kPi / 2, 1e-12);    // north: turn left
  EXPECT_NEAR(WaypointError({0, -100, 0}, east).heading_rad, -kPi / 2, 1e-12);  // south: turn right
  EXPECT_NEAR(std::fabs(WaypointError({-100, 0, 0}, east).heading_rad), kPi, 1e-12);
  EXPECT_NEAR(WaypointError({100, 0, 0}, east).heading_rad, 0.0, 1e-12);
}

TEST(WaypointError, ElevationIsTargetElevationMinusFlightPathAngle) {
  EXPECT_NEAR(WaypointError({100, 0, 100}, {18, 0, 0}).elevation_rad, kPi / 4, 1e-12);  // Eq. 13
  const Eigen::Vector3d climbing = 18.0 * FlightDirection(0.1, 0.0);
  EXPECT_NEAR(WaypointError({100, 0, 0}, climbing).elevation_rad, -0.1, 1e-12);
}

TEST(WaypointError, NoHorizontalProjectionGivesNoHeadingError) {
  // Straight above: only the elevation error (pi/2) remains.
  const GuidanceError above = WaypointError({0, 0, 50}, {18, 0, 0});
  EXPECT_EQ(above.heading_rad, 0.0);
  EXPECT_NEAR(above.elevation_rad, kPi / 2, 1e-12);
  // Flying straight up: no horizontal velocity, no heading error either.
  EXPECT_EQ(WaypointError({100, 30, 0}, {0, 0, 18}).heading_rad, 0.0);
}

// Property: turning the flight direction by the heading error (and the
// flight-path angle by the elevation error) points it at the way-point.
TEST(WaypointError, ApplyingTheErrorPointsAtTheTarget) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double yaw = kPi * u(gen);
    const double pitch = 1.2 * u(gen);
    const Eigen::Vector3d target(300 * u(gen), 300 * u(gen), 100 * u(gen));
    if (std::hypot(target.x(), target.y()) < 1.0) continue;
    const GuidanceError e = WaypointError(target, 18.0 * FlightDirection(pitch, yaw));
    EXPECT_LE(std::fabs(e.heading_rad), kPi + 1e-12);
    const Eigen::Vector3d turned = FlightDirection(pitch + e.elevation_rad, yaw + e.heading_rad);
    EXPECT_NEAR(turned.dot(target.normalized()), 1.0, 1e-9) << i;
  }
}

}  // namespace
}  // namespace uavsim::core
