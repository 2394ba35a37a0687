// Every tunable of the algorithm, with the defaults of the project's own
// "interval" mode. Each open choice of the paper (ALGORITHM.md) is a named
// option here; PresetConfig() gives the four modes the Monte-Carlo study
// compares. Units are in the member names. The YAML loader checks the
// ranges of these values; ValidateScenario (core/scenario.hpp) the rules
// of a scenario as a whole.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace uavsim::core {

// Table II of the paper.
struct SensorConfig {
  double range_m = 250.0;              // sensor range (camera and range-finder)
  double camera_sigma_rad = 5.208e-5;  // azimuth, elevation and angular width
  double range_sigma_m = 0.5;          // range-finder (OpenMAS used 0.1)
  double airspeed_sigma_mps = 0.5;     // own velocity measurement, per axis
  double position_sigma_m = 0.5;       // own position measurement, per axis
  double confidence_k = 3.0;           // interval = measurement +- k sigma
};

enum class VelocityEstimatorMode {
  kPaperDifference,     // Eq. 3: ([S_k] - [S_{k-1}]) / dt
  kMidpointDifference,  // ([S_k] - mid[S_{k-1}]) / dt: a narrower reading of Eq. 3
  kSetMembership,       // window difference, inflated by the acceleration bound,
                        // intersected with the propagated previous estimate
};

// What the set-membership estimator's acceleration bound bounds.
enum class EstimatorFrame {
  kRelative,          // the relative acceleration of the pair (both agents' turns)
  kOwnMotionRemoved,  // the obstacle's own: the agent's displacement, known from
                      // its attitude and constant speed, is added back to [S]
                      // and its current velocity taken off the obstacle's box
};
// The window and the bound of the default (issue 12): with m = 8 and 1 m/s^2
// the box missed the true relative velocity in 42 % of the close-range
// (< 40 m) steps of a ring_16 run, whose agents turn at up to ~5 m/s^2
// each; with m = 4 and 4 m/s^2 it held it in all of them (docs/RESULTS.md).
// 4 m/s^2 is measured, not a physical bound (that is 2 V w_max ~ 38 m/s^2).
struct EstimatorConfig {
  VelocityEstimatorMode mode = VelocityEstimatorMode::kSetMembership;
  int window_samples = 4;             // m: difference over m steps (set-membership)
  double rel_accel_bound_mps2 = 4.0;  // bound on the relative acceleration, per axis
  // > window_samples: intersect the boxes of every window 1..max_window_samples
  // (each an enclosure under the same bound); 0 = window_samples alone.
  // Off in every preset, as is the frame below: neither collided less than
  // the default over issue 12's evaluation set (docs/RESULTS.md, fourth round).
  int max_window_samples = 0;
  EstimatorFrame frame = EstimatorFrame::kRelative;
  // > 0: each track's bound is, per axis, rel_accel_bound_mps2 plus this
  // factor times the acceleration the track itself shows (the second
  // difference of the position midpoints over two windows of
  // window_samples). A neighbour looping back to a way-point turns at up to
  // ~0.6 rad/s, ~10 m/s^2 at 18 m/s, and the fixed 4 m/s^2 box missed its
  // velocity in 55-72 % of the steps within 100 m (issue 12, sixth round).
  // 1 in the default "interval" (and "interval-free-heading") since issue
  // 12's sixth round: 27 collided runs of 5700 against 53 on seeds
  // 1001..1100, 2001..2100 and 3001..3100, every way-point reached
  // (docs/results_notes.md); 0 = off, as in every other preset.
  double observed_accel_factor = 1.0;
};

enum class AvoidanceMode {
  kOff,       // fly to way-points, ignore obstacles
  kPoint,     // the same geometry on the midpoints (no intervals)
  kInterval,  // interval vector sharing
  kOrca,      // 3-D ORCA (van den Berg et al., ISRR 2011) on the midpoints
};

