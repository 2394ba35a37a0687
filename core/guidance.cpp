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
  const double target_elevation = std::atan2(to_target_m.z(), s_h.norm());      // Eq. 13
  const double flight_path_angle = std::atan2(velocity_mps.z(), v_h.norm());
  e.elevation_rad = target_elevation - flight_path_angle;
  return e;
}

}  // namespace uavsim::core
