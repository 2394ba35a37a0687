// Multi-obstacle resolution by free headings (issue 12; ALGORITHM.md §5,
// MultiObstacleResolution::kFreeHeading).
//
// Each obstacle's interval data become a conflict cone in the agent's
// velocity space: the constant-speed flight directions whose straight-line
// prediction loses separation with the obstacle within the cone horizon.
// The boxes' uncertainty is kept either as the boxes themselves (the
// default, ConeUncertainty::kBox: a conflict iff the box of relative
// positions at t comes within R_safe, see ConflictMargin) or as the spheres
// around them, a growing safe radius (ConeUncertainty::kSphere),
//   |S_mid + (v_b,mid - v_eff) t| < R_safe + rho_S + rho_v t,
// with rho_S and rho_v the radii of the boxes [S] and [v_b] (plus the own
// velocity box where responsibility is reciprocal); in both, every member
// of the boxes is covered. With reciprocal responsibility the agent takes its Eq. 10
// share of the change: v_eff = v_a + (v - v_a) / share.
//
// Each candidate direction gets a margin: the least, over the obstacles and
// the cone horizon, of the midpoint distance minus the grown safe radius
// (negative: a predicted intrusion). The command is the free candidate
// (margin > 0 for every obstacle) of least cost, the cost being its change
// from the preferred direction (the way-point) plus turn_cost_weight times
// its change from the current flight direction, vertical changes weighted
// by vertical_cost_weight. The second term is commitment: once a side is
// taken it stays cheaper than its mirror image, so symmetric encounters do
// not flip between sides (or between climbing and descending) from one step
// to the next. Remaining ties go to the agent's right (rules of the air),
// then level flight. If no candidate is free, the one with the largest
// margin wins (the least intrusion, so the nearest and the earliest
// conflicts weigh most: prioritised by [tau]): of the candidates whose
// margin is within 1e-9 m of the largest, the cheapest (at equal cost the
// first in grid order). Inside a safe sphere every separating direction
// has the same margin and the cost decides.
// Options (off in every preset; docs/RESULTS.md, issue 12's ring_16
// bullet): a passing convention for converging obstacles that block the
// way-point direction (PassingRule: the pair's relative motion circling
// counter-clockwise, which both agents compute alike), and, when every
// candidate is blocked, margins without the velocity box's growth
// (BlockedChoice::kMidpointClearance), and headings between the grid's
// around its choice (AvoidanceConfig::heading_refinements: a cheaper free
// one, or when every candidate is blocked a higher margin, wins).
// Units: m, s, rad; ENU, agent-centred positions; yaw counter-clockwise.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/config.hpp"

