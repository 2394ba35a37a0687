#include "record/record_writer.hpp"

#include <array>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "core/hex.hpp"
#include "record/schema.hpp"
#include "record/sqlite_db.hpp"

namespace uavsim::record {
namespace {

using core::Hex16;

std::string Num(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

std::string Json(const std::vector<Eigen::Vector3d>& points) {
  std::string out = "[";
  for (const Eigen::Vector3d& p : points) {
    out += (out.size() > 1 ? "," : "") + std::string("[") + Num(p.x()) + "," + Num(p.y()) + "," + Num(p.z()) + "]";
  }
  return out + "]";
}

std::string Json(const std::vector<double>& values) {
  std::string out = "[";
  for (double v : values) out += (out.size() > 1 ? "," : "") + Num(v);
  return out + "]";
}

// SQLite integers are signed 64-bit: a seed is stored as the same bits.
std::int64_t AsSqlInt(std::uint64_t v) { return static_cast<std::int64_t>(v); }
std::int64_t AsSqlInt(std::uint32_t v) { return static_cast<std::int64_t>(v); }

}  // namespace

std::string UtcNowIso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t secs = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[80];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

// Creates or checks the schema before any statement is prepared on it.
static Database& Prepared(Database& db, const std::string& created_by) {
  PrepareForWriting(db, created_by);
  return db;
}

struct RecordWriter::Impl {
  Database db;
  Statement insert_state;
  Statement insert_separation;
  Statement insert_event;
  Statement insert_decision;
  Statement insert_command;
  Statement insert_gap;

