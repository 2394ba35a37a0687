// Bad configuration and CLI misuse, at the level of the processes a user
// starts: every malformed scenario and checks file in tests/badinput/ must
// give exactly one line on stderr that starts with
//   FILE:LINE:COLUMN: KEY.PATH: RULE
// and exit code 2, print nothing on stdout, write nothing (no out dir, no run
// record, no Markdown table) and start no process. Misuse of the command line
// must print the usage and exit 2.
//
// Distributed runs are pointed (UAVSIM_BIN_DIR) at stand-in world, agent and
// monitor scripts that only leave a marker file when started, so a process
// started before the error is detected without any DDS traffic.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kCases = UAVSIM_BADINPUT_DIR;
const std::string kUavsim = UAVSIM_CLI;
#ifdef UAVSIM_WITH_DDS
const std::string kWorld = UAVSIM_WORLD;
const std::string kAgent = UAVSIM_AGENT;
const std::string kMonitor = UAVSIM_MONITOR;
#endif
// A DDS domain of this test's range, in case a node got as far as DDS.
const std::string kDomain = std::to_string(UAVSIM_DOMAIN_BADINPUT);

struct Result {
  int rc = -1;
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `argv` in `cwd` with UAVSIM_BIN_DIR=`bin_dir`, stdout and stderr to
// files; killed (and the test failed) after 60 s.
Result Run(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& bin_dir, const fs::path& io_dir) {
  const fs::path out_path = io_dir / "stdout";
  const fs::path err_path = io_dir / "stderr";
  const pid_t pid = ::fork();
  if (pid < 0) return {};
  if (pid == 0) {
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0 || ::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::setenv("UAVSIM_BIN_DIR", bin_dir.c_str(), 1);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  Result r;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << argv[0] << " did not exit within 60 s";
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = Slurp(out_path);
  r.err = Slurp(err_path);
  return r;
}

// Every file below `dir` with its size and content: what a run wrote.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    files[rel] = e.is_regular_file() ? Slurp(e.path()) : std::string("(directory)");
  }
  return files;
}

std::string Listing(const std::map<std::string, std::string>& files) {
  std::string out;
  for (const auto& kv : files) out += " " + kv.first;
  return out.empty() ? " (nothing)" : out;
}

// A scratch directory per test: work/ (the current directory of the process
// under test, empty), bin/ (stand-in node binaries), io/ (captured output).
class Sandbox {
 public:
  Sandbox() {
    std::string tmpl = (fs::temp_directory_path() / "uavsim-badinput-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    root_ = tmpl;
    fs::create_directories(work());
    fs::create_directories(bin());
    fs::create_directories(io());
    for (const char* name : {"uavsim-world", "uavsim-agent", "uavsim-monitor"}) {
      const fs::path script = bin() / name;
      std::ofstream(script) << "#!/bin/sh\ntouch \"$(dirname \"$0\")/started-$(basename \"$0\")\"\nexit 0\n";
      fs::permissions(script, fs::perms::owner_all);
    }
  }
  ~Sandbox() {
    std::error_code ec;
    fs::permissions(root_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root_, ec);
  }
  fs::path root() const { return root_; }
  fs::path work() const { return root_ / "work"; }
  fs::path bin() const { return root_ / "bin"; }
  fs::path io() const { return root_ / "io"; }

  Result Run(const std::vector<std::string>& argv) const { return ::Run(argv, work(), bin(), io()); }

  // Node binaries started through UAVSIM_BIN_DIR.
  std::vector<std::string> Started() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(bin())) {
      const std::string n = e.path().filename().string();
      if (n.rfind("started-", 0) == 0) names.push_back(n.substr(8));
    }
    return names;
  }

 private:
  fs::path root_;
};

std::string Joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
  return out;
}

// ---------------------------------------------------------------------------
// The table: a file (under tests/badinput/, or a special one made at run
// time) and the expected start of the message after "FILE:".

struct Case {
  const char* file;    // "scenario/x.yaml", or "@directory", "@missing", "@no-permission"
  const char* expect;  // "LINE:COLUMN: KEY.PATH: RULE..." (a prefix of the rest of the line)
};

