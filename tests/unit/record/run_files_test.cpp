// record/run_files: the per-run files of `uavsim run --out` and
// `uavsim export --run-files`, exported from the record.
#include "record/run_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/hex.hpp"
#include "record/record_writer.hpp"
#include "tests/unit/record/record_test_util.hpp"

namespace uavsim::record {
namespace {

using testing::SyntheticStep;
using testing::TempRecordPath;
using testing::TwoAgents;

std::size_t Lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// A distributed-looking run of TwoAgents: 4 steps, a way-point event, notes.
std::int64_t Write(const std::string& path, bool notes) {
  RecordWriter w(path);
  const core::Scenario s = TwoAgents();
  RunInfo info;
  info.config_yaml = "name: two_agents\n";
  info.seed = 5;
  info.source = "distributed";
  info.source_run_id = "00000000000000ab";
  const std::int64_t id = w.BeginRun(s, info);
  for (std::uint64_t k = 0; k <= 4; ++k) w.AddStep(id, SyntheticStep(k));
  core::Event wp;
  wp.type = core::EventType::kWaypoint;
  wp.step = 3;
  wp.time_s = 1.75;
  wp.agent_a = 1;
  wp.distance_m = 0.5;
  w.AddEvents(id, {wp});
  if (notes) w.SetMonitorNotes(id, MonitorNotes{0.1 + 0.2, 0, "stale-step 2"});
  core::Outcome o;
  o.scenario = "two_agents";
  o.seed = 5;
  o.steps = 4;
  o.duration_s = 2.0;
  o.state_hash = 0xabcdefULL;
  o.end_reason = core::EndReason::kTimeLimit;
  w.EndRun(id, o);
  return id;
}

TEST(RunFiles, SeparationsAndEventsAsTheMonitorWroteThem) {
  const std::string path = TempRecordPath("run_files_csv");
  const std::int64_t id = Write(path, true);
  const RecordReader r(path);
  const std::string sep = SeparationsCsv(r, id);
  EXPECT_EQ(sep.rfind("step,time_s,agent_a,agent_b,distance_m,clearance_m\n", 0), 0u) << sep;
  EXPECT_EQ(Lines(sep), 1 + r.Separations(id).size());
  ASSERT_FALSE(r.Separations(id).empty());
  const SeparationRow first = r.Separations(id).front();
  char want[160];
  std::snprintf(want, sizeof want, "%llu,%.17g,%u,%u,%.17g,%.17g\n", static_cast<unsigned long long>(first.step),
                first.time_s, first.agent_a, first.agent_b, first.distance_m, first.clearance_m);
  EXPECT_NE(sep.find(want), std::string::npos) << sep;
  const std::string ev = EventsCsv(r, id);
  EXPECT_EQ(ev,
            "type,step,time_s,agent_a,agent_b,index,distance_m\n"
            "waypoint,3,1.75,1,0,0,0.5\n"
            "run_ended,4,2,0,0,0,0\n");
}

TEST(RunFiles, SummaryHasTheOutcomeTheNotesAndEveryEvent) {
  const std::string path = TempRecordPath("run_files_json");
  const std::int64_t id = Write(path, true);
  const RecordReader r(path);
  const std::string j = SummaryJson(r, id);
  EXPECT_EQ(j.rfind("{\n  \"run_id\": \"00000000000000ab\",\n  \"scenario\": \"two_agents\",\n  \"seed\": 5,\n", 0), 0u)
      << j;
  EXPECT_NE(j.find("\"wall_time_s\": 0.30000000000000004,"), std::string::npos) << j;
  EXPECT_NE(j.find("\"end_reason\": \"time_limit\","), std::string::npos) << j;
  EXPECT_NE(j.find("\"state_hash\": \"" + core::Hex16(0xabcdefULL) + "\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"rejected_samples\": \"stale-step 2\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"separation_gaps\": [],"), std::string::npos) << j;
  EXPECT_NE(j.find("{\"type\": \"run_ended\", \"step\": 4, \"time_s\": 2,"), std::string::npos) << j;
  EXPECT_EQ(j.substr(j.size() - 7), "\n  ]\n}\n");
}

TEST(RunFiles, WritesTheFourFilesOfARunNamedByTheWorldsRunId) {
  const std::string path = TempRecordPath("run_files_dir");
  const std::int64_t id = Write(path, false);
  const RecordReader r(path);
  EXPECT_EQ(RunFilesName(r.Run(id)), "run-00000000000000ab");
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("uavsim_run_files_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  WriteRunFiles(r, id, dir);
  for (const char* f : {"scenario.yaml", "separations.csv", "events.csv", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / f)) << f;
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir) / (std::string(f) + ".tmp"))) << f;
  }
  std::ifstream yaml(std::filesystem::path(dir) / "scenario.yaml");
  std::stringstream text;
  text << yaml.rdbuf();
  EXPECT_EQ(text.str(), "name: two_agents\n");
  // Without notes (an in-process run): zero wall time, "none".
  EXPECT_NE(SummaryJson(r, id).find("\"rejected_samples\": \"none\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace uavsim::record
