#include "loader/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config.hpp"

namespace uavsim::loader {
namespace {

using core::AgentSpec;
using core::AlgorithmConfig;
using core::Scenario;

std::string SourcePath(const std::string& relative) { return std::string(UAVSIM_SOURCE_DIR) + "/" + relative; }

// How many members a flat aggregate has: the largest N for which T{x1..xN}
// compiles, with xi convertible to anything. Guards the comparisons below:
// a member added to a config struct must be compared here too.
struct AnyMember {
  template <typename T>
  operator T() const;  // NOLINT: implicit on purpose (declared, never defined)
};
template <typename T, typename Seq, typename = void>
struct BraceInitializable : std::false_type {};
template <typename T, std::size_t... I>
struct BraceInitializable<T, std::index_sequence<I...>, std::void_t<decltype(T{(void(I), AnyMember{})...})>>
    : std::true_type {};
template <typename T, std::size_t N = 0>
constexpr std::size_t MemberCount() {
  if constexpr (BraceInitializable<T, std::make_index_sequence<N + 1>>::value) {
    return MemberCount<T, N + 1>();
  } else {
    return N;
  }
}
// A new option key: add its comparison to ExpectAlgorithmEq (or
// ExpectScenarioEq) and count it here; its reading and writing is one line
// in loader/scenario_schema.cpp.
static_assert(MemberCount<core::SensorConfig>() == 6, "compare the new SensorConfig member below");
static_assert(MemberCount<core::EstimatorConfig>() == 6, "compare the new EstimatorConfig member below");
static_assert(MemberCount<core::AvoidanceConfig>() == 29, "compare the new AvoidanceConfig member below");
static_assert(MemberCount<core::ControlConfig>() == 11, "compare the new ControlConfig member below");
static_assert(MemberCount<core::PerturbationConfig>() == 2, "compare the new PerturbationConfig member below");
static_assert(MemberCount<core::ProcessNoiseConfig>() == 2, "compare the new ProcessNoiseConfig member below");

void ExpectAlgorithmEq(const AlgorithmConfig& a, const AlgorithmConfig& b) {
  EXPECT_EQ(a.sensor.range_m, b.sensor.range_m);
  EXPECT_EQ(a.sensor.camera_sigma_rad, b.sensor.camera_sigma_rad);
  EXPECT_EQ(a.sensor.range_sigma_m, b.sensor.range_sigma_m);
  EXPECT_EQ(a.sensor.airspeed_sigma_mps, b.sensor.airspeed_sigma_mps);
  EXPECT_EQ(a.sensor.position_sigma_m, b.sensor.position_sigma_m);
  EXPECT_EQ(a.sensor.confidence_k, b.sensor.confidence_k);
  EXPECT_EQ(a.estimator.mode, b.estimator.mode);
  EXPECT_EQ(a.estimator.window_samples, b.estimator.window_samples);
  EXPECT_EQ(a.estimator.rel_accel_bound_mps2, b.estimator.rel_accel_bound_mps2);
  EXPECT_EQ(a.estimator.max_window_samples, b.estimator.max_window_samples);
  EXPECT_EQ(a.estimator.frame, b.estimator.frame);
  EXPECT_EQ(a.estimator.observed_accel_factor, b.estimator.observed_accel_factor);
  EXPECT_EQ(a.avoidance.mode, b.avoidance.mode);
  EXPECT_EQ(a.avoidance.trigger, b.avoidance.trigger);
  EXPECT_EQ(a.avoidance.safety_factor, b.avoidance.safety_factor);
  EXPECT_EQ(a.avoidance.intersection_space, b.avoidance.intersection_space);
  EXPECT_EQ(a.avoidance.empty_policy, b.avoidance.empty_policy);
  EXPECT_EQ(a.avoidance.correction, b.avoidance.correction);
  EXPECT_EQ(a.avoidance.head_on_fraction, b.avoidance.head_on_fraction);
  EXPECT_EQ(a.avoidance.tau_horizon_s, b.avoidance.tau_horizon_s);
  EXPECT_EQ(a.avoidance.miss_form, b.avoidance.miss_form);
  EXPECT_EQ(a.avoidance.negative_tau, b.avoidance.negative_tau);
  EXPECT_EQ(a.avoidance.unusable_set, b.avoidance.unusable_set);
  EXPECT_EQ(a.process_noise.position_sigma_m, b.process_noise.position_sigma_m);
  EXPECT_EQ(a.process_noise.attitude_sigma_rad, b.process_noise.attitude_sigma_rad);
  EXPECT_EQ(a.avoidance.resolution, b.avoidance.resolution);
  EXPECT_EQ(a.avoidance.responsibility, b.avoidance.responsibility);
  EXPECT_EQ(a.avoidance.cone_horizon_s, b.avoidance.cone_horizon_s);
  EXPECT_EQ(a.avoidance.heading_step_rad, b.avoidance.heading_step_rad);
  EXPECT_EQ(a.avoidance.heading_refinements, b.avoidance.heading_refinements);
  EXPECT_EQ(a.avoidance.elevation_step_rad, b.avoidance.elevation_step_rad);
  EXPECT_EQ(a.avoidance.max_elevation_rad, b.avoidance.max_elevation_rad);
  EXPECT_EQ(a.avoidance.turn_model, b.avoidance.turn_model);
  EXPECT_EQ(a.avoidance.turn_cost_weight, b.avoidance.turn_cost_weight);
  EXPECT_EQ(a.avoidance.vertical_cost_weight, b.avoidance.vertical_cost_weight);
  EXPECT_EQ(a.avoidance.passing_rule, b.avoidance.passing_rule);
  EXPECT_EQ(a.avoidance.passing_rule_cost_rad, b.avoidance.passing_rule_cost_rad);
  EXPECT_EQ(a.avoidance.passing_rule_angle_rad, b.avoidance.passing_rule_angle_rad);
  EXPECT_EQ(a.avoidance.passing_rule_margin_m, b.avoidance.passing_rule_margin_m);
  EXPECT_EQ(a.avoidance.blocked_choice, b.avoidance.blocked_choice);
  EXPECT_EQ(a.avoidance.cone_growth_limit_s, b.avoidance.cone_growth_limit_s);
  EXPECT_EQ(a.avoidance.cone_uncertainty, b.avoidance.cone_uncertainty);
  EXPECT_EQ(a.avoidance.orca_horizon_s, b.avoidance.orca_horizon_s);
  EXPECT_EQ(a.control.kp, b.control.kp);
  EXPECT_EQ(a.control.kd, b.control.kd);
  EXPECT_EQ(a.control.max_roll_accel_radps2, b.control.max_roll_accel_radps2);
  EXPECT_EQ(a.control.max_pitch_accel_radps2, b.control.max_pitch_accel_radps2);
  EXPECT_EQ(a.control.max_yaw_accel_radps2, b.control.max_yaw_accel_radps2);
  EXPECT_EQ(a.control.max_rate_radps, b.control.max_rate_radps);
  EXPECT_EQ(a.control.max_pitch_rad, b.control.max_pitch_rad);
  EXPECT_EQ(a.control.capture, b.control.capture);
  EXPECT_EQ(a.control.capture_radius_turns, b.control.capture_radius_turns);
  EXPECT_EQ(a.control.capture_rate_fraction, b.control.capture_rate_fraction);
  EXPECT_EQ(a.control.capture_rate_gain_per_s, b.control.capture_rate_gain_per_s);
}

// Exact (bitwise up to the sign of zero) equality of every field.
void ExpectScenarioEq(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.waypoint_tolerance_m, b.waypoint_tolerance_m);
  EXPECT_EQ(a.default_seed, b.default_seed);
  ExpectAlgorithmEq(a.algorithm, b.algorithm);
  EXPECT_EQ(a.perturbation.position_sigma_m, b.perturbation.position_sigma_m);
  EXPECT_EQ(a.perturbation.velocity_sigma_mps, b.perturbation.velocity_sigma_mps);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    SCOPED_TRACE("agent " + std::to_string(i));
    const AgentSpec& x = a.agents[i];
    const AgentSpec& y = b.agents[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.radius_m, y.radius_m);
    EXPECT_EQ(x.speed_mps, y.speed_mps);
    EXPECT_EQ(x.position_enu_m, y.position_enu_m);
    EXPECT_EQ(x.velocity_enu_mps, y.velocity_enu_mps);
    ASSERT_EQ(x.waypoints_enu_m.size(), y.waypoints_enu_m.size());
    for (std::size_t w = 0; w < x.waypoints_enu_m.size(); ++w) {
      EXPECT_EQ(x.waypoints_enu_m[w], y.waypoints_enu_m[w]);
    }
  }
}

