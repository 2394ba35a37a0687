// WorldNode::RunOnce: one lockstep run over DDS, step for step the protocol
// of core::RunInProcess (core/simulator.hpp).
#include <cinttypes>
#include <cstdio>
#include <random>

#include "core/loss_deadline.hpp"
#include "core/simulator.hpp"
#include "core/world_report.hpp"
#include "dds/conversions.hpp"
#include "world/world_node.hpp"

namespace uavsim::world {

namespace {

using dds::Seconds;

std::uint64_t NewRunId() {
  std::random_device rd;
  std::uint64_t id = 0;
  while (id == 0) id = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return id;
}

}  // namespace

int WorldNode::RunOnce(std::uint64_t seed, const std::vector<Peer>& agents, const std::vector<Peer>& monitors) {
  const std::uint64_t run_id = NewRunId();
  const std::uint32_t n = static_cast<std::uint32_t>(scenario_.agents.size());
  const std::vector<std::uint32_t> plan = PlanSlots(agents, n, log());
  slot_prefix_.assign(n, std::string());
  run_rejects_.Reset();
  for (std::size_t i = 0; i < agents.size(); ++i) slot_prefix_[plan[i]] = agents[i].prefix;
  // Every state writer must reach the world, the monitors that read the
  // agents' states (the others get the world's uavsim/steps), and with
  // peer-to-peer delivery each agent's reader (its own included: Fast DDS
  // matches endpoints of one participant), named by participant.
  std::vector<std::string> state_readers{node_.participant().prefix()};
  for (const auto& m : monitors) {
    if (m.reads_states) state_readers.push_back(m.prefix);
  }
  if (!options_.hub_delivery) state_readers.insert(state_readers.end(), slot_prefix_.begin(), slot_prefix_.end());
  const auto assign_start = Clock::now();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    wire::Assign a;
    a.instance_id(agents[i].instance_id);
    a.run_id(run_id);
    a.slot(plan[i]);
    a.seed(seed);
    a.perturb(options_.perturb);
    a.scenario_yaml(scenario_yaml_);
    a.agent_count(n);
    a.state_reader_participants(state_readers);
    a.slot_participants(slot_prefix_);
    a.delivery(options_.hub_delivery ? wire::DELIVERY_HUB : wire::DELIVERY_P2P);
    assign_writer_->Write(a);
    admission_.MarkBusy(agents[i].instance_id);
    log().info("run {:016x}: slot {} ('{}') -> {}", run_id, plan[i], scenario_.agents[plan[i]].name,
               agents[i].instance_id);
  }
  log().info("run {:016x}: {} assignments written in {:.3f} s", run_id, agents.size(),
             std::chrono::duration<double>(Clock::now() - assign_start).count());

  const std::vector<core::AgentState> initial = core::InitialStates(scenario_, seed, options_.perturb);
  core::Lockstep lockstep(scenario_, seed, initial);
  std::vector<core::AgentState> got;
  std::vector<std::uint32_t> missing;
  std::vector<double> compute_s(n, 0.0);
  std::uint32_t lost = 0;
  bool interrupted = false;

