#include "core/scenario.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "core/dynamics.hpp"
#include "core/rng.hpp"

namespace uavsim::core {
namespace {

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

constexpr std::size_t kMaxAgents = 1000;
constexpr std::size_t kMaxWaypoints = 10000;
constexpr double kMaxSteps = 1e8;

}  // namespace

std::uint64_t Scenario::StepCount() const { return static_cast<std::uint64_t>(std::ceil(duration_s / dt_s - 1e-9)); }

std::vector<ScenarioIssue> ValidateScenario(const Scenario& s) {
  std::vector<ScenarioIssue> out;
  auto add = [&](std::string key, std::string msg) { out.push_back({std::move(key), std::move(msg)}); };
  if (s.name.empty()) add("name", "must not be empty");
  if (!(s.dt_s > 0.0) || !std::isfinite(s.dt_s)) add("dt_s", "must be a finite number > 0, got " + Num(s.dt_s));
  if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s)) {
    add("duration_s", "must be a finite number > 0, got " + Num(s.duration_s));
  } else if (s.dt_s > 0.0 && s.duration_s / s.dt_s > kMaxSteps) {
    add("duration_s", "more than 1e8 steps (duration_s / dt_s), got " + Num(s.duration_s / s.dt_s));
  }
  if (!(s.waypoint_tolerance_m >= 0.0) || !std::isfinite(s.waypoint_tolerance_m)) {
    add("waypoint_tolerance_m", "must be a finite number >= 0, got " + Num(s.waypoint_tolerance_m));
  }
  if (s.agents.empty()) add("agents", "must hold at least one agent");
  if (s.agents.size() > kMaxAgents) add("agents", "at most 1000 agents, got " + std::to_string(s.agents.size()));
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const AgentSpec& a = s.agents[i];
    const std::string p = "agents[" + std::to_string(i) + "]";
    if (a.name.empty()) add(p + ".name", "must not be empty");
    if (!names.insert(a.name).second) add(p + ".name", "duplicate agent name '" + a.name + "'");
    if (!(a.radius_m > 0.0) || !std::isfinite(a.radius_m)) add(p + ".radius_m", "must be > 0, got " + Num(a.radius_m));
    if (!(a.speed_mps > 0.0) || !std::isfinite(a.speed_mps))
      add(p + ".speed_mps", "must be > 0, got " + Num(a.speed_mps));
    if (!Finite(a.position_enu_m)) add(p + ".position_enu_m", "must be finite");
    if (!Finite(a.velocity_enu_mps)) {
      add(p + ".velocity_enu_mps", "must be finite");
    } else if (a.velocity_enu_mps.norm() < 1e-9) {
      add(p + ".velocity_enu_mps", "must not be zero (it gives the direction of flight)");
    }
    if (a.waypoints_enu_m.empty()) add(p + ".waypoints_enu_m", "must hold at least one way-point");
    if (a.waypoints_enu_m.size() > kMaxWaypoints) add(p + ".waypoints_enu_m", "at most 10000 way-points");
    for (std::size_t w = 0; w < a.waypoints_enu_m.size(); ++w) {
      const std::string wp = p + ".waypoints_enu_m[" + std::to_string(w) + "]";
      if (!Finite(a.waypoints_enu_m[w])) {
        add(wp, "must be finite");
      } else if (w == 0 && Finite(a.position_enu_m) &&
                 (a.waypoints_enu_m[w] - a.position_enu_m).norm() <= a.radius_m + s.waypoint_tolerance_m) {
        add(wp, "lies inside the start sphere (distance " + Num((a.waypoints_enu_m[w] - a.position_enu_m).norm()) +
                    " m <= radius + tolerance)");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const AgentSpec& b = s.agents[j];
      if (!Finite(a.position_enu_m) || !Finite(b.position_enu_m)) continue;
      const double d = (a.position_enu_m - b.position_enu_m).norm();
      if (d <= a.radius_m + b.radius_m) {
        add(p + ".position_enu_m",
            "starts inside agents[" + std::to_string(j) + "] (centre distance " + Num(d) + " m <= sum of radii)");
      }
    }
  }
  return out;
}

AgentState InitialState(const AgentSpec& spec, std::uint32_t id) {
  AgentState st;
  st.id = id;
  st.position_enu_m = spec.position_enu_m;
  const Eigen::Vector3d dir = spec.velocity_enu_mps.normalized();
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, dir.z())));
  const double yaw = std::atan2(dir.y(), dir.x());
  st.attitude_rad = Eigen::Vector3d(0.0, pitch, yaw);
  st.velocity_enu_mps = spec.speed_mps * FlightDirection(pitch, yaw);
  return st;
}

Scenario Perturbed(const Scenario& s, std::uint64_t seed) {
  Scenario out = s;
  Rng rng = Rng::ForStream(seed, 0xF00DULL);
  for (AgentSpec& a : out.agents) {
    const Eigen::Vector3d v = a.speed_mps * a.velocity_enu_mps.normalized();
    for (int i = 0; i < 3; ++i) a.position_enu_m[i] += rng.Normal(s.perturbation.position_sigma_m);
    Eigen::Vector3d dv;
    for (int i = 0; i < 3; ++i) dv[i] = rng.Normal(s.perturbation.velocity_sigma_mps);
    const Eigen::Vector3d nv = v + dv;
    // Heading follows the perturbed velocity; the speed stays the cruise speed.
    if (nv.norm() > 1e-9) a.velocity_enu_mps = nv;
  }
  return out;
}

}  // namespace uavsim::core
