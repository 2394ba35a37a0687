// The one shape of a uavsim process (world, agent, monitor): each node
// composes a dds::Node, which sets up, in this order, the named logger, the
// stop signal (before any DDS thread exists, so they inherit the mask), the
// XML profiles and the participant; and offers what every node did by
// itself before: the join announcement, reject counting with one log line per
// source, the world watchdog (world_watchdog.hpp) and its log lines, and
// Seconds(). RunNodeMain is the main() of the three executables: argument
// errors, exit codes (exit_codes.hpp) and the last-resort error message.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <spdlog/logger.h>
#include <CLI/CLI.hpp>

#include "dds/exit_codes.hpp"
#include "dds/node_options.hpp"
#include "dds/node_support.hpp"
#include "dds/participant.hpp"
#include "dds/topics.hpp"
#include "dds/validation.hpp"
#include "dds/wakeup.hpp"
#include "dds/world_watchdog.hpp"

namespace uavsim::dds {

// `s` seconds as a steady_clock duration (deadlines of the main loops).
inline std::chrono::steady_clock::duration Seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

class Node {
 public:
  // `name`: the logger's name and the participant's name in discovery.
  // Throws ProfileError (bad profiles file) or DdsError.
  Node(const NodeOptions& options, const std::string& name);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const NodeOptions& options() const { return options_; }
  spdlog::logger& log() { return *log_; }
  const std::shared_ptr<spdlog::logger>& logger() const { return log_; }
  // Logs under `name` from now on (an agent renamed after its slot); the
  // participant keeps logging under the first name.
  void RenameLogger(const std::string& name);
  Wakeup& wakeup() { return wakeup_; }
  const StopSignal& stop() const { return *stop_; }
  Participant& participant() { return *participant_; }
  // "<host>/<pid>/<random>", made once per process (see node_support.hpp).
  const std::string& instance_id() const { return instance_id_; }
  // LossTimeoutScale of the --loss percentage: > 1 when deadlines must grow.
  double loss_scale() const;

  // Announces this process on uavsim/join.
  // `reads_states`: a monitor that reads the agents' uavsim/state.
  void PublishJoin(JoinWriter& writer, wire::Role role, std::int32_t requested_slot, bool idle,
                   bool reads_states = false);

  // Counts a rejected `what` sample ("tick", "state") sent by `source`;
  // logs it the first time per source and counter. `context` prefixes the
  // line (e.g. "run 0123...: "), `detail` follows the reason.
  void Reject(RejectCounter& counter, Reject why, const std::string& source, const std::string& what,
              const std::string& context = "", const std::string& detail = "");

  // The pinned world is matched on the tick or the assignment reader.
  static bool WorldMatched(const WorldWatchdog& watchdog, const TickReader& ticks, const AssignReader& assigns);
  // Runs `watchdog` against the tick and assignment readers; logs and returns kExitWorldLost
  // when the world is lost. `run_id` names the current run in the log line.
  std::optional<int> CheckWorld(WorldWatchdog& watchdog, const TickReader& ticks, const AssignReader& assigns,
                                std::uint64_t run_id);

 private:
  NodeOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  Wakeup wakeup_;
  std::unique_ptr<StopSignal> stop_;
  std::string instance_id_;
  std::unique_ptr<Participant> participant_;
};

// main() of a uavsim process: parses `app` (help: exit 0, bad arguments:
// kExitUsage), then runs `body`; an escaping ProfileError exits kExitUsage,
// any other exception kExitError, each with "<program>: <message>" on stderr.
int RunNodeMain(const char* program, CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace uavsim::dds