namespace uavsim::core {

struct ConeObstacle {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // mid [S]
  double position_radius_m = 0.0;                          // |rad [S]|
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // mid [v_b], absolute
  double velocity_radius_mps = 0.0;                        // |rad [v_b]| (+ own part)
  double safe_radius_m = 0.0;                              // sup r_safe (Eq. 6)
  double share = 1.0;                                      // responsibility in (0, 1]
  // The velocity box grows the safe radius for at most this long (s): beyond
  // it the radius stays R + rho_S + rho_v growth_limit_s (+infinity: over the
  // whole horizon, an enclosure of every member of the boxes).
  double growth_limit_s = std::numeric_limits<double>::infinity();
  // ConeUncertainty::kBox: the margin from the boxes' per-axis radii below,
  // not from the circumscribed spheres' position_radius_m and
  // velocity_radius_mps (which stay set: the sphere margin is a lower bound).
  bool box = false;
  Eigen::Vector3d position_half_m = Eigen::Vector3d::Zero();    // rad [S], per axis
  Eigen::Vector3d velocity_half_mps = Eigen::Vector3d::Zero();  // rad [v_b], per axis
};

// One candidate: offsets from the preferred direction, in preference order.
// The slots number the grid's distinct heading and path-angle offsets
// (MakeCandidateGrid sets them), so that ChooseFreeHeading evaluates the
// trigonometry of each once per step, not once per candidate.
struct CandidateOffset {
  double heading_rad;      // added to the preferred yaw
  double elevation_rad;    // added to the preferred path angle
  int heading_slot = 0;    // index of heading_rad among the distinct heading offsets
  int elevation_slot = 0;  // index of elevation_rad among the distinct path-angle offsets
};
// The candidate grid of `config` in preference order: |heading offset| +
// vertical_cost_weight |elevation offset| ascending, right before left, level before climbing.
std::vector<CandidateOffset> MakeCandidateGrid(const AvoidanceConfig& config);

// The first time in [0, horizon] at which `candidate_velocity_mps` loses
// separation with `o` (0 if already inside and not separating); +infinity if
// it does not within the horizon. The growth over the whole horizon (it
// ignores growth_limit_s), and the sphere form always (it ignores box).
double FirstConflictTime(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                         const Eigen::Vector3d& candidate_velocity_mps, double horizon_s);
// The same with a turn lag (TurnModel::kAccelLimited): the agent keeps
// own_velocity_mps for lag_s, then flies the candidate.
double FirstConflictTimeWithLag(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                                const Eigen::Vector3d& candidate_velocity_mps, double lag_s, double horizon_s);

// The margin of `candidate_velocity_mps` against `o` (m): the minimum over
// t in [0, horizon] of |S_mid + (v_b - v_eff) t| - (R + rho_S + rho_v
// min(t, growth_limit_s)). Free if > 0. Closed form (the function is convex
// in t on each side of the growth limit).
// With o.box (ConeUncertainty::kBox): the minimum over t of d(t) - R, d(t)
// the signed distance from the agent (the origin) to the box B(t) = {s + u t
// : s in [S], u in [v_b] - v_eff}, midpoint m(t) = S_mid + u_mid t and
// per-axis radii h(t) = rad [S] + rad [v_b] min(t, growth_limit_s). With
// g_i(t) = |m_i(t)| - h_i(t): d = |max(g, 0)| if some g_i > 0 (outside), else
// max_i g_i (inside, minus the depth). d is the signed distance of g from the
// negative orthant, convex and non-decreasing in g, and each g_i is convex in
// t, so d(t) is convex: its minimum is found exactly among the kinks of the
// g_i, their zeros and crossings and the stationary points of |max(g, 0)|.
// So a candidate is free exactly when no member of the boxes comes within R,
// and the margin is never below the sphere form's (the box lies in its
// circumscribed sphere).
double ConflictMargin(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                      const Eigen::Vector3d& candidate_velocity_mps, double horizon_s);
// The same with the turn lag of FirstConflictTimeWithLag.
double ConflictMarginWithLag(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                             const Eigen::Vector3d& candidate_velocity_mps, double lag_s, double horizon_s);

// Limits of the turn model: angular accelerations (rad/s^2).
struct TurnLimits {
  double yaw_accel_radps2 = 0.2;
  double pitch_accel_radps2 = 0.2;
};

struct FreeHeadingResult {
  bool preferred_free = true;  // the preferred direction conflicts with none
  bool blocked = false;        // no candidate is free: the largest margin won
  double yaw_rad = 0.0;        // chosen direction
  double path_angle_rad = 0.0;
  double worst_margin_m = std::numeric_limits<double>::infinity();  // of the chosen (ConflictMargin)
  std::vector<std::size_t> blocking;  // obstacles (indices) in conflict with the preferred
};

// `preferred_yaw_rad`, `preferred_path_angle_rad`: the way-point direction;
// `own_velocity_mps`: the agent's current velocity; `speed_mps`: its
// constant speed.
FreeHeadingResult ChooseFreeHeading(const std::vector<ConeObstacle>& obstacles,
                                    const std::vector<CandidateOffset>& grid, const Eigen::Vector3d& own_velocity_mps,
                                    double speed_mps, double preferred_yaw_rad, double preferred_path_angle_rad,
                                    const AvoidanceConfig& config, const TurnLimits& limits = {});

}  // namespace uavsim::core
