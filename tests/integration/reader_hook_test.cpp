// A reader's on_data hook (dds/endpoints.hpp), on which the agent runs its
// step: Fast DDS calls it on its receive thread for new samples, the hook may
// take them there (the reader's lock is recursive), and the owner's Wakeup is
// not poked for data (only for matches), so the owner's main thread sleeps
// through a step. Two participants in this process, intra-process delivery
// off (the samples come over the transport, as from another process), on the
// test's own domain (tests/domains.cmake, READER_HOOK).
#include <atomic>
#include <chrono>
#include <mutex>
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

using Clock = std::chrono::steady_clock;

template <typename Pred>
bool WaitFor(Pred pred, std::chrono::seconds limit) {
  const auto deadline = Clock::now() + limit;
  while (!pred()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(ReaderHook, TakesTicksOnTheReceiveThreadWithoutWakingTheOwner) {
  const NodeOptions options = OverTheTransport(UAVSIM_DOMAIN_READER_HOOK);
  auto log = MakeLogger("reader_hook", options.log_level);
  Participant world_side(options, "hook_world", *log);
  Participant agent_side(options, "hook_agent", *log);

  std::mutex mutex;
  std::vector<std::uint64_t> steps;
  std::vector<std::thread::id> threads;
  std::atomic<int> calls{0};
  Wakeup owner;
  std::unique_ptr<TickReader> reader;
  reader = std::make_unique<TickReader>(agent_side, kTickTopic, &owner, nullptr, [&] {
    ++calls;
    std::lock_guard<std::mutex> lock(mutex);
    reader->TakeAll([&](const wire::Tick& t, const eprosima::fastdds::dds::SampleInfo&) {
      steps.push_back(t.step());
      threads.push_back(std::this_thread::get_id());
    });
  });
  TickWriter writer(world_side, kTickTopic);
  ASSERT_TRUE(WaitFor([&] { return writer.matched().Has(agent_side.prefix()); }, std::chrono::seconds(20)))
      << "the tick reader did not match the writer within 20 s";
  ASSERT_TRUE(WaitFor([&] { return reader->matched().Has(world_side.prefix()); }, std::chrono::seconds(20)));
  owner.WaitFor(std::chrono::seconds(0));  // forget the match notifications

  constexpr int kTicks = 20;
  for (int k = 0; k < kTicks; ++k) {
    wire::Tick t;
    t.run_id(5);
    t.step(static_cast<std::uint64_t>(k));
    t.command(wire::TICK_STEP);
    writer.Write(t);
  }
  ASSERT_TRUE(WaitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return steps.size() >= static_cast<std::size_t>(kTicks);
      },
      std::chrono::seconds(20)))
      << "the hook took " << steps.size() << " of " << kTicks << " ticks within 20 s";
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(kTicks));
  for (int k = 0; k < kTicks; ++k) EXPECT_EQ(steps[k], static_cast<std::uint64_t>(k)) << "tick " << k;
  for (const auto& id : threads) EXPECT_NE(id, std::this_thread::get_id()) << "taken on the writer's thread";
  EXPECT_GE(calls.load(), 1);
  EXPECT_FALSE(owner.WaitFor(std::chrono::milliseconds(200))) << "the owner was woken for data";
  reader.reset();  // detaches the hook before what it captured goes
}

}  // namespace
}  // namespace uavsim::dds
