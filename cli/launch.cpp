#include "cli/launch.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "cli/child_process.hpp"
#include "cli/shm_cleanup.hpp"
#include "core/world_report.hpp"
#include "loader/scenario_loader.hpp"
#include "record/run_files.hpp"

namespace uavsim::cli {

namespace fs = std::filesystem;

namespace {

int g_signal_pipe[2] = {-1, -1};
volatile std::sig_atomic_t g_signal = 0;

void OnSignal(int sig) {
  g_signal = sig;
  const char c = 1;
  [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &c, 1);
}

// Catches SIGINT/SIGTERM/SIGHUP for the duration of a run; restores after.
class SignalGuard {
 public:
  SignalGuard() {
    if (::pipe2(g_signal_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("pipe failed");
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &sa, &old_[s]);
  }
  ~SignalGuard() {
    for (auto& kv : old_) ::sigaction(kv.first, &kv.second, nullptr);
    ::close(g_signal_pipe[0]);
    ::close(g_signal_pipe[1]);
  }
  int fd() const { return g_signal_pipe[0]; }

 private:
  std::map<int, struct sigaction> old_;
};

const char* LogLevel(int verbosity) {
  switch (verbosity) {
    case 0: return "warn";
    case 1: return "info";
    case 2: return "debug";
    default: return "trace";
  }
}

std::string Fixed(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// An executable named `name` on PATH, or "".
std::string OnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// A UDP port on 127.0.0.1 that is free now (the kernel's choice), or 0.
int FreeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return 0;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  int port = 0;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  ::close(fd);
  return port;
}

}  // namespace

void AddRunDistributedOptions(CLI::App& run_cmd, RunDistributedArgs& args) {
  dds::AddSharedNodeOptions(run_cmd, args.node);
  run_cmd
      .add_option("--local-discovery-server-from", args.local_discovery_server_from,
                  "From this many agent processes on, start a Fast DDS Discovery Server on 127.0.0.1 and discover "
                  "through it (unless --peers, --discovery-server, --secure or --loss-percent is given); 0: never")
      ->capture_default_str();
  run_cmd.add_option("--seed", args.seed, "Run seed (default: the scenario's seed)")
      ->check(CLI::NonNegativeNumber);  // CLI11 would wrap -3 to 2^64 - 3
  run_cmd
      .add_option("--domain", args.domain_id,
                  "DDS domain id of the run's processes (default: from the pid, 1..99; the tests use 100..232)")
      ->check(CLI::Range(0, 232));
  run_cmd.add_option("--agents", args.agents, "Agent processes (default: the scenario's agent count)")
      ->check(CLI::PositiveNumber);
  run_cmd.add_flag("--realtime", args.realtime, "Pace ticks to the wall clock (dt / speed); default: fast");
  run_cmd.add_option("--speed", args.speed, "Real-time factor for --realtime")->check(CLI::PositiveNumber);
  run_cmd.add_option("--out", args.out_dir, "Directory of the monitor's run records")->capture_default_str();
  run_cmd.add_option("--live", args.live_port, "Live view on this TCP port: 3-D web page and foxglove.websocket.v1")
      ->check(CLI::Range(1, 65535));
  run_cmd
      .add_option("--state-feed", args.state_feed,
                  "Where the monitor's recorded states come from: world (one sample a step from the world) or "
                  "agents (every agent's own samples)")
      ->check(CLI::IsMember({"world", "agents"}))
      ->capture_default_str();
  run_cmd.add_flag("-v,--verbose", args.verbosity, "More log output from the processes (repeatable)");
  run_cmd.add_option("--join-timeout-s", args.join_timeout_s, "How long the world waits for its agents")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run_cmd.add_option("--lost-deadline-s", args.lost_deadline_s, "Silence after which an agent is declared lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

std::string FindNodeBinaries() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("UAVSIM_BIN_DIR"); env && *env) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path());
    candidates.push_back(exe.parent_path() / ".." / "bin");
  }
  for (const auto& dir : candidates) {
    if (fs::exists(dir / "uavsim-world") && fs::exists(dir / "uavsim-agent") && fs::exists(dir / "uavsim-monitor")) {
      return fs::weakly_canonical(dir).string();
    }
  }
  throw std::runtime_error("uavsim-world, uavsim-agent and uavsim-monitor not found next to " + exe.string() +
                           " (set UAVSIM_BIN_DIR)");
}

