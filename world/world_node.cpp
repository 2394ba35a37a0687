#include "world/world_node.hpp"

#include <algorithm>
#include <cstdio>

#include "core/hex.hpp"
#include "core/simulator.hpp"
#include "core/world_report.hpp"
#include "dds/conversions.hpp"
#include "dds/guid.hpp"
#include "dds/profiles.hpp"
#include "dds/validation.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::world {

namespace {

using dds::Seconds;

// Deadlines grow with the loss rate (liveliness and repairs take longer).
WorldOptions Scaled(WorldOptions o) {
  if (const double f = dds::LossTimeoutScale(o.node.loss_percent); f > 1.0) {
    o.lost_deadline_s *= f;
    o.start_timeout_s *= f;
    o.repair_wait_s *= f;
  }
  return o;
}

}  // namespace

WorldNode::WorldNode(core::Scenario scenario, WorldOptions options)
    : scenario_(std::move(scenario)),
      scenario_yaml_(loader::ScenarioToYaml(scenario_)),
      options_(Scaled(std::move(options))),
      node_(options_.node, "world"),
      admission_(node_.log()) {
  if (const double f = node_.loss_scale(); f > 1.0) {
    log().info("{} % loss: deadlines scaled by {:.2f} (agent lost after {:.1f} s, start {:.1f} s)",
               options_.node.loss_percent, f, options_.lost_deadline_s, options_.start_timeout_s);
  }
  dds::Participant& p = node_.participant();
  dds::Wakeup* w = &node_.wakeup();
  // Evaluates every agent's content filter (its own instance id) for as
  // many agents as a world can assign: each assignment goes to its agent
  // (and the monitors, which read them all), not to every agent.
  assign_writer_ = std::make_unique<dds::AssignWriter>(p, dds::kAssignTopic, w, dds::kMaxAssignedAgents);
  tick_writer_ = std::make_unique<dds::TickWriter>(p, dds::kTickTopic, w);
  event_writer_ = std::make_unique<dds::EventWriter>(p, dds::kEventTopic, w);
  outcome_writer_ = std::make_unique<dds::OutcomeWriter>(p, dds::kOutcomeTopic, w);
  steps_writer_ = std::make_unique<dds::StepsWriter>(p, dds::kStepsTopic, w);
  state_reader_ = std::make_unique<dds::StateReader>(p, dds::kStateTopic, w);
  join_reader_ = std::make_unique<dds::JoinReader>(p, dds::kJoinTopic, w);
}

WorldNode::~WorldNode() = default;

bool WorldNode::Reachable(const Peer& peer) const {
  // Agents read assign and tick and write state; monitors read assign, tick,
  // event, outcome and (unless they read the agents' states) steps.
  const std::string& prefix = peer.prefix;
  const bool common = assign_writer_->matched().Has(prefix) && tick_writer_->matched().Has(prefix);
  if (peer.role == wire::ROLE_AGENT) return common && state_reader_->matched().Has(prefix);
  return common && event_writer_->matched().Has(prefix) && outcome_writer_->matched().Has(prefix) &&
         (peer.reads_states || steps_writer_->matched().Has(prefix));
}

bool WorldNode::WaitForPeers(std::vector<Peer>& agents, std::vector<Peer>& monitors) {
  const auto deadline = Clock::now() + Seconds(options_.join_timeout_s);
  for (;;) {
    admission_.Update(*join_reader_);
    agents = admission_.Ready(wire::ROLE_AGENT, [&](const Peer& p) { return Reachable(p); });
    monitors = admission_.Ready(wire::ROLE_MONITOR, [&](const Peer& p) { return Reachable(p); });
    if (agents.size() >= options_.agents && monitors.size() >= options_.monitors) {
      agents.resize(options_.agents);
      return true;
    }
    if (stop().requested() || Clock::now() >= deadline) {
      log().error(
          "{}: {} of {} agents joined and ready ({} announced), {} of {} monitors",
          stop().requested() ? "interrupted" : "join timeout after " + std::to_string(options_.join_timeout_s) + " s",
          agents.size(), options_.agents, admission_.Count(wire::ROLE_AGENT), monitors.size(), options_.monitors);
      std::printf("%s\n", core::FormatReport(core::WorldJoinFailedReport{agents.size(), options_.agents,
                                                                         monitors.size(), options_.monitors})
                              .c_str());
      std::fflush(stdout);
      return false;
    }
    wakeup().WaitUntil(std::min(deadline, Clock::now() + std::chrono::milliseconds(200)));
  }
}

