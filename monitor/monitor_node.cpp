#include "monitor/monitor_node.hpp"

#include <algorithm>

#include <unistd.h>

#include "core/hex.hpp"
#include "core/run_tracker.hpp"
#include "dds/conversions.hpp"
#include "dds/guid.hpp"
#include "dds/profiles.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::monitor {

namespace {
using eprosima::fastdds::dds::SampleInfo;
constexpr std::uint32_t kMaxAgents = 256;     // max_instances of the state topic
constexpr std::size_t kMaxHeldStates = 4096;  // states of not yet assigned runs
constexpr std::size_t kMaxHeldOutcomes = 16;  // outcomes of not yet assigned runs

// Deadlines grow with the loss rate (liveliness and repairs take longer).
MonitorOptions Scaled(MonitorOptions o) {
  if (const double f = dds::LossTimeoutScale(o.node.loss_percent); f > 1.0) {
    o.world_timeout_s *= f;
    o.start_timeout_s *= f;
    o.repair_wait_s *= f;
  }
  return o;
}
}  // namespace

MonitorNode::MonitorNode(MonitorOptions options)
    : options_(Scaled(std::move(options))),
      node_(options_.node, "monitor"),
      recorder_(std::make_unique<Recorder>(options_.record_path, node_.log())),
      world_(options_.world_timeout_s, options_.start_timeout_s) {
  if (const double f = node_.loss_scale(); f > 1.0) {
    log().info("{} % loss: deadlines scaled by {:.2f} (world lost after {:.1f} s without a tick)",
               options_.node.loss_percent, f, options_.world_timeout_s);
  }
  dds::Participant& p = node_.participant();
  dds::Wakeup* w = &node_.wakeup();
  assign_reader_ = std::make_unique<dds::AssignReader>(p, dds::kAssignTopic, w);
  tick_reader_ = std::make_unique<dds::TickReader>(p, dds::kTickTopic, w);
  // Only one of the two: a reader on uavsim/state would make every agent
  // send it each state whether it is read or not.
  if (options_.state_feed == MonitorOptions::StateFeed::kAgents) {
    state_reader_ = std::make_unique<dds::StateReader>(p, dds::kStateTopic, w);
  } else {
    steps_reader_ = std::make_unique<dds::StepsReader>(p, dds::kStepsTopic, w);
  }
  event_reader_ = std::make_unique<dds::EventReader>(p, dds::kEventTopic, w);
  outcome_reader_ = std::make_unique<dds::OutcomeReader>(p, dds::kOutcomeTopic, w);
  join_writer_ = std::make_unique<dds::JoinWriter>(p, dds::kJoinTopic, w);
  if (options_.live) {
    live_steps_.feed = options_.live;
    recorder_->AddObserver(live_steps_);
  }
}

MonitorNode::~MonitorNode() = default;

