// Helpers of the integration tests: start uavsim-world / -agent / -monitor
// as real processes on a test's own DDS domain, with their output in a
// per-test directory; bounded waits; clean-up by PID (the ChildProcess
// destructor stops whatever is still running, even when a test fails) and of
// the /dev/shm files the test's processes left.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/child_process.hpp"
#include "cli/shm_cleanup.hpp"
#include "core/simulator.hpp"
#include "core/world_report.hpp"
#include "record/record_reader.hpp"

namespace uavsim::itest {

std::string BinDir();                           // where the node executables are
std::string SourceDir();                        // the source tree (scenarios, profiles)
std::string Scenario(const std::string& name);  // config/scenarios/<name>.yaml
// 16 lower-case hex digits, as uavsim prints state hashes.
std::string Hex(std::uint64_t v);
// Rows of the separations table for the run `reference` (kept states): one
// per pair active at each step.
long SeparationRows(const core::Scenario& scenario, const core::RunResult& reference);
// The record run of the world's run `source_run_id` (16 hex digits) in
// `reader`; fails the test (throws) if it is not there.
std::int64_t RecordRunOf(const record::RecordReader& reader, const std::string& source_run_id);

std::string ReadFile(const std::string& path);
// Polls `path` until it contains `needle` or `timeout_s` passes.
bool WaitForText(const std::string& path, const std::string& needle, double timeout_s);
// The world's last outcome report in `text` (its stdout), parsed by
// core/world_report.hpp; nullopt if none.
std::optional<core::WorldOutcomeReport> WorldOutcomeOf(const std::string& text);
// The same as key -> value text ("run" -> 16 hex digits, "lost" -> "0", ...),
// empty if none.
std::map<std::string, std::string> OutcomeOf(const std::string& text);
// PIDs of live processes whose command line has "--domain <domain>".
std::vector<int> ProcessesOnDomain(int domain);

class Nodes {
 public:
  // `test_name` names the output directory under the build tree.
  Nodes(const std::string& test_name, int domain);
  ~Nodes();

  cli::ChildProcess& StartMonitor(const std::vector<std::string>& extra = {});
  cli::ChildProcess& StartAgent(const std::vector<std::string>& extra = {});
  cli::ChildProcess& StartWorld(const std::string& scenario, const std::vector<std::string>& extra = {});
  // Any other program (absolute `path`), with its output in dir() like the nodes'.
  cli::ChildProcess& StartProgram(const std::string& name, const std::string& path,
                                  const std::vector<std::string>& args);

  const std::string& dir() const { return dir_; }
  std::string out_dir() const { return dir_ + "/record"; }
  // The monitor's run record (StartMonitor gives it --out out_dir()).
  std::string record_path() const { return out_dir() + "/record.db"; }
  std::string StdoutOf(const cli::ChildProcess& p) const;
  std::string StderrOf(const cli::ChildProcess& p) const;
  std::vector<cli::ChildProcess*> agents();
  // Waits for every process to exit within `timeout_s`; true if all did.
  bool WaitAll(double timeout_s);
  int domain() const { return domain_; }

 private:
  cli::ChildProcess& Start(const std::string& name, const std::string& exe, std::vector<std::string> args);
  std::string dir_;
  int domain_;
  cli::ShmCleaner shm_;
  std::vector<std::unique_ptr<cli::ChildProcess>> procs_;
  std::map<const cli::ChildProcess*, std::string> stem_;
};

}  // namespace uavsim::itest
