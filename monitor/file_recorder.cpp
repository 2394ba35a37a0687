#include "monitor/file_recorder.hpp"

#include <cinttypes>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace uavsim::monitor {

namespace fs = std::filesystem;

namespace {

std::string Hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

// Shortest text that reads back as the same double.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void WriteOrThrow(std::FILE* f, const std::string& text, const std::string& what) {
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0) {
    throw std::runtime_error("cannot write " + what);
  }
}

}  // namespace

FileRecorder::FileRecorder(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create " + dir_ + ": " + ec.message());
}

FileRecorder::~FileRecorder() {
  for (auto& kv : runs_) {
    if (kv.second.separations) std::fclose(kv.second.separations);
    if (kv.second.events) std::fclose(kv.second.events);
  }
}

std::string FileRecorder::Location(std::uint64_t run_id) const { return dir_ + "/run-" + Hex(run_id); }

FileRecorder::Files& FileRecorder::Open(std::uint64_t run_id) {
  auto it = runs_.find(run_id);
  if (it != runs_.end()) return it->second;
  const std::string d = Location(run_id);
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw std::runtime_error("cannot create " + d + ": " + ec.message());
  // Appended to, never truncated: a monitor restarted mid-run (or one that
  // gets an old run's events again) keeps what its predecessor wrote.
  const auto open = [&](const std::string& name, const char* header) {
    const std::string path = d + "/" + name;
    const bool fresh = !fs::exists(path) || fs::file_size(path) == 0;
    std::FILE* f = std::fopen(path.c_str(), "a");
    if (!f) throw std::runtime_error("cannot open " + path);
    if (fresh) WriteOrThrow(f, header, path);
    return f;
  };
  Files f;
  f.separations = open("separations.csv", "step,time_s,agent_a,agent_b,distance_m,clearance_m\n");
  f.events = open("events.csv", "type,step,time_s,agent_a,agent_b,index,distance_m\n");
  return runs_.emplace(run_id, f).first->second;
}

std::optional<std::uint64_t> FileRecorder::LastRecordedStep(std::uint64_t run_id) const {
  std::FILE* f = std::fopen((Location(run_id) + "/separations.csv").c_str(), "r");
  if (!f) return std::nullopt;
  std::optional<std::uint64_t> last;
  char line[512];
  while (std::fgets(line, sizeof line, f)) {
    unsigned long long step = 0;
    if (std::sscanf(line, "%llu,", &step) == 1) last = step;
  }
  std::fclose(f);
  return last;
}

void FileRecorder::BeginRun(const RunInfo& info) {
  Open(info.run_id);
  const std::string path = Location(info.run_id) + "/scenario.yaml";
  if (fs::exists(path)) return;  // a restarted monitor: written by its predecessor
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot open " + path);
  WriteOrThrow(f, info.scenario_yaml, path);
  std::fclose(f);
}

void FileRecorder::RecordSeparations(std::uint64_t run_id, std::uint64_t step, double time_s,
                                     const std::vector<core::PairSeparation>& pairs) {
  if (pairs.empty()) return;
  std::string text;
  for (const auto& p : pairs) {
    text += std::to_string(step) + "," + Num(time_s) + "," + std::to_string(p.agent_a) + "," +
            std::to_string(p.agent_b) + "," + Num(p.min_distance_m) + "," + Num(p.min_clearance_m) + "\n";
  }
  WriteOrThrow(Open(run_id).separations, text, Location(run_id) + "/separations.csv");
}

void FileRecorder::RecordEvent(std::uint64_t run_id, const core::Event& e) {
  const std::string text = std::string(core::ToString(e.type)) + "," + std::to_string(e.step) + "," +
                           Num(e.time_s) + "," + std::to_string(e.agent_a) + "," + std::to_string(e.agent_b) +
                           "," + std::to_string(e.index) + "," + Num(e.distance_m) + "\n";
  WriteOrThrow(Open(run_id).events, text, Location(run_id) + "/events.csv");
}

void FileRecorder::RecordSummary(std::uint64_t run_id, const RunSummary& summary) {
  const std::string d = Location(run_id);
  Open(run_id);
  const std::string tmp = d + "/summary.json.tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("cannot open " + tmp);
  WriteOrThrow(f, SummaryJson(run_id, summary), tmp);
  ::fsync(fileno(f));
  std::fclose(f);
  std::error_code ec;
  fs::rename(tmp, d + "/summary.json", ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + ": " + ec.message());
}

std::string SummaryJson(std::uint64_t run_id, const RunSummary& s) {
  const core::Outcome& o = s.outcome;
  std::ostringstream j;
  j << "{\n  \"run_id\": \"" << Hex(run_id) << "\",\n  \"scenario\": " << Quoted(o.scenario)
    << ",\n  \"seed\": " << o.seed << ",\n  \"steps\": " << o.steps << ",\n  \"duration_s\": " << Num(o.duration_s)
    << ",\n  \"wall_time_s\": " << Num(s.wall_time_s) << ",\n  \"collisions\": " << o.collisions
    << ",\n  \"waypoints_reached\": " << o.waypoints_reached << ",\n  \"waypoints_total\": " << o.waypoints_total
    << ",\n  \"end_reason\": \"" << core::ToString(o.end_reason) << "\",\n  \"agents_lost\": " << s.agents_lost
    << ",\n  \"state_hash\": \"" << Hex(o.state_hash) << "\",\n  \"rejected_samples\": " << Quoted(s.rejected_samples)
    << ",\n  \"separation_gaps\": [";
  for (std::size_t i = 0; i < s.separation_gaps.size(); ++i) {
    j << (i ? ", " : "") << "[" << s.separation_gaps[i].first << ", " << s.separation_gaps[i].second << "]";
  }
  j << "],\n  \"pairs\": [";
  for (std::size_t i = 0; i < o.pairs.size(); ++i) {
    const auto& p = o.pairs[i];
    j << (i ? "," : "") << "\n    {\"agent_a\": " << p.agent_a << ", \"agent_b\": " << p.agent_b
      << ", \"min_distance_m\": " << Num(p.min_distance_m) << ", \"min_clearance_m\": " << Num(p.min_clearance_m)
      << ", \"time_s\": " << Num(p.time_s) << ", \"collisions\": " << p.collisions << "}";
  }
  j << "\n  ],\n  \"agents\": [";
  for (std::size_t i = 0; i < o.agents.size(); ++i) {
    const auto& a = o.agents[i];
    j << (i ? "," : "") << "\n    {\"id\": " << a.id << ", \"name\": " << Quoted(a.name)
      << ", \"waypoints_reached\": " << a.waypoints_reached << ", \"waypoints_total\": " << a.waypoints_total
      << ", \"waypoint_times_s\": [";
    for (std::size_t w = 0; w < a.waypoint_times_s.size(); ++w) j << (w ? ", " : "") << Num(a.waypoint_times_s[w]);
    j << "], \"collisions\": " << a.collisions << ", \"final_status\": \"" << core::ToString(a.final_status)
      << "\"}";
  }
  j << "\n  ],\n  \"events\": [";
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const auto& e = s.events[i];
    j << (i ? "," : "") << "\n    {\"type\": \"" << core::ToString(e.type) << "\", \"step\": " << e.step
      << ", \"time_s\": " << Num(e.time_s) << ", \"agent_a\": " << e.agent_a << ", \"agent_b\": " << e.agent_b
      << ", \"index\": " << e.index << ", \"distance_m\": " << Num(e.distance_m) << "}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

}  // namespace uavsim::monitor
