// `uavsim run SCENARIO` without --in-process: starts uavsim-monitor, N
// uavsim-agent and uavsim-world as local child processes (the executables
// next to the uavsim binary) on a DDS domain of their own, shows progress,
// prints the outcome and stops every child on Ctrl-C / SIGTERM (SIGTERM, then
// SIGKILL after a grace period), then removes the /dev/shm files its children
// left. Exit code: the world's (0 = the run completed; collisions are an
// outcome), 2 on a bad scenario, 1 if a process failed, 130 if interrupted.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/world_report.hpp"
#include "dds/node_options.hpp"

namespace uavsim::cli {

// Without --domain, `uavsim run` picks 1 + pid % kAutoDomainLast, i.e. a
// domain in 1..kAutoDomainLast; the tests' domains (tests/domains.cmake,
// which reads this line at configure time) lie above it.
constexpr int kAutoDomainLast = 99;

struct RunDistributedArgs {
  std::string scenario_path;            // set by the caller (the run positional)
  std::optional<std::uint64_t> seed;    // --seed, default: the scenario's default_seed
  std::optional<int> domain_id;         // --domain, default: 1 + pid % kAutoDomainLast
  std::optional<std::uint32_t> agents;  // --agents, default: the scenario's count
  bool realtime = false;                // --realtime: ticks paced at dt / speed
  double speed = 1.0;                   // --speed: real-time factor
  std::string out_dir = "out";          // --out: the monitor's run records
  std::string record_path;              // --record: the monitor writes this SQLite run record instead
  std::optional<int> live_port;         // --live PORT: the monitor serves the live view (3-D page, Foxglove)
  std::string state_feed = "world";     // --state-feed: where the monitor's states come from (uavsim-monitor)
  int verbosity = 0;                    // -v (repeatable): children's log level
  double join_timeout_s = 30.0;         // --join-timeout-s
  double lost_deadline_s = 1.5;         // --lost-deadline-s (the floor of the world's adaptive deadline)
  double grace_s = 3.0;                 // SIGTERM -> SIGKILL grace period
  dds::NodeOptions node;                // --profiles, ...: forwarded to every child
  // --local-discovery-server-from N: from N agent processes on, a run given
  // neither --peers nor --discovery-server (nor --secure, nor a loss test)
  // starts a Fast DDS Discovery Server on 127.0.0.1 and discovers through it
  // (UDP only): multicast discovery is slower from 32 agents on, and with
  // the shared memory of earlier profiles it failed at 128
  // (docs/PERFORMANCE.md). 0: never.
  std::uint32_t local_discovery_server_from = 32;
  // Monte Carlo (uavsim montecarlo): the same processes serve `runs` runs,
  // seeds seed, seed+1, ..., perturbed if `perturb`.
  std::uint32_t runs = 1;
  bool perturb = false;
  bool step_progress = true;  // print "step k / n" on stderr
};

// The world's outcome report of one run (core/world_report.hpp).
using OutcomeFields = core::WorldOutcomeReport;

// Starts monitor, agents and world for `args` (args.runs runs), forwards
// signals, waits, stops every child and cleans /dev/shm. Calls `on_outcome`
// for each run's outcome as the world reports it. Returns the exit code
// (0 only if the world and the monitor succeeded); `outcomes` gets every
// run's outcome fields. Throws loader::ConfigError on a bad scenario.
int LaunchDistributed(const RunDistributedArgs& args, std::vector<OutcomeFields>& outcomes,
                      const std::function<void(const OutcomeFields&)>& on_outcome = {});

// Adds --seed, --domain, --agents, --realtime, --speed, --out, -v,
// --join-timeout-s, --lost-deadline-s to `run_cmd` (not the scenario
// positional).
void AddRunDistributedOptions(CLI::App& run_cmd, RunDistributedArgs& args);

// Throws loader::ConfigError on a bad scenario (exit code 2 for the caller).
int RunDistributed(const RunDistributedArgs& args);

// Directory holding uavsim-world / uavsim-agent / uavsim-monitor: the
// UAVSIM_BIN_DIR environment variable, else the directory of the running
// executable, else its ../bin. Throws std::runtime_error if none has them.
std::string FindNodeBinaries();

}  // namespace uavsim::cli
