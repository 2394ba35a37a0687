#include "dds/lossy_transport.hpp"

#include <limits>
#include <memory>
#include <string>

#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include "dds/dds_error.hpp"

namespace uavsim::dds {

namespace {

// splitmix64's finaliser: consecutive inputs give independent-looking outputs.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

DatagramLoss::DatagramLoss(int percent, std::uint64_t seed) : percent_(percent), threshold_(0), seed_(Mix(seed)) {
  if (percent < 0 || percent > 100) {
    throw DdsError("loss percentage must be in 0..100, got " + std::to_string(percent));
  }
  threshold_ = static_cast<std::uint64_t>(percent) * (std::numeric_limits<std::uint64_t>::max() / 100);
}

bool DatagramLoss::Drop() {
  if (percent_ == 100) return true;
  const std::uint64_t i = sent_.fetch_add(1, std::memory_order_relaxed);
  return Mix(seed_ ^ Mix(i)) < threshold_;
}

void UseLossyTransport(eprosima::fastdds::dds::DomainParticipantQos& qos, int percent, std::uint64_t seed) {
  if (percent < 1 || percent > 100) {
    throw DdsError("loss percentage must be in 1..100, got " + std::to_string(percent));
  }
  auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
  // The per-submessage percentages stay 0 (the header says why); the filter
  // sees every datagram, discovery included, once per destination.
  auto loss = std::make_shared<DatagramLoss>(percent, seed);
  lossy->messages_filter_ = [loss](eprosima::fastrtps::rtps::CDRMessage_t&) { return loss->Drop(); };
  qos.transport().use_builtin_transports = false;  // no shared memory, no plain UDP
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(lossy);
}

}  // namespace uavsim::dds