void ExpectPaperAgent(const AgentSpec& a, const std::string& name, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                      const Eigen::Vector3d& w) {
  SCOPED_TRACE(name);
  EXPECT_EQ(a.name, name);
  EXPECT_EQ(a.radius_m, 2.5);
  EXPECT_EQ(a.speed_mps, 18.0);
  EXPECT_EQ(a.position_enu_m, p);
  EXPECT_EQ(a.velocity_enu_mps, v);
  ASSERT_EQ(a.waypoints_enu_m.size(), 1u);
  EXPECT_EQ(a.waypoints_enu_m[0], w);
  EXPECT_NEAR(a.velocity_enu_mps.norm(), 18.0, 1e-12);
  EXPECT_NEAR(a.velocity_enu_mps.normalized().dot(-p.normalized()), 1.0, 1e-12);  // toward the centre
}

void ExpectPaperCommon(const Scenario& s, const std::string& name, std::size_t agents) {
  EXPECT_EQ(s.name, name);
  EXPECT_FALSE(s.description.empty());
  EXPECT_EQ(s.dt_s, 0.25);
  EXPECT_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.waypoint_tolerance_m, 2.0);
  EXPECT_EQ(s.default_seed, 1u);
  EXPECT_EQ(s.StepCount(), 480u);
  ExpectAlgorithmEq(s.algorithm, AlgorithmConfig{});  // Table II sensor, "interval" preset
  EXPECT_EQ(s.algorithm.sensor.range_m, 250.0);
  EXPECT_EQ(s.algorithm.sensor.camera_sigma_rad, 5.208e-5);
  EXPECT_EQ(s.perturbation.position_sigma_m, 1.0);
  EXPECT_EQ(s.perturbation.velocity_sigma_mps, 1.0);
  ASSERT_EQ(s.agents.size(), agents);
  for (const AgentSpec& a : s.agents) EXPECT_NEAR(a.position_enu_m.norm(), 250.0, 1e-12);
}

