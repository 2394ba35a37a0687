// monitor/file_recorder: the per-run JSON summary is well-formed.
#include "monitor/file_recorder.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uavsim {
namespace {

TEST(Monitor, SummaryJsonHasTheOutcome) {
  monitor::RunSummary s;
  s.outcome.scenario = "q\"uote";
  s.outcome.state_hash = 0xabcULL;
  core::Event lost;
  lost.type = core::EventType::kLost;
  lost.agent_a = 2;
  s.events.push_back(lost);
  s.agents_lost = 1;
  const std::string j = monitor::SummaryJson(0x10, s);
  EXPECT_NE(j.find("\"run_id\": \"0000000000000010\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"state_hash\": \"0000000000000abc\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"scenario\": \"q\\\"uote\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"type\": \"lost\""), std::string::npos) << j;
}

}  // namespace
}  // namespace uavsim
