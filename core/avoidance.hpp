// Avoidance of one obstacle (paper §III, Eqs. 4-11, ALGORITHM.md §4).
//
// Inputs: the obstacle's relative position box [S] (m, agent-centred ENU),
// relative velocity box [c] (m/s), radius box [r_b] (m); the agent's velocity
// box [v_a] (m/s) and radius r_a (m). Output: tau, r_m, r_res, whether it is a
// threat / conflict, and the avoidance box [U] = [v_a][tau] + [r_vsa] (m,
// agent-centred ENU): where the agent should be at tau.
#pragma once

#include <optional>

#include "core/config.hpp"
#include "core/ivec3.hpp"

namespace uavsim::core {

struct ObstacleInput {
  IVec3 relative_position_m;   // [S]
  IVec3 relative_velocity_mps; // [c]
  Interval radius_m;           // [r_b]
};

struct OwnInput {
  IVec3 velocity_mps;  // [v_a]
  double radius_m;
};

struct AvoidanceResult {
  Interval tau_s;            // Eq. 5
  IVec3 miss_m;              // Eq. 4, r_m = S + c tau
  Interval r_safe_m;         // Eq. 6
  Interval r_res_m;          // Eq. 7
  bool threat = false;       // trigger on tau
  bool conflict = false;     // threat and sup r_res > 0 and tau within horizon
  bool head_on = false;      // symmetry breaking used
  IVec3 correction_m;        // [r_vsa], Eq. 10
  IVec3 avoidance_m;         // [U], Eq. 11 (meaningful if conflict)
};

// Eq. 5 alone: -(S.c)/(c.c).
Interval TimeToClosestApproach(const IVec3& s, const IVec3& c);

// Evaluates one obstacle. `mode` must be kPoint or kInterval; in kPoint mode
// every box is first collapsed to its midpoint.
AvoidanceResult EvaluateObstacle(const ObstacleInput& obstacle, const OwnInput& own,
                                 const AvoidanceConfig& config);

}  // namespace uavsim::core
