#include "tests/integration/process_harness.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/hex.hpp"
#include "core/run_tracker.hpp"

namespace uavsim::itest {

namespace fs = std::filesystem;

std::string BinDir() { return UAVSIM_BIN_DIR; }
std::string SourceDir() { return UAVSIM_SOURCE_DIR; }
std::string Scenario(const std::string& name) { return SourceDir() + "/config/scenarios/" + name + ".yaml"; }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool WaitForText(const std::string& path, const std::string& needle, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (ReadFile(path).find(needle) != std::string::npos) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::optional<core::WorldOutcomeReport> WorldOutcomeOf(const std::string& text) {
  std::optional<core::WorldOutcomeReport> last;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (auto report = core::ParseOutcomeReport(line)) last = std::move(report);
  }
  return last;
}

std::map<std::string, std::string> OutcomeOf(const std::string& text) {
  std::map<std::string, std::string> kv;
  if (const auto report = WorldOutcomeOf(text)) {
    for (auto& [key, value] : core::ReportFields(*report)) kv[key] = value;
  }
  return kv;
}

std::vector<int> ProcessesOnDomain(int domain) {
  std::vector<int> out;
  const std::string needle = std::string("--domain") + '\0' + std::to_string(domain) + '\0';
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmd = ReadFile(e.path().string() + "/cmdline");
    const std::string stat = ReadFile(e.path().string() + "/stat");
    const auto close = stat.rfind(')');
    const bool zombie = close != std::string::npos && stat.size() > close + 2 && stat[close + 2] == 'Z';
    if (!zombie && cmd.find(needle) != std::string::npos) out.push_back(std::stoi(name));
  }
  return out;
}

Nodes::Nodes(const std::string& test_name, int domain)
    : dir_(std::string(UAVSIM_TEST_OUT_DIR) + "/" + test_name), domain_(domain), shm_(domain) {
  std::error_code ec;
  fs::remove_all(dir_, ec);
  fs::create_directories(dir_);
}

Nodes::~Nodes() {
  std::vector<pid_t> pids;
  for (auto& p : procs_) {
    p->Stop(2.0);
    pids.push_back(p->pid());
  }
  shm_.Clean(pids);
}

cli::ChildProcess& Nodes::Start(const std::string& name, const std::string& exe, std::vector<std::string> args) {
  const std::string stem = dir_ + "/" + name + "-" + std::to_string(procs_.size());
  const std::string path = exe.rfind('/', 0) == 0 ? exe : BinDir() + "/" + exe;
  procs_.push_back(std::make_unique<cli::ChildProcess>(name, path, args, false, stem + ".out", stem + ".err"));
  stem_[procs_.back().get()] = stem;
  return *procs_.back();
}

cli::ChildProcess& Nodes::StartProgram(const std::string& name, const std::string& path,
                                       const std::vector<std::string>& args) {
  return Start(name, path, args);
}

cli::ChildProcess& Nodes::StartMonitor(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"--domain", std::to_string(domain_), "--out", out_dir(), "--log-level", "info"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Start("monitor", "uavsim-monitor", args);
}

cli::ChildProcess& Nodes::StartAgent(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"--domain", std::to_string(domain_), "--log-level", "info"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Start("agent", "uavsim-agent", args);
}

cli::ChildProcess& Nodes::StartWorld(const std::string& scenario, const std::vector<std::string>& extra) {
  std::vector<std::string> args{scenario, "--domain", std::to_string(domain_), "--log-level", "info"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Start("world", "uavsim-world", args);
}

std::string Nodes::StdoutOf(const cli::ChildProcess& p) const { return ReadFile(stem_.at(&p) + ".out"); }
std::string Nodes::StderrOf(const cli::ChildProcess& p) const { return ReadFile(stem_.at(&p) + ".err"); }

std::vector<cli::ChildProcess*> Nodes::agents() {
  std::vector<cli::ChildProcess*> out;
  for (auto& p : procs_) {
    if (p->name() == "agent") out.push_back(p.get());
  }
  return out;
}

bool Nodes::WaitAll(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (auto& p : procs_) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (!p->WaitFor(left > 0 ? left : 0)) return false;
  }
  return true;
}

std::string Hex(std::uint64_t v) { return core::Hex16(v); }

long SeparationRows(const core::Scenario& scenario, const core::RunResult& reference) {
  long rows = 0;
  for (const auto& step : reference.steps) {
    rows += static_cast<long>(core::RunTracker::Separations(scenario, step.states).size());
  }
  return rows;
}

std::int64_t RecordRunOf(const record::RecordReader& reader, const std::string& source_run_id) {
  const std::optional<std::int64_t> id = reader.FindBySourceRunId(source_run_id);
  if (!id) throw std::runtime_error(reader.path() + ": no run with source_run_id " + source_run_id);
  return *id;
}

}  // namespace uavsim::itest
