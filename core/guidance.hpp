// Way-point guidance (paper Eqs. 12-16): the heading and elevation change
// that points the flight direction at the way-point. Heading change is in the
// ENU yaw sense (positive = counter-clockwise), within [-pi, pi]; elevation
// change = target elevation - current flight-path angle.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/config.hpp"

namespace uavsim::core {

struct GuidanceError {
  double heading_rad = 0.0;
  double elevation_rad = 0.0;
};

// `to_target_m`: way-point minus own position; `velocity_mps`: own velocity.
// A zero horizontal projection gives a zero heading error.
GuidanceError WaypointError(const Eigen::Vector3d& to_target_m, const Eigen::Vector3d& velocity_mps);

// Turn-circle-aware capture (WaypointCapture::kTurnCircle): the yaw rate
// (rad/s, ENU sense) to command while the way-point is within
// capture_radius_turns minimum turn radii (horizontally); nullopt outside.
// With the usable rate w = capture_rate_fraction * max_rate and the radius
// R = V_h / w of that turn: a way-point inside the turn circle on its side
// cannot be reached by turning, so the agent flies straight (rate 0) until
// it is outside; ahead (|e| <= pi/2) it flies the arc through the way-point,
// rate 2 V_h sin(e) / d; behind it turns at w toward it. The PD law of
// Eq. 17 instead keeps turning at the rate limit and orbits the way-point.
std::optional<double> CaptureYawRate(const Eigen::Vector3d& to_target_m, const Eigen::Vector3d& velocity_mps,
                                     const ControlConfig& config);

}  // namespace uavsim::core
