// The monitor process: subscribes to every uavsim topic and writes the run
// record through a RunRecorder: per-step separations (from the agents' state
// samples and the tick's active set), every event, and the per-run summary
// when the outcome arrives. Announces itself on uavsim/join (role monitor)
// so the world can wait for it. Exits on the shutdown command, on a signal,
// or by itself when the world is gone.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "core/scenario.hpp"
#include "core/separation_assembler.hpp"
#include "dds/node.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"
#include "monitor/live_feed.hpp"
#include "monitor/run_recorder.hpp"

namespace uavsim::monitor {

struct MonitorOptions {
  dds::NodeOptions node;
  std::string out_dir = "out";
  std::string record_path;       // SQLite run record (--record); empty = files under out_dir
  double world_timeout_s = 3.0;  // in a run, no tick for this long: world lost
  double start_timeout_s = 12.0; // the same before the run's first tick (the world's start phase)
  // A step whose tick or states are still incomplete this long after a later
  // step (or the outcome) came is recorded as a gap, so one lost sample
  // cannot hold back the rest of the run.
  double gap_after_s = 1.0;
  LiveFeed* live = nullptr;  // the live view (--live PORT), if any: fed every sample, event and complete step
};

class MonitorNode {
 public:
  MonitorNode(MonitorOptions options, std::unique_ptr<RunRecorder> recorder);
  ~MonitorNode();
  // Exit codes: dds::kExitOk (shutdown command or signal), dds::kExitWorldLost.
  int Run();

 private:
  using Clock = std::chrono::steady_clock;
  struct RunData {
    RunInfo info;
    std::optional<core::Scenario> scenario;
    explicit RunData(double gap_after_s) : steps(gap_after_s) {}
    core::SeparationAssembler steps;  // ticks + states -> separations, gaps
    std::vector<core::Event> events;
    dds::RejectCounter rejects;
    std::vector<std::string> slot_prefix;  // participant flying each slot (from the assignment)
    std::string world_prefix;              // participant that assigned the run
    std::optional<RunSummary> summary;  // the outcome came; written once the steps are
    Clock::time_point summary_at;
    bool summary_written = false;
  };
  RunData& Data(std::uint64_t run_id);
  void HandleAssigns();
  void HandleTicks();
  void HandleStates();
  // One state sample sent by participant `source`; held while its run has no
  // assignment (it may come first), validated once it has one.
  void OnState(const wire::State& s, const std::string& source);
  // Counts a rejected sample of `r`; logs it the first time per source.
  void Reject(RunData& r, dds::Reject why, const std::string& source, const std::string& what);
  void HandleEvents();
  void HandleOutcomes();
  // Records the separations of every step now complete (gives up blocked
  // steps as gaps, at once with `give_up`); true when none is pending.
  bool RecordCompleteSteps(RunData& r, bool give_up = false);
  // Writes the summary of a run whose outcome came, once its steps are
  // recorded or overdue (or at once with `give_up`); true when closed.
  bool FinishRun(RunData& r, bool give_up = false);
  void ServiceRuns();
  spdlog::logger& log() { return node_.log(); }

  MonitorOptions options_;
  std::unique_ptr<RunRecorder> recorder_;
  dds::Node node_;
  dds::WorldWatchdog world_;
  std::unique_ptr<dds::AssignReader> assign_reader_;
  std::unique_ptr<dds::TickReader> tick_reader_;
  std::unique_ptr<dds::StateReader> state_reader_;
  std::unique_ptr<dds::EventReader> event_reader_;
  std::unique_ptr<dds::OutcomeReader> outcome_reader_;
  std::unique_ptr<dds::JoinWriter> join_writer_;
  std::map<std::uint64_t, RunData> runs_;
  // States of runs without an assignment (yet), bounded; those never assigned
  // are rejected as wrong-run when they overflow or at exit (stray_rejects_).
  struct HeldState {
    wire::State state;
    std::string source;
  };
  std::deque<HeldState> held_;
  std::set<std::uint64_t> recorded_runs_;  // runs whose summary is written: late samples dropped
  dds::RejectCounter stray_rejects_;
  std::optional<std::uint64_t> current_run_;
  bool shutdown_ = false;
};

}  // namespace uavsim::monitor
