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
  IVec3 relative_position_m;    // [S]
  IVec3 relative_velocity_mps;  // [c]
  Interval radius_m;            // [r_b]
};

struct OwnInput {
  IVec3 velocity_mps;  // [v_a]
  double radius_m;
};

struct AvoidanceResult {
  Interval tau_s;         // Eq. 5
  IVec3 miss_m;           // Eq. 4 (MissForm: cross product, or S + c tau)
  Interval r_safe_m;      // Eq. 6
  Interval r_res_m;       // Eq. 7
  bool threat = false;    // trigger on tau
  bool conflict = false;  // threat and sup r_res > 0 and tau within horizon
  bool head_on = false;   // symmetry breaking used
  IVec3 correction_m;     // [r_vsa], Eq. 10
  IVec3 avoidance_m;      // [U], Eq. 11 (meaningful if conflict)
};

// Eq. 5 alone: -(S.c)/(c.c).
Interval TimeToClosestApproach(const IVec3& s, const IVec3& c);

// Eq. 4 in the paper's cross-product form, scaled to metres:
// [c] x ([S] x [c]) / ([c].[c]), each component ordered so that [c]'s squares
// are enclosed as squares, and intersected with the sphere on the diameter
// 0..S that every projection of S lies on (bounded even if 0 is in [c]).
// An enclosure of {c x (S x c) / |c|^2 : S in [S], c in [c]}.
IVec3 MissVector(const IVec3& s, const IVec3& c);

// An enclosure of {r / |r| : r in [r]} (Eq. 10's direction), per component
// from the monotonicity of x / |r|: within [-1, 1], and [-1, 1] where the
// box touches the origin.
IVec3 UnitVector(const IVec3& r);

// Whether an avoidance box [U] gives a usable heading set: bounded, and its
// heading interval relative to the flight direction (yaw, pitch) is not the
// whole circle (it neither touches the origin nor straddles the backward
// axis). See UnusableSet in core/config.hpp.
bool UsableSet(const IVec3& u, double yaw_rad, double pitch_rad);

// What EvaluateObstacle computes. kClassification: tau, r_safe, r_res,
// threat, conflict and head_on only (the same values as kFull), for a caller
// that resolves the conflict by other means (the free-heading cones):
// correction_m and avoidance_m keep their defaults (zero), and so does miss_m
// where only the correction needs it (the conservative form).
enum class EvaluationScope { kFull, kClassification };

// Evaluates one obstacle. `mode` must be kPoint or kInterval; in kPoint mode
// every box is first collapsed to its midpoint.
AvoidanceResult EvaluateObstacle(const ObstacleInput& obstacle, const OwnInput& own, const AvoidanceConfig& config,
                                 EvaluationScope scope = EvaluationScope::kFull);

}  // namespace uavsim::core
