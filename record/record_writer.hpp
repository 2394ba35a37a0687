// RecordWriter: writes runs into the run record, an SQLite database whose
// schema is record/SCHEMA.md. The in-process `uavsim run --record` and the
// monitor process both write through this class, so their records have the
// same tables.
//
// A run is BeginRun -> AddStep/AddEvents/MarkGap ... -> EndRun (or
// AbortRun). Rows are written in transactions of `commit_every_steps` steps
// (and at EndRun/AbortRun/Commit/destruction); the database is in WAL mode,
// so a writer killed at any instant leaves a valid record that holds every
// step up to its last commit, with the run's status still 'running'.
//
// Bad input: a path that is not a uavsim record (or has a newer schema) and
// SQLite failures throw RecordError naming the path; broken preconditions of
// the caller (unknown run id, steps out of order, wrong state count) throw
// std::invalid_argument naming the value.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "record/record_error.hpp"
#include "record/record_reader.hpp"

namespace uavsim::record {

struct WriterOptions {
  // Steps per transaction; >= 1. Smaller is safer against a crash, slower.
  std::uint32_t commit_every_steps = 20;
  // Wall clock as ISO-8601 text, used where the caller passes no time.
  // Default: UTC system clock, e.g. "2024-05-01T12:34:56.789Z".
  std::function<std::string()> now_iso8601;
  // Written to meta.created_by when the writer creates the record.
  std::string created_by = "uavsim";
};

// What a run is, known before it starts.
struct RunInfo {
  std::string config_yaml;  // full effective configuration (loader::ScenarioToYaml)
  std::uint64_t seed = 0;
  bool perturbed = false;             // initial states perturbed from the seed (Monte Carlo)
  std::string source = "in-process";  // "in-process" or "distributed"
  std::string source_run_id;          // the world's run id in distributed runs; empty = none
  std::string software_version;
  std::string git_revision;
  std::string started_at;  // ISO-8601; empty = the writer's clock
};

// The current UTC time as ISO-8601 with milliseconds.
std::string UtcNowIso8601();

class RecordWriter {
 public:
  // Opens the record at `path`, creating it (and its schema) if absent or
  // empty; an existing record is appended to.
  explicit RecordWriter(const std::string& path, WriterOptions options = {});
  // Commits what is pending; runs not ended stay 'running'.
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  // Inserts the run (status 'running') and its agents, commits, and returns
  // its run_id. `scenario` gives names, radii and way-points and is used for
  // the separations of every step.
  std::int64_t BeginRun(const core::Scenario& scenario, const RunInfo& info);

  // Continues run `run_id`, begun by an earlier writer (e.g. a monitor that
  // was killed) whose last committed step is `last_step` with `last_states`:
  // further AddStep calls continue from there, a hole is recorded as a gap.
  // Throws std::invalid_argument if the run is not in the record or not
  // 'running'.
  void ResumeRun(std::int64_t run_id, const core::Scenario& scenario, std::uint64_t last_step,
                 const std::vector<core::AgentState>& last_states);

  // The states of step `rec.step` (every agent, id order), their compute
  // times (empty = not measured) and the decisions that produced them (empty
  // = not recorded), plus the separations of the step. Steps must increase;
  // a step after a hole records the hole as a gap ("steps not received").
  void AddStep(std::int64_t run_id, const core::StepRecord& rec);
  void AddEvents(std::int64_t run_id, const std::vector<core::Event>& events);
  // The monitor's counts of a distributed run (table monitor_notes).
  void SetMonitorNotes(std::int64_t run_id, const MonitorNotes& notes);
  // Records that steps from_step..to_step (inclusive) are missing and why.
  void MarkGap(std::int64_t run_id, std::uint64_t from_step, std::uint64_t to_step, const std::string& reason);

  // Writes the outcome (status 'complete', or 'aborted' if the outcome says
  // so), the pairs and agents summaries, and commits.
  void EndRun(std::int64_t run_id, const core::Outcome& outcome, const std::string& ended_at = "");
  // Marks a run that cannot finish as 'aborted' and commits.
  void AbortRun(std::int64_t run_id, const std::string& ended_at = "");

  // Commits the pending rows now.
  void Commit();
  // The last step of the run that is committed (nullopt before the first).
  std::optional<std::uint64_t> LastCommittedStep(std::int64_t run_id) const;

  const std::string& path() const { return path_; }

 private:
  struct Impl;
  struct OpenRun {
    core::Scenario scenario;
    std::optional<std::uint64_t> last_step;
    std::optional<std::uint64_t> committed_step;
    std::vector<core::AgentState> last_states;
  };
  OpenRun& Find(std::int64_t run_id, const char* what);
  void Begin();
  std::string Now() const;

  std::string path_;
  WriterOptions options_;
  std::unique_ptr<Impl> impl_;
  std::map<std::int64_t, OpenRun> runs_;
  std::uint32_t pending_steps_ = 0;
  bool in_transaction_ = false;
};

}  // namespace uavsim::record