  // State 0 is each agent's "ready": its initial state, which must be ours
  // bit for bit (same scenario text, same seed).
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t i = 0; i < n; ++i) all[i] = i;
  if (!Collect(run_id, 0, all, Clock::now() + Seconds(options_.start_timeout_s), got, missing, compute_s,
               options_.start_timeout_s)) {
    interrupted = true;
  }
  for (const auto& s : got) {
    if (s != initial[s.id]) {
      log().error(
          "agent {} started from a state different from the world's: the scenario YAML does not "
          "round-trip exactly; run aborted",
          s.id);
      lockstep.Abort();
      PublishTick(run_id, 0, 0.0, {}, wire::TICK_END);
      return dds::kExitStartFailed;
    }
  }
  for (std::uint32_t id : missing) {
    log().error("agent {} sent no state 0 (no agent's state 0 came for {:.1f} s)", id, options_.start_timeout_s);
    PublishEvents(run_id, {lockstep.MarkLost(id)});
    ++lost;
  }
  log().info("run {:016x} started: seed {}, {} agents", run_id, seed, n - missing.size());

  core::LossDeadline deadline({options_.lost_deadline_s, options_.lost_deadline_factor,
                               std::max(options_.lost_deadline_max_s, options_.lost_deadline_s), 64});
  double longest_deadline_s = deadline.deadline_s();
  const auto wall_start = Clock::now();
  const double tick_period_s = scenario_.dt_s / options_.speed;
  // A completed step's states go to the monitors after the next tick, off
  // the lockstep's critical path.
  std::optional<std::uint64_t> unpublished;
  while (!lockstep.finished() && !interrupted) {
    const std::uint64_t k = lockstep.step();
    const std::vector<std::uint32_t> active = lockstep.Active();
    if (options_.realtime) {
      const auto due = wall_start + Seconds(static_cast<double>(k) * tick_period_s);
      while (Clock::now() < due && !stop().requested()) wakeup().WaitUntil(due);
    }
    PublishTick(run_id, k, lockstep.time_s(), active, wire::TICK_STEP,
                options_.hub_delivery ? core::SensedSnapshot(lockstep.states()) : std::vector<core::SensedAgent>{});
    const auto ticked_at = Clock::now();
    if (unpublished) PublishSteps(run_id, *unpublished);
    unpublished.reset();
    // Before the first completed step nothing is known about this machine's
    // pace (a loaded machine's first step can take seconds): the start
    // timeout applies, as for state 0.
    const double deadline_s =
        deadline.observed() == 0 ? std::max(deadline.deadline_s(), options_.start_timeout_s) : deadline.deadline_s();
    longest_deadline_s = std::max(longest_deadline_s, deadline_s);
    if (!Collect(run_id, k + 1, active, ticked_at + Seconds(deadline_s), got, missing, compute_s)) {
      interrupted = true;
      break;
    }
    // Only complete steps teach the deadline: the step an agent died in says
    // nothing about how slow the machine is.
    if (missing.empty()) deadline.Observe(std::chrono::duration<double>(Clock::now() - ticked_at).count());
    for (std::uint32_t id : missing) {
      log().warn(
          "agent {}: no state {} within {:.2f} s of tick {} (loss deadline: floor {:.2f} s, slowest recent "
          "step {:.3f} s)",
          id, k + 1, deadline_s, k, options_.lost_deadline_s, deadline.slowest_recent_s());
    }
    for (std::uint32_t id : missing) {
      PublishEvents(run_id, {lockstep.MarkLost(id)});
      ++lost;
    }
    if (lockstep.finished()) break;  // every active agent lost: nothing to complete
    if (log().should_log(spdlog::level::trace)) {
      for (const auto& s : got) {
        log().trace("state k={} id={} x={:a} y={:a} z={:a} st={}", k + 1, s.id, s.position_enu_m.x(),
                    s.position_enu_m.y(), s.position_enu_m.z(), static_cast<int>(s.status));
      }
    }
    PublishEvents(run_id, lockstep.Complete(got));
    unpublished = lockstep.step();
    Progress(lockstep.step(), false);
  }
  if (unpublished) PublishSteps(run_id, *unpublished);
  if (interrupted) {
    log().warn("interrupted by signal {}: aborting the run", stop().signal());
    lockstep.Abort();
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const core::Outcome outcome = lockstep.Finish();
  Progress(lockstep.step(), true);
  PublishTick(run_id, lockstep.step(), lockstep.time_s(), lockstep.Active(), wire::TICK_END);
  core::Event ended;
  ended.type = core::EventType::kRunEnded;
  ended.step = lockstep.step();
  ended.time_s = lockstep.time_s();
  PublishEvents(run_id, {ended});
  outcome_writer_->Write(dds::ToWire(outcome, run_id, wall_s, lost));

  const double steps_per_s = wall_s > 0 ? static_cast<double>(outcome.steps) / wall_s : 0.0;
  log().info(
      "run {:016x} ended ({}): {} steps, {:.2f} s simulated, {} collisions, way-points {}/{}, "
      "{} lost, state hash {:016x}, {:.3f} s wall ({:.0f} steps/s)",
      run_id, core::ToString(outcome.end_reason), outcome.steps, outcome.duration_s, outcome.collisions,
      outcome.waypoints_reached, outcome.waypoints_total, lost, outcome.state_hash, wall_s, steps_per_s);
  log().info(
      "run {:016x}: rejected state samples: {} (from {} sources); {} delivery, longest loss deadline "
      "{:.2f} s",
      run_id, run_rejects_.Summary(), run_rejects_.sources(), options_.hub_delivery ? "hub" : "peer-to-peer",
      longest_deadline_s);
  core::WorldOutcomeReport report = core::OutcomeReportOf(outcome, run_id, lost, wall_s, run_rejects_.total());
  report.seed = seed;
  std::printf("%s\n", core::FormatReport(report).c_str());
  std::fflush(stdout);
  return interrupted ? dds::kExitInterrupted : dds::kExitOk;
}

}  // namespace uavsim::world
