// monitor/recorder: the monitor's one pipeline, without DDS. An in-process
// run fed as state samples is recorded exactly (the record's states hash to
// the run's hash); a missing sample holds the steps until the caller gives
// up, then the rest are gaps; a recorder destroyed mid-run (the monitor
// killed) leaves a record that a new recorder continues; observers see every
// step, event and the end.
#include "monitor/recorder.hpp"

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include "core/hex.hpp"
#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "record/record_reader.hpp"

namespace uavsim::monitor {
namespace {

spdlog::logger& Log() {
  static auto log = std::make_shared<spdlog::logger>("recorder-test", std::make_shared<spdlog::sinks::null_sink_mt>());
  return *log;
}

std::string TempPath(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("uavsim_monitor_" + name + "_" + std::to_string(::getpid()) + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

struct FedRun {
  core::Scenario scenario;
  core::RunResult result;
  RunInfo info;
};

FedRun S2() {
  FedRun r;
  r.scenario = loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/s2_head_on.yaml");
  core::RunOptions o;
  o.keep_decisions = true;
  r.result = core::RunInProcess(r.scenario, 1, o);
  r.info.run_id = 0x1234abcd5678ef00ULL;
  r.info.scenario = r.scenario.name;
  r.info.seed = 1;
  r.info.agents = static_cast<std::uint32_t>(r.scenario.agents.size());
  r.info.scenario_yaml = loader::ScenarioToYaml(r.scenario);
  return r;
}

// The samples of step k as the agents publish them: one per agent active at k-1.
void FeedStep(Recorder& rec, const FedRun& run, std::uint64_t k, int skip_agent = -1) {
  const auto& prev = run.result.steps[k - 1].states;
  for (std::uint32_t id = 0; id < prev.size(); ++id) {
    if (!prev[id].IsActive() || static_cast<int>(id) == skip_agent) continue;
    const core::Decision d =
        run.result.steps[k].decisions.empty() ? core::Decision{} : run.result.steps[k].decisions[id];
    EXPECT_TRUE(rec.AddState(run.info.run_id, k, run.result.steps[k].states[id], 1e-4, d)) << "step " << k;
  }
}

// The world's last event of a run, after every other.
core::Event Ended(const FedRun& run) {
  core::Event e;
  e.type = core::EventType::kRunEnded;
  e.step = run.result.outcome.steps;
  e.time_s = run.result.outcome.duration_s;
  return e;
}

RunSummary SummaryOf(const FedRun& run) {
  RunSummary s;
  s.outcome = run.result.outcome;
  s.wall_time_s = 0.125;
  s.agents_lost = 0;
  s.rejected_samples = "none";
  return s;
}

struct Observer : StepObserver {
  std::vector<std::uint64_t> steps;
  std::size_t events = 0, gaps = 0, begins = 0, ends = 0;
  void OnRunBegin(const RunInfo&, const core::Scenario&) override { ++begins; }
  void OnStep(std::uint64_t, const core::StepAssembler::Step& s) override { steps.push_back(s.record.step); }
  void OnEvent(std::uint64_t, const core::Event&) override { ++events; }
  void OnGap(std::uint64_t, const core::StepAssembler::Gap&) override { ++gaps; }
  void OnRunEnd(std::uint64_t, const RunSummary&) override { ++ends; }
};

TEST(Recorder, AFedRunIsRecordedExactly) {
  const FedRun run = S2();
  const std::string path = TempPath("exact");
  Observer obs;
  {
    Recorder rec(path, Log());
    rec.AddObserver(obs);
    // Events may come before the assignment.
    for (const core::Event& e : run.result.events) rec.AddEvent(run.info.run_id, e);
    rec.BeginRun(run.info);
    EXPECT_TRUE(rec.Begun(run.info.run_id));
    // Out of order: every step's samples, the last step first.
    const std::uint64_t last = run.result.outcome.steps;
    FeedStep(rec, run, last);
    for (std::uint64_t k = 1; k < last; ++k) FeedStep(rec, run, k);
    EXPECT_FALSE(rec.Service(run.info.run_id, false)) << "no outcome yet";
    rec.SetOutcome(run.info.run_id, SummaryOf(run));
    EXPECT_FALSE(rec.Service(run.info.run_id, false)) << "the world's run_ended event (its last) has not come";
    rec.AddEvent(run.info.run_id, Ended(run));
    EXPECT_TRUE(rec.Service(run.info.run_id, false));
    EXPECT_FALSE(rec.AddState(run.info.run_id, 3, run.result.steps[3].states[0], 0.0, {})) << "closed: late";
  }
  const record::RecordReader reader(path);
  const auto id = reader.FindBySourceRunId(core::Hex16(run.info.run_id));
  ASSERT_TRUE(id);
  const record::RunRow row = reader.Run(*id);
  EXPECT_EQ(row.status, "complete");
  EXPECT_EQ(row.source, "distributed");
  EXPECT_EQ(reader.HashOfStates(*id), run.result.outcome.state_hash);
  EXPECT_EQ(reader.Steps(*id).size(), run.result.outcome.steps + 1);
  EXPECT_TRUE(reader.Gaps(*id).empty());
  EXPECT_EQ(reader.Events(*id).size(), run.result.events.size()) << "run_ended is the runs row, not an event";
  const auto notes = reader.Notes(*id);
  ASSERT_TRUE(notes);
  EXPECT_EQ(notes->wall_time_s, 0.125);
  EXPECT_EQ(notes->rejected_samples, "none");
  EXPECT_EQ(obs.begins, 1u);
  EXPECT_EQ(obs.ends, 1u);
  EXPECT_EQ(obs.steps.size(), run.result.outcome.steps + 1);
  EXPECT_EQ(obs.steps.front(), 0u);
  EXPECT_EQ(obs.steps.back(), run.result.outcome.steps);
  EXPECT_EQ(obs.events, run.result.events.size() + 1) << "observers get run_ended too";
  EXPECT_EQ(obs.gaps, 0u);
}

TEST(Recorder, AMissingSampleHoldsTheRunUntilGivenUpThenGaps) {
  const FedRun run = S2();
  const std::string path = TempPath("gap");
  Observer obs;
  const std::uint64_t last = run.result.outcome.steps;
  {
    Recorder rec(path, Log());
    rec.AddObserver(obs);
    rec.BeginRun(run.info);
    for (std::uint64_t k = 1; k <= last; ++k) FeedStep(rec, run, k, k == 10 ? 1 : -1);
    rec.SetOutcome(run.info.run_id, SummaryOf(run));
    EXPECT_FALSE(rec.Service(run.info.run_id, false)) << "step 10 is missing agent 1's state";
    EXPECT_EQ(obs.steps.size(), 10u) << "steps 0..9 only";
    EXPECT_TRUE(rec.Service(run.info.run_id, true));
  }
  const record::RecordReader reader(path);
  const auto id = *reader.FindBySourceRunId(core::Hex16(run.info.run_id));
  const auto gaps = reader.Gaps(id);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].from_step, 10u);
  EXPECT_EQ(gaps[0].to_step, 10u);
  EXPECT_EQ(reader.Steps(id).size(), last) << "every step but 10";
  EXPECT_NE(reader.HashOfStates(id), run.result.outcome.state_hash) << "a gap cannot hash like the run";
  EXPECT_EQ(reader.Run(id).status, "complete");
  EXPECT_EQ(obs.gaps, 1u);
}

TEST(Recorder, AKilledRecordersRunIsContinuedByTheNextOne) {
  const FedRun run = S2();
  const std::string path = TempPath("continue");
  const std::uint64_t last = run.result.outcome.steps;
  {
    // The first monitor records 45 steps (two commits of 20 and 5 pending)
    // and dies: its destructor commits, a SIGKILL would lose the last 5 only.
    Recorder rec(path, Log());
    rec.BeginRun(run.info);
    for (std::uint64_t k = 1; k <= 45; ++k) FeedStep(rec, run, k);
  }
  Observer obs;
  {
    Recorder rec(path, Log());
    rec.AddObserver(obs);
    rec.BeginRun(run.info);  // continues: the agents' writers still hold the recent states
    for (std::uint64_t k = 40; k <= last; ++k) {
      if (k <= 45) {
        // Already recorded: refused as late.
        EXPECT_FALSE(rec.AddState(run.info.run_id, k, run.result.steps[k].states[0], 0.0, {}));
      } else {
        FeedStep(rec, run, k);
      }
    }
    rec.AddEvent(run.info.run_id, Ended(run));
    rec.SetOutcome(run.info.run_id, SummaryOf(run));
    EXPECT_TRUE(rec.Service(run.info.run_id, false));
  }
  const record::RecordReader reader(path);
  ASSERT_EQ(reader.Runs().size(), 1u) << "continued, not begun again";
  const std::int64_t id = reader.Runs()[0].run_id;
  EXPECT_EQ(reader.HashOfStates(id), run.result.outcome.state_hash);
  EXPECT_TRUE(reader.Gaps(id).empty());
  ASSERT_FALSE(obs.steps.empty());
  EXPECT_EQ(obs.steps.front(), 46u) << "the new monitor hands out only what it recorded";
}

TEST(Recorder, AnOutcomeOfARunNeverAssignedIsNotRecorded) {
  const FedRun run = S2();
  const std::string path = TempPath("unassigned");
  {
    Recorder rec(path, Log());
    rec.SetOutcome(run.info.run_id, SummaryOf(run));
    EXPECT_TRUE(rec.Service(run.info.run_id, true));
  }
  EXPECT_TRUE(record::RecordReader(path).Runs().empty());
}

}  // namespace
}  // namespace uavsim::monitor
