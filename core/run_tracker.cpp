#include "core/run_tracker.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace uavsim::core {

const char* ToString(EventType t) {
  switch (t) {
    case EventType::kCollision: return "collision";
    case EventType::kWaypoint: return "waypoint";
    case EventType::kArrived: return "arrived";
    case EventType::kLost: return "lost";
    case EventType::kRunEnded: return "run_ended";
  }
  return "?";
}

const char* ToString(EndReason r) {
  switch (r) {
    case EndReason::kAllArrived: return "all_arrived";
    case EndReason::kTimeLimit: return "time_limit";
    case EndReason::kNoActiveAgents: return "no_active_agents";
    case EndReason::kAborted: return "aborted";
  }
  return "?";
}

SegmentApproach ClosestApproach(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                                const Eigen::Vector3d& b1) {
  // Relative motion is linear: d(s) = d0 + s (d1 - d0), s in [0, 1].
  const Eigen::Vector3d d0 = b0 - a0;
  const Eigen::Vector3d dd = (b1 - a1) - d0;
  const double den = dd.squaredNorm();
  double s = den > 0.0 ? -d0.dot(dd) / den : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return {(d0 + s * dd).norm(), s};
}

void StateHasher::Mix(const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h_ ^= p[i];
    h_ *= 0x100000001b3ULL;
  }
}

void StateHasher::Add(std::uint64_t step, const std::vector<AgentState>& states) {
  Mix(&step, sizeof step);
  for (const AgentState& s : states) {
    Mix(&s.id, sizeof s.id);
    const Eigen::Vector3d* vs[4] = {&s.position_enu_m, &s.velocity_enu_mps, &s.attitude_rad, &s.rates_radps};
    for (const Eigen::Vector3d* v : vs) {
      for (int i = 0; i < 3; ++i) {
        std::uint64_t bits;
        const double x = (*v)[i] == 0.0 ? 0.0 : (*v)[i];  // -0 and +0 hash alike
        std::memcpy(&bits, &x, sizeof bits);
        Mix(&bits, sizeof bits);
      }
    }
    const std::uint8_t status = static_cast<std::uint8_t>(s.status);
    Mix(&status, sizeof status);
    Mix(&s.waypoint_index, sizeof s.waypoint_index);
  }
}

RunTracker::RunTracker(const Scenario& scenario, std::uint64_t seed, const std::vector<AgentState>& initial)
    : scenario_(scenario), seed_(seed) {
  const std::size_t n = scenario.agents.size();
  if (initial.size() != n) throw std::invalid_argument("RunTracker: one initial state per agent required");
  for (std::uint32_t a = 0; a < n; ++a) {
    AgentOutcome o;
    o.id = a;
    o.name = scenario.agents[a].name;
    o.waypoints_total = static_cast<std::uint32_t>(scenario.agents[a].waypoints_enu_m.size());
    agents_.push_back(o);
    for (std::uint32_t b = a + 1; b < n; ++b) {
      PairSeparation p;
      p.agent_a = a;
      p.agent_b = b;
      const double d = (initial[a].position_enu_m - initial[b].position_enu_m).norm();
      p.min_distance_m = d;
      p.min_clearance_m = d - scenario.agents[a].radius_m - scenario.agents[b].radius_m;
      pairs_.push_back(p);
    }
  }
  in_contact_.assign(pairs_.size(), false);
  hasher_.Add(0, initial);
}

std::size_t RunTracker::PairIndex(std::uint32_t a, std::uint32_t b) const {
  const std::size_t n = scenario_.agents.size();
  // Row-major index of (a, b), a < b, in the upper triangle.
  return a * n - a * (a + 1) / 2 + (b - a - 1);
}

