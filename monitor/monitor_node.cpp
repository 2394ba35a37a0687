#include "monitor/monitor_node.hpp"

#include <algorithm>

#include <unistd.h>

#include "core/run_tracker.hpp"
#include "dds/conversions.hpp"
#include "dds/profiles.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::monitor {

namespace {
using eprosima::fastdds::dds::SampleInfo;
constexpr std::uint32_t kMaxAgents = 256;  // max_instances of the state topic
}  // namespace

MonitorNode::MonitorNode(MonitorOptions options, std::unique_ptr<RunRecorder> recorder)
    : options_(std::move(options)),
      recorder_(std::move(recorder)),
      log_(dds::MakeLogger("monitor", options_.node.log_level)) {
  stop_ = std::make_unique<dds::StopSignal>(wakeup_);
  const std::string profiles = dds::ResolveProfilesPath(options_.node.profiles);
  dds::LoadProfiles(profiles);
  participant_ = std::make_unique<dds::Participant>(options_.node, "monitor", *log_);
  assign_reader_ = std::make_unique<dds::AssignReader>(*participant_, dds::kAssignTopic, &wakeup_);
  tick_reader_ = std::make_unique<dds::TickReader>(*participant_, dds::kTickTopic, &wakeup_);
  state_reader_ = std::make_unique<dds::StateReader>(*participant_, dds::kStateTopic, &wakeup_);
  event_reader_ = std::make_unique<dds::EventReader>(*participant_, dds::kEventTopic, &wakeup_);
  outcome_reader_ = std::make_unique<dds::OutcomeReader>(*participant_, dds::kOutcomeTopic, &wakeup_);
  join_writer_ = std::make_unique<dds::JoinWriter>(*participant_, dds::kJoinTopic, &wakeup_);
}

MonitorNode::~MonitorNode() = default;

int MonitorNode::Run() {
  wire::Join j;
  j.instance_id(dds::MakeInstanceId());
  j.role(wire::ROLE_MONITOR);
  j.host(dds::HostName());
  j.pid(static_cast<std::uint32_t>(::getpid()));
  j.requested_slot(-1);
  j.idle(true);
  join_writer_->Write(j);
  log().info("recording domain {} into {}", options_.node.domain_id,
             options_.record_path.empty() ? options_.out_dir : options_.record_path);
  while (!shutdown_) {
    if (stop_->requested()) {
      log().info("signal {}: exiting", stop_->signal());
      return kExitOk;
    }
    // Assignments first: they carry the scenario the rest is measured with.
    HandleAssigns();
    HandleTicks();
    HandleStates();
    HandleEvents();
    HandleOutcomes();
    ServiceRuns();
    if (shutdown_) break;
    if (auto rc = CheckWorld()) return *rc;
    // States come one per agent per step: wake once per step's worth of them.
    std::uint64_t batch = 1;
    if (current_run_ && runs_.count(*current_run_) > 0) {
      batch = std::max<std::uint64_t>(1, runs_.at(*current_run_).info.agents);
    }
    state_reader_->WakeWhenUnread(batch);
    if (state_reader_->unread() >= batch) continue;
    wakeup_.WaitFor(std::chrono::milliseconds(100));
  }
  // States may still be on their way when the shutdown comes: give the
  // recorder a moment to complete the runs whose outcome it has.
  const auto pending = [&] {
    return std::any_of(runs_.begin(), runs_.end(), [](const auto& kv) { return kv.second.summary.has_value(); });
  };
  const auto drain_until = Clock::now() + std::chrono::seconds(2);
  while (pending() && Clock::now() < drain_until && !stop_->requested()) {
    HandleAssigns();
    HandleTicks();
    HandleStates();
    HandleEvents();
    HandleOutcomes();
    ServiceRuns();
    if (pending()) wakeup_.WaitFor(std::chrono::milliseconds(20));
  }
  // Whatever is still missing now will not come: record the gaps.
  for (auto it = runs_.begin(); it != runs_.end();) {
    RunData& r = it->second;
    if (!r.summary) {
      ++it;
      continue;
    }
    const bool closed = FinishRun(r, true);
    if (closed && current_run_ == it->first) current_run_.reset();
    it = closed ? runs_.erase(it) : std::next(it);
  }
  log().info("shutdown command: exiting");
  return kExitOk;
}

