// A rogue participant for the rogue-input test: joins a run's DDS domain with
// the project's own endpoints, follows the world's ticks, and for each tick
// (from step 3, up to --rounds ticks) publishes state samples that the world,
// the agents and the monitor must reject: a NaN and an infinite value, a
// wrong run id, a stale and a future step, an unknown agent id, a copy of a
// real agent's key (a plausible state of agent k from a participant that is
// not slot k's), and a tick whose active set is far longer than the run has
// agents (State has no sequence field; Tick.active is the unbounded one).
// Prints its participant prefix and what it sent; exit 0 once it sent at
// least one round, 1 if the run ended (or --timeout-s passed) before that.
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/guid.hpp"
#include "dds/node_support.hpp"
#include "dds/participant.hpp"
#include "dds/profiles.hpp"
#include "dds/topics.hpp"

namespace uavsim {
namespace {

struct Sent {
  std::map<std::string, int> by_kind;
  void Add(const char* kind) { ++by_kind[kind]; }
};

int RogueMain(int argc, char** argv) {
  dds::NodeOptions node;
  int rounds = 40;
  double timeout_s = 60.0;
  std::uint32_t oversized = 20000;
  CLI::App app{"rogue publisher for the rogue-input integration test"};
  dds::AddNodeOptions(app, node);
  app.add_option("--rounds", rounds, "ticks to answer with bad samples")->check(CLI::PositiveNumber);
  app.add_option("--timeout-s", timeout_s, "give up after this long")->check(CLI::PositiveNumber);
  app.add_option("--oversized", oversized, "entries of the oversized tick's active set");
  CLI11_PARSE(app, argc, argv);

  auto log = dds::MakeLogger("rogue", node.log_level);
  dds::LoadProfiles(dds::ResolveProfilesPath(node.profiles));
  dds::Participant participant(node, "rogue", *log);
  dds::TickReader ticks(participant, dds::kTickTopic);
  dds::StateReader states(participant, dds::kStateTopic);
  dds::StateWriter state_writer(participant, dds::kStateTopic);
  dds::TickWriter tick_writer(participant, dds::kTickTopic);
  dds::StepsWriter steps_writer(participant, dds::kStepsTopic);
  std::printf("rogue participant %s\n", participant.prefix().c_str());
  std::fflush(stdout);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::map<std::uint32_t, wire::State> real;  // latest real state per agent id
  std::uint64_t run_id = 0;
  std::uint64_t last_step = ~0ULL;
  std::uint32_t agents = 1;
  int done = 0;
  bool ended = false;
  Sent sent;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  while (!ended && std::chrono::steady_clock::now() < deadline) {
    std::optional<wire::Tick> fresh;
    ticks.TakeAll([&](const wire::Tick& t, const eprosima::fastdds::dds::SampleInfo&) {
      if (t.command() != wire::TICK_STEP) {
        if (run_id != 0 || t.command() == wire::TICK_SHUTDOWN) ended = true;
        return;
      }
      if (t.active().size() > 1000) return;  // our own oversized tick, looped back
      run_id = t.run_id();
      if (t.step() != last_step) fresh = t;
    });
    states.TakeAll([&](const wire::State& s, const eprosima::fastdds::dds::SampleInfo& info) {
      if (dds::PrefixOf(info.publication_handle) == participant.prefix()) return;
      real[s.agent_id()] = s;
      agents = std::max<std::uint32_t>(agents, s.agent_id() + 1);
    });
    if (fresh && fresh->step() >= 3 && done < rounds && !real.empty()) {
      const std::uint64_t k = fresh->step();
      last_step = k;
      const std::uint32_t victim = static_cast<std::uint32_t>(done) % agents;
      wire::State base = real.count(victim) ? real[victim] : real.begin()->second;
      base.agent_id(victim);
      base.run_id(run_id);
      base.step(k + 1);
      auto send = [&](wire::State s, const char* kind) {
        state_writer.Write(s);
        // The same state forged as the world's record of its step, for a
        // monitor that reads uavsim/steps.
        wire::StepStates forged;
        forged.run_id(s.run_id());
        forged.step(s.step());
        forged.states({s});
        steps_writer.Write(forged);
        sent.Add(kind);
      };
      wire::State s = base;
      s.position_enu_m().x(nan);
      send(s, "non-finite");
      s = base;
      s.velocity_enu_mps().y(inf);
      send(s, "non-finite");
      s = base;
      s.run_id(run_id ^ 0x5a5a5a5a5a5a5a5aULL);
      send(s, "wrong-run");
      s = base;
      s.step(k - 2);
      send(s, "stale-step");
      s = base;
      s.step(k + 1000000);
      send(s, "future-step");
      s = base;
      s.agent_id(1000);
      send(s, "unknown-agent");
      // The real agent's key with a plausible, slightly moved state.
      s = base;
      s.position_enu_m().x(base.position_enu_m().x() + 50.0);
      send(s, "duplicate-key");
      wire::Tick t = *fresh;
      std::vector<std::uint32_t> active(oversized);
      for (std::uint32_t i = 0; i < oversized; ++i) active[i] = i;
      t.active(active);
      tick_writer.Write(t);
      sent.Add("oversized-tick");
      ++done;
    } else if (fresh) {
      last_step = fresh->step();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::printf("rogue rounds %d run %016" PRIx64 " sent", done, run_id);
  for (const auto& kv : sent.by_kind) std::printf(" %s=%d", kv.first.c_str(), kv.second);
  std::printf("\n");
  std::fflush(stdout);
  return done > 0 ? 0 : 1;
}

}  // namespace
}  // namespace uavsim

int main(int argc, char** argv) { return uavsim::RogueMain(argc, argv); }