// How the conflicts of several obstacles combine into one command (§5).
enum class MultiObstacleResolution {
  kGreedyIntersection,  // Algorithm 1: intersect the [U_i] greedily (paper)
  kFreeHeading,         // core/free_heading.hpp: the free directions left by
                        // the union of the interval conflict cones, by [tau]
};
// Who changes velocity to resolve a conflict (free-heading resolution).
enum class Responsibility {
  kFull,        // the agent assumes the obstacle keeps its velocity
  kReciprocal,  // each takes its Eq. 10 share (|v_b| / (|v_a| + |v_b|))
};
// How the free-heading resolution predicts a change of direction.
enum class TurnModel {
  kInstant,       // the candidate velocity from now on
  kAccelLimited,  // the current velocity for the time a rest-to-rest turn at
                  // the angular acceleration limit takes to reach half the
                  // change, sqrt(angle / accel), then the candidate
};
// A passing convention the two agents of a converging conflict share
// (free-heading resolution): the rules of the air's "both turn right".
enum class PassingRule {
  kNone,              // either side
  kCounterClockwise,  // the pair's relative motion circles counter-clockwise
                      // seen from above (z of S x (v_b - v_a) > 0): both agents
                      // of the pair compute the same sign, whatever the geometry
};
// How the free-heading resolution chooses when every candidate conflicts.
enum class BlockedChoice {
  kLeastIntrusion,     // the largest margin with the grown safe radius
  kMidpointClearance,  // the largest margin without the velocity box's growth
                       // (the position box kept): the nearest conflict decides,
                       // not the box's far-future growth
};
// How the free-heading cones enclose the boxes [S] and [v_b] (issue 12, fifth
// round). Both are sound: every member of the boxes is covered.
enum class ConeUncertainty {
  kSphere,  // spheres circumscribing the boxes: a safe radius R + |rad [S]| +
            // |rad [v_b]| t around the midpoint motion (Euclidean radii)
  kBox,     // the boxes themselves: {s + u t : s in [S], u in [v_b] - v} is a
            // box (per-axis radii rad [S] + rad [v_b] t); the margin is its
            // signed distance from the agent minus R (core/free_heading.hpp)
};
// Way-point guidance near the way-point (ALGORITHM.md §6).
enum class WaypointCapture {
  kPd,          // Eq. 17 on the heading error everywhere (paper)
  kTurnCircle,  // inside the capture radius: track the yaw rate of the arc
                // through the way-point, flying straight while the way-point
                // is inside the reachable turn circle (core/guidance.hpp)
};

enum class ThreatTrigger { kSup, kMid, kInf };        // tau >= 0 tested on
enum class IntersectionSpace { kVector, kAngle };     // Algorithm 1 space
enum class EmptyIntersectionPolicy { kStop, kSkip };  // paper: stop; OpenMAS: skip
enum class CorrectionForm {
  kLiteral,       // Eq. 10 evaluated in interval arithmetic as written
  kConservative,  // direction from the midpoint miss vector, magnitude sup r_res
};
// Options of the kLiteral correction (docs/PAPER.md); the first value of each
// is the paper's reading, the second what the project did before.
enum class MissForm {
  kCrossProduct,  // Eq. 4: [c] x ([S] x [c]) / ([c].[c]), intersected with Eq. 5's [S] + [c][tau]
  kSum,           // [S] + [c][tau] alone
};
enum class NegativeTau {
  kClip,  // [tau] cut to [0, horizon]: tau < 0 is "avoidance complete" (paper V-A)
  kKeep,  // [tau] cut to (-inf, horizon]: [v_a][tau] reaches behind the agent
};
enum class UnusableSet {
  kDiscard,      // a [U] that is unbounded, touches the origin or straddles the
                 // backward axis gives no set (no set left: way-point guidance)
  kWholeCircle,  // it becomes the heading interval [-pi, pi] (mid 0: hold heading)
};

