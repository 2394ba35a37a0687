// uavsim-agent: one UAV process. See agent_node.hpp.
#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>

#include "agent/agent_node.hpp"
#include "dds/node.hpp"

int main(int argc, char** argv) {
#if defined(M_ARENA_MAX)
  // One malloc arena (glibc). The step runs on Fast DDS's receive thread (the tick
  // listener, agent_node.hpp), whose allocations would otherwise open a
  // second arena: 0.5 MB more resident memory per agent at 64 agents, 1.1 MB
  // at 128 (docs/PERFORMANCE.md section 14). The threads rarely allocate at
  // the same time.
  mallopt(M_ARENA_MAX, 1);
#endif
  uavsim::agent::AgentOptions options;
  CLI::App app{"uavsim-agent: one UAV of a distributed uavsim run"};
  uavsim::dds::AddNodeOptions(app, options.node);
  app.add_option("--slot", options.requested_slot, "agent id to ask the world for (default: any)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--world-timeout-s", options.world_timeout_s, "in a run, exit when no tick came for this long")
      ->check(CLI::PositiveNumber);
  app.add_option("--repair-wait-s", options.repair_wait_s,
                 "on the shutdown command, stay up at most this long until every reader acknowledged our states")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--ready-timeout-s", options.ready_timeout_s,
                 "how long to wait for the other state readers to match before state 0")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--persist", options.persist, "stay up when the world leaves (serve the next world)");
  return uavsim::dds::RunNodeMain("uavsim-agent", app, argc, argv, [&] {
    uavsim::agent::AgentNode node(options);
    return node.Run();
  });
}
