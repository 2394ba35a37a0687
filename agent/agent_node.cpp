#include "agent/agent_node.hpp"

#include <algorithm>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "core/simulator.hpp"
#include "dds/conversions.hpp"
#include "dds/guid.hpp"
#include "dds/instance_filter.hpp"
#include "dds/profiles.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::agent {

namespace {

using dds::Seconds;

std::string LoggerName(int slot) {
  return slot >= 0 ? "agent-" + std::to_string(slot) : "agent-p" + std::to_string(::getpid());
}

}  // namespace

namespace {
// Deadlines grow with the loss rate (liveliness and repairs take longer).
AgentOptions Scaled(AgentOptions o) {
  if (const double f = dds::LossTimeoutScale(o.node.loss_percent); f > 1.0) {
    o.world_timeout_s *= f;
    o.start_timeout_s *= f;
    o.ready_timeout_s *= f;
    o.repair_wait_s *= f;
  }
  return o;
}
}  // namespace

AgentNode::AgentNode(AgentOptions options)
    : options_(Scaled(std::move(options))),
      node_(options_.node, LoggerName(options_.requested_slot)),
      world_(options_.world_timeout_s, options_.start_timeout_s) {
  if (const double f = node_.loss_scale(); f > 1.0) {
    log().info("{} % loss: deadlines scaled by {:.2f} (world lost after {:.1f} s without a tick)",
               options_.node.loss_percent, f, options_.world_timeout_s);
  }
  dds::Participant& p = node_.participant();
  dds::Wakeup* w = &node_.wakeup();
  // Readers first: by the time the world sees our join, they exist.
  // Only our own assignment: the world's writer then sends each agent its
  // own (writer-side filtering) instead of every assignment, scenario text
  // and all, to every agent (N^2 x the scenario at a run's start).
  const dds::ContentFilter own_assignment{
      dds::kInstanceFilterClass, dds::kInstanceFilterExpression, {node_.instance_id()}};
  assign_reader_ = std::make_unique<dds::AssignReader>(p, dds::kAssignTopic, w, &own_assignment);
  // No state reader until a peer-to-peer run needs one: with hub delivery
  // every state sample would still be delivered to it (N^2 a step).
  state_writer_ = std::make_unique<dds::StateWriter>(p, dds::kStateTopic, w);
  join_writer_ = std::make_unique<dds::JoinWriter>(p, dds::kJoinTopic, w);
  // Last: its listener steps and writes with the writers above.
  tick_reader_ = std::make_unique<dds::TickReader>(p, dds::kTickTopic, w, nullptr, [this] { OnTicks(); });
}

AgentNode::~AgentNode() {
  {
    std::lock_guard<std::mutex> lock(mutex_);  // a listener call under way ends first
    closing_ = true;
  }
  tick_reader_.reset();  // before the run state it steps goes
}

int AgentNode::Run() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    node_.PublishJoin(*join_writer_, wire::ROLE_AGENT, options_.requested_slot, true);
  }
  log().info("joined domain {} as {}", options_.node.domain_id, node_.instance_id());
  for (;;) {
    if (node_.stop().requested()) {
      log().info("signal {}: exiting", node_.stop().signal());
      return dds::kExitOk;
    }
    if (want_state_reader_ && !state_reader_) {
      // Created without mutex_ (creating a reader takes Fast DDS's receive
      // locks, which a tick listener may hold while it waits for mutex_),
      // before state 0 is published (MaybePublishInitial waits for every
      // reader of the run to match our writer, the peers' included);
      // TRANSIENT_LOCAL hands it the peers' states 0 that came before.
      state_reader_ = std::make_unique<dds::StateReader>(node_.participant(), dds::kStateTopic, &node_.wakeup());
    }
    bool running = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (listener_error_) std::rethrow_exception(listener_error_);
      if (shutdown_) break;
      HandleAssigns();
      HandleStates();
      MaybePublishInitial();
      MaybeStep();
      if (auto rc = CheckWorld()) return *rc;
      // Wake on a tick the main thread must act on, an assignment, a match
      // change, or once the states the pending tick needs can all be there;
      // at the latest for the deadline checks.
      if (state_reader_) {
        const std::uint64_t needed = StatesNeeded();
        state_reader_->WakeWhenUnread(needed);
        if (needed != dds::StateReader::kNeverWake && state_reader_->unread() >= needed) continue;
      }
      running = run_.has_value();
    }
    node_.wakeup().WaitFor(std::chrono::milliseconds(running ? 100 : 250));
  }
  // Let every reader (a monitor behind, repairing a loss) get our last states;
  // a signal (the launcher stopping us) ends the wait.
  const auto until = Clock::now() + Seconds(options_.repair_wait_s);
  bool acked = state_writer_->WaitForAcknowledgments(0.1);
  while (!acked && Clock::now() < until && !node_.stop().requested())
    acked = state_writer_->WaitForAcknowledgments(0.1);
  log().info("shutdown command: exiting{}", acked ? "" : " (states not acknowledged by every reader)");
  return dds::kExitOk;
}

