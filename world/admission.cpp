#include "world/admission.hpp"

#include <algorithm>
#include <sstream>

#include "dds/guid.hpp"

namespace uavsim::world {

namespace {
std::string HandleText(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  std::ostringstream s;
  for (int i = 0; i < 16; ++i) s << static_cast<int>(h.value[i]) << '.';
  return s.str();
}
}  // namespace

void Admission::Update(dds::JoinReader& reader) {
  using eprosima::fastdds::dds::SampleInfo;
  reader.TakeAll(
      [&](const wire::Join& j, const SampleInfo& info) {
        OnJoin(j, dds::PrefixOf(info.publication_handle), HandleText(info.instance_handle));
      },
      [&](const SampleInfo& info) {
        if (info.instance_state == eprosima::fastdds::dds::ALIVE_INSTANCE_STATE) return;
        OnLeft(HandleText(info.instance_handle));
      });
}

void Admission::OnJoin(const wire::Join& j, const std::string& from, const std::string& instance) {
  const auto known = peers_.find(j.instance_id());
  if (known != peers_.end() && known->second.prefix != from) {
    // An instance id belongs to the participant that announced it first.
    log_.warn("join for {} from participant {}, but it joined from {}: ignored", j.instance_id(), from,
              known->second.prefix);
    return;
  }
  Peer& p = peers_[j.instance_id()];
  const bool is_new = p.instance_id.empty();
  p.instance_id = j.instance_id();
  p.role = j.role();
  p.host = j.host();
  p.pid = j.pid();
  p.requested_slot = j.requested_slot();
  p.idle = j.idle();
  p.reads_states = j.reads_states();
  p.prefix = from;
  log_.trace("join sample from {}", p.prefix);
  if (is_new) {
    p.join_order = next_order_++;
    log_.info("{} joined: {} (host {}, pid {}{})", j.role() == wire::ROLE_AGENT ? "agent" : "monitor", p.instance_id,
              p.host, p.pid, p.requested_slot >= 0 ? ", slot " + std::to_string(p.requested_slot) : "");
  }
  by_handle_[instance] = p.instance_id;
}

void Admission::OnLeft(const std::string& instance) {
  auto it = by_handle_.find(instance);
  if (it == by_handle_.end()) return;
  log_.info("{} left", it->second);
  peers_.erase(it->second);
  by_handle_.erase(it);
}

std::vector<Peer> Admission::Ready(wire::Role role, const std::function<bool(const Peer&)>& reachable) const {
  std::vector<Peer> out;
  for (const auto& kv : peers_) {
    const Peer& p = kv.second;
    if (p.role == role && p.idle && reachable(p)) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const Peer& a, const Peer& b) { return a.join_order < b.join_order; });
  return out;
}

std::size_t Admission::Count(wire::Role role) const {
  return static_cast<std::size_t>(
      std::count_if(peers_.begin(), peers_.end(), [&](const auto& kv) { return kv.second.role == role; }));
}

void Admission::MarkBusy(const std::string& instance_id) {
  auto it = peers_.find(instance_id);
  if (it != peers_.end()) it->second.idle = false;
}

std::vector<std::uint32_t> PlanSlots(const std::vector<Peer>& agents, std::uint32_t slots, spdlog::logger& log) {
  std::vector<std::uint32_t> plan(agents.size(), slots);
  std::vector<bool> taken(slots, false);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const int want = agents[i].requested_slot;
    if (want < 0) continue;
    if (static_cast<std::uint32_t>(want) >= slots || taken[want]) {
      log.warn("{} asked for slot {}, which is {}: giving it another", agents[i].instance_id, want,
               static_cast<std::uint32_t>(want) >= slots ? "out of range" : "taken");
      continue;
    }
    plan[i] = static_cast<std::uint32_t>(want);
    taken[want] = true;
  }
  std::uint32_t next = 0;
  for (auto& slot : plan) {
    if (slot != slots) continue;
    while (taken[next]) ++next;
    slot = next;
    taken[next] = true;
  }
  return plan;
}

}  // namespace uavsim::world
