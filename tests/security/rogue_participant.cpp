// uavsim-rogue: a participant that tries to take part in a run it does not
// belong to (tests/security/dds_security_test.sh). It announces itself as an
// idle agent on uavsim/join and, every 20 ms, writes plausible (finite) states
// for agents 0..3 at the step after the last tick it saw, with that tick's run
// id. On SIGINT/SIGTERM or after --duration-s it prints one line with what it
// achieved:
//   rogue: ticks=T assigns_to_me=A assigns_seen=S states_seen=R states_written=W
//          matched join_writer=.. state_writer=.. tick_reader=.. assign_reader=.. state_reader=..
// (matched: the most remote endpoints each of its endpoints matched at any time)
// Without DDS-Security on the domain every count grows; against a secured
// domain with a certificate of another CA (or none) all stay 0. Its own
// endpoints (its state writer matches its own state reader) are not counted.
// With --exit-on-assign it leaves as soon as the world assigns it a slot
// (so that an unsecured control run does not wait for it). With --tick-writer
// it also writes shutdown ticks every 20 ms. If the local permissions refuse
// one of its writers it prints "rogue: denied: ..." and exits 3.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "dds/dds_error.hpp"
#include "dds/node_support.hpp"
#include "dds/participant.hpp"
#include "dds/profiles.hpp"
#include "dds/topics.hpp"

namespace uavsim {
namespace {

struct Counts {
  std::uint64_t ticks = 0, assigns_to_me = 0, assigns_seen = 0, states_seen = 0, states_written = 0;
  // Most remote endpoints matched at any time: join writer, state writer,
  // tick, assign and state readers.
  std::array<int, 5> matched{};
};

constexpr int kExitDenied = 3;

int Run(const dds::NodeOptions& node, double duration_s, bool exit_on_assign, bool tick_writer_wanted) {
  auto log = dds::MakeLogger("rogue", node.log_level);
  dds::Wakeup wakeup;
  dds::StopSignal stop(wakeup);
  dds::LoadProfiles(dds::ResolveProfilesPath(node.profiles));
  dds::Participant participant(node, "rogue", *log);
  dds::TickReader ticks(participant, dds::kTickTopic, &wakeup);
  dds::AssignReader assigns(participant, dds::kAssignTopic, &wakeup);
  dds::StateReader states(participant, dds::kStateTopic, &wakeup);
  // Access-Permissions refuses to create a writer the identity may not have:
  // say which and leave.
  std::unique_ptr<dds::StateWriter> state_writer_owner;
  std::unique_ptr<dds::TickWriter> tick_writer;
  try {
    state_writer_owner = std::make_unique<dds::StateWriter>(participant, dds::kStateTopic, &wakeup);
    if (tick_writer_wanted) tick_writer = std::make_unique<dds::TickWriter>(participant, dds::kTickTopic, &wakeup);
  } catch (const dds::DdsError& e) {
    std::printf("rogue: denied: %s\n", e.what());
    std::fflush(stdout);
    return kExitDenied;
  }
  dds::StateWriter& state_writer = *state_writer_owner;
  dds::JoinWriter join_writer(participant, dds::kJoinTopic, &wakeup);

  const std::string instance_id = dds::MakeInstanceId();
  wire::Join j;
  j.instance_id(instance_id);
  j.role(wire::ROLE_AGENT);
  j.host(dds::HostName());
  j.pid(static_cast<std::uint32_t>(::getpid()));
  j.requested_slot(-1);
  j.idle(true);
  join_writer.Write(j);
  log->info("announced as {}", instance_id);

  Counts c;
  const std::string own = participant.prefix();
  const auto others = [&own](const dds::MatchSet& m) { return m.count() - (m.Has(own) ? 1 : 0); };
  std::uint64_t run_id = 1, step = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
  bool assigned = false;
  while (!stop.requested() && std::chrono::steady_clock::now() < deadline && !(assigned && exit_on_assign)) {
    ticks.TakeAll([&](const wire::Tick& t, const eprosima::fastdds::dds::SampleInfo& info) {
      if (dds::PrefixOf(info.publication_handle) == own) return;  // its own shutdown ticks
      ++c.ticks;
      if (t.run_id() != 0) run_id = t.run_id();
      step = std::max<std::uint64_t>(step, t.step());
    });
    assigns.TakeAll([&](const wire::Assign& a, const eprosima::fastdds::dds::SampleInfo&) {
      ++c.assigns_seen;
      if (a.instance_id() == instance_id) {
        ++c.assigns_to_me;
        assigned = true;
        log->warn("assigned slot {} of run {:016x}", a.slot(), a.run_id());
      }
    });
    // Its own state writer matches its own reader: count the others only.
    states.TakeAll([&](const wire::State&, const eprosima::fastdds::dds::SampleInfo& info) {
      if (dds::PrefixOf(info.publication_handle) != own) ++c.states_seen;
    });
    for (std::uint32_t id = 0; id < 4; ++id) {
      wire::State s;
      s.agent_id(id);
      s.run_id(run_id);
      s.step(step + 1);
      s.position_enu_m(wire::Vec3());
      s.position_enu_m().x(1234.5);
      s.position_enu_m().y(-987.25);
      s.position_enu_m().z(42.0);
      s.status(0);
      state_writer.Write(s);
      ++c.states_written;
    }
    if (tick_writer) {
      // The worst a tick writer can do: tell every process to exit.
      wire::Tick t;
      t.command(wire::TICK_SHUTDOWN);
      tick_writer->Write(t);
    }
    const std::array<int, 5> now{others(join_writer.matched()), others(state_writer.matched()), others(ticks.matched()),
                                 others(assigns.matched()), others(states.matched())};
    for (std::size_t i = 0; i < now.size(); ++i) c.matched[i] = std::max(c.matched[i], now[i]);
    // Every 20 ms, whatever wakes us up (its own states do).
    const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    while (!stop.requested() && std::chrono::steady_clock::now() < next) wakeup.WaitUntil(next);
  }
  std::printf(
      "rogue: ticks=%llu assigns_to_me=%llu assigns_seen=%llu states_seen=%llu states_written=%llu "
      "matched join_writer=%d state_writer=%d tick_reader=%d assign_reader=%d state_reader=%d\n",
      static_cast<unsigned long long>(c.ticks), static_cast<unsigned long long>(c.assigns_to_me),
      static_cast<unsigned long long>(c.assigns_seen), static_cast<unsigned long long>(c.states_seen),
      static_cast<unsigned long long>(c.states_written), c.matched[0], c.matched[1], c.matched[2], c.matched[3],
      c.matched[4]);
  std::fflush(stdout);
  return 0;
}

}  // namespace
}  // namespace uavsim

int main(int argc, char** argv) {
  uavsim::dds::NodeOptions node;
  double duration_s = 60.0;
  bool exit_on_assign = false;
  bool tick_writer = false;
  CLI::App app{"uavsim-rogue: tries to join and inject states (security tests)"};
  app.failure_message(CLI::FailureMessage::help);
  uavsim::dds::AddNodeOptions(app, node);
  app.add_option("--duration-s", duration_s, "leave after this long")->check(CLI::PositiveNumber);
  app.add_flag("--exit-on-assign", exit_on_assign, "leave once the world assigns this process a slot");
  app.add_flag("--tick-writer", tick_writer, "also write shutdown ticks (exit 3 if the permissions deny it)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  try {
    return uavsim::Run(node, duration_s, exit_on_assign, tick_writer);
  } catch (const uavsim::dds::ProfileError& e) {
    std::fprintf(stderr, "uavsim-rogue: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavsim-rogue: %s\n", e.what());
    return 1;
  }
}
