// The monitor process: subscribes to every uavsim topic, validates what it
// receives (dds/validation.hpp; a run's states only from the participant
// flying the slot, its ticks only from the world that assigned it) and
// feeds the run record's one pipeline (recorder.hpp: core::StepAssembler
// into the SQLite record, and the StepObservers). Announces itself on
// uavsim/join (role monitor) so the world can wait for it. Exits on the
// world's shutdown command, on a signal, or by itself when the world is gone.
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
#include "dds/node.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"
#include "monitor/live_feed.hpp"
#include "monitor/recorder.hpp"
#include "monitor/step_observer.hpp"

namespace uavsim::monitor {

struct MonitorOptions {
  dds::NodeOptions node;
  std::string record_path;       // the SQLite run record (created or appended to)
  double world_timeout_s = 3.0;  // in a run, no tick for this long: world lost
  // After a run's outcome, how long at most to wait for its missing states
  // (repairs of lost deliveries) before recording them as a gap; a complete
  // run is recorded at once. The agents stay up as long (--repair-wait-s).
  double repair_wait_s = 10.0;
  double start_timeout_s = 30.0;  // the same before the run's first tick (the world's start phase)
  // Where the states come from: kWorld, the world's one sample a step of the
  // states it accepted (uavsim/steps: 1 delivery a step), or kAgents, every
  // agent's own samples (uavsim/state: N deliveries a step, and each agent
  // sends to the monitor as well as to the world). Both record the same
  // states bit for bit; kWorld measured faster (docs/PERFORMANCE.md).
  enum class StateFeed { kWorld, kAgents };
  StateFeed state_feed = StateFeed::kWorld;
  LiveFeed* live = nullptr;  // the live view (--live PORT), if any: fed every sample, event and complete step
};

class MonitorNode {
 public:
  // Throws record::RecordError if options.record_path is not a run record.
  explicit MonitorNode(MonitorOptions options);
  ~MonitorNode();
  // `observer` gets every assembled step of every run (must outlive the node).
  void AddObserver(StepObserver& observer) { recorder_->AddObserver(observer); }
  // Exit codes: dds::kExitOk (shutdown command or signal), dds::kExitWorldLost.
  int Run();

 private:
  using Clock = std::chrono::steady_clock;
  struct RunData {
    RunInfo info;
    std::optional<core::Scenario> scenario;
    dds::RejectCounter rejects;
    std::vector<std::string> slot_prefix;  // participant flying each slot (from the assignment)
    std::string world_prefix;              // participant that assigned the run
    std::optional<RunSummary> summary;     // the outcome came; recorded once the steps are
    Clock::time_point summary_at;
  };
  RunData& Data(std::uint64_t run_id);
  void HandleAssigns();
  void HandleTicks();
  void HandleStates();
  // One state sample sent by participant `source`; held while its run has no
  // assignment (it may come first), validated once it has one.
  // `via_world`: from the world's uavsim/steps, so `source` must be the
  // run's world instead of the slot's agent.
  void OnState(const wire::State& s, const std::string& source, bool via_world = false);
  void HandleSteps();
  // Counts a rejected sample of `r`; logs it the first time per source.
  void Reject(RunData& r, dds::Reject why, const std::string& source, const std::string& what);
  void HandleEvents();
  void HandleOutcomes();
  // The outcome `o` of the assigned run `r`: its summary (once).
  void OnOutcome(RunData& r, const wire::Outcome& o);
  // Closes the record of a run whose outcome came, once its steps are
  // recorded or overdue (or at once with `give_up`); true when closed.
  bool FinishRun(RunData& r, bool give_up = false);
  void ServiceRuns();
  spdlog::logger& log() { return node_.log(); }

  // Hands the recorder's assembled steps to the live view (options.live).
  struct LiveSteps : StepObserver {
    LiveFeed* feed = nullptr;
    void OnStep(std::uint64_t run_id, const core::StepAssembler::Step& step) override {
      feed->StepComplete(run_id, step.record.step);
    }
  };

  MonitorOptions options_;
  dds::Node node_;
  std::unique_ptr<Recorder> recorder_;
  LiveSteps live_steps_;
  dds::WorldWatchdog world_;
  std::unique_ptr<dds::AssignReader> assign_reader_;
  std::unique_ptr<dds::TickReader> tick_reader_;
  std::unique_ptr<dds::StateReader> state_reader_;  // StateFeed::kAgents only
  std::unique_ptr<dds::StepsReader> steps_reader_;  // StateFeed::kWorld only
  std::unique_ptr<dds::EventReader> event_reader_;
  std::unique_ptr<dds::OutcomeReader> outcome_reader_;
  std::unique_ptr<dds::JoinWriter> join_writer_;
  std::map<std::uint64_t, RunData> runs_;
  // States of runs without an assignment (yet), bounded; those never assigned
  // are rejected as wrong-run when they overflow or at exit (stray_rejects_).
  struct HeldState {
    wire::State state;
    std::string source;
    bool via_world = false;
  };
  std::deque<HeldState> held_;
  // Outcomes of runs without an assignment (yet), bounded likewise: a run
  // shorter than a repair (0.06 s) can end before a lost assignment to this
  // monitor is resent at the next heartbeat.
  struct HeldOutcome {
    wire::Outcome outcome;
    std::string source;
  };
  std::deque<HeldOutcome> held_outcomes_;
  std::set<std::uint64_t> recorded_runs_;  // runs whose summary is written: late samples dropped
  dds::RejectCounter stray_rejects_;
  std::optional<std::uint64_t> current_run_;
  bool shutdown_ = false;
};

}  // namespace uavsim::monitor
