#include "core/dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace uavsim::core {

double WrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  double w = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

Eigen::Vector3d FlightDirection(double pitch_rad, double yaw_rad) {
  const double cp = std::cos(pitch_rad);
  return {cp * std::cos(yaw_rad), cp * std::sin(yaw_rad), std::sin(pitch_rad)};
}

AgentState Integrate(const AgentState& s, const Eigen::Vector3d& accel_cmd_radps2, double speed_mps, double dt_s,
                     const ControlConfig& config) {
  AgentState n = s;
  // Forward Euler for the position (velocity of step k); the rates are
  // integrated first and the attitude with the new rates (semi-implicit), so
  // a command acts within the step it is given.
  n.position_enu_m = s.position_enu_m + s.velocity_enu_mps * dt_s;
  for (int i = 0; i < 3; ++i) {
    n.rates_radps[i] =
        std::clamp(s.rates_radps[i] + accel_cmd_radps2[i] * dt_s, -config.max_rate_radps, config.max_rate_radps);
  }
  n.attitude_rad = s.attitude_rad + n.rates_radps * dt_s;
  if (std::fabs(n.attitude_rad.y()) > config.max_pitch_rad) {
    n.attitude_rad.y() = std::copysign(config.max_pitch_rad, n.attitude_rad.y());
    n.rates_radps.y() = 0.0;
  }
  n.attitude_rad.x() = WrapAngle(n.attitude_rad.x());
  n.attitude_rad.z() = WrapAngle(n.attitude_rad.z());
  n.velocity_enu_mps = speed_mps * FlightDirection(n.attitude_rad.y(), n.attitude_rad.z());
  return n;
}

void AddProcessNoise(AgentState& s, double speed_mps, const ProcessNoiseConfig& noise, Rng& rng) {
  for (int i = 0; i < 3; ++i) s.position_enu_m[i] += rng.Normal(noise.position_sigma_m);
  s.attitude_rad.y() += rng.Normal(noise.attitude_sigma_rad);
  s.attitude_rad.z() = WrapAngle(s.attitude_rad.z() + rng.Normal(noise.attitude_sigma_rad));
  s.velocity_enu_mps = speed_mps * FlightDirection(s.attitude_rad.y(), s.attitude_rad.z());
}

}  // namespace uavsim::core
