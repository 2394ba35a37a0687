#include "dds/lossy_transport.hpp"

#include <memory>
#include <string>

#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include "dds/dds_error.hpp"

namespace uavsim::dds {

void UseLossyTransport(eprosima::fastdds::dds::DomainParticipantQos& qos, int percent) {
  if (percent < 1 || percent > 100) {
    throw DdsError("loss percentage must be in 1..100, got " + std::to_string(percent));
  }
  auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
  const auto p = static_cast<std::uint8_t>(percent);
  lossy->dropDataMessagesPercentage = p;
  lossy->dropDataFragMessagesPercentage = p;
  lossy->dropHeartbeatMessagesPercentage = p;
  lossy->dropAckNackMessagesPercentage = p;
  lossy->dropGapMessagesPercentage = p;
  // Discovery announcements are DATA too: the percentage applies to them,
  // and the periodic announcements repair what is lost.
  qos.transport().use_builtin_transports = false;  // no shared memory, no plain UDP
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(lossy);
}

}  // namespace uavsim::dds
