// Constant-speed particle dynamics (paper §IV-D), forward Euler over dt:
// position advances with the velocity at step k; Euler rates integrate the
// commanded angular accelerations (rate limited); the attitude integrates the
// rates (pitch limited, yaw wrapped to (-pi, pi]); the new velocity is
// speed * body x axis. Units: m, s, rad.
#pragma once

#include <Eigen/Core>

#include "core/config.hpp"
#include "core/rng.hpp"
#include "core/state.hpp"

namespace uavsim::core {

// The unit flight direction for pitch and yaw.
Eigen::Vector3d FlightDirection(double pitch_rad, double yaw_rad);

AgentState Integrate(const AgentState& s, const Eigen::Vector3d& accel_cmd_radps2, double speed_mps, double dt_s,
                     const ControlConfig& config);

// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

// Eq. 19's process noise w_k on a state just integrated: N(0, sigma^2) on
// each position axis, then on pitch and yaw (5 normals from `rng`, in that
// order); the velocity follows the new attitude at `speed_mps`.
void AddProcessNoise(AgentState& s, double speed_mps, const ProcessNoiseConfig& noise, Rng& rng);

}  // namespace uavsim::core
