// The scenario schema: which keys a scenario file has, which are required,
// and the rules of each value. The flat option structs come from the tables
// of scenario_schema.cpp; the rules of a scenario as a whole are
// core::ValidateScenario's, mapped back to the file's positions here.
#include "loader/scenario_loader.hpp"

#include <vector>

#include "loader/scenario_schema.hpp"
#include "loader/yaml_kit.hpp"

namespace uavsim::loader {
namespace {

using kit::Field;
using kit::MapReader;
using kit::Reader;

core::AlgorithmConfig ReadAlgorithm(Reader& r, const Field& f) {
  const MapReader m(r, f, {"preset", "sensor", "estimator", "avoidance", "control", "process_noise"});
  core::AlgorithmConfig a;
  // The preset sets every default first, whatever the key order in the file.
  if (auto x = m.Get("preset")) {
    const auto preset = core::PresetConfig(r.String(*x));
    if (!preset) {
      std::string names;
      for (const auto& n : core::PresetNames()) names += (names.empty() ? "" : ", ") + n;
      r.Fail(*x, "unknown preset, expected one of: " + names);
    }
    a = *preset;
  }
  if (auto x = m.Get("sensor")) schema::ReadKeys(r, *x, schema::SensorKeys(), a.sensor);
  if (auto x = m.Get("estimator")) schema::ReadKeys(r, *x, schema::EstimatorKeys(), a.estimator);
  if (auto x = m.Get("avoidance")) schema::ReadKeys(r, *x, schema::AvoidanceKeys(), a.avoidance);
  if (auto x = m.Get("control")) schema::ReadKeys(r, *x, schema::ControlKeys(), a.control);
  if (auto x = m.Get("process_noise")) schema::ReadKeys(r, *x, schema::ProcessNoiseKeys(), a.process_noise);
  return a;
}

core::AgentSpec ReadAgent(Reader& r, const Field& f) {
  const MapReader m(r, f, {"name", "radius_m", "speed_mps", "position_enu_m", "velocity_enu_mps", "waypoints_enu_m"});
  core::AgentSpec a;
  a.name = r.NonEmptyString(m.Need("name"));
  if (auto x = m.Get("radius_m")) a.radius_m = r.Positive(*x);
  if (auto x = m.Get("speed_mps")) a.speed_mps = r.Positive(*x);
  a.position_enu_m = r.Vector3(m.Need("position_enu_m"));
  // A zero direction is left to core::ValidateScenario, which owns the threshold.
  a.velocity_enu_mps = r.Vector3(m.Need("velocity_enu_mps"));
  const Field waypoints = m.Need("waypoints_enu_m");
  if (!waypoints.value.IsSequence() || waypoints.value.size() == 0) {
    r.Fail(waypoints, "must be a non-empty sequence of [x, y, z]");
  }
  for (std::size_t i = 0; i < waypoints.value.size(); ++i) {
    a.waypoints_enu_m.push_back(r.Vector3(r.Element(waypoints, i)));
  }
  return a;
}

core::Scenario ReadScenario(Reader& r, const Field& doc) {
  const MapReader m(r, doc,
                    {"name", "description", "dt_s", "duration_s", "waypoint_tolerance_m", "seed", "algorithm",
                     "perturbation", "agents"});
  core::Scenario s;
  s.name = r.NonEmptyString(m.Need("name"));
  if (auto x = m.Get("description")) s.description = r.String(*x);
  if (auto x = m.Get("dt_s")) s.dt_s = r.Positive(*x);
  if (auto x = m.Get("duration_s")) s.duration_s = r.Positive(*x);
  if (auto x = m.Get("waypoint_tolerance_m")) s.waypoint_tolerance_m = r.NonNegative(*x);
  if (auto x = m.Get("seed")) s.default_seed = r.Unsigned(*x);
  if (auto x = m.Get("algorithm")) s.algorithm = ReadAlgorithm(r, *x);
  if (auto x = m.Get("perturbation")) schema::ReadKeys(r, *x, schema::PerturbationKeys(), s.perturbation);
  const Field agents = m.Need("agents");
  if (!agents.value.IsSequence() || agents.value.size() == 0) {
    r.Fail(agents, "must be a non-empty sequence of agents");
  }
  for (std::size_t i = 0; i < agents.value.size(); ++i) s.agents.push_back(ReadAgent(r, r.Element(agents, i)));
  return s;
}

// Every issue of core::ValidateScenario, one line each, at its key's position.
void Validate(const Reader& r, const core::Scenario& s) {
  const std::vector<core::ScenarioIssue> issues = core::ValidateScenario(s);
  if (issues.empty()) return;
  std::string what;
  for (const auto& issue : issues) {
    if (!what.empty()) what += "\n";
    what += ConfigMessage(r.Where(r.MarkOf(issue.key_path)), issue.key_path, issue.message);
  }
  throw ConfigError(what);
}

}  // namespace

core::Scenario LoadScenarioText(const std::string& text, const std::string& source_name) {
  Reader r(source_name);
  const Field doc = r.Parse(text);
  core::Scenario s;
  try {
    s = ReadScenario(r, doc);
  } catch (const YAML::Exception& e) {  // not expected: every node is type-checked before use
    throw ConfigError(ConfigMessage(r.Where(e.mark), "(yaml)", e.msg));
  }
  Validate(r, s);
  return s;
}

core::Scenario LoadScenarioFile(const std::string& path) { return LoadScenarioText(ReadConfigFile(path), path); }

}  // namespace uavsim::loader
