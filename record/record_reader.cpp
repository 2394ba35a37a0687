#include "record/record_reader.hpp"

#include <charconv>
#include <filesystem>
#include <stdexcept>

#include "record/reader_impl.hpp"
#include "record/schema.hpp"
#include "record/sqlite_db.hpp"

namespace uavsim::record {
namespace {

std::uint32_t U32(std::int64_t v) { return static_cast<std::uint32_t>(v); }
std::uint64_t U64(std::int64_t v) { return static_cast<std::uint64_t>(v); }

// "[1,2.5]" as written by the writer.
std::vector<double> ParseNumbers(const std::string& json) {
  std::vector<double> out;
  const char* p = json.data();
  const char* end = p + json.size();
  while (p < end) {
    if (*p == '[' || *p == ']' || *p == ',' || *p == ' ') {
      ++p;
      continue;
    }
    double v = 0.0;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc()) break;
    out.push_back(v);
    p = r.ptr;
  }
  return out;
}

core::EventType ParseEventType(const std::string& s) {
  for (auto t : {core::EventType::kCollision, core::EventType::kWaypoint, core::EventType::kArrived,
                 core::EventType::kLost, core::EventType::kRunEnded}) {
    if (s == core::ToString(t)) return t;
  }
  throw std::invalid_argument("run record: unknown event type '" + s + "'");
}

core::AgentStatus ParseStatus(const std::string& s) {
  for (auto t : {core::AgentStatus::kActive, core::AgentStatus::kArrived, core::AgentStatus::kLost}) {
    if (s == core::ToString(t)) return t;
  }
  throw std::invalid_argument("run record: unknown agent status '" + s + "'");
}

constexpr const char* kRunColumns =
    "SELECT run_id, scenario, config_yaml, seed, perturbed, source, source_run_id, software_version, git_revision, "
    "dt_s, agent_count, "
    "started_at, ended_at, status, waypoints_total, end_reason, steps, duration_s, collisions, waypoints_reached, "
    "state_hash FROM runs";

RunRow ReadRun(const Statement& s) {
  RunRow r;
  int c = 0;
  r.run_id = s.Int(c++);
  r.scenario = s.Text(c++);
  r.config_yaml = s.Text(c++);
  r.seed = U64(s.Int(c++));
  r.perturbed = s.Int(c++) != 0;
  r.source = s.Text(c++);
  r.source_run_id = s.Text(c++);
  r.software_version = s.Text(c++);
  r.git_revision = s.Text(c++);
  r.dt_s = s.Real(c++);
  r.agent_count = U32(s.Int(c++));
  r.started_at = s.Text(c++);
  r.ended_at = s.Text(c++);
  r.status = s.Text(c++);
  r.waypoints_total = U32(s.Int(c++));
  if (!s.IsNull(c + 1)) {  // steps: written by EndRun
    RunOutcome o;
    o.end_reason = s.Text(c++);
    o.steps = U64(s.Int(c++));
    o.duration_s = s.Real(c++);
    o.collisions = U32(s.Int(c++));
    o.waypoints_reached = U32(s.Int(c++));
    o.state_hash = s.Text(c++);
    r.outcome = o;
  }
  return r;
}

}  // namespace

RecordReader::RecordReader(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw RecordError(path + ": no such run record");
  if (std::filesystem::is_directory(path, ec)) throw RecordError(path + ": is a directory, not a run record");
  impl_ = std::make_unique<Impl>(path);
  CheckIsRecord(impl_->db);
}

RecordReader::~RecordReader() = default;

std::vector<RunRow> RecordReader::Runs() const {
  Statement s(impl_->db, std::string(kRunColumns) + " ORDER BY run_id");
  std::vector<RunRow> out;
  while (s.Step()) out.push_back(ReadRun(s));
  return out;
}

RunRow RecordReader::Run(std::int64_t run_id) const {
  Statement s(impl_->db, std::string(kRunColumns) + " WHERE run_id = ?");
  s.Bind(1, run_id);
  if (!s.Step()) throw std::invalid_argument(path_ + ": no run " + std::to_string(run_id) + " in the record");
  return ReadRun(s);
}

std::vector<AgentRow> RecordReader::Agents(std::int64_t run_id) const {
  Statement s(impl_->db,
              "SELECT agent, name, radius_m, waypoints_reached, waypoints_total, waypoint_times_s, collisions, "
              "final_status FROM agents WHERE run_id = ? ORDER BY agent");
  s.Bind(1, run_id);
  std::vector<AgentRow> out;
  while (s.Step()) {
    AgentRow a;
    a.agent = U32(s.Int(0));
    a.name = s.Text(1);
    a.radius_m = s.Real(2);
    a.waypoints_reached = U32(s.Int(3));
    a.waypoints_total = U32(s.Int(4));
    a.waypoint_times_s = ParseNumbers(s.Text(5));
    a.collisions = U32(s.Int(6));
    a.final_status = s.Text(7);
    out.push_back(a);
  }
  return out;
}

std::vector<core::PairSeparation> RecordReader::Pairs(std::int64_t run_id) const {
  Statement s(impl_->db,
              "SELECT agent_a, agent_b, min_distance_m, min_clearance_m, time_s, collisions FROM pairs "
              "WHERE run_id = ? ORDER BY agent_a, agent_b");
  s.Bind(1, run_id);
  std::vector<core::PairSeparation> out;
  while (s.Step()) {
    core::PairSeparation p;
    p.agent_a = U32(s.Int(0));
    p.agent_b = U32(s.Int(1));
    p.min_distance_m = s.Real(2);
    p.min_clearance_m = s.Real(3);
    p.time_s = s.Real(4);
    p.collisions = U32(s.Int(5));
    out.push_back(p);
  }
  return out;
}