std::vector<Case> ScenarioCases() {
  return {
      {"scenario/yaml_syntax.yaml", "7:21: (yaml): syntax error: end of sequence flow not found"},
      {"scenario/yaml_bad_indent.yaml", "2:7: (yaml): syntax error: illegal map value"},
      {"scenario/binary.yaml", "1:1: (text): control character (got byte 0x7f)"},
      {"scenario/empty_file.yaml", "1:1: (document): must be a mapping (got an empty document)"},
      {"scenario/root_sequence.yaml", "1:1: (document): must be a mapping"},
      {"scenario/two_documents.yaml", "13:1: (document): must be a single YAML document (got more than one)"},
      {"scenario/unknown_key.yaml", "4:1: speed: unknown key, expected one of: name, description,"},
      {"scenario/unknown_agent_key.yaml", "9:5: agents[0].colour: unknown key, expected one of: name,"},
      {"scenario/duplicate_key.yaml", "3:1: dt_s: duplicate key"},
      {"scenario/missing_agents.yaml", "1:1: agents: missing required key"},
      {"scenario/missing_waypoints.yaml", "5:5: agents[0].waypoints_enu_m: missing required key"},
      {"scenario/wrong_type_dt.yaml", "2:1: dt_s: must be a number (got fast)"},
      {"scenario/wrong_type_position.yaml",
       "6:5: agents[0].position_enu_m: must be a sequence of 3 numbers [x, y, z] (got origin)"},
      {"scenario/quoted_number.yaml", "2:1: duration_s: must be a number (got \"60\")"},
      {"scenario/nan_duration.yaml", "2:1: duration_s: must be finite (got .nan)"},
      {"scenario/nan_plain.yaml", "6:5: algorithm.sensor.range_m: must be finite (got nan)"},
      {"scenario/inf_position.yaml", "6:25: agents[0].position_enu_m[1]: must be finite (got -.inf)"},
      {"scenario/huge_number.yaml", "2:1: dt_s: is out of the range of a double (got 1e999)"},
      {"scenario/negative_radius.yaml", "9:5: agents[0].radius_m: must be > 0 (got -2.5)"},
      {"scenario/zero_speed.yaml", "13:5: agents[1].speed_mps: must be > 0 (got 0)"},
      {"scenario/negative_speed.yaml", "9:5: agents[0].speed_mps: must be > 0 (got -18)"},
      {"scenario/zero_direction.yaml", "7:5: agents[0].velocity_enu_mps: must not be zero"},
      {"scenario/waypoint_in_start_sphere.yaml", "8:23: agents[0].waypoints_enu_m[0]: lies inside the start sphere"},
      {"scenario/agents_overlap.yaml", "10:5: agents[1].position_enu_m: starts inside agents[0]"},
      {"scenario/duplicate_names.yaml", "9:5: agents[1].name: duplicate agent name 'A1'"},
      // Found by fuzz_scenario_loader: a NUL in a key, a newline in a name, and
      // bytes that are not UTF-8 on which yaml-cpp 0.7 allocates without end.
      {"scenario/control_byte_in_key.yaml", "11:15: (text): control character (got byte 0x00)"},
      {"scenario/invalid_utf8_yaml_cpp_hang.yaml", "4:26: (text): not UTF-8 text (got byte 0x8b)"},
      {"scenario/leading_comma.yaml", "2:2: (yaml): syntax error: ',' outside a flow collection"},
      {"scenario/duplicate_names_newline.yaml", "9:5: agents[1].name: duplicate agent name 'A\\nB'"},
      {"scenario/zero_agents.yaml", "4:1: agents: must be a non-empty sequence of agents (got [])"},
      {"scenario/too_many_agents.yaml", "4:1: agents: at most 1000 agents, got 1001"},
      {"scenario/too_many_steps.yaml", "3:1: duration_s: more than 1e8 steps"},
      {"scenario/absurd_window.yaml", "6:5: algorithm.estimator.window_samples: must be in [1, 100] (got 1000000)"},
      {"scenario/unknown_preset.yaml", "5:3: algorithm.preset: unknown preset, expected one of:"},
      {"scenario/negative_sigma.yaml", "5:3: perturbation.position_sigma_m: must be >= 0 (got -1)"},
      {"scenario/negative_seed.yaml", "4:1: seed: must be an unsigned integer (got -1)"},
      {"@missing", "1:1: (file): cannot open: No such file or directory"},
      {"@directory", "1:1: (file): cannot read: Is a directory"},
      {"@no-permission", "1:1: (file): cannot open: Permission denied"},
  };
}

