// The world process: the clock of a distributed run (ARCHITECTURE.md §2).
// Admits the agents that joined, assigns slots, then drives core::Lockstep:
// tick k goes out once it holds state k of every active agent. With hub
// delivery (the default) tick k carries the sensed snapshot of step k (ids
// and positions copied bit for bit from the agents' states, never altered);
// with peer-to-peer delivery agents read each other's states and the tick
// names only who steps. An agent silent past the adaptive deadline
// (core::LossDeadline) or whose participant is gone is declared lost;
// events and the outcome are published.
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
#include "core/sensed_snapshot.hpp"
#include "dds/node.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"
#include "world/admission.hpp"

namespace uavsim::world {

struct WorldOptions {
  dds::NodeOptions node;
  std::uint64_t seed = 0;
  std::uint32_t runs = 1;  // runs in a row (seed, seed+1, ...)
  bool perturb = false;
  std::uint32_t agents = 0;    // agent processes (= scenario agents used)
  std::uint32_t monitors = 0;  // monitors to wait for before starting
  bool realtime = false;
  double speed = 1.0;  // real-time factor (ticks every dt/speed)
  double join_timeout_s = 30.0;
  double start_timeout_s = 10.0;  // give up on the missing state 0s when none came for this long
  // An active agent silent past the deadline is lost: lost_deadline_s while
  // steps are fast, lost_deadline_factor x the slowest of the last 64 steps
  // when the machine is slow, at most lost_deadline_max_s (core::LossDeadline).
  double lost_deadline_s = 1.5;
  double lost_deadline_factor = 10.0;
  double lost_deadline_max_s = 60.0;
  bool hub_delivery = true;  // false: peer-to-peer (every agent reads every state)
  bool keep_agents = false;  // no shutdown command at exit
  bool progress = false;     // "progress K TOTAL" lines on stdout
  // Before the shutdown command, how long at most to wait until every
  // monitor acknowledged the last steps' states (uavsim/steps; repairs of
  // lost deliveries); ends as soon as they have.
  double repair_wait_s = 10.0;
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
  bool WaitForPeers(std::vector<Peer>& agents, std::vector<Peer>& monitors);
  bool Reachable(const Peer& peer) const;
  // One run; returns an exit code (dds::kExitOk when it completed).
  int RunOnce(std::uint64_t seed, const std::vector<Peer>& agents, const std::vector<Peer>& monitors);
  // Waits for the states `step` of `expect` (agent ids); fills `got`. Ids
  // silent past `deadline` (or whose participant is gone) come back in
  // `missing`. With `progress_s` > 0 every state that comes moves the
  // deadline to at least `progress_s` from then: the wait ends when none
  // came for that long (state 0: the agents of a large run start over many
  // seconds on a loaded machine, and are not lost while they keep coming).
  // The accepted samples themselves, in slot order, wait in `accepted_`
  // for PublishSteps. Returns false if interrupted.
  bool Collect(std::uint64_t run_id, std::uint64_t step, const std::vector<std::uint32_t>& expect,
               Clock::time_point deadline, std::vector<core::AgentState>& got, std::vector<std::uint32_t>& missing,
               std::vector<double>& compute_s, double progress_s = 0.0);
  // `sensed` (hub delivery, step ticks only): the snapshot of step k.
  void PublishTick(std::uint64_t run_id, std::uint64_t k, double time_s, const std::vector<std::uint32_t>& active,
                   wire::TickCommand command, const std::vector<core::SensedAgent>& sensed = {});
  void PublishEvents(std::uint64_t run_id, const std::vector<core::Event>& events);
  // The states of `step` that the last Collect accepted, in one sample for
  // the monitors (uavsim/steps).
  void PublishSteps(std::uint64_t run_id, std::uint64_t step);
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
  std::unique_ptr<dds::StepsWriter> steps_writer_;
  std::unique_ptr<dds::JoinReader> join_reader_;
  std::unique_ptr<dds::StateReader> state_reader_;
  Admission admission_;
  std::vector<std::string> slot_prefix_;  // participant of each slot in the current run
  dds::RejectCounter run_rejects_;        // state samples rejected in the current run
  std::vector<wire::State> accepted_;     // the last Collect's samples
  Clock::time_point last_progress_;
};

}  // namespace uavsim::world
