// Rogue DDS input: a participant that is not part of the run publishes bad
// states (NaN, infinity, wrong run, stale and future steps, unknown agent,
// a real agent's key from the wrong participant) and oversized ticks on the
// run's domain while it runs. World, agents and monitor reject them (counted,
// logged once per source, no crash) and the run's state hash and record are
// those of the in-process run. Domains: tests/domains.cmake (ROGUE_*).
#include <cinttypes>
#include <cstdio>
#include <regex>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "tests/integration/process_harness.hpp"

namespace uavsim::itest {
namespace {

std::size_t Occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

// The line of `text` containing `marker` ("" if none).
std::string LineWith(const std::string& text, const std::string& marker) {
  const auto pos = text.find(marker);
  if (pos == std::string::npos) return "";
  const auto begin = text.rfind('\n', pos);
  const auto end = text.find('\n', pos);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end == std::string::npos ? end : end - begin - 1);
}

void ExpectKinds(const std::string& what, const std::string& line, const std::vector<std::string>& kinds) {
  for (const auto& k : kinds) {
    EXPECT_NE(line.find(k + " "), std::string::npos) << what << " did not count " << k << ": " << line;
  }
}

// `p2p`: the world runs with --delivery p2p (agents read every state, so they
// see and must reject the rogue's states too); otherwise hub delivery, where
// agents read no states and only the rogue's oversized ticks reach them.
// `feed`: the monitor's --state-feed; the rogue forges every bad state both
// on uavsim/state and as the world's uavsim/steps, so either feed meets them.
void RogueRun(const std::string& name, int domain, bool p2p, const std::string& feed = "world") {
  const core::Scenario scenario = loader::LoadScenarioFile(Scenario(name));
  const core::RunResult reference = core::RunInProcess(scenario, scenario.default_seed);
  const long separation_rows = SeparationRows(scenario, reference);

  Nodes nodes("rogue_" + name + (p2p ? "_p2p" : ""), domain);
  cli::ChildProcess& monitor = nodes.StartMonitor({"--state-feed", feed});
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) nodes.StartAgent();
  cli::ChildProcess& rogue = nodes.StartProgram(
      "rogue", UAVSIM_ROGUE, {"--domain", std::to_string(domain), "--rounds", "40", "--timeout-s", "60"});
  // Paced (ticks every dt/10) so the rogue's samples arrive during the run.
  std::vector<std::string> world_args{"--monitors", "1",        "--join-timeout-s", "20",
                                      "--mode",     "realtime", "--speed",          "10"};
  if (p2p) world_args.insert(world_args.end(), {"--delivery", "p2p"});
  cli::ChildProcess& world = nodes.StartWorld(Scenario(name), world_args);
  ASSERT_TRUE(world.WaitFor(60.0)) << "world still running after 60 s";
  EXPECT_EQ(world.exit_code(), 0) << nodes.StderrOf(world);
  ASSERT_TRUE(rogue.WaitFor(20.0)) << "rogue still running";
  const std::string rogue_out = nodes.StdoutOf(rogue);
  EXPECT_EQ(rogue.exit_code(), 0) << rogue_out << nodes.StderrOf(rogue);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(rogue_out, m, std::regex("rogue participant ([0-9a-f]{24})"))) << rogue_out;
  const std::string rogue_prefix = m[1];
  ASSERT_TRUE(std::regex_search(rogue_out, m, std::regex("rogue rounds ([0-9]+)"))) << rogue_out;
  EXPECT_GE(std::stoi(m[1]), 10) << "the rogue answered too few ticks to test anything: " << rogue_out;

  // The run is the in-process run.
  const auto outcome = OutcomeOf(nodes.StdoutOf(world));
  ASSERT_FALSE(outcome.empty()) << nodes.StdoutOf(world) << nodes.StderrOf(world);
  EXPECT_EQ(outcome.at("state_hash"), Hex(reference.outcome.state_hash));
  EXPECT_EQ(outcome.at("steps"), std::to_string(reference.outcome.steps));
  EXPECT_EQ(outcome.at("lost"), "0");
  EXPECT_GT(std::stoul(outcome.at("rejected")), 0u);

  // World: every kind counted, the rogue logged once.
  const std::string world_err = nodes.StderrOf(world);
  ExpectKinds("world", LineWith(world_err, "rejected state samples:"),
              {"non-finite", "wrong-run", "stale-step", "future-step", "unknown-agent", "foreign-writer"});
  EXPECT_EQ(Occurrences(world_err, "sample from " + rogue_prefix), 1u) << world_err;

  EXPECT_TRUE(nodes.WaitAll(15.0)) << "processes still running 15 s after the world";
  // Agents: the oversized ticks counted (and with peer-to-peer delivery the
  // states of every kind); the rogue logged once.
  for (cli::ChildProcess* agent : nodes.agents()) {
    EXPECT_EQ(agent->exit_code(), 0) << nodes.StderrOf(*agent);
    const std::string err = nodes.StderrOf(*agent);
    if (p2p) {
      ExpectKinds(
          "agent", LineWith(err, "rejected samples:"),
          {"non-finite", "wrong-run", "stale-step", "future-step", "unknown-agent", "foreign-writer", "oversized"});
    } else {
      ExpectKinds("agent", LineWith(err, "rejected samples:"), {"oversized"});
    }
    EXPECT_EQ(Occurrences(err, "sample from " + rogue_prefix), 1u) << err;
  }
  // Monitor: the run's record is unchanged; rejects in the summary and the
  // wrong-run states (of no assigned run) counted at exit.
  EXPECT_EQ(monitor.exit_code(), 0) << nodes.StderrOf(monitor);
  const std::string monitor_err = nodes.StderrOf(monitor);
  EXPECT_EQ(Occurrences(monitor_err, "sample from " + rogue_prefix), 1u) << monitor_err;
  ExpectKinds("monitor", LineWith(monitor_err, "rejected samples of no assigned run:"), {"wrong-run"});
  const record::RecordReader reader(nodes.record_path());
  const std::int64_t id = RecordRunOf(reader, outcome.at("run"));
  ASSERT_TRUE(reader.Run(id).outcome);
  EXPECT_EQ(reader.Run(id).outcome->state_hash, Hex(reference.outcome.state_hash));
  EXPECT_EQ(reader.HashOfStates(id), reference.outcome.state_hash);
  const std::optional<record::MonitorNotes> notes = reader.Notes(id);
  ASSERT_TRUE(notes);
  ExpectKinds("monitor", notes->rejected_samples,
              {"non-finite", "future-step", "unknown-agent", "foreign-writer", "oversized"});
  EXPECT_EQ(static_cast<long>(reader.Separations(id).size()), separation_rows);
}

TEST(RogueInput, S2HeadOnRejectsRogueSamplesHashUnchanged) { RogueRun("s2_head_on", UAVSIM_DOMAIN_ROGUE_S2, false); }
TEST(RogueInput, S3ConcentricRejectsRogueSamplesHashUnchanged) {
  // The monitor reads the agents' own states here (the other two: the world's).
  RogueRun("s3_concentric", UAVSIM_DOMAIN_ROGUE_S3, false, "agents");
}
TEST(RogueInput, S2HeadOnPeerToPeerRejectsRogueSamplesHashUnchanged) {
  RogueRun("s2_head_on", UAVSIM_DOMAIN_ROGUE_S2_P2P, true);
}

}  // namespace
}  // namespace uavsim::itest
