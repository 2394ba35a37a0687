// The distributed run (world + one process per agent + monitor, real DDS on
// a domain of its own) gives the state hash of core::RunInProcess, bit for
// bit, for the paper scenarios S1, S2, S3 with their default seed.
#include <cinttypes>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "tests/integration/process_harness.hpp"

namespace uavsim::itest {
namespace {

void ExpectSameHash(const std::string& name, int domain) {
  const core::Scenario scenario = loader::LoadScenarioFile(Scenario(name));
  const core::RunResult reference = core::RunInProcess(scenario, scenario.default_seed);
  const long separation_rows = SeparationRows(scenario, reference);

  Nodes nodes("determinism_" + name, domain);
  cli::ChildProcess& monitor = nodes.StartMonitor();
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) nodes.StartAgent();
  cli::ChildProcess& world = nodes.StartWorld(Scenario(name), {"--monitors", "1", "--join-timeout-s", "20"});
  ASSERT_TRUE(world.WaitFor(60.0)) << "world still running after 60 s";
  EXPECT_EQ(world.exit_code(), 0) << nodes.StderrOf(world);
  const auto outcome = OutcomeOf(nodes.StdoutOf(world));
  ASSERT_FALSE(outcome.empty()) << nodes.StdoutOf(world) << nodes.StderrOf(world);
  EXPECT_EQ(outcome.at("state_hash"), Hex(reference.outcome.state_hash));
  EXPECT_EQ(outcome.at("steps"), std::to_string(reference.outcome.steps));
  EXPECT_EQ(outcome.at("collisions"), std::to_string(reference.outcome.collisions));
  EXPECT_EQ(outcome.at("lost"), "0");

  // Agents and monitor leave on the world's shutdown command.
  EXPECT_TRUE(nodes.WaitAll(10.0)) << "processes still running 10 s after the world";
  // Each agent took its own assignment and no other: its reader filters on
  // its instance id (the world's writer also evaluates that filter).
  for (cli::ChildProcess* a : nodes.agents()) {
    const std::string err = nodes.StderrOf(*a);
    EXPECT_NE(err.find("assigned slot"), std::string::npos) << err;
    EXPECT_EQ(err.find("passed this agent's instance filter"), std::string::npos) << err;
  }
  EXPECT_EQ(monitor.exit_code(), 0) << nodes.StderrOf(monitor);
  // The monitor's record: complete, every state bit for bit, one separation
  // row per pair active at each step, as the reference run's states give.
  const record::RecordReader reader(nodes.record_path());
  const std::int64_t id = RecordRunOf(reader, outcome.at("run"));
  const record::RunRow run = reader.Run(id);
  EXPECT_EQ(run.status, "complete");
  ASSERT_TRUE(run.outcome);
  EXPECT_EQ(run.outcome->state_hash, Hex(reference.outcome.state_hash));
  EXPECT_EQ(reader.HashOfStates(id), reference.outcome.state_hash);
  EXPECT_TRUE(reader.Gaps(id).empty());
  EXPECT_EQ(static_cast<long>(reader.Separations(id).size()), separation_rows);
}

// Domain ids come from tests/domains.cmake (uavsim run picks 1..99).
TEST(DistributedDeterminism, S1IntersectionMatchesInProcess) {
  ExpectSameHash("s1_intersection", UAVSIM_DOMAIN_DETERMINISM_S1);
}
TEST(DistributedDeterminism, S2HeadOnMatchesInProcess) { ExpectSameHash("s2_head_on", UAVSIM_DOMAIN_DETERMINISM_S2); }
TEST(DistributedDeterminism, S3ConcentricMatchesInProcess) {
  ExpectSameHash("s3_concentric", UAVSIM_DOMAIN_DETERMINISM_S3);
}

}  // namespace
}  // namespace uavsim::itest

namespace uavsim::itest {
namespace {

// Monte Carlo: the same agent processes serve several perturbed runs in a
// row (seed, seed+1, ...), each matching the in-process run of its seed.
TEST(DistributedDeterminism, LongLivedAgentsServePerturbedRunsInARow) {
  const core::Scenario scenario = loader::LoadScenarioFile(Scenario("s3_concentric"));
  Nodes nodes("determinism_montecarlo", UAVSIM_DOMAIN_DETERMINISM_MONTECARLO);
  nodes.StartMonitor();
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) nodes.StartAgent();
  cli::ChildProcess& world =
      nodes.StartWorld(Scenario("s3_concentric"), {"--monitors", "1", "--runs", "3", "--perturb", "--seed", "7"});
  ASSERT_TRUE(world.WaitFor(60.0));
  ASSERT_EQ(world.exit_code(), 0) << nodes.StderrOf(world);
  const std::string out = nodes.StdoutOf(world);
  core::RunOptions options;
  options.keep_states = false;
  options.perturb = true;
  for (std::uint64_t seed = 7; seed < 10; ++seed) {
    const auto reference = core::RunInProcess(scenario, seed, options);
    EXPECT_NE(out.find("seed=" + std::to_string(seed) + " "), std::string::npos) << out;
    EXPECT_NE(out.find("state_hash=" + Hex(reference.outcome.state_hash)), std::string::npos) << "seed " << seed << "\n"
                                                                                              << out;
  }
  EXPECT_TRUE(nodes.WaitAll(10.0));
}

}  // namespace
}  // namespace uavsim::itest
