// Message loss for tests: replaces a participant's transports with Fast DDS's
// lossy UDPv4 test transport, which drops a percentage of the RTPS messages
// it sends (DATA, DATA_FRAG, HEARTBEAT, ACKNACK, GAP), and no shared memory,
// so every delivery goes through it. Data-sharing (a DataWriter/DataReader
// QoS) bypasses every transport: the endpoints turn it off when loss is on
// (endpoints.hpp).
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace uavsim::dds {

// Sets `qos` to use only the lossy UDPv4 test transport dropping `percent`
// (1..100) of the messages of each kind. Throws DdsError if out of range.
void UseLossyTransport(eprosima::fastdds::dds::DomainParticipantQos& qos, int percent);

}  // namespace uavsim::dds
