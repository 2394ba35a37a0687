// Message loss for tests: replaces a participant's transports with Fast DDS's
// UDPv4 test transport and no shared memory, so every delivery goes through
// it, and drops each datagram it sends with a given probability,
// independently of the datagram's contents and of earlier ones (a network's
// packet loss). Data-sharing (a DataWriter/DataReader QoS) bypasses every
// transport: the endpoints turn it off when loss is on (endpoints.hpp).
//
// Why not the test transport's own drop percentages: they count
// submessages with a deterministic accumulator (every k-th DATA, HEARTBEAT,
// ACKNACK or GAP submessage of a kind) and drop the whole datagram when one
// submessage is due. A datagram of 100 / P DATA submessages or more (a
// repair of that many samples, or a writer's history sent to a late reader,
// which Fast DDS packs into one datagram) then holds a due submessage every
// time it is sent: it is dropped on every retry, and the stream stalls for
// good (RELIABILITY.md, "Message loss").
#pragma once

#include <atomic>
#include <cstdint>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace uavsim::dds {

// Drop decisions at `percent` (0..100): call i drops when a 64-bit hash of
// (seed, i) falls below percent / 100 of its range. Thread-safe (one atomic
// counter), so one instance serves every sending thread of a transport.
class DatagramLoss {
 public:
  // Throws DdsError if `percent` is outside 0..100.
  DatagramLoss(int percent, std::uint64_t seed);
  bool Drop();
  int percent() const { return percent_; }

 private:
  int percent_;
  std::uint64_t threshold_;
  std::uint64_t seed_;
  std::atomic<std::uint64_t> sent_{0};
};

// Sets `qos` to use only the UDPv4 test transport, dropping `percent`
// (1..100) of the datagrams it sends, decided by DatagramLoss(percent, seed).
// Throws DdsError if out of range.
void UseLossyTransport(eprosima::fastdds::dds::DomainParticipantQos& qos, int percent, std::uint64_t seed);

}  // namespace uavsim::dds
