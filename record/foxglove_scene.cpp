#include "record/foxglove_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "record/foxglove_schemas.hpp"
#include "record/json_text.hpp"

namespace uavsim::record {
namespace {

enum Channel : std::size_t { kUavs = 0, kMarkers, kTf, kEvents, kFrame, kFirstAgent };

// Shortest text that reads back as the same double; JSON has no NaN or
// infinity, so those become null.
void Num(std::string& o, double v) {
  if (!std::isfinite(v)) {
    o += "null";
    return;
  }
  char buf[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  o += buf;
}
// Display coordinates: a millimetre is plenty and keeps trails small.
void Short(std::string& o, double v) {
  if (!std::isfinite(v)) {
    o += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  o += buf;
}
void Str(std::string& o, const std::string& s) { o += JsonQuoted(s); }
void Bool(std::string& o, bool b) { o += b ? "true" : "false"; }
void Time(std::string& o, std::uint64_t t_ns) {
  o += "{\"sec\":" + std::to_string(t_ns / 1000000000ULL) + ",\"nsec\":" + std::to_string(t_ns % 1000000000ULL) + "}";
}
void Vec(std::string& o, const Eigen::Vector3d& v, bool exact) {
  auto put = exact ? Num : Short;
  o += "{\"x\":";
  put(o, v.x());
  o += ",\"y\":";
  put(o, v.y());
  o += ",\"z\":";
  put(o, v.z());
  o += '}';
}
void Quat(std::string& o, const Eigen::Quaterniond& q) {
  o += "{\"x\":";
  Num(o, q.x());
  o += ",\"y\":";
  Num(o, q.y());
  o += ",\"z\":";
  Num(o, q.z());
  o += ",\"w\":";
  Num(o, q.w());
  o += '}';
}
void Pose(std::string& o, const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  o += "{\"position\":";
  Vec(o, p, false);
  o += ",\"orientation\":";
  Quat(o, q);
  o += '}';
}
struct Rgba {
  double r, g, b, a;
};
void Color(std::string& o, Rgba c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{\"r\":%.3g,\"g\":%.3g,\"b\":%.3g,\"a\":%.3g}", c.r, c.g, c.b, c.a);
  o += buf;
}
// An entity with the common fields; the caller appends its primitives.
void EntityStart(std::string& o, std::uint64_t t_ns, const std::string& id) {
  o += "{\"timestamp\":";
  Time(o, t_ns);
  o += ",\"frame_id\":\"world\",\"id\":";
  Str(o, id);
  o += ",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":false,\"metadata\":[]";
}

Rgba StatusColor(const core::AgentState& s, bool avoiding) {
  switch (s.status) {
    case core::AgentStatus::kArrived: return {0.2, 0.75, 0.3, 0.9};
    case core::AgentStatus::kLost: return {0.5, 0.5, 0.5, 0.6};
    case core::AgentStatus::kActive: break;
  }
  return avoiding ? Rgba{1.0, 0.55, 0.0, 0.95} : Rgba{0.2, 0.5, 1.0, 0.95};
}

// Body attitude in ENU: yaw about +z, pitch nose-up (about -y of the
// yawed frame), roll about the body's x axis.
Eigen::Quaterniond Attitude(const core::AgentState& s) {
  return Eigen::AngleAxisd(s.attitude_rad.z(), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-s.attitude_rad.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(s.attitude_rad.x(), Eigen::Vector3d::UnitX());
}

}  // namespace

std::uint64_t FoxgloveScene::Nanoseconds(double time_s) {
  if (!(time_s >= 0.0)) return 0;
  return static_cast<std::uint64_t>(std::llround(time_s * 1e9));
}

FoxgloveScene::FoxgloveScene(core::Scenario scenario, std::string label, std::size_t trail_points)
    : scenario_(std::move(scenario)), label_(std::move(label)), trail_points_(std::max<std::size_t>(2, trail_points)) {
  channels_ = {
      {"/scene/uavs", "foxglove.SceneUpdate", schemas::kSceneUpdate},
      {"/scene/markers", "foxglove.SceneUpdate", schemas::kSceneUpdate},
      {"/tf", "foxglove.FrameTransforms", schemas::kFrameTransforms},
      {"/events", "foxglove.Log", schemas::kLog},
      {"/uavsim/frame", "uavsim.Frame", schemas::kFrame},
  };
  for (std::size_t i = 0; i < scenario_.agents.size(); ++i) {
    channels_.push_back({"/agent/" + std::to_string(i), "uavsim.AgentStep", schemas::kAgentStep});
  }
  trails_.resize(scenario_.agents.size());
  waypoint_index_.assign(scenario_.agents.size(), 0);
  arrived_.assign(scenario_.agents.size(), false);
}

std::vector<SceneMessage> FoxgloveScene::Step(const SceneStep& s) {
  const std::size_t n = scenario_.agents.size();
  if (s.states.size() != n) {
    throw std::invalid_argument("scene: step " + std::to_string(s.step) + " has " + std::to_string(s.states.size()) +
                                " states, the scenario " + std::to_string(n) + " agents");
  }
  if ((!s.decisions.empty() && s.decisions.size() != n) || (!s.compute_us.empty() && s.compute_us.size() != n)) {
    throw std::invalid_argument("scene: step " + std::to_string(s.step) + ": decisions or compute times of " +
                                "another number of agents than " + std::to_string(n));
  }
  const double time_s = static_cast<double>(s.step) * scenario_.dt_s;
  const std::uint64_t t_ns = Nanoseconds(time_s);
  bool markers_changed = !markers_sent_;
  for (std::size_t i = 0; i < n; ++i) {
    const core::AgentState& a = s.states[i];
    if (a.id != i) throw std::invalid_argument("scene: step " + std::to_string(s.step) + ": states not in id order");
    auto& trail = trails_[i];
    if (trail.empty() || trail.back() != a.position_enu_m) trail.push_back(a.position_enu_m);
    while (trail.size() > trail_points_) trail.pop_front();
    const bool arrived = a.status == core::AgentStatus::kArrived;
    if (a.waypoint_index != waypoint_index_[i] || arrived != arrived_[i]) markers_changed = true;
    waypoint_index_[i] = a.waypoint_index;
    arrived_[i] = arrived;
  }
  std::vector<SceneMessage> out;
  for (const core::Event& e : s.events) {
    out.push_back({kEvents, Nanoseconds(e.time_s), EventLog(e)});
    if (e.type == core::EventType::kCollision && e.agent_a < n && e.agent_b < n) {
      // Where: both agents moved on from this step's sample for the event's
      // part of the segment.
      const double ahead_s = std::max(0.0, e.time_s - time_s);
      const auto at = [&](std::uint32_t id) {
        return Eigen::Vector3d(s.states[id].position_enu_m + ahead_s * s.states[id].velocity_enu_mps);
      };
      collisions_.push_back({0.5 * (at(e.agent_a) + at(e.agent_b)), e.time_s, e.agent_a, e.agent_b});
      markers_changed = true;
    }
  }
  out.push_back({kUavs, t_ns, UavScene(s, t_ns)});
  if (markers_changed) {
    out.push_back({kMarkers, t_ns, Markers(t_ns)});
    markers_sent_ = true;
  }
  out.push_back({kTf, t_ns, Transforms(s, t_ns)});
  out.push_back({kFrame, t_ns, Frame(s)});
  for (std::size_t i = 0; i < n; ++i) out.push_back({kFirstAgent + i, t_ns, Agent(s, i)});
  return out;
}

std::string FoxgloveScene::UavScene(const SceneStep& s, std::uint64_t t_ns) const {
  std::string o = "{\"deletions\":[],\"entities\":[";
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const core::AgentState& a = s.states[i];
    const core::AgentSpec& spec = scenario_.agents[i];
    const bool avoiding = !s.decisions.empty() && s.decisions[i].avoiding;
    const Rgba color = StatusColor(a, avoiding);
    if (i > 0) o += ',';
    EntityStart(o, t_ns, "uav/" + std::to_string(i));
    const double d = 2.0 * spec.radius_m;
    o += ",\"spheres\":[{\"pose\":";
    Pose(o, a.position_enu_m, Attitude(a));
    o += ",\"size\":";
    Vec(o, Eigen::Vector3d(d, d, d), false);
    o += ",\"color\":";
    Color(o, color);
    o += "}],\"arrows\":[{\"pose\":";
    Pose(o, a.position_enu_m, Attitude(a));
    o += ",\"shaft_length\":";
    Short(o, 2.0 * d);
    o += ",\"shaft_diameter\":";
    Short(o, 0.15 * d);
    o += ",\"head_length\":";
    Short(o, 0.5 * d);
    o += ",\"head_diameter\":";
    Short(o, 0.35 * d);
    o += ",\"color\":";
    Color(o, {1, 1, 1, 0.9});
    o += "}],\"texts\":[{\"pose\":";
    Pose(o, a.position_enu_m + Eigen::Vector3d(0, 0, spec.radius_m + 1.5));
    o += ",\"billboard\":true,\"font_size\":14,\"scale_invariant\":true,\"color\":";
    Color(o, {1, 1, 1, 1});
    o += ",\"text\":";
    Str(o, spec.name + " (" + core::ToString(a.status) + ")");
    o += "}],\"lines\":[{\"type\":0,\"pose\":";
    Pose(o, Eigen::Vector3d::Zero());
    o += ",\"thickness\":2,\"scale_invariant\":true,\"points\":[";
    bool first = true;
    for (const Eigen::Vector3d& p : trails_[i]) {
      if (!first) o += ',';
      first = false;
      Vec(o, p, false);
    }
    o += "],\"color\":";
    Color(o, {color.r, color.g, color.b, 0.6});
    o += ",\"colors\":[],\"indices\":[]}]}";
  }
  o += "]}";
  return o;
}

std::string FoxgloveScene::Markers(std::uint64_t t_ns) const {
  std::string o = "{\"deletions\":[],\"entities\":[";
  bool first_entity = true;
  for (std::size_t i = 0; i < scenario_.agents.size(); ++i) {
    const core::AgentSpec& spec = scenario_.agents[i];
    if (!first_entity) o += ',';
    first_entity = false;
    EntityStart(o, t_ns, "waypoints/" + std::to_string(i));
    o += ",\"cubes\":[";
    for (std::size_t w = 0; w < spec.waypoints_enu_m.size(); ++w) {
      const bool reached = arrived_[i] || w < waypoint_index_[i];
      if (w > 0) o += ',';
      o += "{\"pose\":";
      Pose(o, spec.waypoints_enu_m[w]);
      o += ",\"size\":";
      Vec(o, Eigen::Vector3d(1.5, 1.5, 1.5), false);
      o += ",\"color\":";
      Color(o, reached ? Rgba{0.2, 0.85, 0.3, 0.9} : Rgba{1.0, 0.9, 0.2, 0.8});
      o += '}';
    }
    o += "],\"texts\":[";
    for (std::size_t w = 0; w < spec.waypoints_enu_m.size(); ++w) {
      if (w > 0) o += ',';
      o += "{\"pose\":";
      Pose(o, spec.waypoints_enu_m[w] + Eigen::Vector3d(0, 0, 2.0));
      o += ",\"billboard\":true,\"font_size\":11,\"scale_invariant\":true,\"color\":";
      Color(o, {1, 0.9, 0.4, 1});
      o += ",\"text\":";
      Str(o, spec.name + " wp " + std::to_string(w));
      o += '}';
    }
    o += "]}";
  }
  for (std::size_t c = 0; c < collisions_.size(); ++c) {
    const Collision& col = collisions_[c];
    if (!first_entity) o += ',';
    first_entity = false;
    EntityStart(o, t_ns, "collision/" + std::to_string(c));
    o += ",\"spheres\":[{\"pose\":";
    Pose(o, col.where);
    o += ",\"size\":";
    Vec(o, Eigen::Vector3d(4, 4, 4), false);
    o += ",\"color\":";
    Color(o, {1, 0.1, 0.1, 0.5});
    o += "}],\"texts\":[{\"pose\":";
    Pose(o, col.where + Eigen::Vector3d(0, 0, 3));
    o += ",\"billboard\":true,\"font_size\":14,\"scale_invariant\":true,\"color\":";
    Color(o, {1, 0.3, 0.3, 1});
    char buf[96];
    std::snprintf(buf, sizeof buf, "collision %u-%u at %.2f s", col.a, col.b, col.time_s);
    o += ",\"text\":";
    Str(o, buf);
    o += "}]}";
  }
  o += "]}";
  return o;
}

std::string FoxgloveScene::Transforms(const SceneStep& s, std::uint64_t t_ns) const {
  std::string o = "{\"transforms\":[";
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    if (i > 0) o += ',';
    o += "{\"timestamp\":";
    Time(o, t_ns);
    o += ",\"parent_frame_id\":\"world\",\"child_frame_id\":\"uav_" + std::to_string(i) + "\",\"translation\":";
    Vec(o, s.states[i].position_enu_m, true);
    o += ",\"rotation\":";
    Quat(o, Attitude(s.states[i]));
    o += '}';
  }
  o += "]}";
  return o;
}

std::string FoxgloveScene::Frame(const SceneStep& s) const {
  std::string o = "{\"run\":";
  Str(o, label_);
  o += ",\"scenario\":";
  Str(o, scenario_.name);
  o += ",\"step\":" + std::to_string(s.step) + ",\"time_s\":";
  Num(o, static_cast<double>(s.step) * scenario_.dt_s);
  o += ",\"dt_s\":";
  Num(o, scenario_.dt_s);
  o += ",\"agents\":[";
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const core::AgentState& a = s.states[i];
    const core::AgentSpec& spec = scenario_.agents[i];
    if (i > 0) o += ',';
    o += "{\"id\":" + std::to_string(i) + ",\"name\":";
    Str(o, spec.name);
    o += ",\"x\":";
    Num(o, a.position_enu_m.x());
    o += ",\"y\":";
    Num(o, a.position_enu_m.y());
    o += ",\"z\":";
    Num(o, a.position_enu_m.z());
    o += ",\"radius_m\":";
    Num(o, spec.radius_m);
    o += ",\"status\":";
    Str(o, core::ToString(a.status));
    o += ",\"avoiding\":";
    Bool(o, !s.decisions.empty() && s.decisions[i].avoiding);
    o += ",\"waypoint_index\":" + std::to_string(a.waypoint_index) + ",\"waypoints_enu_m\":[";
    for (std::size_t w = 0; w < spec.waypoints_enu_m.size(); ++w) {
      if (w > 0) o += ',';
      o += '[';
      Short(o, spec.waypoints_enu_m[w].x());
      o += ',';
      Short(o, spec.waypoints_enu_m[w].y());
      o += ',';
      Short(o, spec.waypoints_enu_m[w].z());
      o += ']';
    }
    o += "]}";
  }
  o += "]}";
  return o;
}

std::string FoxgloveScene::Agent(const SceneStep& s, std::size_t i) const {
  const core::AgentState& a = s.states[i];
  std::string o = "{\"agent\":" + std::to_string(i) + ",\"name\":";
  Str(o, scenario_.agents[i].name);
  o += ",\"step\":" + std::to_string(s.step) + ",\"time_s\":";
  Num(o, static_cast<double>(s.step) * scenario_.dt_s);
  o += ",\"position_enu_m\":";
  Vec(o, a.position_enu_m, true);
  o += ",\"velocity_enu_mps\":";
  Vec(o, a.velocity_enu_mps, true);
  o += ",\"speed_mps\":";
  Num(o, a.velocity_enu_mps.norm());
  o += ",\"attitude_rad\":{\"roll\":";
  Num(o, a.attitude_rad.x());
  o += ",\"pitch\":";
  Num(o, a.attitude_rad.y());
  o += ",\"yaw\":";
  Num(o, a.attitude_rad.z());
  o += "},\"status\":";
  Str(o, core::ToString(a.status));
  o += ",\"waypoint_index\":" + std::to_string(a.waypoint_index);
  if (!s.compute_us.empty() && s.compute_us[i] > 0.0) {
    o += ",\"compute_us\":";
    Num(o, s.compute_us[i]);
  }
  if (!s.decisions.empty()) {
    const core::Decision& d = s.decisions[i];
    o += ",\"decision\":{\"avoiding\":";
    Bool(o, d.avoiding);
    o += ",\"heading_error_rad\":";
    Num(o, d.heading_error_rad);
    o += ",\"elevation_error_rad\":";
    Num(o, d.elevation_error_rad);
    o += ",\"accel_cmd_radps2\":{\"roll\":";
    Num(o, d.accel_cmd_radps2.x());
    o += ",\"pitch\":";
    Num(o, d.accel_cmd_radps2.y());
    o += ",\"yaw\":";
    Num(o, d.accel_cmd_radps2.z());
    // The most urgent obstacle, so one series per agent can be plotted.
    double min_tau = std::numeric_limits<double>::quiet_NaN();
    double max_rres = std::numeric_limits<double>::quiet_NaN();
    for (const core::ObstacleDecision& ob : d.obstacles) {
      if (!ob.tau_s.IsEmpty() && !(ob.tau_s.lo() >= min_tau)) min_tau = ob.tau_s.lo();
      if (!ob.r_res_m.IsEmpty() && !(ob.r_res_m.hi() <= max_rres)) max_rres = ob.r_res_m.hi();
    }
    o += "},\"min_tau_lo_s\":";
    Num(o, min_tau);
    o += ",\"max_r_res_hi_m\":";
    Num(o, max_rres);
    o += ",\"obstacles\":[";
    for (std::size_t k = 0; k < d.obstacles.size(); ++k) {
      const core::ObstacleDecision& ob = d.obstacles[k];
      if (k > 0) o += ',';
      o += "{\"obstacle\":" + std::to_string(ob.obstacle_id) + ",\"tracked\":";
      Bool(o, ob.tracked);
      o += ",\"threat\":";
      Bool(o, ob.threat);
      o += ",\"conflict\":";
      Bool(o, ob.conflict);
      o += ",\"head_on\":";
      Bool(o, ob.head_on);
      o += ",\"used\":";
      Bool(o, ob.used);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      o += ",\"tau_lo_s\":";
      Num(o, ob.tau_s.IsEmpty() ? nan : ob.tau_s.lo());
      o += ",\"tau_hi_s\":";
      Num(o, ob.tau_s.IsEmpty() ? nan : ob.tau_s.hi());
      o += ",\"r_res_lo_m\":";
      Num(o, ob.r_res_m.IsEmpty() ? nan : ob.r_res_m.lo());
      o += ",\"r_res_hi_m\":";
      Num(o, ob.r_res_m.IsEmpty() ? nan : ob.r_res_m.hi());
      o += '}';
    }
    o += "]}";
  }
  o += '}';
  return o;
}

std::string FoxgloveScene::EventLog(const core::Event& e) const {
  const auto name = [&](std::uint32_t id) {
    return id < scenario_.agents.size() ? scenario_.agents[id].name : "agent " + std::to_string(id);
  };
  char buf[160];
  int level = 2;  // info
  switch (e.type) {
    case core::EventType::kCollision:
      level = 4;  // error
      std::snprintf(buf, sizeof buf, "collision: %s and %s, centre distance %.2f m", name(e.agent_a).c_str(),
                    name(e.agent_b).c_str(), e.distance_m);
      break;
    case core::EventType::kWaypoint:
      std::snprintf(buf, sizeof buf, "%s reached way-point %u (%.2f m)", name(e.agent_a).c_str(), e.index,
                    e.distance_m);
      break;
    case core::EventType::kArrived: std::snprintf(buf, sizeof buf, "%s arrived", name(e.agent_a).c_str()); break;
    case core::EventType::kLost:
      level = 3;  // warning
      std::snprintf(buf, sizeof buf, "%s lost", name(e.agent_a).c_str());
      break;
    case core::EventType::kRunEnded:
      std::snprintf(buf, sizeof buf, "run ended at step %llu", static_cast<unsigned long long>(e.step));
      break;
  }
  std::string o = "{\"timestamp\":";
  Time(o, Nanoseconds(e.time_s));
  o += ",\"level\":" + std::to_string(level) + ",\"message\":";
  Str(o, buf);
  o += ",\"name\":";
  Str(o, label_);
  o += ",\"file\":\"\",\"line\":0}";
  return o;
}

}  // namespace uavsim::record