TEST(ScenarioLoader, LoadsS1Intersection) {
  const Scenario s = LoadScenarioFile(SourcePath("config/scenarios/s1_intersection.yaml"));
  ExpectPaperCommon(s, "s1_intersection", 2);
  const double d = 176.7766952966369;   // 250 cos(pi/4)
  const double u = 12.727922061357855;  // 18 cos(pi/4)
  ExpectPaperAgent(s.agents[0], "A1", {0, -250, 0}, {0, 18, 0}, {0, 250, 0});
  ExpectPaperAgent(s.agents[1], "A2", {-d, -d, 0}, {u, u, 0}, {d, d, 0});
  EXPECT_NEAR((s.agents[0].position_enu_m - s.agents[1].position_enu_m).norm(), 191.34, 0.01);
}

TEST(ScenarioLoader, LoadsS2HeadOn) {
  const Scenario s = LoadScenarioFile(SourcePath("config/scenarios/s2_head_on.yaml"));
  ExpectPaperCommon(s, "s2_head_on", 2);
  ExpectPaperAgent(s.agents[0], "A1", {0, -250, 0}, {0, 18, 0}, {0, 375, 0});
  ExpectPaperAgent(s.agents[1], "A2", {0, 250, 0}, {0, -18, 0}, {0, -375, 0});
}

TEST(ScenarioLoader, LoadsS3Concentric) {
  const Scenario s = LoadScenarioFile(SourcePath("config/scenarios/s3_concentric.yaml"));
  ExpectPaperCommon(s, "s3_concentric", 3);
  const double x = 216.50635094610965;   // 250 sin(60 deg)
  const double wx = 324.7595264191645;   // 375 sin(60 deg)
  const double vx = 15.588457268119894;  // 18 sin(60 deg)
  ExpectPaperAgent(s.agents[0], "A1", {0, -250, 0}, {0, 18, 0}, {0, 375, 0});
  ExpectPaperAgent(s.agents[1], "A2", {-x, 125, 0}, {vx, -9, 0}, {wx, -187.5, 0});
  ExpectPaperAgent(s.agents[2], "A3", {x, 125, 0}, {-vx, -9, 0}, {-wx, -187.5, 0});
  for (const AgentSpec& a : s.agents) {
    EXPECT_NEAR(a.waypoints_enu_m[0].norm(), 375.0, 1e-12);
    EXPECT_NEAR(a.waypoints_enu_m[0].normalized().dot(-a.position_enu_m.normalized()), 1.0, 1e-12);
  }
}

