// The monitor's one recording pipeline: the state samples, events and
// outcome of each run go through core::StepAssembler (complete steps, lost
// agents, gaps) into the run record (record/SCHEMA.md), an SQLite database
// written by record::RecordWriter, the writer of the in-process
// `uavsim run --record` (same tables, same conventions), and to the
// observers (step_observer.hpp). CSV and JSON are exported from the record
// (`uavsim export`), never written here. No DDS: the node validates the
// samples and feeds this class (unit-tested on its own).
//
// Events are the world's, except `run_ended` (as in-process, the end is in
// the runs row); the monitor's counts (wall time, agents lost, rejected
// samples) are the run's notes. A run's record is closed once every step up
// to the outcome's last is recorded and the world's `run_ended` event came
// (the world publishes it after every other event of the run, on the same
// reliable writer, so no event is left out), or when the caller gives the
// missing ones up (recorded as gaps; the recomputed state hash then differs
// from the run's, and `uavsim check` says so).
//
// A monitor restarted mid-run (same record file) continues the run the
// killed one left 'running': it reads the committed steps back (states,
// events) and goes on from the last committed step with the states the
// agents' writers still hold (TRANSIENT_LOCAL, 256 steps deep) and the
// events the world's writer still holds; what cannot be recovered is a gap.
// The record commits every 20 steps and at each run's end, so a crash loses
// nothing committed. Throws record::RecordError from the constructor if
// `path` is not a record.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/step_assembler.hpp"
#include "monitor/run_info.hpp"
#include "monitor/step_observer.hpp"
#include "record/record_writer.hpp"

namespace uavsim::monitor {

class Recorder {
 public:
  Recorder(const std::string& path, spdlog::logger& log);
  // Outcomes whose last states never came are written with their gaps.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // `observer` must outlive the recorder.
  void AddObserver(StepObserver& observer) { observers_.push_back(&observer); }

  // A run was assigned: begins its record, or continues the one a killed
  // monitor left running. Throws loader::ConfigError if the scenario YAML
  // does not load (the node checked it already).
  void BeginRun(const RunInfo& info);
  bool Begun(std::uint64_t run_id) const;
  // A validated state sample. Returns false if its step is already recorded
  // or given up (a late sample; the caller counts it as stale).
  bool AddState(std::uint64_t run_id, std::uint64_t step, const core::AgentState& state, double compute_time_s,
                const core::Decision& decision);
  // A validated event; kept until BeginRun if the run is not begun yet.
  void AddEvent(std::uint64_t run_id, const core::Event& event);
  // The world's outcome came.
  void SetOutcome(std::uint64_t run_id, const RunSummary& summary);
  // The monitor's validation counters of the run so far (recorded when the run closes).
  void SetRejected(std::uint64_t run_id, const std::string& rejected_samples);
  // Writes every step now complete. Once the outcome came, closes the run
  // when its steps and events are all in, or at once when `give_up` (the
  // missing steps as gaps). True when the run is closed (or unknown).
  bool Service(std::uint64_t run_id, bool give_up);

  // Where the record of `run_id` is (for logs).
  std::string Location(std::uint64_t run_id) const;
  const std::string& path() const { return writer_.path(); }

 private:
  struct Run {
    RunInfo info;
    std::optional<core::Scenario> scenario;  // set by BeginRun
    std::optional<core::StepAssembler> steps;
    std::int64_t record_id = 0;
    core::StateHasher hasher;
    std::optional<RunSummary> summary;         // the outcome came
    bool ended_event = false;                  // the world's run_ended event came: every event is in
    std::vector<core::Event> recorded_events;  // already in the record (continued run)
    std::vector<core::Event> early_events;     // came before BeginRun
  };
  // A run of this world run id left 'running' by an earlier monitor: continue it.
  bool Continue(Run& r);
  void Record(Run& r, const core::Event& event);
  void Drain(Run& r, bool give_up);
  void Close(std::uint64_t run_id, Run& r);

  spdlog::logger& log_;
  record::RecordWriter writer_;
  std::map<std::uint64_t, Run> runs_;
  std::vector<StepObserver*> observers_;
};

}  // namespace uavsim::monitor
