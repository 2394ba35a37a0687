// 3-D Optimal Reciprocal Collision Avoidance (AvoidanceMode::kOrca), written
// from J. van den Berg, S. J. Guy, M. Lin, D. Manocha, "Reciprocal n-body
// collision avoidance", ISRR 2011: the velocity obstacle of each neighbour
// truncated at the time horizon tau, the vector u from the relative velocity
// to the closest point of its boundary, the half-space
//   ORCA = { v : (v - (v_A + u/2)) . n >= 0 }
// (n the outward normal there), and the velocity closest to the preferred
// one inside all half-spaces and the speed sphere |v| <= v_max: a 3-D linear
// program solved incrementally. When the half-spaces leave nothing, the
// paper's fallback: the velocity that minimises the largest penetration into
// the half-spaces (a 4-D linear program, solved by projecting onto each
// violated plane in turn). Units: m, s; relative quantities are B minus A.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace uavsim::core {

struct OrcaPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // v_A + u/2
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit; feasible side (v - point).n >= 0
};

// The ORCA half-space of agent A for neighbour B. `relative_position_m` is
// p_B - p_A, `relative_velocity_mps` is v_A - v_B, `combined_radius_m`
// r_A + r_B; `dt_s` the step used when already overlapping.
OrcaPlane OrcaHalfSpace(const Eigen::Vector3d& relative_position_m, const Eigen::Vector3d& relative_velocity_mps,
                        const Eigen::Vector3d& own_velocity_mps, double combined_radius_m, double horizon_s,
                        double dt_s);

struct OrcaSolution {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  bool feasible = true;  // false: the fallback (least penetration) was used
};

// The velocity within |v| <= max_speed_mps closest to `preferred_mps` that
// satisfies every plane, or the least-penetration velocity if none does.
OrcaSolution SolveOrca(const std::vector<OrcaPlane>& planes, const Eigen::Vector3d& preferred_mps,
                       double max_speed_mps);

}  // namespace uavsim::core