constexpr double kPi = 3.141592653589793;

Scenario Awkward() {
  Scenario s;
  s.name = "odd \"name\": #1 \\ end";
  s.description = "line one\nline two\ttab, colon: x, hash # y, 60\xC2\xB0, ctrl \x01, 'q'";
  s.dt_s = 0.1;
  s.duration_s = 100.0 / 3.0;
  s.waypoint_tolerance_m = 0.0;
  s.default_seed = std::numeric_limits<std::uint64_t>::max();
  AlgorithmConfig& a = s.algorithm;
  a.sensor.range_m = 1e300;
  a.sensor.camera_sigma_rad = 5e-324;  // smallest subnormal
  a.sensor.range_sigma_m = 0.0;
  a.sensor.airspeed_sigma_mps = 0.1 + 0.2;
  a.sensor.position_sigma_m = 2.2250738585072014e-308;
  a.sensor.confidence_k = kPi;
  a.estimator.mode = core::VelocityEstimatorMode::kPaperDifference;
  a.estimator.window_samples = 100;
  a.estimator.rel_accel_bound_mps2 = 1.0 / 7.0;
  a.estimator.max_window_samples = 13;
  a.estimator.frame = core::EstimatorFrame::kOwnMotionRemoved;
  a.estimator.observed_accel_factor = 0.75;
  a.avoidance.mode = core::AvoidanceMode::kPoint;
  a.avoidance.trigger = core::ThreatTrigger::kInf;
  a.avoidance.safety_factor = 1.2;
  a.avoidance.intersection_space = core::IntersectionSpace::kVector;
  a.avoidance.empty_policy = core::EmptyIntersectionPolicy::kStop;
  a.avoidance.correction = core::CorrectionForm::kLiteral;
  a.avoidance.head_on_fraction = 0.0;
  a.avoidance.tau_horizon_s = 1e-3;
  a.avoidance.cone_growth_limit_s = 2.5;
  a.avoidance.heading_refinements = 3;
  a.avoidance.cone_uncertainty = core::ConeUncertainty::kSphere;
  a.avoidance.miss_form = core::MissForm::kCrossProduct;
  a.avoidance.negative_tau = core::NegativeTau::kClip;
  a.avoidance.unusable_set = core::UnusableSet::kDiscard;
  a.process_noise.position_sigma_m = 1.0 / 3.0;
  a.process_noise.attitude_sigma_rad = 5e-324;
  a.control.kp = 0.0;
  a.control.kd = 123456789.125;
  a.control.max_roll_accel_radps2 = std::nextafter(0.05, 1.0);
  a.control.max_pitch_accel_radps2 = 0.2;
  a.control.max_yaw_accel_radps2 = 1e-10;
  a.control.max_rate_radps = std::sqrt(2.0);
  a.control.max_pitch_rad = kPi / 2 - 1e-12;
  s.perturbation.position_sigma_m = 0.0;
  s.perturbation.velocity_sigma_mps = 2.5;
  AgentSpec b1;
  b1.name = "B1";
  b1.radius_m = 0.1;
  b1.speed_mps = 17.999999999999996;
  b1.position_enu_m = {-0.0, -250.00000000000003, 1e-9};
  b1.velocity_enu_mps = {1e-5, 1.0, -0.0};
  b1.waypoints_enu_m = {{0, 375, 0}, {-1.5e7, 2.0 / 3.0, -123.456}, {0.1, 0.2, 0.3}};
  AgentSpec b2;
  b2.name = "B 2";
  b2.position_enu_m = {176.77669529663686, 3, 4};
  b2.velocity_enu_mps = {-1, 0, 0};
  b2.waypoints_enu_m = {{-176.7766952966369, 3, 4}};
  s.agents = {b1, b2};
  return s;
}

