// `uavsim run SCENARIO` (distributed): the launcher starts world, monitor and
// agents, prints the in-process state hash, stops every child on SIGTERM,
// and leaves no /dev/shm files of its children behind, even after a SIGKILL.
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "tests/integration/process_harness.hpp"

namespace uavsim::itest {
namespace {

namespace fs = std::filesystem;

// /dev/shm files of a domain's ports (fastrtps_port<P>*, sem.fastrtps_port<P>*).
std::vector<std::string> PortFilesOf(int domain) {
  std::vector<std::string> out;
  const long lo = 7400 + 250L * domain, hi = lo + 249;
  for (const auto& e : fs::directory_iterator("/dev/shm")) {
    const std::string n = e.path().filename().string();
    const auto at = n.find("fastrtps_port");
    if (at == std::string::npos) continue;
    const long port = std::strtol(n.c_str() + at + 13, nullptr, 10);
    if (port >= lo && port <= hi) out.push_back(n);
  }
  return out;
}

struct Launcher {
  std::string dir;
  std::unique_ptr<cli::ChildProcess> proc;
  Launcher(const std::string& name, const std::vector<std::string>& args) : dir(std::string(UAVSIM_TEST_OUT_DIR) + "/" + name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> a{"run"};
    a.insert(a.end(), args.begin(), args.end());
    a.insert(a.end(), {"--out", dir + "/record"});
    proc = std::make_unique<cli::ChildProcess>("uavsim", UAVSIM_CLI, a, false, dir + "/stdout", dir + "/stderr");
  }
  std::string out() const { return ReadFile(dir + "/stdout"); }
  std::string err() const { return ReadFile(dir + "/stderr"); }
};

TEST(CliRun, DistributedRunPrintsTheInProcessHash) {
  const core::Scenario s = loader::LoadScenarioFile(Scenario("s2_head_on"));
  core::RunOptions options;
  options.keep_states = false;
  const auto reference = core::RunInProcess(s, s.default_seed, options);
  Launcher run("cli_run_hash", {Scenario("s2_head_on"), "--domain", "208"});
  ASSERT_TRUE(run.proc->WaitFor(60.0));
  EXPECT_EQ(run.proc->exit_code(), 0) << run.err();
  EXPECT_NE(run.out().find("state hash: " + Hex(reference.outcome.state_hash)), std::string::npos) << run.out();
  EXPECT_TRUE(ProcessesOnDomain(208).empty());
  EXPECT_TRUE(PortFilesOf(208).empty());
}

// The in-process run prints the same summary lines, the same state hash.
TEST(CliRun, InProcessRunPrintsTheSameSummaryLines) {
  const core::Scenario s = loader::LoadScenarioFile(Scenario("s2_head_on"));
  Launcher run("cli_run_in_process", {"--in-process", Scenario("s2_head_on")});
  ASSERT_TRUE(run.proc->WaitFor(60.0));
  EXPECT_EQ(run.proc->exit_code(), 0) << run.err();
  core::RunOptions options;
  options.keep_states = false;
  const auto reference = core::RunInProcess(s, s.default_seed, options);
  EXPECT_EQ(run.out().rfind("scenario s2_head_on, seed 1, 2 agents\n", 0), 0u) << run.out();
  EXPECT_NE(run.out().find("\noutcome: s2_head_on seed 1: 140 steps"), std::string::npos) << run.out();
  EXPECT_NE(run.out().find("\nstate hash: " + Hex(reference.outcome.state_hash) + "\n"), std::string::npos)
      << run.out();
  EXPECT_NE(run.out().find("\nwall time: "), std::string::npos) << run.out();
}

TEST(CliRun, SigtermStopsEveryChildAndCleansShm) {
  Launcher run("cli_run_sigterm", {Scenario("s3_concentric"), "--domain", "209", "--realtime", "--speed", "2"});
  ASSERT_TRUE(WaitForText(run.dir + "/stderr", "step", 20.0)) << run.err();
  EXPECT_EQ(ProcessesOnDomain(209).size(), 6u);  // uavsim, world, monitor, 3 agents
  run.proc->Signal(SIGTERM);
  ASSERT_TRUE(run.proc->WaitFor(15.0)) << "launcher still running 15 s after SIGTERM";
  EXPECT_EQ(run.proc->exit_code(), 130) << run.err();
  EXPECT_TRUE(ProcessesOnDomain(209).empty()) << "orphans left";
  EXPECT_TRUE(PortFilesOf(209).empty());
}

TEST(CliRun, KilledAgentLeavesNoShmFiles) {
  Launcher run("cli_run_agent_killed", {Scenario("s3_concentric"), "--domain", "210", "--realtime", "--speed", "10"});
  ASSERT_TRUE(WaitForText(run.dir + "/stderr", "step", 20.0)) << run.err();
  int victim = -1;
  for (int pid : ProcessesOnDomain(210)) {
    if (ReadFile("/proc/" + std::to_string(pid) + "/cmdline").find("uavsim-agent") != std::string::npos) victim = pid;
  }
  ASSERT_GT(victim, 0);
  ::kill(victim, SIGKILL);
  ASSERT_TRUE(run.proc->WaitFor(30.0));
  EXPECT_EQ(run.proc->exit_code(), 0) << run.err();
  EXPECT_NE(run.out().find(", 1 lost,"), std::string::npos) << run.out();
  EXPECT_TRUE(ProcessesOnDomain(210).empty());
  EXPECT_TRUE(PortFilesOf(210).empty());
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, ".%02x.%02x.", victim & 0xff, (victim >> 8) & 0xff);
  for (const auto& e : fs::directory_iterator("/dev/shm")) {
    const std::string n = e.path().filename().string();
    EXPECT_FALSE(n.rfind("fast_datasharing_", 0) == 0 && n.find(prefix) == 16 + 12) << n;
  }
}

}  // namespace
}  // namespace uavsim::itest
