// uavsim-world: the clock of a distributed run. See world_node.hpp.
// Exit codes (dds/exit_codes.hpp): 0 run(s) completed (collisions are an
// outcome), 1 error, 2 usage or configuration error (before any participant
// exists), 4 not enough agents joined in time, 5 a run could not start, 130 signal.
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>

#include "dds/node.hpp"
#include "loader/scenario_loader.hpp"
#include "world/world_node.hpp"

int main(int argc, char** argv) {
  using uavsim::world::WorldOptions;
  WorldOptions options;
  std::string scenario_path;
  std::optional<std::uint64_t> seed;
  std::optional<std::uint32_t> agents;
  std::string mode = "fast";
  CLI::App app{"uavsim-world: runs a scenario in lockstep with uavsim-agent processes over DDS"};
  uavsim::dds::AddNodeOptions(app, options.node);
  app.add_option("scenario", scenario_path, "scenario YAML file")->required();  // the loader checks it
  app.add_option("--seed", seed, "run seed (default: the scenario's seed)")->check(CLI::NonNegativeNumber);
  app.add_option("--runs", options.runs, "runs in a row, seeds seed, seed+1, ...")->check(CLI::PositiveNumber);
  app.add_flag("--perturb", options.perturb, "apply the scenario's Monte-Carlo perturbation");
  app.add_option("--agents", agents,
                 "agent processes (default: the scenario's agent count; fewer flies the "
                 "first N agents of the scenario)")
      ->check(CLI::PositiveNumber);
  app.add_option("--monitors", options.monitors, "monitors to wait for before starting");
  app.add_option("--mode", mode, "fast (as fast as the barrier allows) or realtime (paced at dt/speed)")
      ->check(CLI::IsMember({"fast", "realtime"}));
  app.add_option("--speed", options.speed, "real-time factor")->check(CLI::PositiveNumber);
  app.add_option("--join-timeout-s", options.join_timeout_s, "wait this long for the agents")
      ->check(CLI::PositiveNumber);
  app.add_option("--start-timeout-s", options.start_timeout_s,
                 "give up on the agents whose state 0 has not come when none came for this long")
      ->check(CLI::PositiveNumber);
  app.add_option("--repair-wait-s", options.repair_wait_s,
                 "before the shutdown command, wait at most this long until the monitors acknowledged every step")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--lost-deadline-s", options.lost_deadline_s,
                 "declare an agent lost after this silence while steps are fast (the deadline's floor)")
      ->check(CLI::PositiveNumber);
  app.add_option("--lost-deadline-factor", options.lost_deadline_factor,
                 "under load the deadline is this many times the slowest of the last 64 steps")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--lost-deadline-max-s", options.lost_deadline_max_s, "the deadline never exceeds this")
      ->check(CLI::PositiveNumber);
  std::string delivery = "hub";
  app.add_option("--delivery", delivery,
                 "how agents get the states they sense: hub (the tick carries the snapshot, N deliveries a step) "
                 "or p2p (every agent reads every state, N^2)")
      ->check(CLI::IsMember({"hub", "p2p"}));
  app.add_flag("--keep-agents", options.keep_agents, "do not send the shutdown command at exit");
  app.add_flag("--progress", options.progress, "print 'progress STEP TOTAL' lines on stdout");
  return uavsim::dds::RunNodeMain("uavsim-world", app, argc, argv, [&] {
    options.realtime = mode == "realtime";
    options.hub_delivery = delivery == "hub";
    uavsim::core::Scenario scenario;
    try {
      scenario = uavsim::loader::LoadScenarioFile(scenario_path);
    } catch (const uavsim::loader::ConfigError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return uavsim::dds::kExitUsage;
    }
    const auto count = static_cast<std::uint32_t>(scenario.agents.size());
    options.agents = agents.value_or(count);
    if (options.agents > count) {
      std::fprintf(stderr, "%s: --agents %u but the scenario has %u agents\n", scenario_path.c_str(), options.agents,
                   count);
      return uavsim::dds::kExitUsage;
    }
    scenario.agents.resize(options.agents);
    options.seed = seed.value_or(scenario.default_seed);
    uavsim::world::WorldNode node(std::move(scenario), options);
    return node.Run();
  });
}