TEST(ScenarioLoader, RoundTripIsExact) {
  const Scenario s = Awkward();
  const std::string yaml = ScenarioToYaml(s);
  const Scenario back = LoadScenarioText(yaml, "round-trip");
  ExpectScenarioEq(back, s);
  EXPECT_TRUE(std::signbit(back.agents[0].position_enu_m.x()));
  EXPECT_EQ(ScenarioToYaml(back), yaml);
}

TEST(ScenarioLoader, RoundTripOfEveryPreset) {
  for (const std::string& preset : core::PresetNames()) {
    SCOPED_TRACE(preset);
    Scenario s = Awkward();
    s.algorithm = *core::PresetConfig(preset);
    ExpectScenarioEq(LoadScenarioText(ScenarioToYaml(s), "round-trip"), s);
  }
}

// Every file in config/scenarios (whatever is added there later) loads,
// writes, and loads back to an equal scenario, field by field; the second
// writing is the same text as the first.
TEST(ScenarioLoader, RoundTripOfEveryShippedScenario) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(SourcePath("config/scenarios"))) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 9u);  // s1..s3 and the swarm scenarios at least
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Scenario s = LoadScenarioFile(file.string());
    const std::string yaml = ScenarioToYaml(s);
    const Scenario back = LoadScenarioText(yaml, "round-trip");
    ExpectScenarioEq(back, s);
    EXPECT_EQ(ScenarioToYaml(back), yaml);
  }
}

// The writer writes every member of each option struct: the number of keys
// under each section of the written YAML equals the struct's member count.
TEST(ScenarioLoader, WriterWritesEveryOptionMember) {
  const std::string yaml = ScenarioToYaml(Awkward());
  std::map<std::string, std::size_t> keys;
  std::string section;
  std::istringstream in(yaml);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  - ", 0) == 0 || line.rfind("agents:", 0) == 0) break;
    const std::size_t indent = line.find_first_not_of(' ');
    const std::string key = line.substr(indent, line.find(':') - indent);
    if (line.back() == ':') {
      section = (indent == 0 ? "" : "algorithm.") + key;
    } else if (indent > 0) {
      ++keys[section];
    }
  }
  EXPECT_EQ(keys["algorithm.sensor"], MemberCount<core::SensorConfig>());
  EXPECT_EQ(keys["algorithm.estimator"], MemberCount<core::EstimatorConfig>());
  EXPECT_EQ(keys["algorithm.avoidance"], MemberCount<core::AvoidanceConfig>());
  EXPECT_EQ(keys["algorithm.control"], MemberCount<core::ControlConfig>());
  EXPECT_EQ(keys["perturbation"], MemberCount<core::PerturbationConfig>());
  EXPECT_EQ(keys["algorithm.process_noise"], MemberCount<core::ProcessNoiseConfig>());
}

