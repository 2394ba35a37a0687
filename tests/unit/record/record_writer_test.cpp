// RecordWriter and RecordReader: a run round-trips exactly (states hash to
// the run's state hash), steps are committed in batches, holes become gaps,
// records are appended to, and files that are not records are refused with
// their path.
#include "record/record_writer.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <sstream>

#include "core/hex.hpp"
#include "core/run_tracker.hpp"
#include "loader/scenario_loader.hpp"
#include "record/record_reader.hpp"
#include "tests/unit/record/record_test_util.hpp"

namespace uavsim::record {
namespace {

using testing::SyntheticStep;
using testing::TempRecordPath;
using testing::TwoAgents;

std::string Csv(const RecordReader& r, const std::string& table) {
  std::ostringstream os;
  r.WriteCsv(table, os);
  return os.str();
}

std::size_t Lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(RecordWriter, InProcessRunRoundTripsExactly) {
  const core::Scenario s =
      loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/s2_head_on.yaml");
  const std::string path = TempRecordPath("roundtrip");
  core::RunResult result;
  std::int64_t id = 0;
  {
    RecordWriter w(path);
    RunInfo info;
    info.config_yaml = loader::ScenarioToYaml(s);
    info.seed = 3;
    info.software_version = "test";
    info.git_revision = "abc";
    id = w.BeginRun(s, info);
    core::RunOptions o;
    o.keep_decisions = true;
    double clock = 0.0;
    o.now_us = [&clock] { return clock += 7.0; };
    std::optional<core::RunTracker> tracker;
    std::vector<core::AgentState> prev;
    result = core::RunInProcess(s, 3, o, [&](const core::StepRecord& rec) {
      std::vector<core::Event> events;
      if (!tracker) {
        tracker.emplace(s, 3, rec.states);
      } else {
        events = tracker->Advance(rec.step - 1, prev, rec.states);
      }
      w.AddStep(id, rec);
      w.AddEvents(id, events);
      prev = rec.states;
    });
    w.EndRun(id, result.outcome);
  }
  const RecordReader r(path);
  const RunRow run = r.Run(id);
  EXPECT_EQ(run.status, "complete");
  EXPECT_EQ(run.scenario, "s2_head_on");
  EXPECT_EQ(run.seed, 3u);
  EXPECT_EQ(loader::ScenarioToYaml(loader::LoadScenarioText(run.config_yaml, "record")), run.config_yaml);
  ASSERT_TRUE(run.outcome);
  EXPECT_EQ(run.outcome->steps, result.outcome.steps);
  EXPECT_EQ(run.outcome->end_reason, "all_arrived");
  EXPECT_EQ(run.outcome->state_hash, core::Hex16(result.outcome.state_hash));
  EXPECT_EQ(r.HashOfStates(id), result.outcome.state_hash);  // every double stored bit for bit
  EXPECT_EQ(r.Steps(id).size(), result.outcome.steps + 1);
  ASSERT_EQ(r.Events(id).size(), result.events.size());
  for (std::size_t i = 0; i < result.events.size(); ++i) {
    EXPECT_EQ(r.Events(id)[i].type, result.events[i].type);
    EXPECT_EQ(r.Events(id)[i].time_s, result.events[i].time_s);
  }
  ASSERT_EQ(r.Pairs(id).size(), 1u);
  EXPECT_EQ(r.Pairs(id)[0].min_clearance_m, result.outcome.pairs[0].min_clearance_m);
  const std::vector<AgentRow> agents = r.Agents(id);
  ASSERT_EQ(agents.size(), 2u);
  EXPECT_EQ(agents[1].name, "A2");
  EXPECT_EQ(agents[1].waypoint_times_s, result.outcome.agents[1].waypoint_times_s);
  EXPECT_EQ(agents[1].final_status, "arrived");
  const std::optional<ComputeMax> m = r.MaxComputeUs(id);
  ASSERT_TRUE(m);
  EXPECT_DOUBLE_EQ(m->compute_us, 7.0);  // the injected clock ticks 7 us per call
  // One separation per step while both fly; commands only for agents that stepped.
  EXPECT_GT(Lines(Csv(r, "separations")), 100u);
  const std::vector<core::StepRecord> steps = r.Steps(id);
  std::size_t agent_steps = 0;
  for (std::size_t k = 1; k < steps.size(); ++k) {
    for (const core::AgentState& a : steps[k - 1].states) agent_steps += a.IsActive();
  }
  EXPECT_EQ(Lines(Csv(r, "commands")) - 1, agent_steps);
  EXPECT_EQ(m->samples, agent_steps);
  EXPECT_GT(Lines(Csv(r, "decisions")), 100u);
  EXPECT_TRUE(r.Gaps(id).empty());
}

TEST(RecordWriter, CommitsInBatchesAndReadersSeeOnlyCommittedSteps) {
  const std::string path = TempRecordPath("batches");
  WriterOptions o;
  o.commit_every_steps = 5;
  RecordWriter w(path, o);
  const std::int64_t id = w.BeginRun(TwoAgents(), RunInfo{});
  EXPECT_FALSE(w.LastCommittedStep(id));
  for (std::uint64_t k = 0; k < 7; ++k) w.AddStep(id, SyntheticStep(k));
  EXPECT_EQ(w.LastCommittedStep(id), 4u);
  {
    const RecordReader r(path);  // another connection, while the writer holds steps 5, 6
    EXPECT_EQ(r.Steps(id).size(), 5u);
    EXPECT_EQ(r.Run(id).status, "running");
    EXPECT_FALSE(r.Run(id).outcome);
  }
  w.Commit();
  EXPECT_EQ(w.LastCommittedStep(id), 6u);
  EXPECT_EQ(RecordReader(path).Steps(id).size(), 7u);
}

TEST(RecordWriter, StoresComputeTimesAndDecisionsOnlyForAgentsThatStepped) {
  const std::string path = TempRecordPath("stepped");
  {
    RecordWriter w(path);
    const std::int64_t id = w.BeginRun(TwoAgents(), RunInfo{});
    for (std::uint64_t k = 0; k <= 42; ++k) w.AddStep(id, SyntheticStep(k));
  }
  const RecordReader r(path);
  const std::vector<core::StepRecord> steps = r.Steps(1);
  ASSERT_EQ(steps.size(), 43u);
  EXPECT_EQ(steps[0].compute_us[0], 0.0);    // step 0 was not computed
  EXPECT_EQ(steps[40].compute_us[1], 51.0);  // A2 stepped 39 -> 40 (and arrived)
  EXPECT_EQ(steps[41].compute_us[1], 0.0);   // arrived: did not step
  EXPECT_EQ(steps[41].states[1].status, core::AgentStatus::kArrived);
  EXPECT_EQ(Lines(Csv(r, "commands")) - 1, 42u + 40u);
  EXPECT_EQ(Lines(Csv(r, "separations")) - 1, 40u);  // only while both are active
  const std::optional<ComputeMax> m = r.MaxComputeUs(1);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->compute_us, 52.0);
  EXPECT_EQ(m->step, 42u);
  EXPECT_EQ(m->agent, 0u);
  EXPECT_EQ(m->samples, 42u + 40u);
}

TEST(RecordWriter, AHoleInTheStepsIsAGapAndStepsMustIncrease) {
  const std::string path = TempRecordPath("gaps");
  RecordWriter w(path);
  const std::int64_t id = w.BeginRun(TwoAgents(), RunInfo{});
  w.AddStep(id, SyntheticStep(0));
  w.AddStep(id, SyntheticStep(1));
  w.AddStep(id, SyntheticStep(4));
  w.MarkGap(id, 9, 9, "agent A2 late");
  EXPECT_THROW(w.AddStep(id, SyntheticStep(4)), std::invalid_argument);
  EXPECT_THROW(w.AddStep(id, SyntheticStep(2)), std::invalid_argument);
  EXPECT_THROW(w.MarkGap(id, 5, 4, "x"), std::invalid_argument);
  core::StepRecord short_step = SyntheticStep(5);
  short_step.states.pop_back();
  EXPECT_THROW(w.AddStep(id, short_step), std::invalid_argument);
  EXPECT_THROW(w.AddStep(id + 1, SyntheticStep(5)), std::invalid_argument);
  w.Commit();
  const std::vector<GapRow> gaps = RecordReader(path).Gaps(id);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].from_step, 2u);
  EXPECT_EQ(gaps[0].to_step, 3u);
  EXPECT_EQ(gaps[0].reason, "steps not received");
  EXPECT_EQ(gaps[1].reason, "agent A2 late");
}

