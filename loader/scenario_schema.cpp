// How to add an option key (say a new member of core::AvoidanceConfig):
//  1. declare the member with its default in core/config.hpp;
//  2. add ONE line to its table below: Real(name, member, range),
//     Integer(name, member, lo, hi) or Choice(name, member, {values...}).
// The reader and the writer (the effective configuration in the run record)
// both follow the table, and tests/unit/loader/scenario_loader_test.cpp
// fails to compile (a static_assert on the member count) until the
// round-trip comparison there names the new member too: one more line.
// A table's order is the order keys are written and listed in errors.
#include "loader/scenario_schema.hpp"

#include <array>
#include <charconv>

namespace uavsim::loader::schema {

std::string FormatNumber(double v) {
  std::array<char, 64> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), result.ptr);
}

const std::vector<Key<core::SensorConfig>>& SensorKeys() {
  using S = core::SensorConfig;
  static const std::vector<Key<S>> keys = {
      Real("range_m", &S::range_m, Range::kPositive),
      Real("camera_sigma_rad", &S::camera_sigma_rad, Range::kNonNegative),
      Real("range_sigma_m", &S::range_sigma_m, Range::kNonNegative),
      Real("airspeed_sigma_mps", &S::airspeed_sigma_mps, Range::kNonNegative),
      Real("position_sigma_m", &S::position_sigma_m, Range::kNonNegative),
      Real("confidence_k", &S::confidence_k, Range::kPositive),
  };
  return keys;
}

const std::vector<Key<core::EstimatorConfig>>& EstimatorKeys() {
  using S = core::EstimatorConfig;
  using M = core::VelocityEstimatorMode;
  static const std::vector<Key<S>> keys = {
      Choice("mode", &S::mode, {M::kPaperDifference, M::kMidpointDifference, M::kSetMembership}),
      Integer("window_samples", &S::window_samples, 1, 100),
      Real("rel_accel_bound_mps2", &S::rel_accel_bound_mps2, Range::kNonNegative),
      Integer("max_window_samples", &S::max_window_samples, 0, 100),
      Choice("frame", &S::frame, {core::EstimatorFrame::kRelative, core::EstimatorFrame::kOwnMotionRemoved}),
      Real("observed_accel_factor", &S::observed_accel_factor, Range::kNonNegative),
  };
  return keys;
}

