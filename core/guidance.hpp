// Way-point guidance (paper Eqs. 12-16): the heading and elevation change
// that points the flight direction at the way-point. Heading change is in the
// ENU yaw sense (positive = counter-clockwise), within [-pi, pi]; elevation
// change = target elevation - current flight-path angle.
#pragma once

#include <Eigen/Core>

namespace uavsim::core {

struct GuidanceError {
  double heading_rad = 0.0;
  double elevation_rad = 0.0;
};

// `to_target_m`: way-point minus own position; `velocity_mps`: own velocity.
// A zero horizontal projection gives a zero heading error.
GuidanceError WaypointError(const Eigen::Vector3d& to_target_m, const Eigen::Vector3d& velocity_mps);

}  // namespace uavsim::core
