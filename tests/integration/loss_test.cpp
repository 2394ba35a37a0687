// Message loss: every process of the run (world, agents, monitor) sends over
// Fast DDS's UDPv4 test transport (--loss-percent: each datagram dropped at
// random with that probability, dds/lossy_transport.hpp; no shared memory,
// no data-sharing). Reliable QoS repairs the losses: the run gives the state
// hash of the loss-free (in-process) run and the monitor's record is whole.
// Domains: tests/domains.cmake (LOSS_*).
#include <cinttypes>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "tests/integration/process_harness.hpp"

namespace uavsim::itest {
namespace {

void LossyRun(const std::string& name, int percent, int domain) {
  const core::Scenario scenario = loader::LoadScenarioFile(Scenario(name));
  const core::RunResult reference = core::RunInProcess(scenario, scenario.default_seed);
  const long separation_rows = SeparationRows(scenario, reference);
  const std::vector<std::string> loss{"--loss-percent", std::to_string(percent)};
  Nodes nodes("loss_" + name + "_" + std::to_string(percent), domain);
  cli::ChildProcess& monitor = nodes.StartMonitor(loss);
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) nodes.StartAgent(loss);
  std::vector<std::string> world_args{"--monitors", "1", "--join-timeout-s", "30"};
  world_args.insert(world_args.end(), loss.begin(), loss.end());
  cli::ChildProcess& world = nodes.StartWorld(Scenario(name), world_args);
  ASSERT_TRUE(world.WaitFor(100.0)) << "world still running after 100 s";
  EXPECT_EQ(world.exit_code(), 0) << nodes.StderrOf(world);
  const std::string world_err = nodes.StderrOf(world);
  EXPECT_NE(world_err.find("lossy test transport: " + std::to_string(percent) + " %"), std::string::npos) << world_err;
  const auto outcome = OutcomeOf(nodes.StdoutOf(world));
  ASSERT_FALSE(outcome.empty()) << nodes.StdoutOf(world) << world_err;
  EXPECT_EQ(outcome.at("state_hash"), Hex(reference.outcome.state_hash));
  EXPECT_EQ(outcome.at("steps"), std::to_string(reference.outcome.steps));
  EXPECT_EQ(outcome.at("lost"), "0");
  std::printf("%s at %d %% loss: %s s wall, %s steps/s\n", name.c_str(), percent, outcome.at("wall_s").c_str(),
              outcome.at("steps_per_s").c_str());

  EXPECT_TRUE(nodes.WaitAll(20.0)) << "processes still running 20 s after the world";
  EXPECT_EQ(monitor.exit_code(), 0) << nodes.StderrOf(monitor);
  for (cli::ChildProcess* agent : nodes.agents()) EXPECT_EQ(agent->exit_code(), 0) << nodes.StderrOf(*agent);
  // The monitor recorded every step despite the loss (repaired samples).
  const record::RecordReader reader(nodes.record_path());
  const std::int64_t id = RecordRunOf(reader, outcome.at("run"));
  ASSERT_TRUE(reader.Run(id).outcome);
  EXPECT_EQ(reader.Run(id).outcome->state_hash, Hex(reference.outcome.state_hash));
  EXPECT_EQ(reader.HashOfStates(id), reference.outcome.state_hash);
  EXPECT_TRUE(reader.Gaps(id).empty()) << "monitor:\n" << nodes.StderrOf(monitor);
  EXPECT_EQ(static_cast<long>(reader.Separations(id).size()), separation_rows);
}

TEST(MessageLoss, S1IntersectionAt1PercentSameHash) { LossyRun("s1_intersection", 1, UAVSIM_DOMAIN_LOSS_S1_1); }
TEST(MessageLoss, S1IntersectionAt5PercentSameHash) { LossyRun("s1_intersection", 5, UAVSIM_DOMAIN_LOSS_S1_5); }
TEST(MessageLoss, S2HeadOnAt1PercentSameHash) { LossyRun("s2_head_on", 1, UAVSIM_DOMAIN_LOSS_S2_1); }
TEST(MessageLoss, S3ConcentricAt1PercentSameHash) { LossyRun("s3_concentric", 1, UAVSIM_DOMAIN_LOSS_S3_1); }
TEST(MessageLoss, S2HeadOnAt5PercentSameHash) { LossyRun("s2_head_on", 5, UAVSIM_DOMAIN_LOSS_S2_5); }
TEST(MessageLoss, S3ConcentricAt5PercentSameHash) { LossyRun("s3_concentric", 5, UAVSIM_DOMAIN_LOSS_S3_5); }

}  // namespace
}  // namespace uavsim::itest
