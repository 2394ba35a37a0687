#include "record/schema.hpp"

#include "record/sqlite_db.hpp"

namespace uavsim::record {
namespace {

// Tables filled per step are WITHOUT ROWID with the primary key
// (run_id, step, ...): the rows are stored in that order, so the key is the
// (run_id, step) index and no second copy is kept.
constexpr const char* kSchema = R"sql(
CREATE TABLE meta (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE runs (
  run_id INTEGER PRIMARY KEY,
  scenario TEXT NOT NULL,
  config_yaml TEXT NOT NULL,
  seed INTEGER NOT NULL,
  perturbed INTEGER NOT NULL,
  source TEXT NOT NULL,
  source_run_id TEXT,
  software_version TEXT NOT NULL,
  git_revision TEXT NOT NULL,
  dt_s REAL NOT NULL,
  agent_count INTEGER NOT NULL,
  started_at TEXT NOT NULL,
  ended_at TEXT,
  status TEXT NOT NULL CHECK (status IN ('running', 'complete', 'aborted')),
  end_reason TEXT,
  steps INTEGER,
  duration_s REAL,
  collisions INTEGER,
  waypoints_reached INTEGER,
  waypoints_total INTEGER NOT NULL,
  state_hash TEXT
);
CREATE TABLE agents (
  run_id INTEGER NOT NULL REFERENCES runs (run_id),
  agent INTEGER NOT NULL,
  name TEXT NOT NULL,
  radius_m REAL NOT NULL,
  speed_mps REAL NOT NULL,
  waypoints_enu_m TEXT NOT NULL,
  waypoints_reached INTEGER NOT NULL,
  waypoints_total INTEGER NOT NULL,
  waypoint_times_s TEXT NOT NULL,
  collisions INTEGER NOT NULL,
  final_status TEXT NOT NULL,
  PRIMARY KEY (run_id, agent)
) WITHOUT ROWID;
CREATE TABLE states (
  run_id INTEGER NOT NULL,
  step INTEGER NOT NULL,
  agent INTEGER NOT NULL,
  time_s REAL NOT NULL,
  pos_x_m REAL NOT NULL, pos_y_m REAL NOT NULL, pos_z_m REAL NOT NULL,
  vel_x_mps REAL NOT NULL, vel_y_mps REAL NOT NULL, vel_z_mps REAL NOT NULL,
  roll_rad REAL NOT NULL, pitch_rad REAL NOT NULL, yaw_rad REAL NOT NULL,
  roll_rate_radps REAL NOT NULL, pitch_rate_radps REAL NOT NULL, yaw_rate_radps REAL NOT NULL,
  status TEXT NOT NULL,
  waypoint_index INTEGER NOT NULL,
  compute_us REAL,
  PRIMARY KEY (run_id, step, agent)
) WITHOUT ROWID;
CREATE TABLE separations (
  run_id INTEGER NOT NULL,
  step INTEGER NOT NULL,
  agent_a INTEGER NOT NULL,
  agent_b INTEGER NOT NULL,
  time_s REAL NOT NULL,
  distance_m REAL NOT NULL,
  clearance_m REAL NOT NULL,
  PRIMARY KEY (run_id, step, agent_a, agent_b)
) WITHOUT ROWID;
CREATE TABLE events (
  run_id INTEGER NOT NULL,
  step INTEGER NOT NULL,
  time_s REAL NOT NULL,
  type TEXT NOT NULL,
  agent_a INTEGER,
  agent_b INTEGER,
  waypoint_index INTEGER,
  distance_m REAL
);
CREATE INDEX events_run_step ON events (run_id, step);
CREATE TABLE decisions (
  run_id INTEGER NOT NULL,
  step INTEGER NOT NULL,
  agent INTEGER NOT NULL,
  obstacle INTEGER NOT NULL,
  tracked INTEGER NOT NULL,
  threat INTEGER NOT NULL,
  conflict INTEGER NOT NULL,
  head_on INTEGER NOT NULL,
  used INTEGER NOT NULL,
  tau_lo_s REAL, tau_hi_s REAL,
  r_res_lo_m REAL, r_res_hi_m REAL,
  PRIMARY KEY (run_id, step, agent, obstacle)
) WITHOUT ROWID;
CREATE TABLE commands (
  run_id INTEGER NOT NULL,
  step INTEGER NOT NULL,
  agent INTEGER NOT NULL,
  avoiding INTEGER NOT NULL,
  heading_error_rad REAL NOT NULL,
  elevation_error_rad REAL NOT NULL,
  roll_accel_cmd_radps2 REAL NOT NULL,
  pitch_accel_cmd_radps2 REAL NOT NULL,
  yaw_accel_cmd_radps2 REAL NOT NULL,
  PRIMARY KEY (run_id, step, agent)
) WITHOUT ROWID;
CREATE TABLE pairs (
  run_id INTEGER NOT NULL,
  agent_a INTEGER NOT NULL,
  agent_b INTEGER NOT NULL,
  min_distance_m REAL NOT NULL,
  min_clearance_m REAL NOT NULL,
  time_s REAL NOT NULL,
  collisions INTEGER NOT NULL,
  PRIMARY KEY (run_id, agent_a, agent_b)
) WITHOUT ROWID;
CREATE TABLE gaps (
  run_id INTEGER NOT NULL,
  from_step INTEGER NOT NULL,
  to_step INTEGER NOT NULL,
  reason TEXT NOT NULL
);
CREATE INDEX gaps_run_step ON gaps (run_id, from_step);
)sql";

std::string NotARecord(const Database& db, const std::string& why) {
  return db.path() + ": not a uavsim run record (" + why + ")";
}

// sqlite_master is readable in any SQLite database; reading it is the first
// thing that fails on a file that is not one.
bool IsEmptyDatabase(Database& db) {
  try {
    Statement s(db, "SELECT count(*) FROM sqlite_master");
    s.Step();
    return s.Int(0) == 0;
  } catch (const RecordError&) {
    throw RecordError(NotARecord(db, "not an SQLite database"));
  }
}

}  // namespace

void CheckIsRecord(Database& db) {
  if (IsEmptyDatabase(db)) throw RecordError(NotARecord(db, "empty database"));
  if (!db.TableExists("meta")) throw RecordError(NotARecord(db, "no meta table"));
  std::string application;
  int version = -1;
  Statement s(db, "SELECT key, value FROM meta WHERE key IN ('application', 'schema_version')");
  while (s.Step()) {
    if (s.Text(0) == "application") application = s.Text(1);
    if (s.Text(0) == "schema_version") version = static_cast<int>(s.Int(1));
  }
  if (application != "uavsim-record") throw RecordError(NotARecord(db, "meta.application is not uavsim-record"));
  if (version < 1) throw RecordError(NotARecord(db, "no meta.schema_version"));
  if (version > kSchemaVersion) {
    throw RecordError(db.path() + ": run record schema version " + std::to_string(version) +
                      " is newer than this uavsim reads (" + std::to_string(kSchemaVersion) + ")");
  }
}

// Added after schema version 1 without a version change: older readers
// ignore it, and a writer adds it to an older record it appends to.
constexpr const char* kMonitorNotes = R"sql(
CREATE TABLE IF NOT EXISTS monitor_notes (
  run_id INTEGER PRIMARY KEY REFERENCES runs (run_id),
  wall_time_s REAL NOT NULL,
  agents_lost INTEGER NOT NULL,
  rejected_samples TEXT NOT NULL
);
)sql";

void PrepareForWriting(Database& db, const std::string& created_by) {
  if (IsEmptyDatabase(db)) {
    db.Exec("BEGIN IMMEDIATE");
    db.Exec(kSchema);
    Statement meta(db, "INSERT INTO meta (key, value) VALUES (?, ?)");
    meta.Bind(1, std::string("application")).Bind(2, std::string("uavsim-record")).Run();
    meta.Bind(1, std::string("schema_version")).Bind(2, std::to_string(kSchemaVersion)).Run();
    meta.Bind(1, std::string("created_by")).Bind(2, created_by).Run();
    db.Exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    db.Exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
    db.Exec("COMMIT");
  } else {
    CheckIsRecord(db);
  }
  db.Exec(kMonitorNotes);
  // WAL: a reader never blocks the writer, and a writer killed mid-batch
  // leaves the database as of its last commit.
  Statement wal(db, "PRAGMA journal_mode = WAL");
  if (!wal.Step() || wal.Text(0) != "wal") db.Fail("cannot switch to WAL journal mode");
  db.Exec("PRAGMA synchronous = NORMAL");
}

}  // namespace uavsim::record
