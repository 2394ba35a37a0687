#include "core/control.hpp"

#include <algorithm>

namespace uavsim::core {

Eigen::Vector3d PdCommand(const Eigen::Vector2d& e, const Eigen::Vector2d& prev_e, const ControlConfig& config) {
  const Eigen::Vector2d raw = config.kp * e + config.kd * (e - prev_e);
  const double pitch = std::clamp(raw.x(), -config.max_pitch_accel_radps2, config.max_pitch_accel_radps2);
  const double yaw = std::clamp(raw.y(), -config.max_yaw_accel_radps2, config.max_yaw_accel_radps2);
  return {0.0, pitch, yaw};
}

}  // namespace uavsim::core
