// One-line descriptions of effective QoS, logged at debug level at start-up
// so a profile that silently fell back to defaults is visible.
#pragma once

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace uavsim::dds {

std::string DescribeParticipantQos(const eprosima::fastdds::dds::DomainParticipantQos& qos);
std::string DescribeWriterQos(const eprosima::fastdds::dds::DataWriterQos& qos);
std::string DescribeReaderQos(const eprosima::fastdds::dds::DataReaderQos& qos);

}  // namespace uavsim::dds
