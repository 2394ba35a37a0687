// Several obstacles (paper §III-E, Algorithm 1): the avoidance sets [U_i]
// ordered by priority mid(1/|[S_i]|) (nearest first) and intersected
// greedily, in vector space or in heading/elevation space. The result is the
// heading and elevation change to command, relative to the agent's current
// flight direction (ENU yaw sense: positive turns left / counter-clockwise;
// elevation positive climbs).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/config.hpp"
#include "core/ivec3.hpp"

namespace uavsim::core {

struct AvoidanceSet {
  std::size_t source = 0;  // caller's index (e.g. into the obstacle list)
  double priority = 0.0;   // mid(1 / |[S]|)
  IVec3 avoidance_m;       // [U]
};

struct Resolution {
  double heading_change_rad = 0.0;
  double elevation_change_rad = 0.0;
  std::vector<std::size_t> used;  // sources that took part, in order
};

// Heading and elevation of a box relative to the flight direction given by
// yaw and pitch (angle space of Fig. 5).
struct AngleBox {
  Interval heading_rad;
  Interval elevation_rad;
};
AngleBox ToAngles(const IVec3& u, double yaw_rad, double pitch_rad);

// nullopt if `sets` is empty. yaw/pitch: the agent's current flight direction.
std::optional<Resolution> Resolve(std::vector<AvoidanceSet> sets, double yaw_rad, double pitch_rad,
                                  const AvoidanceConfig& config);

}  // namespace uavsim::core