std::vector<core::Event> RecordReader::Events(std::int64_t run_id) const {
  Statement s(impl_->db,
              "SELECT step, time_s, type, agent_a, agent_b, waypoint_index, distance_m FROM events "
              "WHERE run_id = ? ORDER BY step, rowid");
  s.Bind(1, run_id);
  std::vector<core::Event> out;
  while (s.Step()) {
    core::Event e;
    e.step = U64(s.Int(0));
    e.time_s = s.Real(1);
    e.type = ParseEventType(s.Text(2));
    e.agent_a = U32(s.Int(3));  // NULL reads as 0
    e.agent_b = U32(s.Int(4));
    e.index = U32(s.Int(5));
    e.distance_m = s.Real(6);
    out.push_back(e);
  }
  return out;
}

std::vector<SeparationRow> RecordReader::Separations(std::int64_t run_id) const {
  Statement s(impl_->db,
              "SELECT step, time_s, agent_a, agent_b, distance_m, clearance_m FROM separations WHERE run_id = ? "
              "ORDER BY step, agent_a, agent_b");
  s.Bind(1, run_id);
  std::vector<SeparationRow> out;
  while (s.Step()) {
    out.push_back({U64(s.Int(0)), s.Real(1), U32(s.Int(2)), U32(s.Int(3)), s.Real(4), s.Real(5)});
  }
  return out;
}

std::optional<MonitorNotes> RecordReader::Notes(std::int64_t run_id) const {
  if (!impl_->db.TableExists("monitor_notes")) return std::nullopt;  // a record older than the table
  Statement s(impl_->db, "SELECT wall_time_s, agents_lost, rejected_samples FROM monitor_notes WHERE run_id = ?");
  s.Bind(1, run_id);
  if (!s.Step()) return std::nullopt;
  return MonitorNotes{s.Real(0), U32(s.Int(1)), s.Text(2)};
}

std::optional<std::int64_t> RecordReader::FindBySourceRunId(const std::string& source_run_id) const {
  Statement s(impl_->db, "SELECT run_id FROM runs WHERE source_run_id = ? ORDER BY run_id DESC");
  s.Bind(1, source_run_id);
  if (!s.Step()) return std::nullopt;
  return s.Int(0);
}

std::vector<GapRow> RecordReader::Gaps(std::int64_t run_id) const {
  Statement s(impl_->db, "SELECT from_step, to_step, reason FROM gaps WHERE run_id = ? ORDER BY from_step");
  s.Bind(1, run_id);
  std::vector<GapRow> out;
  while (s.Step()) out.push_back({U64(s.Int(0)), U64(s.Int(1)), s.Text(2)});
  return out;
}

std::vector<core::StepRecord> RecordReader::Steps(std::int64_t run_id) const {
  Statement s(impl_->db,
              "SELECT step, agent, pos_x_m, pos_y_m, pos_z_m, vel_x_mps, vel_y_mps, vel_z_mps, roll_rad, pitch_rad, "
              "yaw_rad, roll_rate_radps, pitch_rate_radps, yaw_rate_radps, status, waypoint_index, compute_us "
              "FROM states WHERE run_id = ? ORDER BY step, agent");
  s.Bind(1, run_id);
  std::vector<core::StepRecord> out;
  while (s.Step()) {
    const std::uint64_t step = U64(s.Int(0));
    if (out.empty() || out.back().step != step) {
      out.emplace_back();
      out.back().step = step;
    }
    core::AgentState a;
    a.id = U32(s.Int(1));
    a.position_enu_m = {s.Real(2), s.Real(3), s.Real(4)};
    a.velocity_enu_mps = {s.Real(5), s.Real(6), s.Real(7)};
    a.attitude_rad = {s.Real(8), s.Real(9), s.Real(10)};
    a.rates_radps = {s.Real(11), s.Real(12), s.Real(13)};
    a.status = ParseStatus(s.Text(14));
    a.waypoint_index = U32(s.Int(15));
    out.back().states.push_back(a);
    out.back().compute_us.push_back(s.IsNull(16) ? 0.0 : s.Real(16));
  }
  return out;
}

std::uint64_t RecordReader::HashOfStates(std::int64_t run_id) const {
  core::StateHasher hasher;
  for (const core::StepRecord& rec : Steps(run_id)) hasher.Add(rec.step, rec.states);
  return hasher.value();
}

std::optional<ComputeMax> RecordReader::MaxComputeUs(std::int64_t run_id) const {
  Statement n(impl_->db, "SELECT count(compute_us) FROM states WHERE run_id = ?");
  n.Bind(1, run_id);
  n.Step();
  const std::uint64_t samples = U64(n.Int(0));
  if (samples == 0) return std::nullopt;
  Statement s(impl_->db,
              "SELECT compute_us, step, agent FROM states WHERE run_id = ? AND compute_us IS NOT NULL "
              "ORDER BY compute_us DESC, step, agent LIMIT 1");
  s.Bind(1, run_id);
  s.Step();
  return ComputeMax{s.Real(0), U64(s.Int(1)), U32(s.Int(2)), samples};
}

const std::vector<std::string>& RecordReader::Tables() {
  static const std::vector<std::string> kTables = {"meta",        "runs",   "agents",       "states",
                                                   "separations", "events", "decisions",    "commands",
                                                   "pairs",       "gaps",   "monitor_notes"};
  return kTables;
}

}  // namespace uavsim::record
