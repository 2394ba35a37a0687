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

wire::State ToWire(const core::AgentState& s, std::uint64_t run_id, std::uint64_t step,
                   double compute_time_s) {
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

wire::Outcome ToWire(const core::Outcome& o, std::uint64_t run_id, double wall_time_s,
                     std::uint32_t agents_lost) {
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