TEST(RecordWriter, AppendsRunsAndUsesTheInjectedClock) {
  const std::string path = TempRecordPath("append");
  WriterOptions o;
  int tick = 0;
  o.now_iso8601 = [&tick] { return "2024-01-01T00:00:0" + std::to_string(tick++) + "Z"; };
  for (int i = 0; i < 2; ++i) {
    RecordWriter w(path, o);
    const std::int64_t id = w.BeginRun(TwoAgents(), RunInfo{});
    w.AddStep(id, SyntheticStep(0));
    if (i == 0) {
      core::Outcome out;
      out.end_reason = core::EndReason::kTimeLimit;
      out.state_hash = 0xabc;
      w.EndRun(id, out);
    } else {
      w.AbortRun(id, "2024-02-02T00:00:00Z");
    }
  }
  const std::vector<RunRow> runs = RecordReader(path).Runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].run_id, 1);
  EXPECT_EQ(runs[0].started_at, "2024-01-01T00:00:00Z");
  EXPECT_EQ(runs[0].ended_at, "2024-01-01T00:00:01Z");
  EXPECT_EQ(runs[0].status, "complete");
  EXPECT_EQ(runs[0].outcome->state_hash, "0000000000000abc");
  EXPECT_EQ(runs[1].run_id, 2);
  EXPECT_EQ(runs[1].status, "aborted");
  EXPECT_EQ(runs[1].ended_at, "2024-02-02T00:00:00Z");
  EXPECT_FALSE(runs[1].outcome);
}

