// world/admission: who joined, who left, who is ready, and the slot plan.
#include "world/admission.hpp"

#include <memory>

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

namespace uavsim::world {
namespace {

spdlog::logger& Log() {
  static auto log = std::make_shared<spdlog::logger>("admission-test", std::make_shared<spdlog::sinks::null_sink_mt>());
  return *log;
}

wire::Join MakeJoin(const std::string& id, wire::Role role, int slot = -1, bool idle = true) {
  wire::Join j;
  j.instance_id(id);
  j.role(role);
  j.host("h");
  j.pid(7);
  j.requested_slot(slot);
  j.idle(idle);
  return j;
}

const auto kAll = [](const Peer&) { return true; };

TEST(Admission, ReadyPeersAreIdleReachableAndInJoinOrder) {
  Admission a(Log());
  a.OnJoin(MakeJoin("b", wire::ROLE_AGENT), "pb", "hb");
  a.OnJoin(MakeJoin("a", wire::ROLE_AGENT), "pa", "ha");
  a.OnJoin(MakeJoin("m", wire::ROLE_MONITOR), "pm", "hm");
  a.OnJoin(MakeJoin("c", wire::ROLE_AGENT, -1, false), "pc", "hc");  // busy
  EXPECT_EQ(a.Count(wire::ROLE_AGENT), 3u);
  EXPECT_EQ(a.Count(wire::ROLE_MONITOR), 1u);
  auto ready = a.Ready(wire::ROLE_AGENT, kAll);
  ASSERT_EQ(ready.size(), 2u);
  EXPECT_EQ(ready[0].instance_id, "b") << "join order, not name order";
  EXPECT_EQ(ready[1].instance_id, "a");
  EXPECT_EQ(ready[0].prefix, "pb");
  ready = a.Ready(wire::ROLE_AGENT, [](const Peer& p) { return p.prefix != "pb"; });
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].instance_id, "a") << "an unreachable peer is not ready";
  a.MarkBusy("a");
  EXPECT_TRUE(a.Ready(wire::ROLE_AGENT, [](const Peer& p) { return p.prefix != "pb"; }).empty());
  // A later idle join (the agent finished its run) makes it ready again, keeping its join order.
  a.OnJoin(MakeJoin("a", wire::ROLE_AGENT), "pa", "ha");
  ready = a.Ready(wire::ROLE_AGENT, kAll);
  ASSERT_EQ(ready.size(), 2u);
  EXPECT_EQ(ready[0].instance_id, "b");
}

TEST(Admission, AMonitorSaysWhetherItReadsTheAgentsStates) {
  Admission a(Log());
  wire::Join reads = MakeJoin("m1", wire::ROLE_MONITOR);
  reads.reads_states(true);
  a.OnJoin(reads, "p1", "h1");
  a.OnJoin(MakeJoin("m2", wire::ROLE_MONITOR), "p2", "h2");
  const auto ready = a.Ready(wire::ROLE_MONITOR, [](const Peer& p) { return !p.reads_states; });
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].instance_id, "m2");
  const auto all = a.Ready(wire::ROLE_MONITOR, kAll);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(all[0].reads_states);
  EXPECT_FALSE(all[1].reads_states);
}

TEST(Admission, AnInstanceIdBelongsToTheParticipantThatAnnouncedItFirst) {
  Admission a(Log());
  a.OnJoin(MakeJoin("x", wire::ROLE_AGENT, 2), "p1", "h1");
  a.OnJoin(MakeJoin("x", wire::ROLE_AGENT, 0, false), "p2", "h2");  // hijack attempt
  const auto ready = a.Ready(wire::ROLE_AGENT, kAll);
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].prefix, "p1");
  EXPECT_EQ(ready[0].requested_slot, 2);
  EXPECT_TRUE(ready[0].idle);
}

TEST(Admission, APeerWhoseJoinInstanceEndedIsForgotten) {
  Admission a(Log());
  a.OnJoin(MakeJoin("x", wire::ROLE_AGENT), "p1", "h1");
  a.OnJoin(MakeJoin("y", wire::ROLE_AGENT), "p2", "h2");
  a.OnLeft("unknown-handle");
  EXPECT_EQ(a.Count(wire::ROLE_AGENT), 2u);
  a.OnLeft("h1");
  ASSERT_EQ(a.Count(wire::ROLE_AGENT), 1u);
  EXPECT_EQ(a.Ready(wire::ROLE_AGENT, kAll)[0].instance_id, "y");
  a.OnLeft("h1");  // twice: nothing more
  EXPECT_EQ(a.Count(wire::ROLE_AGENT), 1u);
}

Peer Agent(const std::string& id, int slot) {
  Peer p;
  p.instance_id = id;
  p.requested_slot = slot;
  return p;
}

TEST(PlanSlots, RequestedSlotsFirstThenTheFreeOnesInOrder) {
  const auto plan = PlanSlots({Agent("a", -1), Agent("b", 2), Agent("c", -1), Agent("d", 0)}, 4, Log());
  EXPECT_EQ(plan, (std::vector<std::uint32_t>{1, 2, 3, 0}));
}

TEST(PlanSlots, TakenOrOutOfRangeRequestsGetAnotherSlot) {
  const auto plan = PlanSlots({Agent("a", 1), Agent("b", 1), Agent("c", 9)}, 3, Log());
  EXPECT_EQ(plan, (std::vector<std::uint32_t>{1, 0, 2}));
  // Every slot exactly once.
  std::vector<bool> seen(3, false);
  for (auto s : plan) seen.at(s) = true;
  EXPECT_EQ(seen, (std::vector<bool>{true, true, true}));
}

}  // namespace
}  // namespace uavsim::world
