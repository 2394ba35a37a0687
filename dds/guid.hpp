// Identity of remote DDS entities: the 12-byte GUID prefix names a
// participant (one per process), so "which process sent this sample / matched
// this endpoint" is a prefix comparison.
#pragma once

#include <string>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>

namespace uavsim::dds {

// Hex text of the participant GUID prefix (24 hex digits).
std::string PrefixText(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
// The participant prefix of an endpoint handle (SampleInfo::publication_handle,
// matched-status last_*_handle).
std::string PrefixOf(const eprosima::fastrtps::rtps::InstanceHandle_t& handle);

}  // namespace uavsim::dds
