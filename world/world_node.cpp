#include "world/world_node.hpp"

#include <cstdio>

#include "core/simulator.hpp"
#include "core/world_report.hpp"
#include "dds/conversions.hpp"
#include "dds/guid.hpp"
#include "dds/profiles.hpp"
#include "dds/validation.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::world {

namespace {

std::chrono::steady_clock::duration Seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

WorldNode::WorldNode(core::Scenario scenario, WorldOptions options)
    : scenario_(std::move(scenario)),
      scenario_yaml_(loader::ScenarioToYaml(scenario_)),
      options_(std::move(options)),
      log_(dds::MakeLogger("world", options_.node.log_level)),
      admission_(*log_) {
  if (const double f = dds::LossTimeoutScale(options_.node.loss_percent); f > 1.0) {
    options_.lost_deadline_s *= f;
    options_.start_timeout_s *= f;
    log().info("{} % loss: deadlines scaled by {:.2f} (agent lost after {:.1f} s, start {:.1f} s)",
               options_.node.loss_percent, f, options_.lost_deadline_s, options_.start_timeout_s);
  }
  stop_ = std::make_unique<dds::StopSignal>(wakeup_);
  const std::string profiles = dds::ResolveProfilesPath(options_.node.profiles);
  dds::LoadProfiles(profiles);
  log().debug("profiles {}", profiles);
  participant_ = std::make_unique<dds::Participant>(options_.node, "world", *log_);
  assign_writer_ = std::make_unique<dds::AssignWriter>(*participant_, dds::kAssignTopic, &wakeup_);
  tick_writer_ = std::make_unique<dds::TickWriter>(*participant_, dds::kTickTopic, &wakeup_);
  event_writer_ = std::make_unique<dds::EventWriter>(*participant_, dds::kEventTopic, &wakeup_);
  outcome_writer_ = std::make_unique<dds::OutcomeWriter>(*participant_, dds::kOutcomeTopic, &wakeup_);
  state_reader_ = std::make_unique<dds::StateReader>(*participant_, dds::kStateTopic, &wakeup_);
  join_reader_ = std::make_unique<dds::JoinReader>(*participant_, dds::kJoinTopic, &wakeup_);
}

WorldNode::~WorldNode() = default;

bool WorldNode::Reachable(const std::string& prefix, bool agent) const {
  // Agents read assign and tick and write state; monitors read all but join.
  const bool common = assign_writer_->matched().Has(prefix) && tick_writer_->matched().Has(prefix);
  if (agent) return common && state_reader_->matched().Has(prefix);
  return common && event_writer_->matched().Has(prefix) && outcome_writer_->matched().Has(prefix);
}

bool WorldNode::WaitForPeers(std::vector<Peer>& agents) {
  const auto deadline = Clock::now() + Seconds(options_.join_timeout_s);
  for (;;) {
    admission_.Update(*join_reader_);
    agents = admission_.Ready(wire::ROLE_AGENT, [&](const std::string& p) { return Reachable(p, true); });
    const auto monitors =
        admission_.Ready(wire::ROLE_MONITOR, [&](const std::string& p) { return Reachable(p, false); });
    if (agents.size() >= options_.agents && monitors.size() >= options_.monitors) {
      agents.resize(options_.agents);
      return true;
    }
    if (stop_->requested() || Clock::now() >= deadline) {
      log().error("{}: {} of {} agents joined and ready ({} announced), {} of {} monitors",
                  stop_->requested() ? "interrupted" : "join timeout after " + std::to_string(options_.join_timeout_s) + " s",
                  agents.size(), options_.agents, admission_.Count(wire::ROLE_AGENT), monitors.size(),
                  options_.monitors);
      std::printf("%s\n", core::FormatReport(core::WorldJoinFailedReport{agents.size(), options_.agents, monitors.size(),
                                                                          options_.monitors})
                                .c_str());
      std::fflush(stdout);
      return false;
    }
    wakeup_.WaitUntil(std::min(deadline, Clock::now() + std::chrono::milliseconds(200)));
  }
}

int WorldNode::Run() {
  log().info("scenario '{}': {} agents, dt {} s, {} steps at most; waiting for {} agents and {} monitors on domain {}",
             scenario_.name, scenario_.agents.size(), scenario_.dt_s, scenario_.StepCount(), options_.agents,
             options_.monitors, options_.node.domain_id);
  int rc = kExitOk;
  for (std::uint32_t r = 0; r < options_.runs && rc == kExitOk; ++r) {
    std::vector<Peer> agents;
    if (!WaitForPeers(agents)) {
      rc = stop_->requested() ? kExitInterrupted : kExitJoinTimeout;
      break;
    }
    rc = RunOnce(options_.seed + r, agents);
  }
  Shutdown();
  return rc;
}

void WorldNode::PublishTick(std::uint64_t run_id, std::uint64_t k, double time_s,
                            const std::vector<std::uint32_t>& active, wire::TickCommand command) {
  wire::Tick t;
  t.run_id(run_id);
  t.step(k);
  t.time_s(time_s);
  t.step_count(scenario_.StepCount());
  t.active(active);
  t.command(command);
  tick_writer_->Write(t);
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
                        std::vector<std::uint32_t>& missing, std::vector<double>& compute_s) {
  const std::uint32_t n = static_cast<std::uint32_t>(scenario_.agents.size());
  std::vector<bool> have(n, false);
  std::size_t remaining = expect.size();
  got.clear();
  missing.clear();
  for (;;) {
    state_reader_->TakeAll([&](const wire::State& s, const eprosima::fastdds::dds::SampleInfo& info) {
      std::optional<dds::Reject> bad = dds::CheckState(s, run_id, n, {step, step});
      const std::string source = dds::PrefixOf(info.publication_handle);
      // Slot k's states come only from the participant assigned slot k.
      if (!bad && source != slot_prefix_[s.agent_id()]) bad = dds::Reject::kForeignWriter;
      if (bad) {
        if (run_rejects_.Count(*bad, source)) {
          log().warn("rejected a state sample from {} ({}: agent {}, run {:016x}, step {}; expected step {}); "
                     "further rejects from it are counted, not logged",
                     source, dds::ToString(*bad), s.agent_id(), s.run_id(), s.step(), step);
        }
        return;
      }
      if (have[s.agent_id()] || std::find(expect.begin(), expect.end(), s.agent_id()) == expect.end()) return;
      have[s.agent_id()] = true;
      got.push_back(dds::FromWire(s));
      compute_s[s.agent_id()] = s.compute_time_s();
      --remaining;
    });
    if (remaining == 0) break;
    if (stop_->requested()) return false;
    // A participant that left, or whose writer lost liveliness, will not answer.
    bool gone = false;
    for (std::uint32_t id : expect) {
      if (have[id]) continue;
      const std::string& p = slot_prefix_[id];
      if (!state_reader_->matched().Has(p) || state_reader_->not_alive().Has(p)) gone = true;
    }
    if (gone || Clock::now() >= deadline) {
      for (std::uint32_t id : expect) {
        if (!have[id]) missing.push_back(id);
      }
      break;
    }
    // Sleep until all the missing states can be there (one wake-up per step,
    // not one per sample), a match/liveliness change, or the deadline.
    state_reader_->WakeWhenUnread(remaining);
    if (state_reader_->unread() >= remaining) continue;
    wakeup_.WaitUntil(deadline);
  }
  state_reader_->WakeWhenUnread(dds::StateReader::kNeverWake);  // until the next Collect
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
  using namespace std::chrono_literals;
  // Interrupted: the launcher's grace period is short; do not spend it here.
  const eprosima::fastrtps::Duration_t wait =
      stop_->requested() ? eprosima::fastrtps::Duration_t{0, 500000000} : eprosima::fastrtps::Duration_t{2, 0};
  // Let monitors and agents receive everything before the participant goes.
  const auto t0 = Clock::now();
  const auto rc_e = event_writer_->get()->wait_for_acknowledgments(wait);
  // Fast DDS 2.9 reports TRANSIENT_LOCAL writers as never fully acknowledged
  // here (measured), so this wait is short and only best effort.
  const auto rc_o = outcome_writer_->get()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t{0, 300000000});
  log().debug("acknowledgments: events {}, outcome {} after {:.3f} s", dds::ReturnCodeName(rc_e),
              dds::ReturnCodeName(rc_o), std::chrono::duration<double>(Clock::now() - t0).count());
  if (!options_.keep_agents) {
    PublishTick(0, 0, 0.0, {}, wire::TICK_SHUTDOWN);
    if (tick_writer_->get()->wait_for_acknowledgments(wait) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      log().warn("shutdown command not acknowledged by every reader within 2 s");
    }
  }
}

}  // namespace uavsim::world
