// The lossy test transport (dds/lossy_transport.hpp) against the stall it
// replaced: a reliable writer's history of 40 samples, sent to a reader that
// joins late, reaches it at 5 % and 20 % loss. Fast DDS packs such a burst
// into one datagram; with the transport's own per-submessage percentages that
// datagram was dropped on every retry and the reader never got the samples.
// Two participants in this process (intra-process delivery off), each over
// its own lossy transport, on the test's own domain (tests/domains.cmake, LOSS_HISTORY).
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "dds/conversions.hpp"
#include "dds/node_options.hpp"
#include "dds/node_support.hpp"
#include "dds/participant.hpp"
#include "dds/profiles.hpp"
#include "dds/topics.hpp"
#include "tests/integration/transport_participants.hpp"

namespace uavsim::dds {
namespace {

constexpr int kSamples = 40;

void LateReaderGetsTheHistory(int percent, int domain) {
  NodeOptions options = OverTheTransport(domain);
  options.loss_percent = percent;
  auto log = MakeLogger("lossy_history_" + std::to_string(percent), options.log_level);
  Participant writer_side(options, "history_writer", *log);
  StateWriter writer(writer_side, kStateTopic);
  for (int k = 0; k < kSamples; ++k) {
    core::AgentState s;
    s.id = 1;
    s.position_enu_m = {static_cast<double>(k), 0.0, 100.0};
    writer.Write(ToWire(s, 77, static_cast<std::uint64_t>(k), 0.0));
  }
  Participant reader_side(options, "history_reader", *log);
  StateReader reader(reader_side, kStateTopic);
  std::vector<std::uint64_t> steps;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (static_cast<int>(steps.size()) < kSamples && std::chrono::steady_clock::now() < deadline) {
    reader.TakeAll([&](const wire::State& s, const eprosima::fastdds::dds::SampleInfo&) { steps.push_back(s.step()); });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(static_cast<int>(steps.size()), kSamples)
      << "the late reader got " << steps.size() << " of the writer's " << kSamples << " samples within 30 s";
  for (int k = 0; k < kSamples; ++k) EXPECT_EQ(steps[k], static_cast<std::uint64_t>(k));
}

TEST(LossyTransport, LateReaderGetsAWritersHistoryAt5Percent) {
  LateReaderGetsTheHistory(5, UAVSIM_DOMAIN_LOSS_HISTORY);
}

TEST(LossyTransport, LateReaderGetsAWritersHistoryAt20Percent) {
  LateReaderGetsTheHistory(20, UAVSIM_DOMAIN_LOSS_HISTORY + 1);
}

}  // namespace
}  // namespace uavsim::dds