TEST(RecordWriter, DefaultClockIsIso8601Utc) {
  const std::string t = UtcNowIso8601();
  ASSERT_EQ(t.size(), 24u) << t;
  EXPECT_EQ(t[4], '-');
  EXPECT_EQ(t[10], 'T');
  EXPECT_EQ(t.back(), 'Z');
}

void ExpectRefused(const std::string& path, const std::string& why) {
  for (int writer = 0; writer < 2; ++writer) {
    try {
      if (writer) {
        RecordWriter w(path);
      } else {
        RecordReader r(path);
      }
      ADD_FAILURE() << path << " was accepted";
    } catch (const RecordError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

TEST(RecordReader, RefusesFilesThatAreNotRecordsNamingThePath) {
  const std::string text = TempRecordPath("text");
  std::ofstream(text) << "name: not a database\n";
  ExpectRefused(text, "not a uavsim run record (not an SQLite database)");

  const std::string foreign = TempRecordPath("foreign");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(foreign.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE t (x)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  ExpectRefused(foreign, "not a uavsim run record (no meta table)");

  const std::string newer = TempRecordPath("newer");
  { RecordWriter w(newer); }
  ASSERT_EQ(sqlite3_open(newer.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE meta SET value = '99' WHERE key = 'schema_version'", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  ExpectRefused(newer, "schema version 99 is newer");

  try {
    RecordReader r(TempRecordPath("missing"));
    ADD_FAILURE();
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("no such run record"), std::string::npos);
  }
  EXPECT_THROW(RecordReader(newer.substr(0, newer.rfind('/'))), RecordError);  // a directory
}

TEST(RecordReader, UnknownRunAndTableAreInvalidArguments) {
  const std::string path = TempRecordPath("unknown");
  { RecordWriter w(path); }
  const RecordReader r(path);
  EXPECT_TRUE(r.Runs().empty());
  EXPECT_THROW(r.Run(7), std::invalid_argument);
  std::ostringstream os;
  EXPECT_THROW(r.WriteCsv("sqlite_master", os), std::invalid_argument);
}

TEST(RecordReader, CsvHasAHeaderQuotesTextAndKeepsEveryDigit) {
  const std::string path = TempRecordPath("csv");
  {
    RecordWriter w(path);
    RunInfo info;
    info.config_yaml = "name: \"x, y\"\nseed: 1\n";
    const std::int64_t id = w.BeginRun(TwoAgents(), info);
    w.AddStep(id, SyntheticStep(0));
  }
  const RecordReader r(path);
  const std::string runs = Csv(r, "runs");
  EXPECT_EQ(runs.rfind("run_id,scenario,config_yaml,seed,perturbed,source,source_run_id,", 0), 0u) << runs;
  EXPECT_NE(runs.find(",\"name: \"\"x, y\"\"\nseed: 1\n\","), std::string::npos) << runs;
  EXPECT_NE(runs.find(",running,,"), std::string::npos) << runs;  // NULL end_reason: empty
  const std::string states = Csv(r, "states");
  EXPECT_NE(states.find(",0.3333333333333333,"), std::string::npos) << states;
  for (const std::string& t : RecordReader::Tables()) EXPECT_GE(Lines(Csv(r, t)), 1u) << t;
}

}  // namespace
}  // namespace uavsim::record