std::vector<Event> RunTracker::Advance(std::uint64_t k, const std::vector<AgentState>& at_k,
                                       const std::vector<AgentState>& at_k1) {
  const std::size_t n = scenario_.agents.size();
  if (at_k.size() != n || at_k1.size() != n) throw std::invalid_argument("RunTracker::Advance: wrong state count");
  const double dt = scenario_.dt_s;
  std::vector<Event> out;
  for (std::uint32_t a = 0; a < n; ++a) {
    for (std::uint32_t b = a + 1; b < n; ++b) {
      const std::size_t pi = PairIndex(a, b);
      if (!at_k[a].IsActive() || !at_k[b].IsActive()) {
        in_contact_[pi] = false;
        continue;
      }
      const SegmentApproach ca = ClosestApproach(at_k[a].position_enu_m, at_k1[a].position_enu_m,
                                                 at_k[b].position_enu_m, at_k1[b].position_enu_m);
      const double radii = scenario_.agents[a].radius_m + scenario_.agents[b].radius_m;
      PairSeparation& p = pairs_[pi];
      if (ca.distance_m < p.min_distance_m) {
        p.min_distance_m = ca.distance_m;
        p.min_clearance_m = ca.distance_m - radii;
        p.time_s = (static_cast<double>(k) + ca.fraction) * dt;
      }
      const bool touching = ca.distance_m <= radii;
      if (touching && !in_contact_[pi]) {
        Event e;
        e.type = EventType::kCollision;
        e.step = k;
        e.time_s = (static_cast<double>(k) + ca.fraction) * dt;
        e.agent_a = a;
        e.agent_b = b;
        e.distance_m = ca.distance_m;
        out.push_back(e);
        ++p.collisions;
        ++agents_[a].collisions;
        ++agents_[b].collisions;
      }
      in_contact_[pi] = touching;
    }
  }
  for (std::uint32_t a = 0; a < n; ++a) {
    agents_[a].final_status = at_k1[a].status;
    if (at_k1[a].waypoint_index > at_k[a].waypoint_index) {
      Event e;
      e.type = EventType::kWaypoint;
      e.step = k;
      e.time_s = static_cast<double>(k + 1) * dt;
      e.agent_a = a;
      e.index = at_k[a].waypoint_index;
      e.distance_m = (at_k1[a].position_enu_m - scenario_.agents[a].waypoints_enu_m[e.index]).norm();
      out.push_back(e);
      ++agents_[a].waypoints_reached;
      agents_[a].waypoint_times_s.push_back(e.time_s);
    }
    if (at_k1[a].status == AgentStatus::kArrived && at_k[a].status != AgentStatus::kArrived) {
      Event e;
      e.type = EventType::kArrived;
      e.step = k;
      e.time_s = static_cast<double>(k + 1) * dt;
      e.agent_a = a;
      out.push_back(e);
    }
  }
  hasher_.Add(k + 1, at_k1);
  events_.insert(events_.end(), out.begin(), out.end());
  return out;
}

Event RunTracker::MarkLost(std::uint64_t k, std::uint32_t agent) {
  if (agent >= agents_.size()) throw std::invalid_argument("RunTracker::MarkLost: unknown agent");
  Event e;
  e.type = EventType::kLost;
  e.step = k;
  e.time_s = static_cast<double>(k) * scenario_.dt_s;
  e.agent_a = agent;
  agents_[agent].final_status = AgentStatus::kLost;
  events_.push_back(e);
  return e;
}

std::vector<PairSeparation> RunTracker::Separations(const Scenario& scenario, const std::vector<AgentState>& at_k) {
  std::vector<PairSeparation> out;
  for (std::uint32_t a = 0; a < at_k.size(); ++a) {
    if (!at_k[a].IsActive()) continue;
    for (std::uint32_t b = a + 1; b < at_k.size(); ++b) {
      if (!at_k[b].IsActive()) continue;
      PairSeparation p;
      p.agent_a = a;
      p.agent_b = b;
      p.min_distance_m = (at_k[a].position_enu_m - at_k[b].position_enu_m).norm();
      p.min_clearance_m = p.min_distance_m - scenario.agents[a].radius_m - scenario.agents[b].radius_m;
      out.push_back(p);
    }
  }
  return out;
}

Outcome RunTracker::Finish(std::uint64_t steps, EndReason reason) const {
  Outcome o;
  o.scenario = scenario_.name;
  o.seed = seed_;
  o.steps = steps;
  o.duration_s = static_cast<double>(steps) * scenario_.dt_s;
  o.end_reason = reason;
  o.pairs = pairs_;
  o.agents = agents_;
  for (const PairSeparation& p : pairs_) o.collisions += p.collisions;
  for (const AgentOutcome& a : agents_) {
    o.waypoints_reached += a.waypoints_reached;
    o.waypoints_total += a.waypoints_total;
  }
  o.state_hash = hasher_.value();
  return o;
}

}  // namespace uavsim::core
