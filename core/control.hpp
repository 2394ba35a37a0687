// The PD flight controller (paper Eq. 17) with the saturation of Table I:
// angular acceleration = Kp e + Kd (e_k - e_{k-1}) on pitch and yaw, each
// clamped to its limit; roll is held at zero. Units: rad, rad/s^2.
#pragma once

#include <Eigen/Core>

#include "core/config.hpp"

namespace uavsim::core {

// e and prev_e: (pitch, yaw) errors this step and last step. Returns the
// commanded (roll, pitch, yaw) angular accelerations after saturation.
Eigen::Vector3d PdCommand(const Eigen::Vector2d& e, const Eigen::Vector2d& prev_e, const ControlConfig& config);

}  // namespace uavsim::core