int WorldNode::Run() {
  log().info("scenario '{}': {} agents, dt {} s, {} steps at most; waiting for {} agents and {} monitors on domain {}",
             scenario_.name, scenario_.agents.size(), scenario_.dt_s, scenario_.StepCount(), options_.agents,
             options_.monitors, options_.node.domain_id);
  int rc = dds::kExitOk;
  for (std::uint32_t r = 0; r < options_.runs && rc == dds::kExitOk; ++r) {
    std::vector<Peer> agents, monitors;
    if (!WaitForPeers(agents, monitors)) {
      rc = stop().requested() ? dds::kExitInterrupted : dds::kExitJoinTimeout;
      break;
    }
    rc = RunOnce(options_.seed + r, agents, monitors);
  }
  Shutdown();
  return rc;
}

void WorldNode::PublishTick(std::uint64_t run_id, std::uint64_t k, double time_s,
                            const std::vector<std::uint32_t>& active, wire::TickCommand command,
                            const std::vector<core::SensedAgent>& sensed) {
  wire::Tick t;
  t.run_id(run_id);
  t.step(k);
  t.time_s(time_s);
  t.step_count(scenario_.StepCount());
  t.active(active);
  t.command(command);
  t.sensed(dds::ToWire(sensed));
  tick_writer_->Write(t);
}

void WorldNode::PublishSteps(std::uint64_t run_id, std::uint64_t step) {
  wire::StepStates batch;
  batch.run_id(run_id);
  batch.step(step);
  batch.states(std::move(accepted_));
  accepted_.clear();
  steps_writer_->Write(batch);
}

void WorldNode::PublishEvents(std::uint64_t run_id, const std::vector<core::Event>& events) {
  for (const auto& e : events) {
    event_writer_->Write(dds::ToWire(e, run_id));
    if (e.type == core::EventType::kCollision) {
      log().warn("collision: agents {} and {} at t={:.2f} s (distance {:.2f} m)", e.agent_a, e.agent_b, e.time_s,
                 e.distance_m);
    } else if (e.type == core::EventType::kLost) {
      log().warn("agent {} declared lost at step {}", e.agent_a, e.step);
    } else {
      log().debug("{}: agent {} index {} at t={:.2f} s", core::ToString(e.type), e.agent_a, e.index, e.time_s);
    }
  }
}