std::vector<Case> ChecksCases() {
  return {
      {"checks/yaml_syntax.yaml", "3:1: (yaml): syntax error: end of map flow not found"},
      {"checks/empty_file.yaml", "1:1: (document): must be a mapping (got an empty document)"},
      {"checks/no_checks.yaml", "1:1: (document): must hold at least one check"},
      {"checks/unknown_key.yaml", "2:1: min_clearence_m: unknown key, expected one of: no_collision,"},
      {"checks/duplicate_key.yaml", "2:1: no_collision: duplicate key"},
      {"checks/wrong_type_bool.yaml", "1:1: no_collision: must be true or false (got yes please)"},
      {"checks/nan_clearance.yaml", "1:1: min_clearance_m: must be finite (got .nan)"},
      {"checks/inf_compute.yaml", "2:1: max_compute_us_per_step: must be finite (got .inf)"},
      {"checks/negative_time.yaml", "1:1: waypoints_reached_by_s: must be > 0 (got -5)"},
      {"checks/bad_hash.yaml", "1:1: state_hash: must be 16 hex digits"},
      {"checks/bad_end_reason.yaml", "1:1: end_reason: must be one of: all_arrived, time_limit,"},
      {"checks/bad_pair_key.yaml", "2:3: min_clearance_m.A1A2: must be 'default' or a pair of agent names"},
      {"checks/unknown_pair.yaml", "3:3: min_clearance_m.A1-A9: run 1 (badinput) has no pair A1-A9"},
      {"checks/negative_count.yaml", "1:1: max_collided_runs: must be an unsigned integer (got -1)"},
      {"checks/huge_count.yaml", "1:1: max_collided_runs: is out of the range of a 64-bit unsigned integer"},
      {"@missing", "1:1: (file): cannot open: No such file or directory"},
      {"@directory", "1:1: (file): cannot read: Is a directory"},
  };
}

// The path given to the process for a case; made in `box` for the special ones.
std::string CasePath(const Case& c, const Sandbox& box) {
  const std::string f = c.file;
  if (f == "@missing") return (box.root() / "no_such_file.yaml").string();
  if (f == "@directory") {
    fs::create_directories(box.root() / "a_directory.yaml");
    return (box.root() / "a_directory.yaml").string();
  }
  if (f == "@no-permission") {
    const fs::path p = box.root() / "no_permission.yaml";
    fs::copy_file(kCases + "/valid_scenario.yaml", p);
    fs::permissions(p, fs::perms::none);
    return p.string();
  }
  return kCases + "/" + f;
}

// The one-line rule: "PATH:" + expect, one line, nothing else.
void ExpectOneLineError(const Result& r, const std::string& path, const std::string& expect) {
  EXPECT_EQ(r.rc, 2) << "stderr: " << r.err;
  const std::string want = path + ":" + expect;
  EXPECT_EQ(r.err.rfind(want, 0), 0u) << "want a line starting with\n  " << want << "\ngot\n  " << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not exactly one line:\n" << r.err;
  EXPECT_EQ(r.out, "") << "stdout: " << r.out;
}

enum class Mode { kValidate, kRunDistributed, kRunInProcess, kMonteCarlo, kWorld };

const char* ModeName(Mode m) {
  switch (m) {
    case Mode::kValidate: return "validate";
    case Mode::kRunDistributed: return "run";
    case Mode::kRunInProcess: return "run_in_process";
    case Mode::kMonteCarlo: return "montecarlo";
    case Mode::kWorld: return "world";
  }
  return "?";
}

std::vector<Mode> Modes() {
  std::vector<Mode> m{Mode::kValidate, Mode::kRunInProcess, Mode::kMonteCarlo};
#ifdef UAVSIM_WITH_DDS
  m.push_back(Mode::kRunDistributed);
  m.push_back(Mode::kWorld);
#endif
  return m;
}

