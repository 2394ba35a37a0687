#include "core/sensed_snapshot.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace uavsim::core {

std::vector<SensedAgent> SensedSnapshot(const std::vector<AgentState>& at_k) {
  std::vector<SensedAgent> out;
  out.reserve(at_k.size());
  for (const AgentState& s : at_k) {
    if (s.IsActive()) out.push_back({s.id, s.position_enu_m});
  }
  // Id order: the wire order is then independent of the order states came in.
  std::sort(out.begin(), out.end(), [](const SensedAgent& a, const SensedAgent& b) { return a.id < b.id; });
  return out;
}

std::vector<AgentState> StatesFromSensed(const std::vector<SensedAgent>& sensed, std::size_t n, const AgentState& own) {
  if (own.id >= n) {
    throw std::invalid_argument("StatesFromSensed: own id " + std::to_string(own.id) + " >= agent count " +
                                std::to_string(n));
  }
  std::vector<AgentState> at_k(n);
  std::vector<bool> listed(n, false);
  for (std::uint32_t i = 0; i < n; ++i) {
    at_k[i].id = i;
    at_k[i].status = AgentStatus::kLost;
  }
  for (const SensedAgent& s : sensed) {
    if (s.id >= n) {
      throw std::invalid_argument("StatesFromSensed: agent id " + std::to_string(s.id) + " >= agent count " +
                                  std::to_string(n));
    }
    if (listed[s.id]) throw std::invalid_argument("StatesFromSensed: agent " + std::to_string(s.id) + " listed twice");
    listed[s.id] = true;
    if (s.id == own.id) {
      if (s.position_enu_m != own.position_enu_m) {
        throw std::invalid_argument("StatesFromSensed: the snapshot puts agent " + std::to_string(own.id) +
                                    " elsewhere than its own state");
      }
      continue;
    }
    at_k[s.id].status = AgentStatus::kActive;
    at_k[s.id].position_enu_m = s.position_enu_m;
  }
  at_k[own.id] = own;
  return at_k;
}

}  // namespace uavsim::core
