// Where the monitor puts what it receives: the run record. A small interface
// so the storage (files: FileRecorder; SQLite: DbRecorder) can change without
// touching the DDS side. Every call must be durable when it returns (a crash of the
// monitor loses nothing already recorded).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/agent_controller.hpp"
#include "core/run_tracker.hpp"

namespace uavsim::monitor {

struct RunInfo {
  std::uint64_t run_id = 0;
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint32_t agents = 0;
  std::string scenario_yaml;   // effective configuration, as assigned
  bool perturb = false;        // initial states perturbed from the seed
};

struct RunSummary {
  core::Outcome outcome;
  double wall_time_s = 0.0;
  std::uint32_t agents_lost = 0;
  std::vector<core::Event> events;   // every event received for the run
  std::string rejected_samples;      // validation counters ("none" if clean)
  // Steps (from, to inclusive) whose separations could not be recorded:
  // a state sample or a tick never reached the monitor in time.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> separation_gaps;
};

class RunRecorder {
 public:
  virtual ~RunRecorder() = default;
  virtual void BeginRun(const RunInfo& info) = 0;
  // Centre distance and clearance of every pair active at `step`.
  virtual void RecordSeparations(std::uint64_t run_id, std::uint64_t step, double time_s,
                                 const std::vector<core::PairSeparation>& pairs) = 0;
  virtual void RecordEvent(std::uint64_t run_id, const core::Event& event) = 0;
  // Every validated state sample (an agent's state at `step`, with the time
  // its step step-1 -> step took and what it decided in it), for recorders
  // that keep the states.
  virtual void RecordState(std::uint64_t /*run_id*/, std::uint64_t /*step*/, const core::AgentState& /*state*/,
                           double /*compute_time_s*/, const core::Decision& /*decision*/) {}
  virtual void RecordSummary(std::uint64_t run_id, const RunSummary& summary) = 0;
  // The last step whose separations a previous monitor recorded for
  // `run_id` (restarted mid-run), if the recorder measures separations from
  // the monitor (RecordSeparations) and has any.
  virtual std::optional<std::uint64_t> LastRecordedStep(std::uint64_t /*run_id*/) const { return std::nullopt; }
  // Where the record of `run_id` is (for logs).
  virtual std::string Location(std::uint64_t run_id) const = 0;
  // True while the summary of `run_id` came but some of its states are
  // still due (the monitor keeps reading for a moment).
  virtual bool Busy(std::uint64_t /*run_id*/) const { return false; }
  // The summary of `run_id` came and its missing states are overdue: record
  // what there is, with the missing steps as gaps, and close the run.
  virtual void GiveUp(std::uint64_t /*run_id*/) {}
};

}  // namespace uavsim::monitor