struct AvoidanceConfig {
  AvoidanceMode mode = AvoidanceMode::kInterval;
  ThreatTrigger trigger = ThreatTrigger::kSup;
  // r_safe = r_a + s_f * r_b (Eq. 6); not given in the paper.
  double safety_factor = 2.0;
  IntersectionSpace intersection_space = IntersectionSpace::kAngle;
  EmptyIntersectionPolicy empty_policy = EmptyIntersectionPolicy::kSkip;
  CorrectionForm correction = CorrectionForm::kConservative;
  // Head-on symmetry breaking: if |mid r_m| < head_on_fraction * sup r_safe the
  // agent moves to its own right (rules of the air). 0 disables it.
  double head_on_fraction = 0.5;
  // Obstacles whose closest approach is further ahead than this are ignored
  // (tau is unbounded when the relative velocity box contains zero).
  // 0 = no horizon (the paper has none).
  double tau_horizon_s = 30.0;
  // Used by CorrectionForm::kLiteral only.
  MissForm miss_form = MissForm::kSum;
  NegativeTau negative_tau = NegativeTau::kKeep;
  UnusableSet unusable_set = UnusableSet::kWholeCircle;
  // Multi-obstacle resolution (issue 12).
  MultiObstacleResolution resolution = MultiObstacleResolution::kFreeHeading;
  // Free-heading resolution (core/free_heading.hpp).
  Responsibility responsibility = Responsibility::kReciprocal;
  double cone_horizon_s = 10.0;                      // conflicts further ahead are free
  double heading_step_rad = 0.0872664625997164788;   // candidate grid (5 deg)
  double elevation_step_rad = 0.174532925199432958;  // candidate grid (10 deg)
  double max_elevation_rad = 0.523598775598298873;   // |candidate path angle| (30 deg)
  // Headings between the grid's: after the grid's choice, the headings half a
  // step to either side of it, then a quarter step to either side of the
  // better, and so on, this many times (0: the grid alone). 0 in every
  // preset: 2 halves ring_16's and ring_32's collided runs on fresh seeds
  // but not the total over the seed sets (docs/results_notes.md,
  // issue 12's tenth round).
  int heading_refinements = 0;
  TurnModel turn_model = TurnModel::kAccelLimited;
  // Candidate cost (core/free_heading.hpp): change from the way-point
  // direction + turn_cost_weight * change from the flight direction; path
  // angle changes count vertical_cost_weight times a heading change.
  double turn_cost_weight = 1.0;
  double vertical_cost_weight = 1.0;
  // Passing convention for the obstacles that block the way-point direction,
  // converge, and fly at least passing_rule_angle_rad away from the agent's
  // direction (0: every one; 3 pi / 4: near head-on): a free candidate that
  // breaks it costs passing_rule_cost_rad more; when every candidate
  // conflicts, it loses passing_rule_margin_m of its margin (1e6: every
  // candidate that keeps the convention wins over it). Off in every preset:
  // on ring_16 no setting tried collided less than the default over 300
  // seeds (docs/RESULTS.md).
  PassingRule passing_rule = PassingRule::kNone;
  double passing_rule_cost_rad = 0.0;
  double passing_rule_angle_rad = 0.0;
  double passing_rule_margin_m = 1e6;
  BlockedChoice blocked_choice = BlockedChoice::kLeastIntrusion;
  // The free-heading cones' safe radius grows with the velocity box's radius
  // for at most this long (s), then stays: 0 = over the whole cone horizon
  // (every member of the boxes covered). Not an enclosure beyond the limit.
  // Off in every preset: 2.5 s and 5 s let ring_32 collide in 9-11 runs of
  // 100 (docs/RESULTS.md, fourth round).
  double cone_growth_limit_s = 0.0;
  // The cones' enclosure of the boxes: kBox is never more conservative than
  // kSphere (the box lies inside its circumscribed sphere). kBox is the
  // default since issue 12's fifth round (7 collided runs of 1450 in its
  // evaluation set against 14, and 16 of 3100 against 33 on fresh seeds:
  // docs/RESULTS.md); "interval-v4" keeps kSphere.
  ConeUncertainty cone_uncertainty = ConeUncertainty::kBox;
  // ORCA (core/orca.hpp): the time horizon of the truncated velocity obstacle.
  double orca_horizon_s = 10.0;
};