// Every mode asks for every output it has (out dir, run record, table), so
// that "nothing written" means something.
std::vector<std::string> CommandFor(Mode m, const std::string& scenario) {
  switch (m) {
    case Mode::kValidate: return {kUavsim, "validate", scenario};
    case Mode::kRunDistributed:
      return {kUavsim, "run", scenario, "--domain", kDomain, "--out", "out", "--record", "run.db"};
    case Mode::kRunInProcess: return {kUavsim, "run", "--in-process", scenario, "--record", "run.db"};
    case Mode::kMonteCarlo:
      return {kUavsim, "montecarlo", "--in-process", scenario, "--runs", "2", "--markdown", "table.md"};
    case Mode::kWorld:
#ifdef UAVSIM_WITH_DDS
      return {kWorld, scenario, "--domain", kDomain, "--monitors", "0", "--join-timeout-s", "1"};
#else
      break;
#endif
  }
  return {};
}

// Readable parameters in test listings and ctest (gtest prints bytes otherwise).
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }
void PrintTo(Mode m, std::ostream* os) { *os << ModeName(m); }

std::string Label(const char* file) {
  std::string s = file;
  for (char& ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  if (s.size() > 5 && s.substr(s.size() - 5) == "_yaml") s.resize(s.size() - 5);
  while (!s.empty() && s[0] == '_') s.erase(0, 1);
  return s;
}

class BadScenarioFile : public testing::TestWithParam<std::tuple<Case, Mode>> {};

TEST_P(BadScenarioFile, OneLineExit2NothingWrittenNothingStarted) {
  const auto& [c, mode] = GetParam();
  if (std::string(c.file) == "@no-permission" && ::geteuid() == 0) {
    GTEST_SKIP() << "root reads a file without read permission (the @directory case covers unreadable files)";
  }
  const Sandbox box;
  const std::string path = CasePath(c, box);
  const Result r = box.Run(CommandFor(mode, path));
  ExpectOneLineError(r, path, c.expect);
  const auto written = Snapshot(box.work());
  EXPECT_TRUE(written.empty()) << "written before the error:" << Listing(written);
  EXPECT_TRUE(box.Started().empty()) << "started before the error: " << Joined(box.Started());
}

INSTANTIATE_TEST_SUITE_P(Table, BadScenarioFile,
                         testing::Combine(testing::ValuesIn(ScenarioCases()), testing::ValuesIn(Modes())),
                         [](const testing::TestParamInfo<std::tuple<Case, Mode>>& info) {
                           return Label(std::get<0>(info.param).file) + "_" + ModeName(std::get<1>(info.param));
                         });

// The controls: a valid file does get to write and (distributed) to start
// processes, so the assertions above would see it if a bad one did.
TEST(BadInputControl, ValidScenarioWritesAndStarts) {
  const std::string valid = kCases + "/valid_scenario.yaml";
  for (Mode m : Modes()) {
    if (m == Mode::kWorld) continue;  // would wait for agents on DDS
    const Sandbox box;
    const Result r = box.Run(CommandFor(m, valid));
    SCOPED_TRACE(ModeName(m));
    switch (m) {
      case Mode::kValidate:
        EXPECT_EQ(r.rc, 0) << r.err;
        EXPECT_NE(r.out.find(": ok (badinput, 2 agents)"), std::string::npos) << r.out;
        break;
      case Mode::kRunInProcess:
        EXPECT_EQ(r.rc, 0) << r.err;
        EXPECT_EQ(Snapshot(box.work()).count("run.db"), 1u) << Listing(Snapshot(box.work()));
        break;
      case Mode::kMonteCarlo:
        EXPECT_EQ(r.rc, 0) << r.err;
        EXPECT_EQ(Snapshot(box.work()).count("table.md"), 1u) << Listing(Snapshot(box.work()));
        break;
      case Mode::kRunDistributed: {
        // The stand-ins exit at once without an outcome: a failed run, but started.
        EXPECT_EQ(r.rc, 1) << r.err;
        std::vector<std::string> started = box.Started();
        std::sort(started.begin(), started.end());
        EXPECT_EQ(Joined(started), "uavsim-agent uavsim-monitor uavsim-world");
        break;
      }
      case Mode::kWorld: break;
    }
  }
}

// ---------------------------------------------------------------------------
// uavsim check RECORD BADCHECKS, against a real record made once.

class BadChecksFile : public testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    record_box_ = new Sandbox();
    const Result r =
        record_box_->Run({kUavsim, "run", "--in-process", kCases + "/valid_scenario.yaml", "--record", "record.db"});
    ASSERT_EQ(r.rc, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete record_box_;
    record_box_ = nullptr;
  }
  static Sandbox* record_box_;
};
Sandbox* BadChecksFile::record_box_ = nullptr;

