#include "core/resolution.hpp"

#include <algorithm>

#include "core/sensing.hpp"

namespace uavsim::core {

AngleBox ToAngles(const IVec3& u, double yaw_rad, double pitch_rad) {
  const Eigen::Matrix3d enu_to_flight = BodyToEnu(Eigen::Vector3d(0.0, pitch_rad, yaw_rad)).transpose();
  const IVec3 f = Multiply(enu_to_flight, u);
  return {Atan2(f.y, f.x), Atan2(f.z, Sqrt(Sqr(f.x) + Sqr(f.y)))};
}

std::optional<Resolution> Resolve(std::vector<AvoidanceSet> sets, double yaw_rad, double pitch_rad,
                                  const AvoidanceConfig& config) {
  if (sets.empty()) return std::nullopt;
  // Nearest first; ties keep the caller's order so the result is deterministic.
  std::stable_sort(sets.begin(), sets.end(),
                   [](const AvoidanceSet& a, const AvoidanceSet& b) { return a.priority > b.priority; });
  Resolution out;
  const bool stop = config.empty_policy == EmptyIntersectionPolicy::kStop;
  AngleBox result;
  if (config.intersection_space == IntersectionSpace::kVector) {
    IVec3 acc = sets[0].avoidance_m;
    out.used.push_back(sets[0].source);
    for (std::size_t i = 1; i < sets.size(); ++i) {
      const IVec3 next = Intersect(acc, sets[i].avoidance_m);
      if (next.IsEmpty()) {
        if (stop) break;
        continue;
      }
      acc = next;
      out.used.push_back(sets[i].source);
    }
    result = ToAngles(acc, yaw_rad, pitch_rad);
  } else {
    result = ToAngles(sets[0].avoidance_m, yaw_rad, pitch_rad);
    out.used.push_back(sets[0].source);
    for (std::size_t i = 1; i < sets.size(); ++i) {
      const AngleBox a = ToAngles(sets[i].avoidance_m, yaw_rad, pitch_rad);
      const AngleBox next{Intersect(result.heading_rad, a.heading_rad),
                          Intersect(result.elevation_rad, a.elevation_rad)};
      if (next.heading_rad.IsEmpty() || next.elevation_rad.IsEmpty()) {
        if (stop) break;
        continue;
      }
      result = next;
      out.used.push_back(sets[i].source);
    }
  }
  out.heading_change_rad = result.heading_rad.IsEmpty() ? 0.0 : result.heading_rad.Mid();
  out.elevation_change_rad = result.elevation_rad.IsEmpty() ? 0.0 : result.elevation_rad.Mid();
  return out;
}

}  // namespace uavsim::core