std::uint64_t AgentNode::StatesNeeded() const {
  if (!run_ || run_->hub || !run_->pending || !run_->own.IsActive()) return dds::StateReader::kNeverWake;
  const auto it = run_->states.find(run_->pending->step());
  std::uint64_t missing = 0;
  for (std::uint32_t id : run_->pending->active()) {
    if (id != run_->slot && (it == run_->states.end() || it->second.count(id) == 0)) ++missing;
  }
  return missing == 0 ? 1 : missing;
}

void AgentNode::HandleAssigns() {
  assign_reader_->TakeAll([&](const wire::Assign& a, const eprosima::fastdds::dds::SampleInfo& info) {
    if (a.instance_id() != node_.instance_id()) {  // someone else's: the reader's filter should have kept it out
      log().warn("assignment for {} passed this agent's instance filter: ignored", a.instance_id());
      return;
    }
    if (served_runs_.count(a.run_id()) != 0) return;
    if (run_) {
      log().warn("assignment to run {:016x} while in run {:016x}: ignored", a.run_id(), run_->run_id);
      return;
    }
    RunState r;
    r.run_id = a.run_id();
    r.slot = a.slot();
    try {
      r.scenario = loader::LoadScenarioText(a.scenario_yaml(), "assign(run " + std::to_string(a.run_id()) + ")");
    } catch (const loader::ConfigError& e) {
      log().error("assigned scenario rejected: {}", e.what());
      return;
    }
    if (r.slot >= r.scenario.agents.size()) {
      log().error("assigned slot {} but the scenario has {} agents", r.slot, r.scenario.agents.size());
      return;
    }
    node_.RenameLogger(LoggerName(static_cast<int>(r.slot)));
    r.controller = std::make_unique<core::AgentController>(r.slot, r.scenario.agents[r.slot], r.scenario.algorithm,
                                                           r.scenario.dt_s, r.scenario.waypoint_tolerance_m, a.seed());
    r.own = core::InitialStates(r.scenario, a.seed(), a.perturb()).at(r.slot);
    r.state_readers.assign(a.state_reader_participants().begin(), a.state_reader_participants().end());
    r.slot_prefix.assign(a.slot_participants().begin(), a.slot_participants().end());
    if (r.slot_prefix.size() != r.scenario.agents.size()) {
      log().error("assignment names the participants of {} slots, the scenario has {} agents: ignored",
                  r.slot_prefix.size(), r.scenario.agents.size());
      return;
    }
    r.hub = a.delivery() != wire::DELIVERY_P2P;
    if (!r.hub) want_state_reader_ = true;  // Run() creates it
    r.assigned_at = Clock::now();
    world_.Pin(dds::PrefixOf(info.publication_handle));
    world_.RunStarted(r.assigned_at);
    log().info("assigned slot {} ('{}') of run {:016x}, scenario '{}', seed {}, {} delivery", r.slot,
               r.scenario.agents[r.slot].name, r.run_id, r.scenario.name, a.seed(), r.hub ? "hub" : "peer-to-peer");
    served_runs_.insert(r.run_id);
    run_ = std::move(r);
  });
}