TEST(ScenarioLoader, EmittedYamlNamesEveryKey) {
  const std::string yaml = ScenarioToYaml(Awkward());
  for (const char* key : {"name:",
                          "description:",
                          "dt_s:",
                          "duration_s:",
                          "waypoint_tolerance_m:",
                          "seed:",
                          "range_m:",
                          "camera_sigma_rad:",
                          "range_sigma_m:",
                          "airspeed_sigma_mps:",
                          "position_sigma_m:",
                          "confidence_k:",
                          "window_samples:",
                          "rel_accel_bound_mps2:",
                          "max_window_samples:",
                          "frame:",
                          "observed_accel_factor:",
                          "cone_growth_limit_s:",
                          "heading_refinements:",
                          "cone_uncertainty:",
                          "trigger:",
                          "safety_factor:",
                          "intersection_space:",
                          "empty_policy:",
                          "correction:",
                          "head_on_fraction:",
                          "tau_horizon_s:",
                          "miss_form:",
                          "negative_tau:",
                          "unusable_set:",
                          "attitude_sigma_rad:",
                          "kp:",
                          "kd:",
                          "max_roll_accel_radps2:",
                          "max_pitch_accel_radps2:",
                          "max_yaw_accel_radps2:",
                          "max_rate_radps:",
                          "max_pitch_rad:",
                          "velocity_sigma_mps:",
                          "radius_m:",
                          "speed_mps:",
                          "position_enu_m:",
                          "velocity_enu_mps:",
                          "waypoints_enu_m:"}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(yaml.find("preset:"), std::string::npos);
}

constexpr const char* kAgentsBlock =
    "agents:\n"
    "  - name: A1\n"
    "    position_enu_m: [0, -250, 0]\n"
    "    velocity_enu_mps: [0, 18, 0]\n"
    "    waypoints_enu_m: [[0, 375, 0]]\n";

TEST(ScenarioLoader, MinimalScenarioTakesStructDefaults) {
  const Scenario s = LoadScenarioText(std::string("name: t\n") + kAgentsBlock, "t.yaml");
  const Scenario d;
  EXPECT_EQ(s.dt_s, d.dt_s);
  EXPECT_EQ(s.duration_s, d.duration_s);
  EXPECT_EQ(s.default_seed, d.default_seed);
  ExpectAlgorithmEq(s.algorithm, AlgorithmConfig{});
  ASSERT_EQ(s.agents.size(), 1u);
  EXPECT_EQ(s.agents[0].radius_m, AgentSpec{}.radius_m);
  EXPECT_EQ(s.agents[0].speed_mps, AgentSpec{}.speed_mps);
}

TEST(ScenarioLoader, PresetSetsDefaultsAndKeysOverrideWhateverTheOrder) {
  const Scenario s = LoadScenarioText(std::string("name: t\n"
                                                  "algorithm:\n"
                                                  "  avoidance: {safety_factor: 2, trigger: mid}\n"
                                                  "  preset: interval-paper\n") +
                                          kAgentsBlock,
                                      "t.yaml");
  AlgorithmConfig expected = *core::PresetConfig("interval-paper");
  expected.avoidance.safety_factor = 2.0;
  expected.avoidance.trigger = core::ThreatTrigger::kMid;
  ExpectAlgorithmEq(s.algorithm, expected);
}

struct BadCase {
  const char* label;
  std::string text;
  std::string prefix;  // exact start of the message
};

std::string Header(const std::string& lines) { return "name: t\n" + lines + kAgentsBlock; }

// One agent on line 3; `extra` lines follow from line 4, then position,
// velocity and way-points, whose values start at columns 21, 23 and 22.
std::string OneAgent(const std::string& extra, const std::string& position = "[0, -250, 0]",
                     const std::string& velocity = "[0, 18, 0]", const std::string& waypoints = "[[0, 375, 0]]") {
  return "name: t\nagents:\n  - name: A1\n" + extra + "    position_enu_m: " + position +
         "\n    velocity_enu_mps: " + velocity + "\n    waypoints_enu_m: " + waypoints + "\n";
}

std::vector<BadCase> BadCases() {
  return {
      {"SyntaxError", "name: t\nagents: [1, 2\ndt_s: 3\n", "t.yaml:3:5: (yaml): syntax error: "},
      {"BadIndentation", "name: t\n  dt_s: 3\n", "t.yaml:2:7: (yaml): syntax error: "},
      {"EmptyDocument", "# nothing\n", "t.yaml:1:1: (document): "},
      {"RootNotMapping", "- a\n- b\n", "t.yaml:1:1: (document): must be a mapping"},
      {"TwoDocuments", Header("") + "---\nname: u\n", "t.yaml:7:1: (document): "},
      {"UnknownTopLevelKey", Header("speed: 3\n"), "t.yaml:2:1: speed: unknown key"},
      {"UnknownNestedKey", Header("algorithm:\n  sensor:\n    rang_m: 100\n"),
       "t.yaml:4:5: algorithm.sensor.rang_m: unknown key"},
      {"UnknownAgentKey", OneAgent("    colour: red\n"), "t.yaml:4:5: agents[0].colour: unknown key"},
      {"DuplicateKey", Header("dt_s: 1\ndt_s: 2\n"), "t.yaml:3:1: dt_s: duplicate key"},
      {"MissingName", kAgentsBlock, "t.yaml:1:1: name: missing required key"},
      {"MissingAgents", "name: t\ndt_s: 0.5\n", "t.yaml:1:1: agents: missing required key"},
      {"EmptyAgents", "name: t\nagents: []\n", "t.yaml:2:1: agents: "},
      {"MissingAgentName",
       "name: t\nagents:\n  - position_enu_m: [0, -250, 0]\n    velocity_enu_mps: [0, 18, 0]\n"
       "    waypoints_enu_m: [[0, 375, 0]]\n",
       "t.yaml:3:5: agents[0].name: missing required key"},
      {"MissingWaypoints",
       "name: t\nagents:\n  - {name: A1, position_enu_m: [0, 0, 0],\n"
       "     velocity_enu_mps: [1, 0, 0]}\n",
       "t.yaml:3:5: agents[0].waypoints_enu_m: missing required key"},
      {"EmptyWaypoints", OneAgent("", "[0, -250, 0]", "[0, 18, 0]", "[]"),
       "t.yaml:6:5: agents[0].waypoints_enu_m: must be a non-empty sequence"},
      {"StringForNumber", Header("dt_s: fast\n"), "t.yaml:2:1: dt_s: must be a number (got fast)"},
      {"QuotedNumber", Header("dt_s: \"0.25\"\n"), "t.yaml:2:1: dt_s: must be a number (got \"0.25\")"},
      {"MappingForNumber", Header("duration_s: {a: 1}\n"), "t.yaml:2:1: duration_s: "},
      {"ScalarForSequence", OneAgent("", "5"), "t.yaml:4:5: agents[0].position_enu_m: must be a sequence of 3 numbers"},
      {"VectorOfLength2", OneAgent("", "[0, -250]"),
       "t.yaml:4:5: agents[0].position_enu_m: must be a sequence of 3 numbers [x, y, z] (got [0, -250])"},
      {"WaypointOfLength4", OneAgent("", "[0, -250, 0]", "[0, 18, 0]", "[[0, 375, 0], [1, 2, 3, 4]]"),
       "t.yaml:6:36: agents[0].waypoints_enu_m[1]: "},
      {"Nan", Header("duration_s: .nan\n"), "t.yaml:2:1: duration_s: must be finite (got .nan)"},
      {"InfInVector", OneAgent("", "[0, .inf, 0]"),
       "t.yaml:4:25: agents[0].position_enu_m[1]: must be finite (got .inf)"},
      {"NegativeInfSigma", Header("perturbation: {velocity_sigma_mps: -.inf}\n"),
       "t.yaml:2:16: perturbation.velocity_sigma_mps: must be finite"},
      {"NumberOutOfDoubleRange", Header("dt_s: 1e999\n"), "t.yaml:2:1: dt_s: "},
      {"NegativeRadius", OneAgent("    radius_m: -2.5\n"), "t.yaml:4:5: agents[0].radius_m: must be > 0 (got -2.5)"},
      {"ZeroSpeed", OneAgent("    speed_mps: 0\n"), "t.yaml:4:5: agents[0].speed_mps: must be > 0 (got 0)"},
      {"ZeroDt", Header("dt_s: 0\n"), "t.yaml:2:1: dt_s: must be > 0"},
      {"NegativeTolerance", Header("waypoint_tolerance_m: -1\n"), "t.yaml:2:1: waypoint_tolerance_m: "},
      {"NegativeSigma", Header("algorithm:\n  sensor: {range_sigma_m: -0.5}\n"),
       "t.yaml:3:12: algorithm.sensor.range_sigma_m: must be >= 0 (got -0.5)"},
      {"ZeroRange", Header("algorithm:\n  sensor:\n    range_m: 0\n"), "t.yaml:4:5: algorithm.sensor.range_m: "},
      {"ZeroControlLimit", Header("algorithm:\n  control:\n    max_rate_radps: 0\n"),
       "t.yaml:4:5: algorithm.control.max_rate_radps: must be > 0"},
      {"BadEnum", Header("algorithm:\n  avoidance:\n    trigger: maybe\n"),
       "t.yaml:4:5: algorithm.avoidance.trigger: must be one of: sup, mid, inf (got maybe)"},
      {"BadEstimatorMode", Header("algorithm:\n  estimator: {mode: paper_difference}\n"),
       "t.yaml:3:15: algorithm.estimator.mode: must be one of: paper-difference, midpoint-difference, set-membership"},
      {"WindowSamplesNotInteger", Header("algorithm:\n  estimator:\n    window_samples: 2.5\n"),
       "t.yaml:4:5: algorithm.estimator.window_samples: must be an integer (got 2.5)"},
      {"WindowSamplesOutOfRange", Header("algorithm:\n  estimator:\n    window_samples: 101\n"),
       "t.yaml:4:5: algorithm.estimator.window_samples: must be in [1, 100] (got 101)"},
      {"NegativeSeed", Header("seed: -1\n"), "t.yaml:2:1: seed: must be an unsigned integer"},
      {"HugeSeed", Header("seed: 18446744073709551616\n"), "t.yaml:2:1: seed: "},
      {"UnknownPreset", Header("algorithm:\n  preset: fancy\n"),
       "t.yaml:3:3: algorithm.preset: unknown preset, expected one of: off, point, orca, "
       "interval-paper, interval-greedy, interval-free-heading, interval-v4, interval-v5, interval (got fancy)"},
      {"AlgorithmNotMapping", Header("algorithm: interval\n"), "t.yaml:2:1: algorithm: must be a mapping"},
      {"NullName", "name:\n" + std::string(kAgentsBlock), "t.yaml:1:1: name: must be a string (got null)"},
      {"EmptyName", "name: ''\n" + std::string(kAgentsBlock), "t.yaml:1:1: name: must not be empty"},
      // Rules of core::ValidateScenario, mapped back to the key's line and column.
      {"DuplicateAgentName",
       std::string(kAgentsBlock) + "  - name: A1\n    position_enu_m: [9, 9, 0]\n"
                                   "    velocity_enu_mps: [0, 1, 0]\n    waypoints_enu_m: [[9, 99, 0]]\n"
                                   "name: t\n",
       "t.yaml:6:5: agents[1].name: "},
      {"ZeroDirection", OneAgent("", "[0, -250, 0]", "[0, 0, 0]"), "t.yaml:5:5: agents[0].velocity_enu_mps: "},
      {"WaypointAtStart", OneAgent("", "[0, -250, 0]", "[0, 18, 0]", "[[0, -249, 0]]"),
       "t.yaml:6:23: agents[0].waypoints_enu_m[0]: "},
  };
}

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class BadScenario : public testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, FailsWithFileLineColumnAndKeyPath) {
  const BadCase& c = GetParam();
  try {
    LoadScenarioText(c.text, "t.yaml");
    FAIL() << "loaded without error:\n" << c.text;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, c.prefix.size()), c.prefix) << "message: " << what << "\ntext:\n" << c.text;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadScenario, testing::ValuesIn(BadCases()),
                         [](const testing::TestParamInfo<BadCase>& info) { return info.param.label; });

