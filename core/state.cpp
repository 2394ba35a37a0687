#include "core/state.hpp"

namespace uavsim::core {

const char* ToString(AgentStatus s) {
  switch (s) {
    case AgentStatus::kActive: return "active";
    case AgentStatus::kArrived: return "arrived";
    case AgentStatus::kLost: return "lost";
  }
  return "?";
}

bool operator==(const AgentState& a, const AgentState& b) {
  return a.id == b.id && a.position_enu_m == b.position_enu_m && a.velocity_enu_mps == b.velocity_enu_mps &&
         a.attitude_rad == b.attitude_rad && a.rates_radps == b.rates_radps && a.status == b.status &&
         a.waypoint_index == b.waypoint_index;
}

}  // namespace uavsim::core
