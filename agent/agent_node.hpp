// One UAV process over DDS (ARCHITECTURE.md §2). It announces itself on
// uavsim/join, takes the run the world assigns it (slot, seed, scenario
// YAML, delivery), publishes its state 0, and then for every tick k: with
// hub delivery senses from the snapshot tick k carries (the others' ids and
// positions at k, core::SensedSnapshot); with peer-to-peer delivery waits
// until it holds state k of every agent in the tick's active set from
// uavsim/state (the reader exists only once a peer-to-peer run came). Then
// runs core::AgentController::Step and publishes state k+1. Serves runs one
// after another until told to shut down. Exits by itself when the world is
// gone: no tick for the adaptive deadline (core::LossDeadline over the tick
// intervals, world_timeout_s while fast), its participant gone, or its tick
// writer's liveliness lapsed for longer than start_timeout_s.
//
// Threads: the tick reader's listener (Fast DDS's receive thread) takes
// every tick and, when it completes a step (always with hub delivery), runs
// the step and writes state k+1 there: a step costs the process one
// wake-up, not two. The main thread does what is not per step: start-up
// (assignment, state 0), the peer-to-peer states, the world watchdog and the
// shutdown. `mutex_` guards everything both touch. Lock order: a listener
// holds its reader's lock, then takes `mutex_`; the main thread never takes
// from the tick reader, and creates or deletes readers only without `mutex_`.
#pragma once

#include <chrono>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "core/agent_controller.hpp"
#include "core/scenario.hpp"
#include "dds/node.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"

namespace uavsim::agent {

struct AgentOptions {
  dds::NodeOptions node;
  int requested_slot = -1;       // --slot, -1 = any
  double world_timeout_s = 3.0;  // no tick for this long in a run: world lost
  // On the world's shutdown command, how long at most to stay up until every
  // reader (a monitor still repairing a loss) acknowledged our states; the
  // wait ends as soon as they have. Under 5 % loss a monitor's reader could
  // need longer than the 3 s world timeout (docs/PERFORMANCE.md section 9).
  double repair_wait_s = 10.0;
  // Before a run's first tick the world collects every agent's state 0 (it
  // gives up on the missing ones when none came for its --start-timeout-s,
  // 10 s): no tick for this long then is a lost world. 30 s: the start of a
  // 128-agent run on a loaded 2-core machine took 16 s.
  double start_timeout_s = 30.0;
  double ready_timeout_s = 5.0;  // wait this long for state readers to match
  bool persist = false;          // survive the world leaving (serve the next world)
};

class AgentNode {
 public:
  explicit AgentNode(AgentOptions options);
  ~AgentNode();
  // Exit codes: dds::kExitOk (shutdown command or signal), kExitWorldLost.
  int Run();

 private:
  using Clock = std::chrono::steady_clock;
  struct RunState {
    std::uint64_t run_id = 0;
    std::uint32_t slot = 0;
    core::Scenario scenario;
    std::unique_ptr<core::AgentController> controller;
    core::AgentState own;
    std::uint64_t own_step = 0;  // step of `own`
    bool published_initial = false;
    std::vector<std::string> state_readers;  // participants whose state reader must match ours first
    Clock::time_point assigned_at;
    bool hub = true;                    // hub delivery: sense from the tick's snapshot
    std::optional<wire::Tick> pending;  // tick waiting for states
    // step -> agent id -> state of that step (others only).
    std::map<std::uint64_t, std::map<std::uint32_t, core::AgentState>> states;
    dds::RejectCounter rejects;
    std::vector<std::string> slot_prefix;  // participant flying each slot (from the assignment)
    std::uint64_t steps_done = 0;
  };

  void HandleAssigns();
  // The tick reader's listener: takes the ticks and steps (under mutex_).
  void OnTicks();
  void HandleTicks();
  void HandleStates();
  void MaybePublishInitial();
  void MaybeStep();
  // How many unread state samples make a step possible (kNeverWake if none).
  std::uint64_t StatesNeeded() const;
  void EndRun(const char* why);
  // Returns an exit code if the world is gone, else nullopt.
  std::optional<int> CheckWorld();
  spdlog::logger& log() { return node_.log(); }

  AgentOptions options_;
  dds::Node node_;
  // Guards what the tick listener and the main thread share: the run, the
  // watchdog, the served runs, shutdown_, listener_error_, and the logger's
  // name. Declared before the readers so that it outlives them.
  std::mutex mutex_;
  std::exception_ptr listener_error_;  // thrown in the listener, rethrown by Run()
  bool closing_ = false;               // the destructor runs: the listener does nothing
  dds::WorldWatchdog world_;
  std::unique_ptr<dds::JoinWriter> join_writer_;
  std::unique_ptr<dds::StateWriter> state_writer_;
  std::unique_ptr<dds::AssignReader> assign_reader_;
  std::unique_ptr<dds::TickReader> tick_reader_;
  std::unique_ptr<dds::StateReader> state_reader_;  // main thread only
  bool want_state_reader_ = false;                  // a peer-to-peer run came: create it (without mutex_)
  std::optional<RunState> run_;
  std::set<std::uint64_t> served_runs_;
  bool shutdown_ = false;
};

}  // namespace uavsim::agent