TEST(ScenarioLoader, EveryValidationIssueIsOneLineOfItsOwn) {
  const std::string text = OneAgent("", "[0, -250, 0]", "[0, 0, 0]", "[[0, -249, 0]]");
  try {
    LoadScenarioText(text, "t.yaml");
    FAIL() << "loaded without error";
  } catch (const ConfigError& e) {
    // The wording is core's; the place is the loader's.
    const std::string what = e.what();
    const std::size_t newline = what.find('\n');
    ASSERT_NE(newline, std::string::npos) << what;
    EXPECT_EQ(what.rfind("t.yaml:5:5: agents[0].velocity_enu_mps: ", 0), 0u) << what;
    EXPECT_EQ(what.find("t.yaml:6:23: agents[0].waypoints_enu_m[0]: ", newline + 1), newline + 1) << what;
    EXPECT_EQ(what.find('\n', newline + 1), std::string::npos) << what;
  }
}

TEST(ScenarioLoader, MissingFileNamesPathAndReason) {
  const std::string path = SourcePath("config/scenarios/does_not_exist.yaml");
  try {
    LoadScenarioFile(path);
    FAIL() << "loaded a missing file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":1:1: (file): cannot open: No such file or directory");
  }
}

TEST(ScenarioLoader, UnreadableFileNamesPathAndReason) {
  const std::string path = SourcePath("config/scenarios");  // a directory opens but cannot be read
  try {
    LoadScenarioFile(path);
    FAIL() << "loaded a directory";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":1:1: (file): cannot read: Is a directory");
  }
}

TEST(ScenarioLoader, FileErrorsNameThePath) {
  const std::string path = testing::TempDir() + "scenario_loader_test_bad.yaml";
  {
    std::ofstream out(path);
    out << Header("dt_s: -1\n");
  }
  try {
    LoadScenarioFile(path);
    FAIL() << "loaded a bad file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2:1: dt_s: must be > 0 (got -1)");
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace uavsim::loader
