#include "core/config.hpp"

namespace uavsim::core {

std::vector<std::string> PresetNames() {
  return {"off",         "point",       "orca",    "interval-paper", "interval-greedy", "interval-free-heading",
          "interval-v4", "interval-v5", "interval"};
}

std::optional<AlgorithmConfig> PresetConfig(const std::string& name) {
  AlgorithmConfig c;  // the project defaults are the "interval" preset
  if (name == "interval") return c;
  if (name == "interval-free-heading") {
    c.avoidance.resolution = MultiObstacleResolution::kFreeHeading;
    c.control.capture = WaypointCapture::kTurnCircle;
    return c;
  }
  // Issue 12's sixth-round default stays out of every other preset, so that
  // each keeps the estimator it was measured with.
  c.estimator.observed_accel_factor = 0.0;
  // The default of issue 12's fifth round: the box cones with the fixed
  // acceleration bound.
  if (name == "interval-v5") return c;
  if (name == "off") {
    c.avoidance.mode = AvoidanceMode::kOff;
    return c;
  }
  if (name == "point") {
    c.avoidance.mode = AvoidanceMode::kPoint;
    return c;
  }
  if (name == "orca") {
    c.avoidance.mode = AvoidanceMode::kOrca;
    return c;
  }
  if (name == "interval-greedy") {
    // The defaults before issue 12: Algorithm 1's greedy intersection, the
    // paper's PD way-point guidance everywhere with Kp 0.3, the estimator's
    // window of 8 samples and 1 m/s^2 relative acceleration bound.
    c.avoidance.resolution = MultiObstacleResolution::kGreedyIntersection;
    c.control.capture = WaypointCapture::kPd;
    c.estimator.window_samples = 8;
    c.estimator.rel_accel_bound_mps2 = 1.0;
    c.control.kp = 0.3;
    c.avoidance.cone_uncertainty = ConeUncertainty::kSphere;  // no cones: the same commands either way
    return c;
  }
  if (name == "interval-v4") {
    // The default of issue 12's fourth round: the free-heading cones grow
    // with the circumscribed spheres of the boxes [S] and [v_b].
    c.avoidance.cone_uncertainty = ConeUncertainty::kSphere;
    return c;
  }
  if (name == "interval-paper") {
    c.avoidance.resolution = MultiObstacleResolution::kGreedyIntersection;
    c.control.capture = WaypointCapture::kPd;
    // The paper's literal choices: two-sample difference, sup tau trigger,
    // vector-space intersection that stops at the first empty one, Eq. 10 in
    // interval arithmetic, OpenMAS's safety factor 1.2, no symmetry breaking.
    c.estimator.mode = VelocityEstimatorMode::kPaperDifference;
    c.control.kp = 0.3;  // Table I
    c.avoidance.safety_factor = 1.2;
    c.avoidance.intersection_space = IntersectionSpace::kVector;
    c.avoidance.empty_policy = EmptyIntersectionPolicy::kStop;
    c.avoidance.correction = CorrectionForm::kLiteral;
    c.avoidance.head_on_fraction = 0.0;
    // Eq. 4 in its cross-product form, tau < 0 = avoidance complete, no tau
    // horizon, an unbounded or backward [U] gives no set (docs/PAPER.md).
    c.avoidance.miss_form = MissForm::kCrossProduct;
    c.avoidance.negative_tau = NegativeTau::kClip;
    c.avoidance.unusable_set = UnusableSet::kDiscard;
    c.avoidance.tau_horizon_s = 0.0;
    c.avoidance.cone_uncertainty = ConeUncertainty::kSphere;  // no cones: the same commands either way
    return c;
  }
  return std::nullopt;
}

const char* ToString(VelocityEstimatorMode m) {
  switch (m) {
    case VelocityEstimatorMode::kPaperDifference: return "paper-difference";
    case VelocityEstimatorMode::kMidpointDifference: return "midpoint-difference";
    case VelocityEstimatorMode::kSetMembership: return "set-membership";
  }
  return "?";
}
const char* ToString(AvoidanceMode m) {
  switch (m) {
    case AvoidanceMode::kOff: return "off";
    case AvoidanceMode::kPoint: return "point";
    case AvoidanceMode::kInterval: return "interval";
    case AvoidanceMode::kOrca: return "orca";
  }
  return "?";
}
const char* ToString(ThreatTrigger t) {
  switch (t) {
    case ThreatTrigger::kSup: return "sup";
    case ThreatTrigger::kMid: return "mid";
    case ThreatTrigger::kInf: return "inf";
  }
  return "?";
}
const char* ToString(IntersectionSpace s) { return s == IntersectionSpace::kVector ? "vector" : "angle"; }
const char* ToString(EmptyIntersectionPolicy p) { return p == EmptyIntersectionPolicy::kStop ? "stop" : "skip"; }
const char* ToString(CorrectionForm c) { return c == CorrectionForm::kLiteral ? "literal" : "conservative"; }
const char* ToString(MissForm f) { return f == MissForm::kCrossProduct ? "cross-product" : "sum"; }
const char* ToString(NegativeTau t) { return t == NegativeTau::kClip ? "clip" : "keep"; }
const char* ToString(UnusableSet u) { return u == UnusableSet::kDiscard ? "discard" : "whole-circle"; }

const char* ToString(MultiObstacleResolution r) {
  return r == MultiObstacleResolution::kGreedyIntersection ? "greedy-intersection" : "free-heading";
}
const char* ToString(Responsibility r) { return r == Responsibility::kFull ? "full" : "reciprocal"; }
const char* ToString(TurnModel t) { return t == TurnModel::kInstant ? "instant" : "accel-limited"; }
const char* ToString(PassingRule p) { return p == PassingRule::kNone ? "none" : "counter-clockwise"; }
const char* ToString(EstimatorFrame f) { return f == EstimatorFrame::kRelative ? "relative" : "own-motion-removed"; }
const char* ToString(BlockedChoice b) {
  return b == BlockedChoice::kLeastIntrusion ? "least-intrusion" : "midpoint-clearance";
}
const char* ToString(ConeUncertainty u) { return u == ConeUncertainty::kSphere ? "sphere" : "box"; }
const char* ToString(WaypointCapture w) { return w == WaypointCapture::kPd ? "pd" : "turn-circle"; }

}  // namespace uavsim::core