int MonitorNode::Run() {
  node_.PublishJoin(*join_writer_, wire::ROLE_MONITOR, -1, true, state_reader_ != nullptr);
  log().info("recording domain {} into {}", options_.node.domain_id, options_.record_path);
  while (!shutdown_) {
    if (node_.stop().requested()) {
      log().info("signal {}: exiting", node_.stop().signal());
      return dds::kExitOk;
    }
    // Assignments first: they carry the scenario the rest is measured with.
    HandleAssigns();
    HandleTicks();
    HandleStates();
    HandleEvents();
    HandleOutcomes();
    ServiceRuns();
    if (shutdown_) break;
    // Ticks waiting in the reader mean the world is not silent: the monitor
    // is behind (recording a large swarm takes longer than flying it).
    if (tick_reader_->unread() == 0) {
      if (auto rc = node_.CheckWorld(world_, *tick_reader_, *assign_reader_, current_run_.value_or(0))) {
        // A world that left between runs, or after the current run's
        // outcome, is the end of the work, even when its shutdown command
        // never reached us (a tick reader that had not matched yet): record
        // what is complete and leave cleanly.
        const bool awaiting_outcome =
            current_run_ && runs_.count(*current_run_) != 0 && !runs_.at(*current_run_).summary;
        if (awaiting_outcome) return *rc;
        log().warn("the world left without a shutdown command reaching this monitor: exiting");
        break;
      }
    }
    if (state_reader_) {
      // States come one per agent per step: wake once per step's worth of them.
      std::uint64_t batch = 1;
      if (current_run_ && runs_.count(*current_run_) > 0) {
        batch = std::max<std::uint64_t>(1, runs_.at(*current_run_).info.agents);
      }
      state_reader_->WakeWhenUnread(batch);
      if (state_reader_->unread() >= batch) continue;
    } else {
      // In a run the world's sample of each step wakes us; the step's tick
      // (read for the watchdog) comes just before it and need not wake us
      // as well: a second tick unread does. Between runs every tick does
      // (the shutdown command).
      tick_reader_->WakeWhenUnread(current_run_ ? 2 : 1);
      if (steps_reader_->unread() > 0) continue;
    }
    node_.wakeup().WaitFor(std::chrono::milliseconds(100));
  }
  // States may still be on their way when the shutdown comes: give the
  // recorder a moment to complete the runs whose outcome it has, and the
  // outcome of an assigned run a moment to come. The shutdown command can
  // overtake the outcome: a monitor that joined just before a run of 0.1 s
  // had its outcome reader matched after the world had written the outcome
  // (TRANSIENT_LOCAL hands it over on the match, which came after the
  // shutdown; the interop test's record then had no summary).
  const auto pending = [&] {
    return std::any_of(runs_.begin(), runs_.end(),
                       [](const auto& kv) { return kv.second.summary.has_value() || kv.second.scenario.has_value(); });
  };
  const auto drain_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(std::max(2.0, options_.repair_wait_s)));
  while (pending() && Clock::now() < drain_until && !node_.stop().requested()) {
    HandleAssigns();
    HandleTicks();
    HandleStates();
    HandleEvents();
    HandleOutcomes();
    ServiceRuns();
    if (pending()) node_.wakeup().WaitFor(std::chrono::milliseconds(20));
  }
  // Whatever is still missing now will not come: record the gaps.
  for (auto it = runs_.begin(); it != runs_.end();) {
    RunData& r = it->second;
    if (!r.summary) {
      ++it;
      continue;
    }
    const bool closed = FinishRun(r, true);
    if (closed && current_run_ == it->first) {
      current_run_.reset();
      world_.RunEnded();
    }
    if (closed) recorded_runs_.insert(it->first);
    it = closed ? runs_.erase(it) : std::next(it);
  }
  for (const auto& h : held_) stray_rejects_.Count(dds::Reject::kWrongRun, h.source);
  held_.clear();
  for (const auto& h : held_outcomes_) stray_rejects_.Count(dds::Reject::kWrongRun, h.source);
  held_outcomes_.clear();
  log().info("shutdown command: exiting; rejected samples of no assigned run: {} (from {} sources)",
             stray_rejects_.Summary(), stray_rejects_.sources());
  return dds::kExitOk;
}

MonitorNode::RunData& MonitorNode::Data(std::uint64_t run_id) {
  auto it = runs_.find(run_id);
  if (it == runs_.end()) {
    it = runs_.emplace(run_id, RunData()).first;
    it->second.info.run_id = run_id;
  }
  return it->second;
}

