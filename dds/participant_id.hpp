// The RTPS participant id a new participant starts from, chosen so that it
// never takes over the ports of a participant that died without cleaning
// up (SIGKILL).
//
// Fast DDS 2.9 starts every process at participant id 0 and mutates the
// port upward until a UDP port binds, so a process started after a SIGKILL
// gets the dead participant's unicast ports, and with them its shared-memory
// port (same number, /dev/shm/fastrtps_port<N>). Participants that still
// run keep the dead one's port mapped and cached; what they send to the new
// participant there is lost until they restart, and a restarted monitor
// once never heard of the running world for 20 s. Starting from an id whose
// metatraffic port has no shared-memory file and does not bind-collide
// avoids that: ports of dead participants are left alone until their files
// are cleaned up (when every process that knew them has ended).
#pragma once

#include <cstdint>
#include <functional>

namespace uavsim::dds {

// RTPS well-known port rule (DDSI-RTPS 9.6.1.1): metatraffic unicast port =
// base + domain_gain * domain + offset_d1 + participant_gain * id.
struct PortRule {
  std::uint32_t base = 7400;
  std::uint32_t domain_gain = 250;
  std::uint32_t participant_gain = 2;
  std::uint32_t offset_d1 = 10;
  std::uint32_t offset_d3 = 11;  // user-data unicast

  std::uint32_t MetatrafficUnicast(int domain, int id) const {
    return base + domain_gain * static_cast<std::uint32_t>(domain) + offset_d1 +
           participant_gain * static_cast<std::uint32_t>(id);
  }
  std::uint32_t UserUnicast(int domain, int id) const {
    return base + domain_gain * static_cast<std::uint32_t>(domain) + offset_d3 +
           participant_gain * static_cast<std::uint32_t>(id);
  }
};

// The lowest id in [0, max_id] whose two unicast ports are both free by
// `port_free`, or -1 (let Fast DDS choose) when none is.
int PickParticipantId(const PortRule& rule, int domain, int max_id,
                      const std::function<bool(std::uint32_t port)>& port_free);

// The probe on this host: no /dev/shm/fastrtps_port<port> file and the UDP
// port binds (then closed again).
bool PortFreeOnThisHost(std::uint32_t port);

}  // namespace uavsim::dds