void AgentNode::MaybePublishInitial() {
  if (!run_ || run_->published_initial) return;
  if (!run_->hub && !state_reader_) return;  // Run() creates it first
  // State 0 is our "ready": hold it until the state reader of every
  // participant the assignment names (world, monitors, peers with
  // peer-to-peer delivery) has matched our writer, bounded. By identity: a
  // reader of someone else (another vendor's tool) does not count.
  std::size_t unmatched = 0;
  for (const auto& p : run_->state_readers) unmatched += state_writer_->matched().Has(p) ? 0 : 1;
  const bool late = Clock::now() - run_->assigned_at > Seconds(options_.ready_timeout_s);
  if (unmatched != 0 && !late) return;
  if (unmatched != 0) {
    log().warn("state writer matched {} of the run's {} state readers after {:.1f} s: publishing state 0 anyway",
               run_->state_readers.size() - unmatched, run_->state_readers.size(), options_.ready_timeout_s);
  }
  state_writer_->Write(dds::ToWire(run_->own, run_->run_id, 0, 0.0));
  run_->published_initial = true;
  world_.RestartTimer(Clock::now());
}

void AgentNode::OnTicks() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_ || listener_error_ || shutdown_) return;
  bool wake = false;
  try {
    const bool had_run = run_.has_value();
    HandleTicks();
    MaybeStep();
    // The main thread acts on the end of a run or the shutdown, and gathers
    // the peers' states a pending peer-to-peer tick waits for.
    wake = shutdown_ || had_run != run_.has_value() || (run_ && run_->pending);
  } catch (...) {  // nothing may escape into Fast DDS
    listener_error_ = std::current_exception();
    wake = true;
  }
  if (wake) node_.wakeup().Notify();
}

void AgentNode::HandleTicks() {
  tick_reader_->TakeAll([&](const wire::Tick& t, const eprosima::fastdds::dds::SampleInfo& info) {
    // Ticks come from the world that assigned us (any world before that).
    const std::string source = dds::PrefixOf(info.publication_handle);
    const bool from_world = world_.FromWorld(source);
    if (t.command() == wire::TICK_SHUTDOWN && from_world) {
      shutdown_ = true;
      return;
    }
    if (!run_) return;  // between runs: a late tick of a finished run
    const std::uint32_t n = static_cast<std::uint32_t>(run_->scenario.agents.size());
    std::optional<dds::Reject> bad = dds::CheckTick(t, run_->run_id, n);
    if (!bad && !from_world) bad = dds::Reject::kForeignWriter;
    // Hub delivery: a step tick must carry the snapshot (validated above
    // against its active set); peer-to-peer ticks carry none.
    if (!bad && t.command() == wire::TICK_STEP && run_->hub != !t.sensed().empty() && !t.active().empty()) {
      bad = dds::Reject::kBadValue;
    }
    if (bad) {
      node_.Reject(run_->rejects, *bad, source, "tick");
      return;
    }
    world_.Ticked(Clock::now());
    if (t.command() == wire::TICK_END) {
      EndRun("end of run");
      return;
    }
    if (!run_->own.IsActive()) return;  // we left the run; the others go on
    if (t.step() != run_->own_step) {
      run_->rejects.Count(t.step() < run_->own_step ? dds::Reject::kStaleStep : dds::Reject::kFutureStep);
      return;
    }
    run_->pending = t;
  });
}