bool WorldNode::Collect(std::uint64_t run_id, std::uint64_t step, const std::vector<std::uint32_t>& expect,
                        Clock::time_point deadline, std::vector<core::AgentState>& got,
                        std::vector<std::uint32_t>& missing, std::vector<double>& compute_s, double progress_s) {
  const std::uint32_t n = static_cast<std::uint32_t>(scenario_.agents.size());
  std::vector<bool> have(n, false);
  std::size_t remaining = expect.size();
  got.clear();
  missing.clear();
  accepted_.clear();
  for (;;) {
    state_reader_->TakeAll([&](const wire::State& s, const eprosima::fastdds::dds::SampleInfo& info) {
      std::optional<dds::Reject> bad = dds::CheckState(s, run_id, n, {step, step});
      const std::string source = dds::PrefixOf(info.publication_handle);
      // Slot k's states come only from the participant assigned slot k.
      if (!bad && source != slot_prefix_[s.agent_id()]) bad = dds::Reject::kForeignWriter;
      if (bad) {
        node_.Reject(run_rejects_, *bad, source, "state", "",
                     fmt::format(": agent {}, run {}, step {}; expected step {}", s.agent_id(), core::Hex16(s.run_id()),
                                 s.step(), step));
        return;
      }
      if (have[s.agent_id()] || std::find(expect.begin(), expect.end(), s.agent_id()) == expect.end()) return;
      have[s.agent_id()] = true;
      got.push_back(dds::FromWire(s));
      accepted_.push_back(s);
      compute_s[s.agent_id()] = s.compute_time_s();
      --remaining;
      if (progress_s > 0.0) deadline = std::max(deadline, Clock::now() + Seconds(progress_s));
    });
    if (remaining == 0) break;
    if (stop().requested()) return false;
    // A participant that left (clean exit, or its 30 s lease expired after a
    // SIGKILL) will not answer: its agent is missing at once, while the wait
    // for the others goes on.
    for (std::uint32_t id : expect) {
      if (have[id]) continue;
      const std::string& p = slot_prefix_[id];
      if (state_reader_->matched().Has(p) && !state_reader_->not_alive().Has(p)) continue;
      have[id] = true;
      missing.push_back(id);
      --remaining;
    }
    if (remaining == 0) break;
    if (Clock::now() >= deadline) {
      for (std::uint32_t id : expect) {
        if (!have[id]) missing.push_back(id);
      }
      break;
    }
    // Sleep until all the missing states can be there (one wake-up per step,
    // not one per sample), a match/liveliness change, or the deadline.
    state_reader_->WakeWhenUnread(remaining);
    if (state_reader_->unread() >= remaining) continue;
    wakeup().WaitUntil(deadline);
  }
  state_reader_->WakeWhenUnread(dds::StateReader::kNeverWake);  // until the next Collect
  std::sort(missing.begin(), missing.end());                    // in slot order, however they went missing
  std::sort(accepted_.begin(), accepted_.end(),
            [](const wire::State& a, const wire::State& b) { return a.agent_id() < b.agent_id(); });
  return true;
}

void WorldNode::Progress(std::uint64_t k, bool force) {
  if (!options_.progress) return;
  const auto now = Clock::now();
  if (!force && now - last_progress_ < std::chrono::milliseconds(100)) return;
  last_progress_ = now;
  std::printf("%s\n", core::FormatReport(core::WorldProgressReport{k, scenario_.StepCount()}).c_str());
  std::fflush(stdout);
}

void WorldNode::Shutdown() {
  // Interrupted: the launcher's grace period is short; do not spend it here.
  const double wait_s = stop().requested() ? 0.5 : 2.0;
  // Let monitors and agents receive everything before the participant goes.
  const auto t0 = Clock::now();
  const bool events_acked = event_writer_->WaitForAcknowledgments(wait_s);
  // Fast DDS 2.9 reports TRANSIENT_LOCAL writers as never fully acknowledged
  // here (measured), so this wait is short and only best effort.
  const bool outcome_acked = outcome_writer_->WaitForAcknowledgments(0.3);
  // The monitors record from uavsim/steps: let them repair the last steps
  // (a signal ends the wait).
  const auto until = Clock::now() + Seconds(stop().requested() ? 0.0 : options_.repair_wait_s);
  bool steps_acked = steps_writer_->WaitForAcknowledgments(0.1);
  while (!steps_acked && Clock::now() < until && !stop().requested()) {
    steps_acked = steps_writer_->WaitForAcknowledgments(0.1);
  }
  log().debug("acknowledgments: events {}, outcome {}, steps {} after {:.3f} s", events_acked ? "all" : "not all",
              outcome_acked ? "all" : "not all", steps_acked ? "all" : "not all",
              std::chrono::duration<double>(Clock::now() - t0).count());
  if (!options_.keep_agents) {
    PublishTick(0, 0, 0.0, {}, wire::TICK_SHUTDOWN);
    if (!tick_writer_->WaitForAcknowledgments(wait_s)) {
      log().warn("shutdown command not acknowledged by every reader within {} s", wait_s);
    }
  }
}

}  // namespace uavsim::world
