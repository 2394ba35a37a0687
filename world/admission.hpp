// Who is in the domain: the agents and monitors that announced themselves on
// uavsim/join, whether they are idle, and which of them the world can talk
// to (every world endpoint matched with their participant). Plus the slot
// plan: requested slots first, the rest in join order.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "dds/topics.hpp"

namespace uavsim::world {

struct Peer {
  std::string instance_id;
  wire::Role role = wire::ROLE_AGENT;
  std::string host;
  std::uint32_t pid = 0;
  std::int32_t requested_slot = -1;
  bool idle = true;
  bool reads_states = false;  // a monitor reading uavsim/state (not the world's uavsim/steps)
  std::string prefix;         // participant GUID prefix (from the join sample)
  std::uint64_t join_order = 0;
};

class Admission {
 public:
  explicit Admission(spdlog::logger& log) : log_(log) {}

  // Takes the join samples; a peer whose join instance lost its writer (the
  // process left or its lease expired) is forgotten.
  void Update(dds::JoinReader& reader);
  // The two things Update does per sample, without DDS (unit-tested):
  // a join sample sent by participant `from` on join instance `instance`
  // (an opaque key), and the end of join instance `instance`.
  void OnJoin(const wire::Join& join, const std::string& from, const std::string& instance);
  void OnLeft(const std::string& instance);

  // Peers of `role` that are idle and for which `reachable(peer)` holds,
  // in join order.
  std::vector<Peer> Ready(wire::Role role, const std::function<bool(const Peer&)>& reachable) const;
  std::size_t Count(wire::Role role) const;
  void MarkBusy(const std::string& instance_id);

 private:
  spdlog::logger& log_;
  std::map<std::string, Peer> peers_;             // by instance id
  std::map<std::string, std::string> by_handle_;  // join instance handle -> instance id
  std::uint64_t next_order_ = 0;
};

// Slot of each of `agents` (same order) for a run with `slots` agents:
// a valid, unique requested slot is honoured; the others take the free slots
// in ascending order. Precondition: agents.size() == slots.
std::vector<std::uint32_t> PlanSlots(const std::vector<Peer>& agents, std::uint32_t slots, spdlog::logger& log);

}  // namespace uavsim::world
