// core/config: the presets of the Monte-Carlo study and the option
// names (which the scenario files use).
#include "core/config.hpp"

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

TEST(Presets, NamesAndUnknown) {
  EXPECT_EQ(PresetNames(),
            (std::vector<std::string>{"off", "point", "orca", "interval-paper", "interval-greedy",
                                      "interval-free-heading", "interval-v4", "interval-v5", "interval"}));
  for (const std::string& n : PresetNames()) EXPECT_TRUE(PresetConfig(n).has_value()) << n;
  EXPECT_FALSE(PresetConfig("Interval").has_value());
  EXPECT_FALSE(PresetConfig("").has_value());
}

TEST(Presets, IntervalIsTheDefaults) {
  const AlgorithmConfig d;
  const AlgorithmConfig p = *PresetConfig("interval");
  EXPECT_EQ(p.avoidance.mode, AvoidanceMode::kInterval);
  EXPECT_EQ(p.avoidance.safety_factor, d.avoidance.safety_factor);
  EXPECT_EQ(p.estimator.mode, VelocityEstimatorMode::kSetMembership);
  EXPECT_EQ(p.avoidance.intersection_space, IntersectionSpace::kAngle);
  EXPECT_EQ(p.avoidance.empty_policy, EmptyIntersectionPolicy::kSkip);
  EXPECT_EQ(p.avoidance.correction, CorrectionForm::kConservative);
}

TEST(Presets, FourthRoundOptionsAreOffInEveryPreset) {
  // Issue 12's intersected windows, own-motion-removed frame and cone growth
  // limit collided no less than the default (docs/RESULTS.md): off everywhere.
  for (const std::string& n : PresetNames()) {
    const AlgorithmConfig p = *PresetConfig(n);
    EXPECT_EQ(p.estimator.max_window_samples, 0) << n;
    EXPECT_EQ(p.estimator.frame, EstimatorFrame::kRelative) << n;
    EXPECT_EQ(p.avoidance.cone_growth_limit_s, 0.0) << n;
    EXPECT_EQ(p.avoidance.heading_refinements, 0) << n;  // the tenth round's, likewise
  }
}

TEST(Presets, ObservedAccelerationBoundIsInTheDefaultOnly) {
  // Issue 12's sixth round: estimator.observed_accel_factor 1 in "interval"
  // (and "interval-free-heading", the same by name), 0 in every other preset.
  for (const std::string& n : PresetNames()) {
    const AlgorithmConfig p = *PresetConfig(n);
    const bool default_preset = n == "interval" || n == "interval-free-heading";
    EXPECT_EQ(p.estimator.observed_accel_factor, default_preset ? 1.0 : 0.0) << n;
  }
  EXPECT_EQ(AlgorithmConfig{}.estimator.observed_accel_factor, 1.0);
}

TEST(Presets, IntervalV5IsTheDefaultWithTheFixedAccelerationBound) {
  // Issue 12's sixth round raised each track's acceleration bound by the
  // acceleration it shows; the fifth round's default stays reachable as
  // "interval-v5": the same configuration with the observed part off.
  const AlgorithmConfig d = *PresetConfig("interval");
  AlgorithmConfig v5 = *PresetConfig("interval-v5");
  EXPECT_EQ(d.estimator.observed_accel_factor, 1.0);
  EXPECT_EQ(v5.estimator.observed_accel_factor, 0.0);
  EXPECT_EQ(v5.avoidance.cone_uncertainty, ConeUncertainty::kBox);
  EXPECT_EQ(v5.avoidance.resolution, d.avoidance.resolution);
  EXPECT_EQ(v5.avoidance.responsibility, d.avoidance.responsibility);
  EXPECT_EQ(v5.avoidance.cone_horizon_s, d.avoidance.cone_horizon_s);
  EXPECT_EQ(v5.control.kp, d.control.kp);
  EXPECT_EQ(v5.control.capture, d.control.capture);
  EXPECT_EQ(v5.estimator.window_samples, d.estimator.window_samples);
  EXPECT_EQ(v5.estimator.rel_accel_bound_mps2, d.estimator.rel_accel_bound_mps2);
}

