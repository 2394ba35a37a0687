// `uavsim run SCENARIO` (distributed): the launcher starts world, monitor and
// agents, prints the in-process state hash, stops every child on SIGTERM,
// and leaves no /dev/shm files of its children behind, even after a SIGKILL.
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "tests/integration/process_harness.hpp"

namespace uavsim::itest {
namespace {

namespace fs = std::filesystem;

// The Fast DDS files in /dev/shm now. /dev/shm is shared with every other
// test and process of the machine, and pids are reused (pid_max is often
// 32768): a file is this run's only if it is new since the snapshot taken
// before the launch -- the rule of the launcher's ShmCleaner, which the
// checks below must follow too.
std::set<std::string> ShmSnapshot() {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator("/dev/shm")) out.insert(e.path().filename().string());
  return out;
}

// New /dev/shm files of a domain's ports (fastrtps_port<P>*, sem.fastrtps_port<P>*).
std::vector<std::string> NewPortFilesOf(int domain, const std::set<std::string>& before) {
  std::vector<std::string> out;
  const long lo = 7400 + 250L * domain, hi = lo + 249;
  for (const std::string& n : ShmSnapshot()) {
    const auto at = n.find("fastrtps_port");
    if (at == std::string::npos || before.count(n) != 0) continue;
    const long port = std::strtol(n.c_str() + at + 13, nullptr, 10);
    if (port >= lo && port <= hi) out.push_back(n);
  }
  return out;
}

// New data-sharing segments (fast_datasharing_<guid prefix>_...) made by
// process `pid`: bytes 4-5 of the prefix are the low 16 bits of its pid.
std::vector<std::string> NewDataSharingFilesOf(int pid, const std::set<std::string>& before) {
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, ".%02x.%02x.", pid & 0xff, (pid >> 8) & 0xff);
  std::vector<std::string> out;
  for (const std::string& n : ShmSnapshot()) {
    if (before.count(n) == 0 && n.rfind("fast_datasharing_", 0) == 0 && n.find(prefix) == 16 + 12) out.push_back(n);
  }
  return out;
}

std::string Joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += " " + s;
  return out;
}