int LaunchDistributed(const RunDistributedArgs& args, std::vector<OutcomeFields>& outcomes,
                      const std::function<void(const OutcomeFields&)>& on_outcome) {
  const core::Scenario scenario = loader::LoadScenarioFile(args.scenario_path);
  const auto count = static_cast<std::uint32_t>(scenario.agents.size());
  const std::uint32_t n = args.agents.value_or(count);
  if (n > count) {
    throw loader::ConfigError(args.scenario_path + ": --agents " + std::to_string(n) + " but the scenario has " +
                              std::to_string(count) + " agents");
  }
  const std::uint64_t seed = args.seed.value_or(scenario.default_seed);
  const int domain = args.domain_id.value_or(1 + static_cast<int>(::getpid() % kAutoDomainLast));
  const std::string bin = FindNodeBinaries();
  const std::string level = LogLevel(args.verbosity);
  const std::string d = std::to_string(domain);

  SignalGuard signals;
  ShmCleaner shm(domain);

  // A large run on this host discovers through a Discovery Server of its own.
  dds::NodeOptions node = args.node;
  std::unique_ptr<ChildProcess> discovery_server;
  std::string discovery_note;
  if (args.local_discovery_server_from > 0 && n >= args.local_discovery_server_from && node.peers.empty() &&
      node.discovery_server.empty() && node.secure_dir.empty() && node.loss_percent == 0) {
    const std::string exe = OnPath("fast-discovery-server");
    const int port = FreeUdpPort();
    if (exe.empty() || port == 0) {
      std::fprintf(stderr,
                   "uavsim: warning: %u agent processes, but %s: discovering by multicast (slower; may fail "
                   "near 128 processes)\n",
                   n, exe.empty() ? "fast-discovery-server (Debian fastdds-tools) is not on PATH" : "no free UDP port");
    } else {
      discovery_server = std::make_unique<ChildProcess>(
          "discovery-server", exe, std::vector<std::string>{"-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)},
          false, "/dev/null");
      if (discovery_server->WaitFor(0.3)) {  // exited at once (e.g. the port was taken meanwhile)
        std::fprintf(stderr, "uavsim: warning: the Discovery Server exited (code %d): discovering by multicast\n",
                     discovery_server->exit_code().value_or(-1));
        discovery_server.reset();
      } else {
        node.discovery_server = "127.0.0.1:" + std::to_string(port);
        discovery_note = ", Discovery Server on " + node.discovery_server;
      }
    }
  }
  std::fprintf(stderr, "uavsim: %s, seed %llu, %u agent processes on DDS domain %d (%s%s)\n", scenario.name.c_str(),
               static_cast<unsigned long long>(seed), n, domain, args.realtime ? "real time" : "fast",
               discovery_note.c_str());

  std::vector<std::unique_ptr<ChildProcess>> children;
  const std::vector<std::string> node_args = dds::ForwardedNodeArgs(node);
  const auto with_node_args = [&node_args](std::vector<std::string> a) {
    a.insert(a.end(), node_args.begin(), node_args.end());
    return a;
  };
  std::vector<std::string> monitor_args{"--domain", d, "--out", args.out_dir, "--log-level", level};
  if (!args.record_path.empty()) {
    monitor_args.push_back("--record");
    monitor_args.push_back(args.record_path);
  }
  monitor_args.push_back("--state-feed");
  monitor_args.push_back(args.state_feed);
  if (args.live_port) {
    monitor_args.push_back("--live");
    monitor_args.push_back(std::to_string(*args.live_port));
  }
  children.push_back(std::make_unique<ChildProcess>("monitor", bin + "/uavsim-monitor", with_node_args(monitor_args)));
  for (std::uint32_t i = 0; i < n; ++i) {
    children.push_back(std::make_unique<ChildProcess>("agent", bin + "/uavsim-agent",
                                                      with_node_args({"--domain", d, "--log-level", level})));
  }
  std::vector<std::string> world_args{args.scenario_path,
                                      "--domain",
                                      d,
                                      "--seed",
                                      std::to_string(seed),
                                      "--runs",
                                      std::to_string(args.runs),
                                      "--agents",
                                      std::to_string(n),
                                      "--monitors",
                                      "1",
                                      "--mode",
                                      args.realtime ? "realtime" : "fast",
                                      "--speed",
                                      Fixed(args.speed),
                                      "--join-timeout-s",
                                      Fixed(args.join_timeout_s),
                                      "--lost-deadline-s",
                                      Fixed(args.lost_deadline_s),
                                      "--progress",
                                      "--log-level",
                                      level};
  if (args.perturb) world_args.push_back("--perturb");
  children.push_back(std::make_unique<ChildProcess>("world", bin + "/uavsim-world", with_node_args(world_args), true));
  ChildProcess& world = *children.back();

  const bool tty = args.step_progress && ::isatty(STDERR_FILENO) != 0;
  LineReader reader;
  std::uint64_t last_tenth = 0;
  bool world_open = true;
  bool interrupted = false;
  while (world_open || world.running()) {
    pollfd fds[2] = {{signals.fd(), POLLIN, 0}, {world.stdout_fd(), POLLIN, 0}};
    ::poll(fds, world_open ? 2 : 1, 100);
    if (g_signal != 0) {
      interrupted = true;
      break;
    }
    if (world_open && (fds[1].revents & (POLLIN | POLLHUP)) != 0) {
      std::vector<std::string> lines;
      world_open = reader.ReadSome(world.stdout_fd(), lines);
      for (const auto& line : lines) {
        if (const auto progress = core::ParseProgressReport(line)) {
          if (!args.step_progress || progress->total == 0) continue;
          const auto k = static_cast<unsigned long long>(progress->step);
          const auto total = static_cast<unsigned long long>(progress->total);
          if (tty) {
            std::fprintf(stderr, "\ruavsim: step %llu / %llu", k, total);
          } else if (10 * k / total > last_tenth) {
            last_tenth = 10 * k / total;
            std::fprintf(stderr, "uavsim: step %llu / %llu\n", k, total);
          }
        } else if (const auto outcome = core::ParseOutcomeReport(line)) {
          outcomes.push_back(*outcome);
          if (on_outcome) on_outcome(outcomes.back());
        } else if (const auto failed = core::ParseJoinFailedReport(line)) {
          std::fprintf(stderr, "uavsim: error: not every process joined: %llu of %llu agents, %llu of %llu monitors\n",
                       static_cast<unsigned long long>(failed->agents),
                       static_cast<unsigned long long>(failed->agents_wanted),
                       static_cast<unsigned long long>(failed->monitors),
                       static_cast<unsigned long long>(failed->monitors_wanted));
        } else {
          std::printf("%s\n", line.c_str());
        }
      }
    }
  }
  if (tty) std::fprintf(stderr, "\n");

  int rc = 0;
  if (interrupted) {
    std::fprintf(stderr, "uavsim: signal %d: stopping %zu processes\n", static_cast<int>(g_signal), children.size());
    // The world first: it ends the run, publishes the outcome and tells the
    // others to shut down; then whoever is left gets SIGTERM, all at once.
    world.Stop(args.grace_s);
    for (auto& c : children) c->Signal(SIGTERM);
    for (auto& c : children) {
      if (!c->WaitFor(args.grace_s)) c->Stop(0.0);
    }
    rc = 130;
  } else {
    rc = world.exit_code().value_or(1);
    if (rc != 0) std::fprintf(stderr, "uavsim: error: world exit code %d\n", rc);
    // After the world's shutdown command the others exit by themselves.
    for (auto& c : children) {
      if (!c->WaitFor(5.0)) {
        std::fprintf(stderr, "uavsim: warning: %s (pid %d) still running 5 s after the world: stopping it\n",
                     c->name().c_str(), static_cast<int>(c->pid()));
        c->Stop(args.grace_s);
      }
    }
    const int monitor_rc = children.front()->exit_code().value_or(1);
    if (rc == 0 && monitor_rc != 0) {
      std::fprintf(stderr, "uavsim: error: the monitor failed (exit %d)\n", monitor_rc);
      rc = 1;
    }
  }
  std::vector<pid_t> pids;
  for (auto& c : children) pids.push_back(c->pid());
  if (discovery_server) {
    // Last: every client has left.
    discovery_server->Stop(args.grace_s);
    pids.push_back(discovery_server->pid());
  }
  const auto removed = shm.Clean(pids);
  if (!removed.empty()) std::fprintf(stderr, "uavsim: removed %zu stale /dev/shm files\n", removed.size());
  return rc;
}

int RunDistributed(const RunDistributedArgs& args) {
  std::vector<OutcomeFields> outcomes;
  int rc = LaunchDistributed(args, outcomes);
  if (!outcomes.empty()) {
    const core::WorldOutcomeReport& o = outcomes.back();
    std::printf("%s", core::FormatRunSummary(o).c_str());
    if (args.record_path.empty()) {
      // The monitor wrote OUT/record.db; the per-run files come from it.
      const std::string db = args.out_dir + "/record.db";
      try {
        const record::RecordReader reader(db);
        for (const core::WorldOutcomeReport& each : outcomes) {
          const std::string source_id = core::Hex16(each.run_id);
          const auto run = reader.FindBySourceRunId(source_id);
          if (!run) throw record::RecordError(db + ": run " + source_id + " is not in the record");
          record::WriteRunFiles(reader, *run, args.out_dir + "/" + record::RunFilesName(reader.Run(*run)));
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "uavsim: error: %s\n", e.what());
        if (rc == 0) rc = 1;
      }
      std::printf("record: %s, %s/run-%s/summary.json\n", db.c_str(), args.out_dir.c_str(),
                  core::Hex16(o.run_id).c_str());
    } else {
      std::printf("record: %s\n", args.record_path.c_str());
    }
  } else if (rc == 0) {
    std::fprintf(stderr, "uavsim: error: the world exited without an outcome\n");
    rc = 1;
  }
  return rc;
}

}  // namespace uavsim::cli
