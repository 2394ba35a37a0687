#include "core/guidance.hpp"

#include <cmath>

namespace uavsim::core {

GuidanceError WaypointError(const Eigen::Vector3d& to_target_m, const Eigen::Vector3d& velocity_mps) {
  GuidanceError e;
  const Eigen::Vector2d s_h(to_target_m.x(), to_target_m.y());
  const Eigen::Vector2d v_h(velocity_mps.x(), velocity_mps.y());
  // atan2 of cross and dot is Eq. 16's signed acos without its clamp problem.
  if (s_h.norm() > 1e-9 && v_h.norm() > 1e-9) {
    const double cross = v_h.x() * s_h.y() - v_h.y() * s_h.x();
    e.heading_rad = std::atan2(cross, v_h.dot(s_h));
  }
  const double target_elevation = std::atan2(to_target_m.z(), s_h.norm());  // Eq. 13
  const double flight_path_angle = std::atan2(velocity_mps.z(), v_h.norm());
  e.elevation_rad = target_elevation - flight_path_angle;
  return e;
}

std::optional<double> CaptureYawRate(const Eigen::Vector3d& to_target_m, const Eigen::Vector3d& velocity_mps,
                                     const ControlConfig& config) {
  constexpr double kHalfPi = 1.57079632679489662;
  const Eigen::Vector2d s_h(to_target_m.x(), to_target_m.y());
  const Eigen::Vector2d v_h(velocity_mps.x(), velocity_mps.y());
  const double speed = v_h.norm(), d = s_h.norm();
  const double w = config.capture_rate_fraction * config.max_rate_radps;
  if (speed < 1e-9 || d < 1e-9 || !(w > 0.0)) return std::nullopt;
  if (d > config.capture_radius_turns * speed / config.max_rate_radps) return std::nullopt;
  const double e = std::atan2(v_h.x() * s_h.y() - v_h.y() * s_h.x(), v_h.dot(s_h));
  const double arc_rate = 2.0 * speed * std::sin(e) / d;   // the arc through the way-point
  if (std::fabs(arc_rate) > w) return 0.0;                 // inside the turn circle
  if (std::fabs(e) > kHalfPi) return std::copysign(w, e);  // behind: turn toward it
  return arc_rate;
}

}  // namespace uavsim::core