  Impl(const std::string& path, const std::string& created_by)
      : db(path, false),
        insert_state(Prepared(db, created_by),
                     "INSERT INTO states VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        insert_separation(db, "INSERT INTO separations VALUES (?, ?, ?, ?, ?, ?, ?)"),
        insert_event(db, "INSERT INTO events VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
        insert_decision(db, "INSERT INTO decisions VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        insert_command(db, "INSERT INTO commands VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        insert_gap(db, "INSERT INTO gaps VALUES (?, ?, ?, ?)") {}
};

RecordWriter::RecordWriter(const std::string& path, WriterOptions options) : path_(path), options_(std::move(options)) {
  if (options_.commit_every_steps < 1) {
    throw std::invalid_argument("RecordWriter: commit_every_steps must be >= 1, got 0");
  }
  impl_ = std::make_unique<Impl>(path, options_.created_by);
}

RecordWriter::~RecordWriter() {
  try {
    Commit();
  } catch (...) {  // a destructor must not throw; the rows of the batch are lost
  }
}

std::string RecordWriter::Now() const { return options_.now_iso8601 ? options_.now_iso8601() : UtcNowIso8601(); }

RecordWriter::OpenRun& RecordWriter::Find(std::int64_t run_id, const char* what) {
  const auto it = runs_.find(run_id);
  if (it == runs_.end()) {
    throw std::invalid_argument(std::string("RecordWriter::") + what + ": run " + std::to_string(run_id) +
                                " is not open in this writer");
  }
  return it->second;
}

void RecordWriter::Begin() {
  if (in_transaction_) return;
  impl_->db.Exec("BEGIN IMMEDIATE");
  in_transaction_ = true;
}

void RecordWriter::Commit() {
  if (!in_transaction_) return;
  impl_->db.Exec("COMMIT");
  in_transaction_ = false;
  pending_steps_ = 0;
  for (auto& [id, run] : runs_) run.committed_step = run.last_step;
}

std::optional<std::uint64_t> RecordWriter::LastCommittedStep(std::int64_t run_id) const {
  const auto it = runs_.find(run_id);
  if (it == runs_.end()) {
    throw std::invalid_argument("RecordWriter::LastCommittedStep: run " + std::to_string(run_id) + " is not open");
  }
  return it->second.committed_step;
}

std::int64_t RecordWriter::BeginRun(const core::Scenario& scenario, const RunInfo& info) {
  Begin();
  Database& db = impl_->db;
  std::uint32_t waypoints_total = 0;
  for (const core::AgentSpec& a : scenario.agents)
    waypoints_total += static_cast<std::uint32_t>(a.waypoints_enu_m.size());
  Statement run(db,
                "INSERT INTO runs (scenario, config_yaml, seed, perturbed, source, source_run_id, software_version, "
                "git_revision, dt_s, agent_count, started_at, status, waypoints_total) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'running', ?)");
  run.Bind(1, scenario.name).Bind(2, info.config_yaml).Bind(3, AsSqlInt(info.seed));
  run.Bind(4, std::int64_t{info.perturbed}).Bind(5, info.source);
  if (!info.source_run_id.empty()) run.Bind(6, info.source_run_id);
  run.Bind(7, info.software_version).Bind(8, info.git_revision).Bind(9, scenario.dt_s);
  run.Bind(10, static_cast<std::int64_t>(scenario.agents.size()));
  run.Bind(11, info.started_at.empty() ? Now() : info.started_at).Bind(12, AsSqlInt(waypoints_total));
  run.Run();
  const std::int64_t run_id = db.LastInsertRowid();
  Statement agent(db, "INSERT INTO agents VALUES (?, ?, ?, ?, ?, ?, 0, ?, '[]', 0, 'active')");
  for (std::uint32_t i = 0; i < scenario.agents.size(); ++i) {
    const core::AgentSpec& a = scenario.agents[i];
    agent.Bind(1, run_id).Bind(2, AsSqlInt(i)).Bind(3, a.name).Bind(4, a.radius_m).Bind(5, a.speed_mps);
    agent.Bind(6, Json(a.waypoints_enu_m)).Bind(7, static_cast<std::int64_t>(a.waypoints_enu_m.size()));
    agent.Run();
  }
  runs_[run_id] = OpenRun{scenario, std::nullopt, std::nullopt, {}};
  // The run is visible (as 'running') before its first step.
  Commit();
  return run_id;
}

void RecordWriter::ResumeRun(std::int64_t run_id, const core::Scenario& scenario, std::uint64_t last_step,
                             const std::vector<core::AgentState>& last_states) {
  Statement q(impl_->db, "SELECT status FROM runs WHERE run_id = ?");
  q.Bind(1, run_id);
  if (!q.Step())
    throw std::invalid_argument("RecordWriter::ResumeRun: run " + std::to_string(run_id) + " is not in " + path_);
  const std::string status = q.Text(0);
  if (status != "running") {
    throw std::invalid_argument("RecordWriter::ResumeRun: run " + std::to_string(run_id) + " is " + status +
                                ", not running");
  }
  if (last_states.size() != scenario.agents.size()) {
    throw std::invalid_argument("RecordWriter::ResumeRun: " + std::to_string(last_states.size()) + " last states for " +
                                std::to_string(scenario.agents.size()) + " agents");
  }
  runs_[run_id] = OpenRun{scenario, last_step, last_step, last_states};
}

void RecordWriter::AddStep(std::int64_t run_id, const core::StepRecord& rec) {
  OpenRun& run = Find(run_id, "AddStep");
  const std::size_t n = run.scenario.agents.size();
  if (rec.states.size() != n) {
    throw std::invalid_argument("RecordWriter::AddStep: step " + std::to_string(rec.step) + " has " +
                                std::to_string(rec.states.size()) + " states, the run has " + std::to_string(n) +
                                " agents");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (rec.states[i].id != i) {
      throw std::invalid_argument("RecordWriter::AddStep: states must be in id order, got id " +
                                  std::to_string(rec.states[i].id) + " at index " + std::to_string(i));
    }
  }
  if ((!rec.compute_us.empty() && rec.compute_us.size() != n) ||
      (!rec.decisions.empty() && rec.decisions.size() != n)) {
    throw std::invalid_argument("RecordWriter::AddStep: step " + std::to_string(rec.step) +
                                ": compute_us and decisions must be empty or hold one entry per agent");
  }
  if (run.last_step && rec.step <= *run.last_step) {
    throw std::invalid_argument("RecordWriter::AddStep: step " + std::to_string(rec.step) +
                                " is not after the last recorded step " + std::to_string(*run.last_step));
  }
  Begin();
  const std::uint64_t first_expected = run.last_step ? *run.last_step + 1 : 0;
  if (rec.step > first_expected) MarkGap(run_id, first_expected, rec.step - 1, "steps not received");

  const double time_s = static_cast<double>(rec.step) * run.scenario.dt_s;
  const auto step = AsSqlInt(rec.step);
  // An agent's compute time and decision belong to the step it made from
  // the previous state, so only agents active there have them.
  const auto stepped = [&](std::size_t i) {
    return rec.step > 0 && (run.last_states.empty() || run.last_states[i].IsActive());
  };
  Statement& st = impl_->insert_state;
  for (std::size_t i = 0; i < n; ++i) {
    const core::AgentState& s = rec.states[i];
    st.Bind(1, run_id).Bind(2, step).Bind(3, AsSqlInt(s.id)).Bind(4, time_s);
    const Eigen::Vector3d* vs[4] = {&s.position_enu_m, &s.velocity_enu_mps, &s.attitude_rad, &s.rates_radps};
    int col = 5;
    for (const Eigen::Vector3d* v : vs) {
      for (int k = 0; k < 3; ++k) st.Bind(col++, (*v)[k]);
    }
    st.Bind(17, std::string(core::ToString(s.status))).Bind(18, AsSqlInt(s.waypoint_index));
    if (!rec.compute_us.empty() && stepped(i)) {
      st.Bind(19, rec.compute_us[i]);
    } else {
      st.BindNull(19);
    }
    st.Run();
  }
  Statement& sep = impl_->insert_separation;
  for (const core::PairSeparation& p : core::RunTracker::Separations(run.scenario, rec.states)) {
    sep.Bind(1, run_id).Bind(2, step).Bind(3, AsSqlInt(p.agent_a)).Bind(4, AsSqlInt(p.agent_b)).Bind(5, time_s);
    sep.Bind(6, p.min_distance_m).Bind(7, p.min_clearance_m).Run();
  }
  for (std::size_t i = 0; i < rec.decisions.size(); ++i) {
    if (!stepped(i)) continue;
    const core::Decision& d = rec.decisions[i];
    Statement& c = impl_->insert_command;
    c.Bind(1, run_id).Bind(2, step).Bind(3, static_cast<std::int64_t>(i)).Bind(4, std::int64_t{d.avoiding});
    c.Bind(5, d.heading_error_rad).Bind(6, d.elevation_error_rad);
    c.Bind(7, d.accel_cmd_radps2.x()).Bind(8, d.accel_cmd_radps2.y()).Bind(9, d.accel_cmd_radps2.z()).Run();
    for (const core::ObstacleDecision& o : d.obstacles) {
      Statement& q = impl_->insert_decision;
      q.Bind(1, run_id).Bind(2, step).Bind(3, static_cast<std::int64_t>(i)).Bind(4, AsSqlInt(o.obstacle_id));
      q.Bind(5, std::int64_t{o.tracked}).Bind(6, std::int64_t{o.threat}).Bind(7, std::int64_t{o.conflict});
      q.Bind(8, std::int64_t{o.head_on}).Bind(9, std::int64_t{o.used});
      const auto lo = [](const core::Interval& x) {
        return x.IsEmpty() ? std::nullopt : std::optional<double>(x.lo());
      };
      const auto hi = [](const core::Interval& x) {
        return x.IsEmpty() ? std::nullopt : std::optional<double>(x.hi());
      };
      q.BindOpt(10, lo(o.tau_s)).BindOpt(11, hi(o.tau_s)).BindOpt(12, lo(o.r_res_m)).BindOpt(13, hi(o.r_res_m));
      q.Run();
    }
  }
  run.last_step = rec.step;
  run.last_states = rec.states;
  if (++pending_steps_ >= options_.commit_every_steps) Commit();
}

void RecordWriter::AddEvents(std::int64_t run_id, const std::vector<core::Event>& events) {
  Find(run_id, "AddEvents");
  if (events.empty()) return;
  Begin();
  Statement& e = impl_->insert_event;
  for (const core::Event& ev : events) {
    const bool pair = ev.type == core::EventType::kCollision;
    const bool waypoint = ev.type == core::EventType::kWaypoint;
    const bool has_agent = ev.type != core::EventType::kRunEnded;
    e.Bind(1, run_id).Bind(2, AsSqlInt(ev.step)).Bind(3, ev.time_s).Bind(4, std::string(core::ToString(ev.type)));
    if (has_agent) e.Bind(5, AsSqlInt(ev.agent_a));
    if (pair) e.Bind(6, AsSqlInt(ev.agent_b));
    if (waypoint) e.Bind(7, AsSqlInt(ev.index));
    if (pair || waypoint) e.Bind(8, ev.distance_m);
    e.Run();  // unbound parameters are NULL (Run clears the bindings)
  }
}

void RecordWriter::SetMonitorNotes(std::int64_t run_id, const MonitorNotes& notes) {
  Find(run_id, "SetMonitorNotes");
  Begin();
  Statement s(impl_->db, "INSERT OR REPLACE INTO monitor_notes VALUES (?, ?, ?, ?)");
  s.Bind(1, run_id)
      .Bind(2, notes.wall_time_s)
      .Bind(3, AsSqlInt(notes.agents_lost))
      .Bind(4, notes.rejected_samples)
      .Run();
}

void RecordWriter::MarkGap(std::int64_t run_id, std::uint64_t from_step, std::uint64_t to_step,
                           const std::string& reason) {
  Find(run_id, "MarkGap");
  if (to_step < from_step) {
    throw std::invalid_argument("RecordWriter::MarkGap: to_step " + std::to_string(to_step) + " < from_step " +
                                std::to_string(from_step));
  }
  Begin();
  impl_->insert_gap.Bind(1, run_id).Bind(2, AsSqlInt(from_step)).Bind(3, AsSqlInt(to_step)).Bind(4, reason).Run();
}

void RecordWriter::EndRun(std::int64_t run_id, const core::Outcome& o, const std::string& ended_at) {
  Find(run_id, "EndRun");
  Begin();
  Database& db = impl_->db;
  Statement run(db,
                "UPDATE runs SET ended_at = ?, status = ?, end_reason = ?, steps = ?, duration_s = ?, collisions = ?, "
                "waypoints_reached = ?, waypoints_total = ?, state_hash = ? WHERE run_id = ?");
  const bool aborted = o.end_reason == core::EndReason::kAborted;
  run.Bind(1, ended_at.empty() ? Now() : ended_at).Bind(2, std::string(aborted ? "aborted" : "complete"));
  run.Bind(3, std::string(core::ToString(o.end_reason))).Bind(4, AsSqlInt(o.steps)).Bind(5, o.duration_s);
  run.Bind(6, AsSqlInt(o.collisions)).Bind(7, AsSqlInt(o.waypoints_reached)).Bind(8, AsSqlInt(o.waypoints_total));
  run.Bind(9, Hex16(o.state_hash)).Bind(10, run_id).Run();
  Statement pair(db, "INSERT OR REPLACE INTO pairs VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const core::PairSeparation& p : o.pairs) {
    pair.Bind(1, run_id).Bind(2, AsSqlInt(p.agent_a)).Bind(3, AsSqlInt(p.agent_b)).Bind(4, p.min_distance_m);
    pair.Bind(5, p.min_clearance_m).Bind(6, p.time_s).Bind(7, AsSqlInt(p.collisions)).Run();
  }
  Statement agent(db,
                  "UPDATE agents SET waypoints_reached = ?, waypoints_total = ?, waypoint_times_s = ?, collisions = ?, "
                  "final_status = ? WHERE run_id = ? AND agent = ?");
  for (const core::AgentOutcome& a : o.agents) {
    agent.Bind(1, AsSqlInt(a.waypoints_reached)).Bind(2, AsSqlInt(a.waypoints_total)).Bind(3, Json(a.waypoint_times_s));
    agent.Bind(4, AsSqlInt(a.collisions)).Bind(5, std::string(core::ToString(a.final_status)));
    agent.Bind(6, run_id).Bind(7, AsSqlInt(a.id)).Run();
  }
  Commit();
  runs_.erase(run_id);
}

void RecordWriter::AbortRun(std::int64_t run_id, const std::string& ended_at) {
  Find(run_id, "AbortRun");
  Begin();
  Statement run(impl_->db, "UPDATE runs SET ended_at = ?, status = 'aborted', end_reason = 'aborted' WHERE run_id = ?");
  run.Bind(1, ended_at.empty() ? Now() : ended_at).Bind(2, run_id).Run();
  Commit();
  runs_.erase(run_id);
}

}  // namespace uavsim::record
