#include "record/run_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/hex.hpp"
#include "record/json_text.hpp"

namespace uavsim::record {

namespace fs = std::filesystem;

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Quoted(const std::string& s) { return JsonQuoted(s); }

// Every event of the run as it happened: the record's, then `run_ended`
// (kept in the runs row, not as an event).
std::vector<core::Event> AllEvents(const RecordReader& reader, std::int64_t run_id) {
  std::vector<core::Event> events = reader.Events(run_id);
  const RunRow run = reader.Run(run_id);
  if (run.outcome) {
    core::Event ended;
    ended.type = core::EventType::kRunEnded;
    ended.step = run.outcome->steps;
    ended.time_s = run.outcome->duration_s;
    events.push_back(ended);
  }
  return events;
}

void WriteFile(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw RecordError(tmp.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw RecordError(path.string() + ": cannot write (" + ec.message() + ")");
}

}  // namespace

std::string RunFilesName(const RunRow& run) {
  return "run-" + (run.source_run_id.empty() ? core::Hex16(static_cast<std::uint64_t>(run.run_id)) : run.source_run_id);
}

std::string SeparationsCsv(const RecordReader& reader, std::int64_t run_id) {
  std::string text = "step,time_s,agent_a,agent_b,distance_m,clearance_m\n";
  for (const SeparationRow& s : reader.Separations(run_id)) {
    text += std::to_string(s.step) + "," + Num(s.time_s) + "," + std::to_string(s.agent_a) + "," +
            std::to_string(s.agent_b) + "," + Num(s.distance_m) + "," + Num(s.clearance_m) + "\n";
  }
  return text;
}

std::string EventsCsv(const RecordReader& reader, std::int64_t run_id) {
  std::string text = "type,step,time_s,agent_a,agent_b,index,distance_m\n";
  for (const core::Event& e : AllEvents(reader, run_id)) {
    text += std::string(core::ToString(e.type)) + "," + std::to_string(e.step) + "," + Num(e.time_s) + "," +
            std::to_string(e.agent_a) + "," + std::to_string(e.agent_b) + "," + std::to_string(e.index) + "," +
            Num(e.distance_m) + "\n";
  }
  return text;
}

std::string SummaryJson(const RecordReader& reader, std::int64_t run_id) {
  const RunRow run = reader.Run(run_id);
  const std::optional<MonitorNotes> notes = reader.Notes(run_id);
  const RunOutcome o = run.outcome.value_or(RunOutcome{});
  std::ostringstream j;
  j << "{\n  \"run_id\": \"" << RunFilesName(run).substr(4) << "\",\n  \"scenario\": " << Quoted(run.scenario)
    << ",\n  \"seed\": " << run.seed << ",\n  \"steps\": " << o.steps << ",\n  \"duration_s\": " << Num(o.duration_s)
    << ",\n  \"wall_time_s\": " << Num(notes ? notes->wall_time_s : 0.0) << ",\n  \"collisions\": " << o.collisions
    << ",\n  \"waypoints_reached\": " << o.waypoints_reached << ",\n  \"waypoints_total\": " << run.waypoints_total
    << ",\n  \"end_reason\": \"" << (run.outcome ? o.end_reason : run.status)
    << "\",\n  \"agents_lost\": " << (notes ? notes->agents_lost : 0u) << ",\n  \"state_hash\": \"" << o.state_hash
    << "\",\n  \"rejected_samples\": " << Quoted(notes ? notes->rejected_samples : "none")
    << ",\n  \"separation_gaps\": [";
  const std::vector<GapRow> gaps = reader.Gaps(run_id);
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    j << (i ? ", " : "") << "[" << gaps[i].from_step << ", " << gaps[i].to_step << "]";
  }
  j << "],\n  \"pairs\": [";
  const std::vector<core::PairSeparation> pairs = reader.Pairs(run_id);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    j << (i ? "," : "") << "\n    {\"agent_a\": " << p.agent_a << ", \"agent_b\": " << p.agent_b
      << ", \"min_distance_m\": " << Num(p.min_distance_m) << ", \"min_clearance_m\": " << Num(p.min_clearance_m)
      << ", \"time_s\": " << Num(p.time_s) << ", \"collisions\": " << p.collisions << "}";
  }
  j << "\n  ],\n  \"agents\": [";
  const std::vector<AgentRow> agents = reader.Agents(run_id);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const auto& a = agents[i];
    j << (i ? "," : "") << "\n    {\"id\": " << a.agent << ", \"name\": " << Quoted(a.name)
      << ", \"waypoints_reached\": " << a.waypoints_reached << ", \"waypoints_total\": " << a.waypoints_total
      << ", \"waypoint_times_s\": [";
    for (std::size_t w = 0; w < a.waypoint_times_s.size(); ++w) j << (w ? ", " : "") << Num(a.waypoint_times_s[w]);
    j << "], \"collisions\": " << a.collisions << ", \"final_status\": \"" << a.final_status << "\"}";
  }
  j << "\n  ],\n  \"events\": [";
  const std::vector<core::Event> events = AllEvents(reader, run_id);
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    j << (i ? "," : "") << "\n    {\"type\": \"" << core::ToString(e.type) << "\", \"step\": " << e.step
      << ", \"time_s\": " << Num(e.time_s) << ", \"agent_a\": " << e.agent_a << ", \"agent_b\": " << e.agent_b
      << ", \"index\": " << e.index << ", \"distance_m\": " << Num(e.distance_m) << "}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

void WriteRunFiles(const RecordReader& reader, std::int64_t run_id, const std::string& dir) {
  const RunRow run = reader.Run(run_id);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RecordError(dir + ": cannot create (" + ec.message() + ")");
  const fs::path d(dir);
  WriteFile(d / "scenario.yaml", run.config_yaml);
  WriteFile(d / "separations.csv", SeparationsCsv(reader, run_id));
  WriteFile(d / "events.csv", EventsCsv(reader, run_id));
  WriteFile(d / "summary.json", SummaryJson(reader, run_id));
}

}  // namespace uavsim::record