TEST_P(BadChecksFile, OneLineExit2RecordUntouched) {
  const Case& c = GetParam();
  ASSERT_NE(record_box_, nullptr);
  auto before = Snapshot(record_box_->work());
  ASSERT_EQ(before.count("record.db"), 1u);
  const Sandbox box;
  const std::string path = CasePath(c, box);
  const Result r = box.Run({kUavsim, "check", (record_box_->work() / "record.db").string(), path});
  ExpectOneLineError(r, path, c.expect);
  EXPECT_TRUE(Snapshot(box.work()).empty()) << Listing(Snapshot(box.work()));
  // The record itself is untouched. SQLite's read-only open of a WAL record
  // leaves an empty -wal and a -shm index beside it (the reader cannot
  // remove them); no data goes into them.
  auto after = Snapshot(record_box_->work());
  EXPECT_EQ(after["record.db"], before.at("record.db")) << "the record changed";
  if (after.count("record.db-wal") != 0) {
    EXPECT_EQ(after["record.db-wal"], "") << "data in the WAL";
  }
  after.erase("record.db-wal");
  after.erase("record.db-shm");
  after.erase("record.db");
  EXPECT_TRUE(after.empty()) << "written beside the record:" << Listing(after);
}

INSTANTIATE_TEST_SUITE_P(Table, BadChecksFile, testing::ValuesIn(ChecksCases()),
                         [](const testing::TestParamInfo<Case>& info) { return Label(info.param.file); });

TEST(BadInputControl, ValidChecksPass) {
  const Sandbox box;
  Result r = box.Run({kUavsim, "run", "--in-process", kCases + "/valid_scenario.yaml", "--record", "r.db"});
  ASSERT_EQ(r.rc, 0) << r.err;
  std::ofstream(box.work() / "ok.yaml") << "no_collision: true\nend_reason: all_arrived\n";
  r = box.Run({kUavsim, "check", "r.db", "ok.yaml"});
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("all 4 checks passed"), std::string::npos) << r.out;
}

// ---------------------------------------------------------------------------
// CLI misuse: usage on stderr, exit 2, nothing written or started.

struct Misuse {
  const char* label;
  std::vector<std::string> argv;  // "@valid" = the valid scenario
};