void MonitorNode::HandleAssigns() {
  assign_reader_->TakeAll([&](const wire::Assign& a, const SampleInfo& info) {
    RunData& r = Data(a.run_id());
    if (r.scenario) return;  // every agent's assignment carries the same scenario
    try {
      r.scenario = loader::LoadScenarioText(a.scenario_yaml(), "assign(run " + std::to_string(a.run_id()) + ")");
    } catch (const loader::ConfigError& e) {
      log().error("run {:016x}: assigned scenario rejected: {}", a.run_id(), e.what());
      return;
    }
    if (a.slot_participants().size() != r.scenario->agents.size()) {
      log().error("run {:016x}: assignment names the participants of {} slots, the scenario has {} agents", a.run_id(),
                  a.slot_participants().size(), r.scenario->agents.size());
      r.scenario.reset();
      return;
    }
    r.slot_prefix.assign(a.slot_participants().begin(), a.slot_participants().end());
    r.world_prefix = dds::PrefixOf(info.publication_handle);
    r.info.scenario = r.scenario->name;
    r.info.seed = a.seed();
    r.info.agents = a.agent_count();
    r.info.scenario_yaml = a.scenario_yaml();
    r.info.perturb = a.perturb();
    // The live view first: the recorder hands it the steps it assembles.
    if (options_.live) options_.live->BeginRun(a.run_id(), *r.scenario);
    recorder_->BeginRun(r.info);
    current_run_ = a.run_id();
    world_.Pin(r.world_prefix);
    world_.RunStarted(Clock::now());
    // States of this run that came before its assignment.
    std::deque<HeldState> held;
    held.swap(held_);
    for (const auto& h : held) {
      if (h.state.run_id() == a.run_id()) {
        OnState(h.state, h.source, h.via_world);
      } else {
        held_.push_back(h);
      }
    }
    // And its outcome, if the run ended before its assignment reached us.
    std::deque<HeldOutcome> outcomes;
    outcomes.swap(held_outcomes_);
    for (const auto& h : outcomes) {
      if (h.outcome.run_id() == a.run_id()) {
        OnOutcome(r, h.outcome);
      } else {
        held_outcomes_.push_back(h);
      }
    }
    log().info("run {:016x}: scenario '{}', seed {}, {} agents -> {}", a.run_id(), r.info.scenario, a.seed(),
               a.agent_count(), recorder_->Location(a.run_id()));
  });
}

void MonitorNode::HandleTicks() {
  tick_reader_->TakeAll([&](const wire::Tick& t, const SampleInfo& info) {
    const std::string source = dds::PrefixOf(info.publication_handle);
    if (t.command() == wire::TICK_SHUTDOWN) {
      // The world's command only (any world before the first assignment).
      if (world_.FromWorld(source)) shutdown_ = true;
      return;
    }
    RunData& r = Data(t.run_id());
    const std::uint32_t n = r.scenario ? static_cast<std::uint32_t>(r.scenario->agents.size()) : kMaxAgents;
    std::optional<dds::Reject> bad = dds::CheckTick(t, t.run_id(), n);
    // A run's ticks come from the world that assigned it.
    if (!bad && r.scenario && source != r.world_prefix) bad = dds::Reject::kForeignWriter;
    if (bad) {
      Reject(r, *bad, source, "tick");
      return;
    }
    if (r.scenario) world_.Ticked(Clock::now());
  });
}

void MonitorNode::HandleStates() {
  if (steps_reader_) {
    HandleSteps();
    return;
  }
  state_reader_->TakeAll(
      [&](const wire::State& s, const SampleInfo& info) { OnState(s, dds::PrefixOf(info.publication_handle)); });
}

void MonitorNode::HandleSteps() {
  steps_reader_->TakeAll([&](const wire::StepStates& b, const SampleInfo& info) {
    const std::string source = dds::PrefixOf(info.publication_handle);
    for (const auto& s : b.states()) {
      // Every state of a step's sample belongs to that run and step.
      if (s.run_id() != b.run_id() || s.step() != b.step()) {
        if (const auto it = runs_.find(b.run_id()); it != runs_.end()) {
          Reject(it->second, dds::Reject::kBadValue, source, "steps");
        } else {
          stray_rejects_.Count(dds::Reject::kBadValue, source);
        }
        continue;
      }
      OnState(s, source, true);
    }
  });
}

