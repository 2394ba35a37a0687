// dds/lossy_transport: the per-datagram loss decisions (no participant).
#include "dds/lossy_transport.hpp"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "dds/dds_error.hpp"

namespace uavsim::dds {
namespace {

int Drops(DatagramLoss& loss, int n) {
  int dropped = 0;
  for (int i = 0; i < n; ++i) dropped += loss.Drop() ? 1 : 0;
  return dropped;
}

TEST(DatagramLoss, DropsTheGivenFraction) {
  for (const int percent : {1, 5, 10, 30}) {
    DatagramLoss loss(percent, 7);
    const int n = 200000;
    const double fraction = static_cast<double>(Drops(loss, n)) / n;
    // Binomial: the standard deviation at 30 % is 0.1 %; 0.5 % is 5 of them.
    EXPECT_NEAR(fraction, percent / 100.0, 0.005) << percent << " %";
  }
}

TEST(DatagramLoss, NoneAndAll) {
  DatagramLoss none(0, 1);
  DatagramLoss all(100, 1);
  EXPECT_EQ(Drops(none, 10000), 0);
  EXPECT_EQ(Drops(all, 10000), 10000);
}

TEST(DatagramLoss, NoPeriodicPattern) {
  // Fast DDS's own percentages drop every 20th submessage at 5 %: a fixed
  // period. Here the gaps between drops vary, and runs of two or more drops
  // in a row occur (at 5 %, one in 20 drops is followed by another).
  DatagramLoss loss(5, 3);
  std::vector<int> gaps;
  int since = 0;
  int doubles = 0;
  bool last = false;
  for (int i = 0; i < 100000; ++i) {
    const bool d = loss.Drop();
    if (d) {
      gaps.push_back(since);
      if (last) ++doubles;
      since = 0;
    } else {
      ++since;
    }
    last = d;
  }
  ASSERT_GT(gaps.size(), 4000u);
  int distinct = 0;
  std::vector<bool> seen(100000, false);
  for (const int g : gaps) {
    if (!seen[g]) ++distinct;
    seen[g] = true;
  }
  EXPECT_GT(distinct, 50) << "gaps between drops should vary";
  EXPECT_GT(doubles, 100) << "consecutive drops should occur";
  EXPECT_LT(doubles, 400);
}

TEST(DatagramLoss, SeedsGiveDifferentPatterns) {
  DatagramLoss a(50, 1);
  DatagramLoss b(50, 2);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) differ += a.Drop() != b.Drop() ? 1 : 0;
  EXPECT_GT(differ, 400);
  EXPECT_LT(differ, 600);
}

TEST(DatagramLoss, SharedBetweenThreads) {
  DatagramLoss loss(10, 9);
  std::vector<int> dropped(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { dropped[t] = Drops(loss, 50000); });
  for (auto& t : threads) t.join();
  int total = 0;
  for (const int d : dropped) total += d;
  EXPECT_NEAR(total / 200000.0, 0.10, 0.005);
}

TEST(DatagramLoss, RejectsOutOfRange) {
  EXPECT_THROW(DatagramLoss(-1, 0), DdsError);
  EXPECT_THROW(DatagramLoss(101, 0), DdsError);
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_THROW(UseLossyTransport(qos, 0, 1), DdsError);
  EXPECT_NO_THROW(UseLossyTransport(qos, 5, 1));
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_EQ(qos.transport().user_transports.size(), 1u);
}

}  // namespace
}  // namespace uavsim::dds