std::vector<Misuse> MisuseCases() {
  std::vector<Misuse> m = {
      {"uavsim_no_subcommand", {kUavsim}},
      {"uavsim_unknown_subcommand", {kUavsim, "fly"}},
      {"uavsim_unknown_option", {kUavsim, "--bogus", "validate", "@valid"}},
      {"validate_no_file", {kUavsim, "validate"}},
      {"run_no_scenario", {kUavsim, "run", "--in-process"}},
      {"run_unknown_option", {kUavsim, "run", "@valid", "--bogus"}},
      {"run_seed_not_a_number", {kUavsim, "run", "--in-process", "@valid", "--seed", "abc"}},
      {"run_seed_missing_argument", {kUavsim, "run", "--in-process", "@valid", "--seed"}},
      {"run_negative_seed", {kUavsim, "run", "--in-process", "@valid", "--seed", "-3"}},
      {"montecarlo_zero_runs", {kUavsim, "montecarlo", "--in-process", "@valid", "--runs", "0"}},
      {"montecarlo_absurd_runs", {kUavsim, "montecarlo", "--in-process", "@valid", "--runs", "1000000000000"}},
      {"montecarlo_unknown_mode", {kUavsim, "montecarlo", "--in-process", "@valid", "--modes", "interval,warp"}},
      {"montecarlo_empty_modes", {kUavsim, "montecarlo", "--in-process", "@valid", "--modes", ","}},
      {"montecarlo_absurd_jobs", {kUavsim, "montecarlo", "--in-process", "@valid", "--jobs", "100000"}},
      {"check_missing_argument", {kUavsim, "check", "record.db"}},
      {"report_missing_output", {kUavsim, "report", "record.db"}},
      {"export_missing_csv", {kUavsim, "export", "record.db"}},
  };
#ifdef UAVSIM_WITH_DDS
  const std::vector<Misuse> dds = {
      {"run_domain_out_of_range", {kUavsim, "run", "@valid", "--domain", "999"}},
      {"run_zero_agents", {kUavsim, "run", "@valid", "--agents", "0"}},
      {"run_negative_speed", {kUavsim, "run", "@valid", "--realtime", "--speed", "-1"}},
      {"run_missing_profiles_file", {kUavsim, "run", "@valid", "--profiles", "no_such_profiles.xml"}},
      {"world_no_scenario", {kWorld, "--domain", kDomain}},
      {"world_no_domain", {kWorld, "@valid"}},
      {"world_unknown_option", {kWorld, "@valid", "--domain", kDomain, "--bogus"}},
      {"world_bad_mode", {kWorld, "@valid", "--domain", kDomain, "--mode", "warp"}},
      {"world_zero_runs", {kWorld, "@valid", "--domain", kDomain, "--runs", "0"}},
      {"world_domain_not_a_number", {kWorld, "@valid", "--domain", "ten"}},
      {"agent_unknown_option", {kAgent, "--domain", kDomain, "--bogus"}},
      {"agent_no_domain", {kAgent}},
      {"agent_negative_slot", {kAgent, "--domain", kDomain, "--slot", "-1"}},
      {"agent_zero_world_timeout", {kAgent, "--domain", kDomain, "--world-timeout-s", "0"}},
      {"agent_domain_missing_argument", {kAgent, "--domain"}},
      {"monitor_unknown_option", {kMonitor, "--domain", kDomain, "--bogus"}},
      {"monitor_no_domain", {kMonitor, "--out", "out"}},
      {"monitor_negative_world_timeout", {kMonitor, "--domain", kDomain, "--world-timeout-s", "-3"}},
      {"monitor_bad_log_level", {kMonitor, "--domain", kDomain, "--log-level", "loud"}},
  };
  m.insert(m.end(), dds.begin(), dds.end());
#endif
  return m;
}

void PrintTo(const Misuse& m, std::ostream* os) { *os << m.label; }

class CliMisuse : public testing::TestWithParam<Misuse> {};

TEST_P(CliMisuse, UsageExit2NothingWrittenNothingStarted) {
  const Sandbox box;
  std::vector<std::string> argv = GetParam().argv;
  for (std::string& a : argv) {
    if (a == "@valid") a = kCases + "/valid_scenario.yaml";
  }
  const Result r = box.Run(argv);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("Usage: "), std::string::npos) << "no usage in stderr:\n" << r.err;
  EXPECT_EQ(r.err.find("ERROR: "), 0u) << "the error is not said first:\n" << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(Snapshot(box.work()).empty()) << Listing(Snapshot(box.work()));
  EXPECT_TRUE(box.Started().empty()) << Joined(box.Started());
}

INSTANTIATE_TEST_SUITE_P(Table, CliMisuse, testing::ValuesIn(MisuseCases()),
                         [](const testing::TestParamInfo<Misuse>& info) { return std::string(info.param.label); });

#ifdef UAVSIM_WITH_DDS
// More agent processes than the scenario has agents: a configuration error
// of one line, found before anything starts.
TEST(BadInputRun, MoreAgentsThanTheScenarioHas) {
  const std::string valid = kCases + "/valid_scenario.yaml";
  for (const std::vector<std::string>& argv :
       {std::vector<std::string>{kUavsim, "run", valid, "--agents", "3", "--domain", kDomain, "--out", "out"},
        std::vector<std::string>{kWorld, valid, "--agents", "3", "--domain", kDomain}}) {
    const Sandbox box;
    const Result r = box.Run(argv);
    SCOPED_TRACE(argv[0]);
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_EQ(r.err, valid + ": --agents 3 but the scenario has 2 agents\n");
    EXPECT_TRUE(Snapshot(box.work()).empty()) << Listing(Snapshot(box.work()));
    EXPECT_TRUE(box.Started().empty()) << Joined(box.Started());
  }
}
#endif

}  // namespace