// Eq. 19's process noise w_k, added to the true state after each step (the
// paper gives no magnitude; 0 = off). Drawn from a generator of its own per
// agent, seeded from (run seed, agent id), so the sensor noise is the same
// with it on or off. The velocity follows the perturbed attitude (constant
// speed).
struct ProcessNoiseConfig {
  double position_sigma_m = 0.0;    // per axis, per step
  double attitude_sigma_rad = 0.0;  // pitch and yaw, per step
  bool Enabled() const { return position_sigma_m > 0.0 || attitude_sigma_rad > 0.0; }
};

// Eq. 17 and Table I (OpenMAS numbers), but Kp: with the derivative on the
// per-step error difference (Kd dt = 2.5 s) the paper's Kp 0.3 leaves a
// closed-loop pole at 0.13 1/s, an 8 s time constant, too slow to follow an
// avoidance command (the free-heading turn model assumes 1-2 s). Kp 0.6
// (pole 0.27 1/s, 3.7 s) is the default since issue 12; interval-greedy and
// interval-paper keep 0.3. Measured: ring_16 4/100 collided runs with 0.3,
// 2/100 with 0.6, 0/100 with 1.0, which lets S1 collide in 1/100.
struct ControlConfig {
  double kp = 0.6;
  double kd = 10.0;
  double max_roll_accel_radps2 = 0.05;
  double max_pitch_accel_radps2 = 0.2;
  double max_yaw_accel_radps2 = 0.2;
  double max_rate_radps = 1.0471975511965976;  // pi/3
  double max_pitch_rad = 1.0471975511965976;   // |pitch| limit (pi/3)
  WaypointCapture capture = WaypointCapture::kTurnCircle;
  // Turn-circle capture applies within this many minimum turn radii of the
  // way-point, tracks at most this fraction of the rate limit, and converges
  // on the commanded yaw rate with this gain (rad/s^2 per rad/s).
  double capture_radius_turns = 4.0;
  double capture_rate_fraction = 0.6;
  double capture_rate_gain_per_s = 2.0;
};

struct AlgorithmConfig {
  SensorConfig sensor;
  EstimatorConfig estimator;
  AvoidanceConfig avoidance;
  ControlConfig control;
  ProcessNoiseConfig process_noise;
};

// Names of the presets: "off", "point", "orca", "interval-paper",
// "interval-greedy" (the defaults before issue 12: greedy intersection, PD
// guidance, estimator window 8 and 1 m/s^2), "interval-free-heading"
// (free-heading resolution and turn-circle capture by name: today the same
// as "interval"), "interval-v4" (the default of issue 12's fourth round:
// the cones from the circumscribed spheres of the boxes), "interval-v5" (the
// default of issue 12's fifth round: the box cones, the estimator's fixed
// acceleration bound), "interval" (the project defaults).
std::vector<std::string> PresetNames();
// The preset's configuration, or nullopt for an unknown name.
std::optional<AlgorithmConfig> PresetConfig(const std::string& name);

const char* ToString(VelocityEstimatorMode m);
const char* ToString(AvoidanceMode m);
const char* ToString(ThreatTrigger t);
const char* ToString(IntersectionSpace s);
const char* ToString(EmptyIntersectionPolicy p);
const char* ToString(CorrectionForm c);
const char* ToString(MissForm f);
const char* ToString(NegativeTau t);
const char* ToString(UnusableSet u);
const char* ToString(MultiObstacleResolution r);
const char* ToString(Responsibility r);
const char* ToString(WaypointCapture w);
const char* ToString(TurnModel t);
const char* ToString(PassingRule p);
const char* ToString(BlockedChoice b);
const char* ToString(EstimatorFrame f);
const char* ToString(ConeUncertainty u);

}  // namespace uavsim::core