struct Launcher {
  std::string dir;
  std::unique_ptr<cli::ChildProcess> proc;
  Launcher(const std::string& name, const std::vector<std::string>& args)
      : dir(std::string(UAVSIM_TEST_OUT_DIR) + "/" + name) {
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

// The "state hash: X" line of the in-process run of `name` (default seed).
std::string InProcessHashLine(const std::string& name) {
  const core::Scenario s = loader::LoadScenarioFile(Scenario(name));
  core::RunOptions options;
  options.keep_states = false;
  return "state hash: " + Hex(core::RunInProcess(s, s.default_seed, options).outcome.state_hash);
}

TEST(CliRun, DistributedRunPrintsTheInProcessHash) {
  constexpr int kDomain = UAVSIM_DOMAIN_CLI_RUN_HASH;
  const std::string hash_line = InProcessHashLine("s2_head_on");
  const std::set<std::string> before = ShmSnapshot();
  Launcher run("cli_run_hash", {Scenario("s2_head_on"), "--domain", std::to_string(kDomain)});
  ASSERT_TRUE(run.proc->WaitFor(60.0));
  EXPECT_EQ(run.proc->exit_code(), 0) << run.err();
  EXPECT_NE(run.out().find(hash_line), std::string::npos) << run.out();
  EXPECT_TRUE(ProcessesOnDomain(kDomain).empty());
  EXPECT_TRUE(NewPortFilesOf(kDomain, before).empty()) << Joined(NewPortFilesOf(kDomain, before));
}

// From --local-discovery-server-from agents on, the launcher starts a
// Discovery Server of its own on 127.0.0.1, every child discovers through
// it, the hash is the in-process one and the server is gone afterwards.
TEST(CliRun, LargeRunDiscoversThroughADiscoveryServerOfItsOwn) {
  constexpr int kDomain = UAVSIM_DOMAIN_CLI_RUN_LOCAL_DS;
  const std::string hash_line = InProcessHashLine("s3_concentric");
  Launcher run("cli_run_local_ds",
               {Scenario("s3_concentric"), "--domain", std::to_string(kDomain), "--local-discovery-server-from", "3"});
  ASSERT_TRUE(run.proc->WaitFor(60.0));
  EXPECT_EQ(run.proc->exit_code(), 0) << run.err();
  EXPECT_NE(run.err().find("3 agent processes on DDS domain " + std::to_string(kDomain) +
                           " (fast, Discovery Server on 127.0.0.1:"),
            std::string::npos)
      << run.err();
  EXPECT_NE(run.out().find(hash_line), std::string::npos) << run.out();
  EXPECT_TRUE(ProcessesOnDomain(kDomain).empty());
  // Below the threshold: multicast discovery, as before.
  Launcher small("cli_run_local_ds_below", {Scenario("s3_concentric"), "--domain", std::to_string(kDomain),
                                            "--local-discovery-server-from", "4"});
  ASSERT_TRUE(small.proc->WaitFor(60.0));
  EXPECT_EQ(small.proc->exit_code(), 0) << small.err();
  EXPECT_EQ(small.err().find("Discovery Server"), std::string::npos) << small.err();
  EXPECT_NE(small.out().find(hash_line), std::string::npos) << small.out();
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
  EXPECT_NE(run.out().find("\noutcome: s2_head_on seed 1: 139 steps"), std::string::npos) << run.out();
  EXPECT_NE(run.out().find("\nstate hash: " + Hex(reference.outcome.state_hash) + "\n"), std::string::npos)
      << run.out();
  EXPECT_NE(run.out().find("\nwall time: "), std::string::npos) << run.out();
}

TEST(CliRun, SigtermStopsEveryChildAndCleansShm) {
  constexpr int kDomain = UAVSIM_DOMAIN_CLI_RUN_SIGTERM;
  const std::set<std::string> before = ShmSnapshot();
  Launcher run("cli_run_sigterm",
               {Scenario("s3_concentric"), "--domain", std::to_string(kDomain), "--realtime", "--speed", "2"});
  ASSERT_TRUE(WaitForText(run.dir + "/stderr", "uavsim: step", 20.0)) << run.err();
  EXPECT_EQ(ProcessesOnDomain(kDomain).size(), 6u);  // uavsim, world, monitor, 3 agents
  run.proc->Signal(SIGTERM);
  ASSERT_TRUE(run.proc->WaitFor(15.0)) << "launcher still running 15 s after SIGTERM";
  EXPECT_EQ(run.proc->exit_code(), 130) << run.err();
  EXPECT_TRUE(ProcessesOnDomain(kDomain).empty()) << "orphans left";
  EXPECT_TRUE(NewPortFilesOf(kDomain, before).empty()) << Joined(NewPortFilesOf(kDomain, before));
}

// Flaky before (failed once in a full `ctest -j2`): the check below counted
// every fast_datasharing_ file whose guid prefix holds the victim's pid,
// including files left in the shared /dev/shm by an earlier SIGKILLed
// process of another test (e.g. the monitors the restart test kills) that
// happened to have the same pid -- pids wrap at pid_max (32768 here) within
// a full run. The launcher rightly keeps such files (they are not new, so
// not provably its children's); the test now judges by the same rule.
TEST(CliRun, KilledAgentLeavesNoShmFiles) {
  constexpr int kDomain = UAVSIM_DOMAIN_CLI_RUN_AGENT_KILLED;
  const std::set<std::string> before = ShmSnapshot();
  Launcher run("cli_run_agent_killed",
               {Scenario("s3_concentric"), "--domain", std::to_string(kDomain), "--realtime", "--speed", "10"});
  ASSERT_TRUE(WaitForText(run.dir + "/stderr", "uavsim: step", 20.0)) << run.err();
  int victim = -1;
  for (int pid : ProcessesOnDomain(kDomain)) {
    if (ReadFile("/proc/" + std::to_string(pid) + "/cmdline").find("uavsim-agent") != std::string::npos) victim = pid;
  }
  ASSERT_GT(victim, 0);
  ::kill(victim, SIGKILL);
  ASSERT_TRUE(run.proc->WaitFor(30.0));
  EXPECT_EQ(run.proc->exit_code(), 0) << run.err();
  EXPECT_NE(run.out().find(", 1 lost,"), std::string::npos) << run.out();
  EXPECT_TRUE(ProcessesOnDomain(kDomain).empty());
  EXPECT_TRUE(NewPortFilesOf(kDomain, before).empty()) << Joined(NewPortFilesOf(kDomain, before));
  EXPECT_TRUE(NewDataSharingFilesOf(victim, before).empty()) << Joined(NewDataSharingFilesOf(victim, before));
}

}  // namespace
}  // namespace uavsim::itest