const std::vector<Key<core::AvoidanceConfig>>& AvoidanceKeys() {
  using S = core::AvoidanceConfig;
  using core::AvoidanceMode;
  using core::CorrectionForm;
  using core::EmptyIntersectionPolicy;
  using core::IntersectionSpace;
  using core::ThreatTrigger;
  static const std::vector<Key<S>> keys = {
      Choice("mode", &S::mode,
             {AvoidanceMode::kOff, AvoidanceMode::kPoint, AvoidanceMode::kInterval, AvoidanceMode::kOrca}),
      Choice("trigger", &S::trigger, {ThreatTrigger::kSup, ThreatTrigger::kMid, ThreatTrigger::kInf}),
      Real("safety_factor", &S::safety_factor, Range::kNonNegative),
      Choice("intersection_space", &S::intersection_space, {IntersectionSpace::kVector, IntersectionSpace::kAngle}),
      Choice("empty_policy", &S::empty_policy, {EmptyIntersectionPolicy::kStop, EmptyIntersectionPolicy::kSkip}),
      Choice("correction", &S::correction, {CorrectionForm::kLiteral, CorrectionForm::kConservative}),
      Real("head_on_fraction", &S::head_on_fraction, Range::kNonNegative),
      Real("tau_horizon_s", &S::tau_horizon_s, Range::kNonNegative),  // 0 = none
      Choice("miss_form", &S::miss_form, {core::MissForm::kCrossProduct, core::MissForm::kSum}),
      Choice("negative_tau", &S::negative_tau, {core::NegativeTau::kClip, core::NegativeTau::kKeep}),
      Choice("unusable_set", &S::unusable_set, {core::UnusableSet::kDiscard, core::UnusableSet::kWholeCircle}),
      Choice("resolution", &S::resolution,
             {core::MultiObstacleResolution::kGreedyIntersection, core::MultiObstacleResolution::kFreeHeading}),
      Choice("responsibility", &S::responsibility, {core::Responsibility::kFull, core::Responsibility::kReciprocal}),
      Real("cone_horizon_s", &S::cone_horizon_s, Range::kPositive),
      Real("heading_step_rad", &S::heading_step_rad, Range::kPositive),
      Integer("heading_refinements", &S::heading_refinements, 0, 8),
      Real("elevation_step_rad", &S::elevation_step_rad, Range::kPositive),
      Real("max_elevation_rad", &S::max_elevation_rad, Range::kNonNegative),
      Choice("turn_model", &S::turn_model, {core::TurnModel::kInstant, core::TurnModel::kAccelLimited}),
      Real("turn_cost_weight", &S::turn_cost_weight, Range::kNonNegative),
      Real("vertical_cost_weight", &S::vertical_cost_weight, Range::kNonNegative),
      Choice("passing_rule", &S::passing_rule, {core::PassingRule::kNone, core::PassingRule::kCounterClockwise}),
      Real("passing_rule_cost_rad", &S::passing_rule_cost_rad, Range::kNonNegative),
      Real("passing_rule_angle_rad", &S::passing_rule_angle_rad, Range::kNonNegative),
      Real("passing_rule_margin_m", &S::passing_rule_margin_m, Range::kNonNegative),
      Choice("blocked_choice", &S::blocked_choice,
             {core::BlockedChoice::kLeastIntrusion, core::BlockedChoice::kMidpointClearance}),
      Real("cone_growth_limit_s", &S::cone_growth_limit_s, Range::kNonNegative),  // 0 = none
      Choice("cone_uncertainty", &S::cone_uncertainty, {core::ConeUncertainty::kSphere, core::ConeUncertainty::kBox}),
      Real("orca_horizon_s", &S::orca_horizon_s, Range::kPositive),
  };
  return keys;
}

const std::vector<Key<core::ControlConfig>>& ControlKeys() {
  using S = core::ControlConfig;
  static const std::vector<Key<S>> keys = {
      Real("kp", &S::kp, Range::kNonNegative),
      Real("kd", &S::kd, Range::kNonNegative),
      Real("max_roll_accel_radps2", &S::max_roll_accel_radps2, Range::kPositive),
      Real("max_pitch_accel_radps2", &S::max_pitch_accel_radps2, Range::kPositive),
      Real("max_yaw_accel_radps2", &S::max_yaw_accel_radps2, Range::kPositive),
      Real("max_rate_radps", &S::max_rate_radps, Range::kPositive),
      Real("max_pitch_rad", &S::max_pitch_rad, Range::kPositive),
      Choice("capture", &S::capture, {core::WaypointCapture::kPd, core::WaypointCapture::kTurnCircle}),
      Real("capture_radius_turns", &S::capture_radius_turns, Range::kNonNegative),
      Real("capture_rate_fraction", &S::capture_rate_fraction, Range::kPositive),
      Real("capture_rate_gain_per_s", &S::capture_rate_gain_per_s, Range::kPositive),
  };
  return keys;
}

const std::vector<Key<core::ProcessNoiseConfig>>& ProcessNoiseKeys() {
  using S = core::ProcessNoiseConfig;
  static const std::vector<Key<S>> keys = {
      Real("position_sigma_m", &S::position_sigma_m, Range::kNonNegative),
      Real("attitude_sigma_rad", &S::attitude_sigma_rad, Range::kNonNegative),
  };
  return keys;
}

const std::vector<Key<core::PerturbationConfig>>& PerturbationKeys() {
  using S = core::PerturbationConfig;
  static const std::vector<Key<S>> keys = {
      Real("position_sigma_m", &S::position_sigma_m, Range::kNonNegative),
      Real("velocity_sigma_mps", &S::velocity_sigma_mps, Range::kNonNegative),
  };
  return keys;
}

}  // namespace uavsim::loader::schema
