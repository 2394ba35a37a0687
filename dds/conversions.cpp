#include "dds/conversions.hpp"

namespace uavsim::dds {

namespace {

wire::Vec3 V(const Eigen::Vector3d& v) {
  wire::Vec3 w;
  w.x(v.x());
  w.y(v.y());
  w.z(v.z());
  return w;
}
Eigen::Vector3d V(const wire::Vec3& w) { return {w.x(), w.y(), w.z()}; }

}  // namespace

namespace {

enum DecisionFlag : std::uint8_t {
  kTracked = 1 << 0,
  kThreat = 1 << 1,
  kConflict = 1 << 2,
  kHeadOn = 1 << 3,
  kUsed = 1 << 4,
  kTauEmpty = 1 << 5,
  kResEmpty = 1 << 6,
};

wire::StepDecision ToWire(const core::Decision& d) {
  wire::StepDecision w;
  w.avoiding(d.avoiding);
  w.heading_error_rad(d.heading_error_rad);
  w.elevation_error_rad(d.elevation_error_rad);
  w.accel_cmd_radps2(V(d.accel_cmd_radps2));
  w.obstacles().reserve(d.obstacles.size());
  for (const core::ObstacleDecision& o : d.obstacles) {
    wire::ObstacleDecision x;
    x.obstacle_id(o.obstacle_id);
    std::uint8_t f = 0;
    if (o.tracked) f |= kTracked;
    if (o.threat) f |= kThreat;
    if (o.conflict) f |= kConflict;
    if (o.head_on) f |= kHeadOn;
    if (o.used) f |= kUsed;
    if (o.tau_s.IsEmpty()) {
      f |= kTauEmpty;
    } else {
      x.tau_lo_s(o.tau_s.lo());
      x.tau_hi_s(o.tau_s.hi());
    }
    if (o.r_res_m.IsEmpty()) {
      f |= kResEmpty;
    } else {
      x.r_res_lo_m(o.r_res_m.lo());
      x.r_res_hi_m(o.r_res_m.hi());
    }
    x.flags(f);
    w.obstacles().push_back(x);
  }
  return w;
}

}  // namespace

core::Decision DecisionFromWire(const wire::State& s) {
  const wire::StepDecision& w = s.decision();
  core::Decision d;
  d.avoiding = w.avoiding();
  d.heading_error_rad = w.heading_error_rad();
  d.elevation_error_rad = w.elevation_error_rad();
  d.accel_cmd_radps2 = V(w.accel_cmd_radps2());
  d.obstacles.reserve(w.obstacles().size());
  for (const wire::ObstacleDecision& x : w.obstacles()) {
    core::ObstacleDecision o;
    o.obstacle_id = x.obstacle_id();
    const std::uint8_t f = x.flags();
    o.tracked = (f & kTracked) != 0;
    o.threat = (f & kThreat) != 0;
    o.conflict = (f & kConflict) != 0;
    o.head_on = (f & kHeadOn) != 0;
    o.used = (f & kUsed) != 0;
    if ((f & kTauEmpty) == 0) o.tau_s = core::Interval(x.tau_lo_s(), x.tau_hi_s());
    if ((f & kResEmpty) == 0) o.r_res_m = core::Interval(x.r_res_lo_m(), x.r_res_hi_m());
    d.obstacles.push_back(o);
  }
  return d;
}

std::vector<wire::SensedAgent> ToWire(const std::vector<core::SensedAgent>& sensed) {
  std::vector<wire::SensedAgent> out(sensed.size());
  for (std::size_t i = 0; i < sensed.size(); ++i) {
    out[i].agent_id(sensed[i].id);
    out[i].position_enu_m(V(sensed[i].position_enu_m));
  }
  return out;
}

std::vector<core::SensedAgent> FromWire(const std::vector<wire::SensedAgent>& sensed) {
  std::vector<core::SensedAgent> out(sensed.size());
  for (std::size_t i = 0; i < sensed.size(); ++i) out[i] = {sensed[i].agent_id(), V(sensed[i].position_enu_m())};
  return out;
}

wire::State ToWire(const core::AgentState& s, std::uint64_t run_id, std::uint64_t step, double compute_time_s,
                   const core::Decision* decision) {
  wire::State w;
  w.agent_id(s.id);
  w.run_id(run_id);
  w.step(step);
  w.position_enu_m(V(s.position_enu_m));
  w.velocity_enu_mps(V(s.velocity_enu_mps));
  w.attitude_rad(V(s.attitude_rad));
  w.rates_radps(V(s.rates_radps));
  w.status(static_cast<std::uint8_t>(s.status));
  w.waypoint_index(s.waypoint_index);
  w.compute_time_s(compute_time_s);
  if (decision) w.decision(ToWire(*decision));
  return w;
}

core::AgentState FromWire(const wire::State& w) {
  core::AgentState s;
  s.id = w.agent_id();
  s.position_enu_m = V(w.position_enu_m());
  s.velocity_enu_mps = V(w.velocity_enu_mps());
  s.attitude_rad = V(w.attitude_rad());
  s.rates_radps = V(w.rates_radps());
  s.status = static_cast<core::AgentStatus>(w.status());
  s.waypoint_index = w.waypoint_index();
  return s;
}

wire::Event ToWire(const core::Event& e, std::uint64_t run_id) {
  wire::Event w;
  w.run_id(run_id);
  w.type(static_cast<std::uint8_t>(e.type));
  w.step(e.step);
  w.time_s(e.time_s);
  w.agent_a(e.agent_a);
  w.agent_b(e.agent_b);
  w.index(e.index);
  w.distance_m(e.distance_m);
  return w;
}

core::Event FromWire(const wire::Event& w) {
  core::Event e;
  e.type = static_cast<core::EventType>(w.type());
  e.step = w.step();
  e.time_s = w.time_s();
  e.agent_a = w.agent_a();
  e.agent_b = w.agent_b();
  e.index = w.index();
  e.distance_m = w.distance_m();
  return e;
}

wire::Outcome ToWire(const core::Outcome& o, std::uint64_t run_id, double wall_time_s, std::uint32_t agents_lost) {
  wire::Outcome w;
  w.run_id(run_id);
  w.scenario(o.scenario);
  w.seed(o.seed);
  w.steps(o.steps);
  w.duration_s(o.duration_s);
  w.collisions(o.collisions);
  w.waypoints_reached(o.waypoints_reached);
  w.waypoints_total(o.waypoints_total);
  w.end_reason(static_cast<std::uint8_t>(o.end_reason));
  for (const auto& p : o.pairs) {
    wire::PairSeparation wp;
    wp.agent_a(p.agent_a);
    wp.agent_b(p.agent_b);
    wp.min_distance_m(p.min_distance_m);
    wp.min_clearance_m(p.min_clearance_m);
    wp.time_s(p.time_s);
    wp.collisions(p.collisions);
    w.pairs().push_back(wp);
  }
  for (const auto& a : o.agents) {
    wire::AgentOutcome wa;
    wa.id(a.id);
    wa.name(a.name);
    wa.waypoints_reached(a.waypoints_reached);
    wa.waypoints_total(a.waypoints_total);
    wa.waypoint_times_s(a.waypoint_times_s);
    wa.collisions(a.collisions);
    wa.final_status(static_cast<std::uint8_t>(a.final_status));
    w.agents().push_back(wa);
  }
  w.state_hash(o.state_hash);
  w.wall_time_s(wall_time_s);
  w.agents_lost(agents_lost);
  return w;
}

core::Outcome FromWire(const wire::Outcome& w) {
  core::Outcome o;
  o.scenario = w.scenario();
  o.seed = w.seed();
  o.steps = w.steps();
  o.duration_s = w.duration_s();
  o.collisions = w.collisions();
  o.waypoints_reached = w.waypoints_reached();
  o.waypoints_total = w.waypoints_total();
  o.end_reason = static_cast<core::EndReason>(w.end_reason());
  for (const auto& wp : w.pairs()) {
    core::PairSeparation p;
    p.agent_a = wp.agent_a();
    p.agent_b = wp.agent_b();
    p.min_distance_m = wp.min_distance_m();
    p.min_clearance_m = wp.min_clearance_m();
    p.time_s = wp.time_s();
    p.collisions = wp.collisions();
    o.pairs.push_back(p);
  }
  for (const auto& wa : w.agents()) {
    core::AgentOutcome a;
    a.id = wa.id();
    a.name = wa.name();
    a.waypoints_reached = wa.waypoints_reached();
    a.waypoints_total = wa.waypoints_total();
    a.waypoint_times_s = wa.waypoint_times_s();
    a.collisions = wa.collisions();
    a.final_status = static_cast<core::AgentStatus>(wa.final_status());
    o.agents.push_back(a);
  }
  o.state_hash = w.state_hash();
  return o;
}

}  // namespace uavsim::dds
