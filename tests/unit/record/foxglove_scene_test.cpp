// FoxgloveScene: the channels and schema names, what one step produces, the
// trail and markers, collisions as markers and log messages, simulated time,
// and bad steps.
#include "record/foxglove_scene.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::record {
namespace {

core::Scenario TwoAgents() {
  core::Scenario s;
  s.name = "two";
  s.dt_s = 0.25;
  for (int i = 0; i < 2; ++i) {
    core::AgentSpec a;
    a.name = "A" + std::to_string(i + 1);
    a.radius_m = 2.5;
    a.waypoints_enu_m = {Eigen::Vector3d(100.0 * i, 50, 0)};
    s.agents.push_back(a);
  }
  return s;
}

SceneStep Step(std::uint64_t k, double x0) {
  SceneStep s;
  s.step = k;
  for (std::uint32_t i = 0; i < 2; ++i) {
    core::AgentState a;
    a.id = i;
    a.position_enu_m = {x0 + 10.0 * i, 0, 0};
    a.velocity_enu_mps = {18, 0, 0};
    s.states.push_back(a);
  }
  return s;
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(FoxgloveScene, Channels) {
  FoxgloveScene scene(TwoAgents(), "run 1");
  const auto& c = scene.Channels();
  ASSERT_EQ(c.size(), 7U);
  EXPECT_EQ(c[0].topic, "/scene/uavs");
  EXPECT_EQ(c[0].schema_name, "foxglove.SceneUpdate");
  EXPECT_EQ(c[1].schema_name, "foxglove.SceneUpdate");
  EXPECT_EQ(c[2].schema_name, "foxglove.FrameTransforms");
  EXPECT_EQ(c[3].schema_name, "foxglove.Log");
  EXPECT_EQ(c[4].topic, "/uavsim/frame");
  EXPECT_EQ(c[6].topic, "/agent/1");
  EXPECT_EQ(c[6].schema_name, "uavsim.AgentStep");
}

TEST(FoxgloveScene, StepsTrailsMarkersAndTime) {
  FoxgloveScene scene(TwoAgents(), "run 1", 3);
  auto first = scene.Step(Step(0, 0));
  // uavs, markers (first step), tf, frame, 2 agents.
  ASSERT_EQ(first.size(), 6U);
  EXPECT_EQ(first[1].channel, 1U);
  auto second = scene.Step(Step(4, 5));
  ASSERT_EQ(second.size(), 5U) << "markers only when they change";
  for (const SceneMessage& m : second) EXPECT_EQ(m.log_time_ns, 1000000000ULL);  // step 4 * 0.25 s
  EXPECT_NE(second[0].json.find("\"sec\":1,\"nsec\":0"), std::string::npos);
  EXPECT_EQ(Count(second[0].json, "\"id\":\"uav/"), 2U);
  EXPECT_NE(second[0].json.find("\"size\":{\"x\":5.000"), std::string::npos) << "a sphere of the radius";
  scene.Step(Step(5, 10));
  const auto fourth = scene.Step(Step(6, 15));
  // Trail of 3 points: x = 5, 10, 15 for agent 0 (0 dropped).
  const std::string& uavs = fourth[0].json;
  const auto trail = uavs.find("\"points\":[");
  ASSERT_NE(trail, std::string::npos);
  const std::string oldest = "\"points\":[{\"x\":5.000,\"y\":0.000";
  EXPECT_EQ(uavs.compare(trail, oldest.size(), oldest), 0) << uavs.substr(trail, 60);
  // The agent channel has the exact position.
  EXPECT_NE(fourth.back().json.find("\"position_enu_m\":{\"x\":25,\"y\":0,\"z\":0}"), std::string::npos)
      << fourth.back().json;
}

TEST(FoxgloveScene, CollisionsAreLoggedAndMarked) {
  FoxgloveScene scene(TwoAgents(), "run 1");
  scene.Step(Step(0, 0));
  SceneStep s = Step(1, 0);
  core::Event e;
  e.type = core::EventType::kCollision;
  e.step = 1;
  e.time_s = 0.375;
  e.agent_a = 0;
  e.agent_b = 1;
  e.distance_m = 4.9;
  s.events.push_back(e);
  const auto out = scene.Step(s);
  ASSERT_GE(out.size(), 2U);
  EXPECT_EQ(out[0].channel, 3U);  // the log message first, at the event's time
  EXPECT_EQ(out[0].log_time_ns, 375000000ULL);
  EXPECT_NE(out[0].json.find("collision: A1 and A2"), std::string::npos);
  EXPECT_NE(out[0].json.find("\"level\":4"), std::string::npos);
  bool marked = false;
  for (const auto& m : out) marked |= m.channel == 1 && m.json.find("collision/0") != std::string::npos;
  EXPECT_TRUE(marked);
}

TEST(FoxgloveScene, BadSteps) {
  FoxgloveScene scene(TwoAgents(), "run 1");
  SceneStep s = Step(0, 0);
  s.states.pop_back();
  EXPECT_THROW(scene.Step(s), std::invalid_argument);
  s = Step(0, 0);
  std::swap(s.states[0], s.states[1]);
  EXPECT_THROW(scene.Step(s), std::invalid_argument);
  s = Step(0, 0);
  s.decisions.resize(1);
  EXPECT_THROW(scene.Step(s), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::record
