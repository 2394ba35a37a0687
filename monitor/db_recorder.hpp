// RunRecorder into the run record (record/SCHEMA.md), an SQLite database
// written through record::RecordWriter, the writer of the in-process
// `uavsim run --record`: same tables, same conventions.
//
// The states of every step are assembled from the samples like the world's
// core::Lockstep does: step 0 is core::InitialStates (what every agent must
// start from, bit for bit); step k+1 is step k with the state k+1 of each
// agent active at k, agents not active at k carried unchanged, and an agent
// declared lost at k or before (event `lost`) carried with status lost. The
// active set is taken from the states, not from the ticks (a tick is not
// resent to a reader matched late). A step is written when all its states
// are in; the outcome is written (EndRun) once every step up to the
// outcome's last is.
// is. Events are the world's, except `run_ended` (as in-process, the end is
// in the runs row). Compute times and decisions are the agents' own, as
// their state samples carry them (decisions and commands tables).
// A monitor restarted mid-run (same --record file) continues the run the
// killed one left 'running': it reads the committed steps back (states,
// hash, events) and goes on from the last committed step with the states
// the agents' writers still hold (TRANSIENT_LOCAL, 256 steps deep) and the
// events the world's writer still holds; what cannot be recovered is
// recorded as a gap.
// Throws record::RecordError from the constructor if `path` is not a record.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "monitor/run_recorder.hpp"
#include "record/record_writer.hpp"

namespace uavsim::monitor {

class DbRecorder : public RunRecorder {
 public:
  explicit DbRecorder(const std::string& path);
  ~DbRecorder() override;

  void BeginRun(const RunInfo& info) override;
  void RecordSeparations(std::uint64_t run_id, std::uint64_t step, double time_s,
                         const std::vector<core::PairSeparation>& pairs) override;
  void RecordEvent(std::uint64_t run_id, const core::Event& event) override;
  void RecordState(std::uint64_t run_id, std::uint64_t step, const core::AgentState& state,
                   double compute_time_s, const core::Decision& decision) override;
  void RecordSummary(std::uint64_t run_id, const RunSummary& summary) override;
  std::string Location(std::uint64_t run_id) const override;
  bool Busy(std::uint64_t run_id) const override;
  void GiveUp(std::uint64_t run_id) override;

 private:
  struct Sample {
    core::AgentState state;
    double compute_time_s = 0.0;
    core::Decision decision;
  };
  struct Run {
    std::optional<core::Scenario> scenario;  // set by BeginRun
    std::int64_t record_id = 0;
    std::vector<core::AgentState> current;   // every agent's state at next_step - 1
    std::uint64_t next_step = 0;             // the next step to write
    std::map<std::uint64_t, std::map<std::uint32_t, Sample>> states;
    std::map<std::uint32_t, std::uint64_t> lost;  // agent -> step it was declared lost at
    std::optional<core::Outcome> outcome;         // came, not written yet
    core::StateHasher hasher;
    std::vector<core::Event> recorded_events;     // already in the record (resumed run)
    std::vector<core::Event> early_events;        // came before BeginRun
  };
  // A run of this world run id left 'running' by an earlier monitor: continue it.
  bool Resume(const RunInfo& info, Run& r);
  std::optional<core::StepRecord> Assemble(const Run& r, std::uint64_t step) const;
  void WriteCompleteSteps(std::uint64_t run_id, Run& r);
  void WriteStep(Run& r, const core::StepRecord& rec);
  void FinishIfDone(std::uint64_t run_id, Run& r);

  record::RecordWriter writer_;
  std::map<std::uint64_t, Run> runs_;
};

}  // namespace uavsim::monitor