TEST(Presets, IntervalV4IsTheDefaultWithTheCircumscribedSpheres) {
  // Issue 12's fifth round made the cones from the boxes the default; the
  // fourth round's default stays reachable as "interval-v4", and the
  // greedy presets (which build no cones) name the sphere form.
  const AlgorithmConfig d = *PresetConfig("interval");
  AlgorithmConfig v4 = *PresetConfig("interval-v4");
  EXPECT_EQ(d.avoidance.cone_uncertainty, ConeUncertainty::kBox);
  EXPECT_EQ(v4.avoidance.cone_uncertainty, ConeUncertainty::kSphere);
  EXPECT_EQ(PresetConfig("interval-greedy")->avoidance.cone_uncertainty, ConeUncertainty::kSphere);
  EXPECT_EQ(PresetConfig("interval-paper")->avoidance.cone_uncertainty, ConeUncertainty::kSphere);
  v4.avoidance.cone_uncertainty = ConeUncertainty::kBox;
  EXPECT_EQ(v4.avoidance.resolution, d.avoidance.resolution);
  EXPECT_EQ(v4.control.kp, d.control.kp);
  EXPECT_EQ(v4.control.capture, d.control.capture);
  EXPECT_EQ(v4.estimator.window_samples, d.estimator.window_samples);
  EXPECT_EQ(v4.estimator.rel_accel_bound_mps2, d.estimator.rel_accel_bound_mps2);
  EXPECT_EQ(v4.avoidance.cone_horizon_s, d.avoidance.cone_horizon_s);
  EXPECT_STREQ(ToString(ConeUncertainty::kSphere), "sphere");
  EXPECT_STREQ(ToString(ConeUncertainty::kBox), "box");
}

TEST(Presets, OffAndPointChangeOnlyTheMode) {
  const AlgorithmConfig d;
  for (const auto& [name, mode] : {std::pair<std::string, AvoidanceMode>{"off", AvoidanceMode::kOff},
                                   std::pair<std::string, AvoidanceMode>{"point", AvoidanceMode::kPoint}}) {
    const AlgorithmConfig p = *PresetConfig(name);
    EXPECT_EQ(p.avoidance.mode, mode) << name;
    EXPECT_EQ(p.avoidance.safety_factor, d.avoidance.safety_factor) << name;
    EXPECT_EQ(p.avoidance.head_on_fraction, d.avoidance.head_on_fraction) << name;
    EXPECT_EQ(p.estimator.mode, d.estimator.mode) << name;
    EXPECT_EQ(p.sensor.range_m, d.sensor.range_m) << name;
  }
}

TEST(Presets, IntervalPaperIsThePapersLiteralChoices) {
  const AlgorithmConfig p = *PresetConfig("interval-paper");
  EXPECT_EQ(p.avoidance.mode, AvoidanceMode::kInterval);
  EXPECT_EQ(p.estimator.mode, VelocityEstimatorMode::kPaperDifference);
  EXPECT_EQ(p.avoidance.trigger, ThreatTrigger::kSup);
  EXPECT_EQ(p.avoidance.safety_factor, 1.2);
  EXPECT_EQ(p.avoidance.intersection_space, IntersectionSpace::kVector);
  EXPECT_EQ(p.avoidance.empty_policy, EmptyIntersectionPolicy::kStop);
  EXPECT_EQ(p.avoidance.correction, CorrectionForm::kLiteral);
  EXPECT_EQ(p.avoidance.head_on_fraction, 0.0);
  EXPECT_EQ(p.avoidance.miss_form, MissForm::kCrossProduct);  // Eq. 4 as written
  EXPECT_EQ(p.avoidance.negative_tau, NegativeTau::kClip);
  EXPECT_EQ(p.avoidance.unusable_set, UnusableSet::kDiscard);
  EXPECT_EQ(p.avoidance.tau_horizon_s, 0.0);  // no horizon
  // Table II sensors in every preset.
  EXPECT_EQ(p.sensor.range_m, 250.0);
  EXPECT_EQ(p.sensor.camera_sigma_rad, 5.208e-5);
}

TEST(OptionNames, AsWrittenInScenarioFiles) {
  EXPECT_STREQ(ToString(VelocityEstimatorMode::kPaperDifference), "paper-difference");
  EXPECT_STREQ(ToString(VelocityEstimatorMode::kSetMembership), "set-membership");
  EXPECT_STREQ(ToString(AvoidanceMode::kOff), "off");
  EXPECT_STREQ(ToString(AvoidanceMode::kPoint), "point");
  EXPECT_STREQ(ToString(AvoidanceMode::kInterval), "interval");
  EXPECT_STREQ(ToString(ThreatTrigger::kSup), "sup");
  EXPECT_STREQ(ToString(ThreatTrigger::kMid), "mid");
  EXPECT_STREQ(ToString(ThreatTrigger::kInf), "inf");
  EXPECT_STREQ(ToString(IntersectionSpace::kVector), "vector");
  EXPECT_STREQ(ToString(IntersectionSpace::kAngle), "angle");
  EXPECT_STREQ(ToString(EmptyIntersectionPolicy::kStop), "stop");
  EXPECT_STREQ(ToString(EmptyIntersectionPolicy::kSkip), "skip");
  EXPECT_STREQ(ToString(CorrectionForm::kLiteral), "literal");
  EXPECT_STREQ(ToString(CorrectionForm::kConservative), "conservative");
  EXPECT_STREQ(ToString(EstimatorFrame::kRelative), "relative");
  EXPECT_STREQ(ToString(EstimatorFrame::kOwnMotionRemoved), "own-motion-removed");
}

}  // namespace
}  // namespace uavsim::core
