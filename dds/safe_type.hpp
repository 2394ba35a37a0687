// The generated PubSubTypes catch only fastcdr's NotEnoughMemoryException
// while deserializing; a malformed sample (a string without its terminator,
// a bad boolean: BadParamException) would escape into Fast DDS's receive
// thread and terminate the process. Found by fuzz_state_validation. This
// wrapper turns every fastcdr exception into "not deserialized" (the sample
// is dropped).
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace uavsim::dds {

template <typename PubSubType>
class SafePubSubType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace uavsim::dds