void MonitorNode::OnState(const wire::State& s, const std::string& source, bool via_world) {
  if (recorded_runs_.count(s.run_id()) != 0) return;  // late: the run's summary is written
  const auto it = runs_.find(s.run_id());
  if (it == runs_.end() || !it->second.scenario) {
    if (held_.size() >= kMaxHeldStates) {
      stray_rejects_.Count(dds::Reject::kWrongRun, held_.front().source);
      held_.pop_front();
    }
    held_.push_back({s, source, via_world});
    return;
  }
  RunData& r = it->second;
  const std::uint32_t n = static_cast<std::uint32_t>(r.scenario->agents.size());
  // Nothing runs further than the step limit.
  const std::uint64_t max_step = r.scenario->StepCount();
  std::optional<dds::Reject> bad = dds::CheckState(s, s.run_id(), n, {0, max_step});
  // Slot k's states come only from the participant assigned slot k, or
  // through the world that assigned the run.
  if (!bad && source != (via_world ? r.world_prefix : r.slot_prefix[s.agent_id()])) bad = dds::Reject::kForeignWriter;
  if (bad) {
    Reject(r, *bad, source, via_world ? "steps" : "state");
    return;
  }
  if (options_.live) {
    options_.live->AddState(s.run_id(), s.step(), dds::FromWire(s), s.compute_time_s(), dds::DecisionFromWire(s));
  }
  // A state of a step already recorded (a duplicate, or one given up) is stale.
  if (!recorder_->AddState(s.run_id(), s.step(), dds::FromWire(s), s.compute_time_s(), dds::DecisionFromWire(s))) {
    r.rejects.Count(dds::Reject::kStaleStep);
  }
}

void MonitorNode::Reject(RunData& r, dds::Reject why, const std::string& source, const std::string& what) {
  node_.Reject(r.rejects, why, source, what, "run " + core::Hex16(r.info.run_id) + ": ");
}

bool MonitorNode::FinishRun(RunData& r, bool give_up) {
  // Lost samples are repaired within a few heartbeats (more under loss):
  // the record waits up to the repair wait for the last steps.
  const bool overdue = give_up || Clock::now() - r.summary_at > dds::Seconds(options_.repair_wait_s);
  recorder_->SetRejected(r.info.run_id, r.rejects.Summary());
  return recorder_->Service(r.info.run_id, overdue);
}

void MonitorNode::ServiceRuns() {
  for (auto it = runs_.begin(); it != runs_.end();) {
    RunData& r = it->second;
    if (!r.summary) {
      ++it;
      continue;
    }
    const bool closed = FinishRun(r);
    if (closed && current_run_ == it->first) {
      current_run_.reset();
      world_.RunEnded();
    }
    if (closed) recorded_runs_.insert(it->first);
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
    recorder_->AddEvent(e.run_id(), ev);
    if (options_.live) options_.live->AddEvent(e.run_id(), ev);
    if (ev.type == core::EventType::kLost) log().warn("run {:016x}: agent {} lost", e.run_id(), ev.agent_a);
  });
}

void MonitorNode::HandleOutcomes() {
  outcome_reader_->TakeAll([&](const wire::Outcome& o, const SampleInfo& info) {
    RunData& r = Data(o.run_id());
    if (auto bad = dds::CheckOutcome(o)) {
      r.rejects.Count(*bad);
      log().error("run {:016x}: outcome rejected ({})", o.run_id(), dds::ToString(*bad));
      return;
    }
    if (!r.scenario) {
      // Not assigned (yet): held until its assignment comes, or rejected as
      // wrong-run (another run on the domain) when it overflows or at exit.
      runs_.erase(o.run_id());
      if (held_outcomes_.size() >= kMaxHeldOutcomes) {
        stray_rejects_.Count(dds::Reject::kWrongRun, held_outcomes_.front().source);
        held_outcomes_.pop_front();
      }
      held_outcomes_.push_back({o, dds::PrefixOf(info.publication_handle)});
      return;
    }
    OnOutcome(r, o);
  });
}

void MonitorNode::OnOutcome(RunData& r, const wire::Outcome& o) {
  // Events are reliable and come from the same writer participant, but on
  // another topic: take what is there before the outcome closes the run.
  HandleEvents();
  if (r.summary) return;  // a duplicate
  RunSummary summary;
  summary.outcome = dds::FromWire(o);
  summary.wall_time_s = o.wall_time_s();
  summary.agents_lost = o.agents_lost();
  r.summary = summary;
  r.summary_at = Clock::now();
  recorder_->SetOutcome(o.run_id(), summary);
  // Closed by ServiceRuns once the run's steps are recorded (or overdue).
}

}  // namespace uavsim::monitor
