// Streams an in-process run into the run record (record/SCHEMA.md), for
// `uavsim run --in-process --record FILE.db`. The record is written through
// record::RecordWriter, the same writer the monitor process uses.
//
// Use: construct before core::RunInProcess (it sets options.keep_decisions
// and a steady-clock options.now_us), pass OnStep() as the on_step callback,
// then Finish(result). Steps are streamed, not kept in memory; events are
// found step by step by a core::RunTracker of its own, so that a record cut
// short holds the events up to its last commit.
//
// Errors: record::RecordError (not a record, SQLite failure) from the
// constructor and the callbacks; Finish throws std::logic_error if the
// recorded states do not hash to the run's state hash.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "record/record_writer.hpp"

namespace uavsim::cli {

class RunRecorder {
 public:
  RunRecorder(const std::string& record_path, const core::Scenario& scenario, std::uint64_t seed,
              core::RunOptions& options);

  std::function<void(const core::StepRecord&)> OnStep();
  void Finish(const core::RunResult& result);

  std::int64_t run_id() const { return run_id_; }

 private:
  void Add(const core::StepRecord& rec);

  const core::Scenario& scenario_;
  std::uint64_t seed_;
  record::RecordWriter writer_;
  std::int64_t run_id_ = 0;
  std::optional<core::RunTracker> tracker_;
  std::vector<core::AgentState> previous_;
};

// The steady clock in microseconds, for core::RunOptions::now_us.
double SteadyNowUs();

}  // namespace uavsim::cli
