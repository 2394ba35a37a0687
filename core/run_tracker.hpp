// The referee of a run: given the states of every agent at step k and k+1 it
// finds collisions on the segment between the samples (not only at the
// samples), way-points reached, and keeps the per-pair minimum separation,
// the per-agent way-point record and the hash of the per-step states.
// Used by the in-process simulator, the world process and the monitor, so
// all three agree on events and outcome.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "core/state.hpp"

namespace uavsim::core {

enum class EventType : std::uint8_t {
  kCollision = 0,  // two agents' spheres touched (first step of a contact)
  kWaypoint = 1,   // agent_a reached way-point `index`
  kArrived = 2,    // agent_a reached its last way-point and left the run
  kLost = 3,       // agent_a stopped answering (distributed runs)
  kRunEnded = 4,
};
const char* ToString(EventType t);

struct Event {
  EventType type = EventType::kRunEnded;
  std::uint64_t step = 0;  // the event happened on the segment step -> step+1
  double time_s = 0.0;     // time of the event (interpolated on the segment)
  std::uint32_t agent_a = 0;
  std::uint32_t agent_b = 0;  // collisions only
  std::uint32_t index = 0;    // way-point index
  double distance_m = 0.0;    // centre distance at the event
};

struct PairSeparation {
  std::uint32_t agent_a = 0, agent_b = 0;
  double min_distance_m = 1e300;   // centre distance (on segments)
  double min_clearance_m = 1e300;  // centre distance - r_a - r_b
  double time_s = 0.0;             // when the minimum happened
  std::uint32_t collisions = 0;
};

struct AgentOutcome {
  std::uint32_t id = 0;
  std::string name;
  std::uint32_t waypoints_reached = 0;
  std::uint32_t waypoints_total = 0;
  std::vector<double> waypoint_times_s;
  std::uint32_t collisions = 0;
  AgentStatus final_status = AgentStatus::kActive;
};

enum class EndReason : std::uint8_t { kAllArrived = 0, kTimeLimit = 1, kNoActiveAgents = 2, kAborted = 3 };
const char* ToString(EndReason r);

struct Outcome {
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint64_t steps = 0;  // number of completed steps
  double duration_s = 0.0;
  std::uint32_t collisions = 0;  // collision events over all pairs
  std::uint32_t waypoints_reached = 0;
  std::uint32_t waypoints_total = 0;
  EndReason end_reason = EndReason::kTimeLimit;
  std::vector<PairSeparation> pairs;
  std::vector<AgentOutcome> agents;
  std::uint64_t state_hash = 0;

  bool Collided() const { return collisions > 0; }
};

// Closest approach of two points moving linearly from a0->a1 and b0->b1 over
// the same interval: the distance and the fraction s in [0, 1] where it
// happens.
struct SegmentApproach {
  double distance_m;
  double fraction;
};
SegmentApproach ClosestApproach(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                                const Eigen::Vector3d& b1);

// FNV-1a over the bit patterns of each state (id order), step after step.
class StateHasher {
 public:
  void Add(std::uint64_t step, const std::vector<AgentState>& states);
  std::uint64_t value() const { return h_; }

 private:
  void Mix(const void* data, std::size_t n);
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

class RunTracker {
 public:
  // `initial` holds one state per agent, ids 0..n-1 in order.
  RunTracker(const Scenario& scenario, std::uint64_t seed, const std::vector<AgentState>& initial);

  // Step k -> k+1. Both vectors hold every agent in id order. Returns the
  // events of the step (also kept for Finish()).
  std::vector<Event> Advance(std::uint64_t k, const std::vector<AgentState>& at_k,
                             const std::vector<AgentState>& at_k1);

  // Record that an agent was declared lost at step k.
  Event MarkLost(std::uint64_t k, std::uint32_t agent);

  // Separations at step k (centre distance, clearance) for every pair of
  // agents active at k, in (a, b) order with a < b.
  static std::vector<PairSeparation> Separations(const Scenario& scenario, const std::vector<AgentState>& at_k);

  std::uint64_t hash() const { return hasher_.value(); }
  const std::vector<Event>& events() const { return events_; }
  Outcome Finish(std::uint64_t steps, EndReason reason) const;

 private:
  const Scenario& scenario_;
  std::uint64_t seed_;
  StateHasher hasher_;
  std::vector<Event> events_;
  std::vector<PairSeparation> pairs_;
  std::vector<AgentOutcome> agents_;
  std::vector<bool> in_contact_;  // per pair: touching at the end of the last step
  std::size_t PairIndex(std::uint32_t a, std::uint32_t b) const;
};

}  // namespace uavsim::core