void AgentNode::HandleStates() {
  // Between runs the samples stay in the reader: a peer's state 0 may come
  // before our assignment does.
  if (!run_ || !state_reader_) return;
  const std::string own_prefix = node_.participant().prefix();
  state_reader_->TakeAll([&](const wire::State& s, const eprosima::fastdds::dds::SampleInfo& info) {
    const std::string source = dds::PrefixOf(info.publication_handle);
    if (source == own_prefix) return;   // ours, looped back
    if (!run_->own.IsActive()) return;  // we left the run: nothing more to sense
    const std::uint32_t n = static_cast<std::uint32_t>(run_->scenario.agents.size());
    // A peer is at most one step ahead of us (lockstep).
    const dds::StepWindow window{run_->own_step, run_->own_step + 1};
    std::optional<dds::Reject> bad = dds::CheckState(s, run_->run_id, n, window);
    // Slot k's states come only from the participant assigned slot k.
    if (!bad && source != run_->slot_prefix[s.agent_id()]) bad = dds::Reject::kForeignWriter;
    if (bad) {
      node_.Reject(run_->rejects, *bad, source, "state");
      return;
    }
    run_->states[s.step()][s.agent_id()] = dds::FromWire(s);
  });
}

void AgentNode::MaybeStep() {
  if (!run_ || !run_->pending) return;
  RunState& r = *run_;
  const std::uint64_t k = r.pending->step();
  auto& at = r.states[k];
  bool self_active = false;
  for (std::uint32_t id : r.pending->active()) {
    if (id == r.slot) {
      self_active = true;
    } else if (!r.hub && at.count(id) == 0) {
      return;  // still waiting for a peer's state k
    }
  }
  if (!self_active) {  // we left the run (arrived); nothing to fly
    r.pending.reset();
    return;
  }
  // The states at k as the lockstep sees them: the tick's active agents with
  // their published state (hub: their sensed part, all that sensing reads),
  // everyone else inactive (not observed).
  std::vector<core::AgentState> at_k;
  if (r.hub) {
    try {
      at_k = core::StatesFromSensed(dds::FromWire(r.pending->sensed()), r.scenario.agents.size(), r.own);
    } catch (const std::invalid_argument& e) {
      // The snapshot disagrees with our own state: not a tick of our world.
      log().error("tick {} rejected: {}", k, e.what());
      r.rejects.Count(dds::Reject::kBadValue);
      r.pending.reset();
      return;
    }
  } else {
    at_k.resize(r.scenario.agents.size());
    for (std::uint32_t i = 0; i < at_k.size(); ++i) {
      at_k[i].id = i;
      at_k[i].status = core::AgentStatus::kLost;
    }
    for (std::uint32_t id : r.pending->active()) at_k[id] = id == r.slot ? r.own : at[id];
  }
  const auto t0 = Clock::now();
  core::StepOutput out = r.controller->Step(r.own, core::ObservationsFor(r.scenario, at_k, r.slot));
  const double compute_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.own = out.next;
  r.own_step = k + 1;
  ++r.steps_done;
  state_writer_->Write(dds::ToWire(r.own, r.run_id, r.own_step, compute_s, &out.decision));
  r.pending.reset();
  r.states.erase(r.states.begin(), r.states.upper_bound(k));
}

void AgentNode::EndRun(const char* why) {
  log().info("run {:016x} over ({}): {} steps flown, rejected samples: {} (from {} sources)", run_->run_id, why,
             run_->steps_done, run_->rejects.Summary(), run_->rejects.sources());
  run_.reset();
  world_.RunEnded();
  node_.PublishJoin(*join_writer_, wire::ROLE_AGENT, options_.requested_slot, true);
}

std::optional<int> AgentNode::CheckWorld() {
  if (!run_ && options_.persist) {
    // Between runs (no silence rule then) a persistent agent outlives a
    // world that left, and serves the next one.
    const bool matched = dds::Node::WorldMatched(world_, *tick_reader_, *assign_reader_);
    if (world_.Check(Clock::now(), matched, tick_reader_->alive_writers()) == dds::WorldWatchdog::Verdict::kGone) {
      log().info("the world left; staying up for the next one (--persist)");
      world_.Forget();
    }
    return std::nullopt;
  }
  return node_.CheckWorld(world_, *tick_reader_, *assign_reader_, run_ ? run_->run_id : 0);
}

}  // namespace uavsim::agent