MonitorNode::RunData& MonitorNode::Data(std::uint64_t run_id) {
  auto it = runs_.find(run_id);
  if (it == runs_.end()) {
    it = runs_.emplace(run_id, RunData(options_.gap_after_s)).first;
    it->second.info.run_id = run_id;
  }
  return it->second;
}

void MonitorNode::HandleAssigns() {
  assign_reader_->TakeAll([&](const wire::Assign& a, const SampleInfo&) {
    RunData& r = Data(a.run_id());
    if (r.scenario) return;  // every agent's assignment carries the same scenario
    try {
      r.scenario = loader::LoadScenarioText(a.scenario_yaml(), "assign(run " + std::to_string(a.run_id()) + ")");
    } catch (const loader::ConfigError& e) {
      log().error("run {:016x}: assigned scenario rejected: {}", a.run_id(), e.what());
      return;
    }
    r.info.scenario = r.scenario->name;
    r.info.seed = a.seed();
    r.info.agents = a.agent_count();
    r.info.scenario_yaml = a.scenario_yaml();
    r.info.perturb = a.perturb();
    r.steps.SetScenario(*r.scenario);
    if (const auto last = recorder_->LastRecordedStep(a.run_id())) {
      log().warn("run {:016x}: continuing a record that holds steps up to {}", a.run_id(), *last);
      r.steps.StartAt(*last + 1);
    }
    recorder_->BeginRun(r.info);
    current_run_ = a.run_id();
    last_tick_at_ = Clock::now();
    // Ticks and states may have come before the assignment (other topics).
    RecordCompleteSteps(r);
    log().info("run {:016x}: scenario '{}', seed {}, {} agents -> {}", a.run_id(), r.info.scenario, a.seed(),
               a.agent_count(), recorder_->Location(a.run_id()));
  });
}

void MonitorNode::HandleTicks() {
  tick_reader_->TakeAll([&](const wire::Tick& t, const SampleInfo&) {
    if (t.command() == wire::TICK_SHUTDOWN) {
      shutdown_ = true;
      return;
    }
    RunData& r = Data(t.run_id());
    const std::uint32_t n = r.scenario ? static_cast<std::uint32_t>(r.scenario->agents.size()) : kMaxAgents;
    if (auto bad = dds::CheckTick(t, t.run_id(), n)) {
      r.rejects.Count(*bad);
      return;
    }
    last_tick_at_ = Clock::now();
    r.steps.AddTick(t.step(), t.active());
    if (t.command() == wire::TICK_END) r.steps.SetEnded();
    RecordCompleteSteps(r);
  });
}

void MonitorNode::HandleStates() {
  state_reader_->TakeAll([&](const wire::State& s, const SampleInfo&) {
    RunData& r = Data(s.run_id());
    const std::uint32_t n = r.scenario ? static_cast<std::uint32_t>(r.scenario->agents.size()) : kMaxAgents;
    // Steps already recorded are stale; nothing runs further than the step limit.
    const std::uint64_t max_step = r.scenario ? r.scenario->StepCount() : ~0ULL;
    const std::uint64_t next = r.steps.next_step();
    // The recorder gets every valid state, also those the separations no
    // longer need (an agent's last state after it arrived).
    if (!dds::CheckState(s, s.run_id(), n, {0, max_step})) {
      recorder_->RecordState(s.run_id(), s.step(), dds::FromWire(s), s.compute_time_s(), dds::DecisionFromWire(s));
    }
    if (auto bad = dds::CheckState(s, s.run_id(), n, {next, max_step})) {
      r.rejects.Count(*bad);
      return;
    }
    r.steps.AddState(s.step(), dds::FromWire(s));
    RecordCompleteSteps(r);
  });
}

bool MonitorNode::RecordCompleteSteps(RunData& r, bool give_up) {
  const double now_s = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  const std::size_t gaps = r.steps.gaps().size();
  const bool done = r.steps.Poll(now_s, give_up, [&](const core::SeparationAssembler::Step& step) {
    recorder_->RecordSeparations(r.info.run_id, step.step, step.time_s, step.pairs);
  });
  for (std::size_t g = gaps; g < r.steps.gaps().size(); ++g) {
    log().warn("run {:016x}: steps {}..{} incomplete (a tick or state sample missing): recorded as a gap",
               r.info.run_id, r.steps.gaps()[g].first, r.steps.gaps()[g].second);
  }
  return done;
}

