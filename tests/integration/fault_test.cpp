// Faults with real processes: an agent killed with SIGKILL mid-run is
// declared lost within the deadline and the run completes with the others;
// an agent that leaves is the only one lost, however many are pending;
// a killed world makes agents and monitor exit by themselves; a bad scenario
// and missing agents fail the world cleanly.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/integration/process_harness.hpp"

namespace uavsim::itest {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// S3 in real time at 10x: 35 s simulated last 3.5 s of wall time.
std::vector<std::string> SlowRun() {
  return {"--monitors", "1", "--mode", "realtime", "--speed", "10", "--lost-deadline-s", "2", "--join-timeout-s", "20"};
}

struct S3Run {
  cli::ChildProcess& world;
  cli::ChildProcess& monitor;
};

// A monitor, three agents and a world flying S3 slowly (SlowRun), 0.8 s
// into the run (a failed start is an EXPECT failure: check HasFailure).
S3Run StartS3IntoTheRun(Nodes& nodes) {
  cli::ChildProcess& monitor = nodes.StartMonitor();
  for (int i = 0; i < 3; ++i) nodes.StartAgent();
  cli::ChildProcess& world = nodes.StartWorld(Scenario("s3_concentric"), SlowRun());
  EXPECT_TRUE(WaitForText(nodes.dir() + "/world-4.err", "started", 20.0)) << nodes.StderrOf(world);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // well into the run
  return {world, monitor};
}

TEST(Faults, KilledAgentIsDeclaredLostAndTheRunCompletes) {
  Nodes nodes("fault_agent_killed", UAVSIM_DOMAIN_FAULT_AGENT_KILLED);
  const S3Run run = StartS3IntoTheRun(nodes);
  ASSERT_FALSE(::testing::Test::HasFailure());
  cli::ChildProcess& world = run.world;
  cli::ChildProcess& monitor = run.monitor;
  const std::string world_err = nodes.dir() + "/world-4.err";
  cli::ChildProcess* victim = nodes.agents().front();
  const auto killed_at = Clock::now();
  victim->Signal(SIGKILL);
  ASSERT_TRUE(WaitForText(world_err, "declared lost", 5.0)) << nodes.StderrOf(world);
  const double detect_s = SecondsSince(killed_at);
  // Deadline 2 s; 1 s of slack for log polling and scheduling on a loaded
  // 2-core CI machine (the participant lease, 30 s, would fail this).
  EXPECT_LE(detect_s, 2.0 + 1.0) << "lost after " << detect_s << " s";
  std::printf("[ info     ] agent declared lost %.3f s after SIGKILL\n", detect_s);

  ASSERT_TRUE(world.WaitFor(30.0));
  EXPECT_EQ(world.exit_code(), 0) << nodes.StderrOf(world);
  const auto outcome = OutcomeOf(nodes.StdoutOf(world));
  ASSERT_FALSE(outcome.empty());
  EXPECT_EQ(outcome.at("lost"), "1");
  // The two others fly on to their way-points; the lost one never arrives.
  EXPECT_EQ(outcome.at("end"), "no_active_agents");
  EXPECT_TRUE(nodes.WaitAll(10.0));
  EXPECT_EQ(monitor.exit_code(), 0);
  const record::RecordReader reader(nodes.record_path());
  const std::int64_t id = RecordRunOf(reader, outcome.at("run"));
  const std::vector<core::Event> events = reader.Events(id);
  EXPECT_EQ(std::count_if(events.begin(), events.end(),
                          [](const core::Event& e) { return e.type == core::EventType::kLost; }),
            1);
  const std::optional<record::MonitorNotes> notes = reader.Notes(id);
  ASSERT_TRUE(notes);
  EXPECT_EQ(notes->agents_lost, 1u);
  EXPECT_EQ(reader.Run(id).status, "complete");
}

// An agent that leaves mid-run (SIGTERM: a clean exit, its participant gone
// at once) is the only one lost: at the next tick the other agents are still
// pending when the world sees it gone, and they fly on. (Before, the first
// gone participant ended the wait for every agent still pending, and all
// three were lost.)
TEST(Faults, AgentThatLeavesIsTheOnlyOneLost) {
  Nodes nodes("fault_agent_left", UAVSIM_DOMAIN_FAULT_AGENT_LEFT);
  const S3Run run = StartS3IntoTheRun(nodes);
  ASSERT_FALSE(::testing::Test::HasFailure());
  cli::ChildProcess& world = run.world;
  cli::ChildProcess& monitor = run.monitor;
  cli::ChildProcess* leaving = nodes.agents()[1];
  leaving->Signal(SIGTERM);

  ASSERT_TRUE(world.WaitFor(30.0));
  EXPECT_EQ(world.exit_code(), 0) << nodes.StderrOf(world);
  const auto outcome = OutcomeOf(nodes.StdoutOf(world));
  ASSERT_FALSE(outcome.empty());
  EXPECT_EQ(outcome.at("lost"), "1") << nodes.StderrOf(world);
  EXPECT_EQ(outcome.at("end"), "no_active_agents");
  EXPECT_TRUE(nodes.WaitAll(10.0));
  EXPECT_EQ(monitor.exit_code(), 0);
  for (cli::ChildProcess* a : nodes.agents()) {
    if (a == leaving) continue;
    EXPECT_EQ(a->exit_code(), 0) << nodes.StderrOf(*a);
  }
}

TEST(Faults, AgentsAndMonitorExitWhenTheWorldIsKilled) {
  Nodes nodes("fault_world_killed", UAVSIM_DOMAIN_FAULT_WORLD_KILLED);
  nodes.StartMonitor();
  for (int i = 0; i < 3; ++i) nodes.StartAgent();
  cli::ChildProcess& world = nodes.StartWorld(Scenario("s3_concentric"), SlowRun());
  ASSERT_TRUE(WaitForText(nodes.dir() + "/world-4.err", "started", 20.0)) << nodes.StderrOf(world);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto killed_at = Clock::now();
  world.Signal(SIGKILL);
  ASSERT_TRUE(nodes.WaitAll(8.0)) << "agents or monitor still running 8 s after the world was killed";
  const double gone_s = SecondsSince(killed_at);
  EXPECT_LE(gone_s, 5.0);
  std::printf("[ info     ] agents and monitor gone %.3f s after the world's SIGKILL\n", gone_s);
  for (cli::ChildProcess* a : nodes.agents()) {
    EXPECT_EQ(a->exit_code(), 3) << nodes.StderrOf(*a);
    EXPECT_NE(nodes.StderrOf(*a).find("world lost"), std::string::npos);
  }
}

TEST(Faults, BadScenarioExitsWithCode2BeforeAnyParticipant) {
  Nodes nodes("fault_bad_scenario", UAVSIM_DOMAIN_FAULT_BAD_SCENARIO);
  const std::string bad = nodes.dir() + "/bad.yaml";
  std::ofstream(bad) << "name: bad\ndt_s: -1\nagents: []\nbogus_key: 3\n";
  cli::ChildProcess& world = nodes.StartWorld(bad);
  ASSERT_TRUE(world.WaitFor(10.0));
  EXPECT_EQ(world.exit_code(), 2);
  EXPECT_NE(nodes.StderrOf(world).find("bad.yaml"), std::string::npos) << nodes.StderrOf(world);
}

TEST(Faults, JoinTimeoutSaysHowManyJoined) {
  Nodes nodes("fault_join_timeout", UAVSIM_DOMAIN_FAULT_JOIN_TIMEOUT);
  nodes.StartAgent();
  cli::ChildProcess& world = nodes.StartWorld(Scenario("s3_concentric"), {"--join-timeout-s", "2"});
  ASSERT_TRUE(world.WaitFor(15.0));
  EXPECT_EQ(world.exit_code(), 4);
  EXPECT_NE(nodes.StdoutOf(world).find("join-failed agents=1/3"), std::string::npos) << nodes.StdoutOf(world);
  EXPECT_TRUE(nodes.WaitAll(5.0)) << "the agent should leave on the world's shutdown command";
}

}  // namespace
}  // namespace uavsim::itest
