// The world process: the clock of a distributed run (ARCHITECTURE.md §2).
// Admits the agents that joined, assigns slots, then drives core::Lockstep:
// tick k goes out once it holds state k of every active agent (it never
// relays states), an agent silent past the deadline (or whose writer lost
// liveliness) is declared lost, events and the outcome are published.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "dds/node.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"
#include "world/admission.hpp"

namespace uavsim::world {

struct WorldOptions {
  dds::NodeOptions node;
  std::uint64_t seed = 0;
  std::uint32_t runs = 1;          // runs in a row (seed, seed+1, ...)
  bool perturb = false;
  std::uint32_t agents = 0;        // agent processes (= scenario agents used)
  std::uint32_t monitors = 0;      // monitors to wait for before starting
  bool realtime = false;
  double speed = 1.0;              // real-time factor (ticks every dt/speed)
  double join_timeout_s = 30.0;
  double start_timeout_s = 10.0;   // for every agent's state 0 after assignment
  double lost_deadline_s = 2.0;    // an active agent silent this long is lost
  bool keep_agents = false;        // no shutdown command at exit
  bool progress = false;           // "progress K TOTAL" lines on stdout
};

class WorldNode {
 public:
  // `scenario` is validated and already cut to options.agents agents.
  WorldNode(core::Scenario scenario, WorldOptions options);
  ~WorldNode();
  // Exit codes (dds/exit_codes.hpp): kExitOk when every run completed
  // (collisions are an outcome), kExitJoinTimeout, kExitStartFailed, kExitInterrupted.
  int Run();

 private:
  using Clock = std::chrono::steady_clock;
  bool WaitForPeers(std::vector<Peer>& agents);
  bool Reachable(const std::string& prefix, bool agent) const;
  // One run; returns an exit code (dds::kExitOk when it completed).
  int RunOnce(std::uint64_t seed, const std::vector<Peer>& agents);
  // Waits for the states `step` of `expect` (agent ids); fills `got`. Ids
  // silent past `deadline` (or whose participant is gone) come back in
  // `missing`. Returns false if interrupted.
  bool Collect(std::uint64_t run_id, std::uint64_t step, const std::vector<std::uint32_t>& expect,
               Clock::time_point deadline, std::vector<core::AgentState>& got,
               std::vector<std::uint32_t>& missing, std::vector<double>& compute_s);
  void PublishTick(std::uint64_t run_id, std::uint64_t k, double time_s, const std::vector<std::uint32_t>& active,
                   wire::TickCommand command);
  void PublishEvents(std::uint64_t run_id, const std::vector<core::Event>& events);
  void Progress(std::uint64_t k, bool force);
  void Shutdown();
  spdlog::logger& log() { return node_.log(); }
  const dds::StopSignal& stop() const { return node_.stop(); }
  dds::Wakeup& wakeup() { return node_.wakeup(); }

  core::Scenario scenario_;
  std::string scenario_yaml_;
  WorldOptions options_;
  dds::Node node_;
  std::unique_ptr<dds::AssignWriter> assign_writer_;
  std::unique_ptr<dds::TickWriter> tick_writer_;
  std::unique_ptr<dds::EventWriter> event_writer_;
  std::unique_ptr<dds::OutcomeWriter> outcome_writer_;
  std::unique_ptr<dds::JoinReader> join_reader_;
  std::unique_ptr<dds::StateReader> state_reader_;
  Admission admission_;
  std::vector<std::string> slot_prefix_;  // participant of each slot in the current run
  dds::RejectCounter run_rejects_;        // state samples rejected in the current run
  Clock::time_point last_progress_;
};

}  // namespace uavsim::world