bool MonitorNode::FinishRun(RunData& r, bool give_up) {
  const bool overdue =
      give_up || Clock::now() - r.summary_at >
                     std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.gap_after_s));
  if (!r.summary_written) {
    r.steps.SetEnded();
    if (!RecordCompleteSteps(r, overdue)) return false;
    RunSummary& s = *r.summary;
    s.events = r.events;
    s.rejected_samples = r.rejects.Summary();
    s.separation_gaps = r.steps.gaps();
    recorder_->RecordSummary(r.info.run_id, s);
    r.summary_written = true;
    log().info("run {:016x} recorded: {} steps, {} collisions, {} lost, hash {:016x}, {} separation gaps -> {}",
               r.info.run_id, s.outcome.steps, s.outcome.collisions, s.agents_lost, s.outcome.state_hash,
               s.separation_gaps.size(), recorder_->Location(r.info.run_id));
  }
  if (recorder_->Busy(r.info.run_id)) {
    if (!overdue) return false;
    recorder_->GiveUp(r.info.run_id);
  }
  return true;
}

void MonitorNode::ServiceRuns() {
  for (auto it = runs_.begin(); it != runs_.end();) {
    RunData& r = it->second;
    if (!r.summary) {
      RecordCompleteSteps(r);  // gives up a blocked step after gap_after_s
      ++it;
      continue;
    }
    const bool closed = FinishRun(r);
    if (closed && current_run_ == it->first) current_run_.reset();
    it = closed ? runs_.erase(it) : std::next(it);
  }
}

void MonitorNode::HandleEvents() {
  event_reader_->TakeAll([&](const wire::Event& e, const SampleInfo&) {
    RunData& r = Data(e.run_id());
    const std::uint32_t n = r.scenario ? static_cast<std::uint32_t>(r.scenario->agents.size()) : kMaxAgents;
    if (auto bad = dds::CheckEvent(e, e.run_id(), n)) {
      r.rejects.Count(*bad);
      return;
    }
    const core::Event ev = dds::FromWire(e);
    r.events.push_back(ev);
    recorder_->RecordEvent(e.run_id(), ev);
    if (ev.type == core::EventType::kLost) log().warn("run {:016x}: agent {} lost", e.run_id(), ev.agent_a);
  });
}

void MonitorNode::HandleOutcomes() {
  outcome_reader_->TakeAll([&](const wire::Outcome& o, const SampleInfo&) {
    RunData& r = Data(o.run_id());
    if (auto bad = dds::CheckOutcome(o)) {
      r.rejects.Count(*bad);
      log().error("run {:016x}: outcome rejected ({})", o.run_id(), dds::ToString(*bad));
      return;
    }
    // Events are reliable and come from the same writer participant, but on
    // another topic: take what is there before the summary is cut.
    HandleEvents();
    if (r.summary) return;  // a duplicate
    RunSummary summary;
    summary.outcome = dds::FromWire(o);
    summary.wall_time_s = o.wall_time_s();
    summary.agents_lost = o.agents_lost();
    r.summary = summary;
    r.summary_at = Clock::now();
    // Written by ServiceRuns once the run's steps are recorded (or overdue).
  });
}

std::optional<int> MonitorNode::CheckWorld() {
  if (tick_reader_->alive_writers() > 0) world_seen_alive_ = true;
  if (current_run_ && Clock::now() - last_tick_at_ > std::chrono::duration<double>(options_.world_timeout_s)) {
    log().error("no tick from the world for {:.1f} s in run {:016x}: world lost, exiting", options_.world_timeout_s,
                *current_run_);
    return kExitWorldLost;
  }
  if (world_seen_alive_ && (tick_reader_->matched().count() == 0 || tick_reader_->alive_writers() == 0)) {
    log().error("the world's tick writer is gone: world lost, exiting");
    return kExitWorldLost;
  }
  return std::nullopt;
}

}  // namespace uavsim::monitor
