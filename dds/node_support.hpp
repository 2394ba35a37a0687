// What every uavsim process (world, agent, monitor) needs around its DDS
// participant: a named spdlog logger, stop on SIGINT/SIGTERM delivered to the
// main loop's Wakeup, a unique instance id, and the common CLI options.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include <spdlog/logger.h>
#include <CLI/CLI.hpp>

#include "dds/node_options.hpp"
#include "dds/wakeup.hpp"

namespace uavsim::dds {

// Logger `name` writing to stderr at `level` (trace, debug, info, warn,
// error, critical, off). Throws std::invalid_argument on an unknown level.
std::shared_ptr<spdlog::logger> MakeLogger(const std::string& name, const std::string& level);

// SIGINT, SIGTERM and SIGHUP are blocked in every thread (install before the
// participant so DDS threads inherit the mask) and received by a helper
// thread, which sets the flag and notifies `wakeup`. Also asks the kernel to
// send SIGTERM when the parent dies (no orphans if the launcher is killed).
// The helper thread lives as long as the process; it notifies the Wakeup of
// the newest StopSignal alive, and none once that one is destroyed (a
// signal that comes while a node shuts down never reaches a freed Wakeup).
class StopSignal {
 public:
  explicit StopSignal(Wakeup& wakeup);
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;
  bool requested() const { return signal_.load() != 0; }
  int signal() const { return signal_.load(); }

 private:
  static std::atomic<int> signal_;
  Wakeup* wakeup_;
};

std::string HostName();
// "<host>/<pid>/<8 random hex digits>": unique across processes and restarts.
std::string MakeInstanceId();

// Adds the options of NodeOptions (node_options.hpp) to `app`.
void AddNodeOptions(CLI::App& app, NodeOptions& options);

}  // namespace uavsim::dds
