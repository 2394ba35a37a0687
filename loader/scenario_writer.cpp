#include "loader/scenario_writer.hpp"

#include "loader/config_error.hpp"
#include "loader/scenario_schema.hpp"

namespace uavsim::loader {
namespace {

using schema::FormatNumber;

std::string Vec(const Eigen::Vector3d& v) {
  return "[" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + ", " + FormatNumber(v.z()) + "]";
}

std::string Quoted(const std::string& s) { return "\"" + Escaped(s, kNoLimit, /*quote_for_yaml=*/true) + "\""; }

}  // namespace

std::string ScenarioToYaml(const core::Scenario& s) {
  const core::AlgorithmConfig& a = s.algorithm;
  std::string y;
  const auto line = [&y](const std::string& indent, const char* key, const std::string& value) {
    y += indent + key + ":" + (value.empty() ? "" : " " + value) + "\n";
  };
  line("", "name", Quoted(s.name));
  line("", "description", Quoted(s.description));
  line("", "dt_s", FormatNumber(s.dt_s));
  line("", "duration_s", FormatNumber(s.duration_s));
  line("", "waypoint_tolerance_m", FormatNumber(s.waypoint_tolerance_m));
  line("", "seed", std::to_string(s.default_seed));
  line("", "algorithm", "");
  line("  ", "sensor", "");
  schema::WriteKeys(y, "    ", schema::SensorKeys(), a.sensor);
  line("  ", "estimator", "");
  schema::WriteKeys(y, "    ", schema::EstimatorKeys(), a.estimator);
  line("  ", "avoidance", "");
  schema::WriteKeys(y, "    ", schema::AvoidanceKeys(), a.avoidance);
  line("  ", "control", "");
  schema::WriteKeys(y, "    ", schema::ControlKeys(), a.control);
  line("  ", "process_noise", "");
  schema::WriteKeys(y, "    ", schema::ProcessNoiseKeys(), a.process_noise);
  line("", "perturbation", "");
  schema::WriteKeys(y, "  ", schema::PerturbationKeys(), s.perturbation);
  line("", "agents", s.agents.empty() ? "[]" : "");
  for (const core::AgentSpec& agent : s.agents) {
    line("  - ", "name", Quoted(agent.name));
    line("    ", "radius_m", FormatNumber(agent.radius_m));
    line("    ", "speed_mps", FormatNumber(agent.speed_mps));
    line("    ", "position_enu_m", Vec(agent.position_enu_m));
    line("    ", "velocity_enu_mps", Vec(agent.velocity_enu_mps));
    line("    ", "waypoints_enu_m", agent.waypoints_enu_m.empty() ? "[]" : "");
    for (const Eigen::Vector3d& w : agent.waypoints_enu_m) y += "      - " + Vec(w) + "\n";
  }
  return y;
}

}  // namespace uavsim::loader
