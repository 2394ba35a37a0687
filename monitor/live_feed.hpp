// LiveFeed: what the monitor hands to the live view (LiveServer). It keeps
// the newest valid state and decision of each agent as samples come in, and
// when the monitor has a step complete (every active agent's state in),
// publishes that step with the state of every agent (the last one an
// inactive agent sent) and the events received since the previous one.
// Costs the monitor's loop a map insert per sample and a copy per step; the
// server does the rest on its own thread.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/agent_controller.hpp"
#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "monitor/live_server.hpp"

namespace uavsim::monitor {

class LiveFeed {
 public:
  explicit LiveFeed(LiveServer& server) : server_(server) {}

  void BeginRun(std::uint64_t run_id, const core::Scenario& scenario);
  void AddState(std::uint64_t run_id, std::uint64_t step, const core::AgentState& state, double compute_time_s,
                const core::Decision& decision);
  void AddEvent(std::uint64_t run_id, const core::Event& event);
  // Every state of `step` is in (the monitor measured the step).
  void StepComplete(std::uint64_t run_id, std::uint64_t step);

 private:
  struct Sample {
    core::AgentState state;
    double compute_us = 0.0;
    core::Decision decision;
  };
  LiveServer& server_;
  std::uint64_t run_id_ = 0;
  bool active_ = false;
  std::size_t agents_ = 0;
  // Per agent: its samples by step, pruned below the last published step.
  std::vector<std::map<std::uint64_t, Sample>> samples_;
  std::vector<Sample> last_;  // per agent: the sample at the last published step
  std::vector<bool> has_last_;
  std::vector<core::Event> events_;
};

}  // namespace uavsim::monitor
