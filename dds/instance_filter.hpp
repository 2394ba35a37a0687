// A content filter that passes the samples addressed to one instance id:
// filter class kInstanceFilterClass, expression kInstanceFilterExpression,
// parameter %0 the id (quoted or not). It reads the sample's first member, a
// string (Assign::instance_id, the key), straight from the CDR payload, so
// it needs no TypeObject (Fast DDS's DDSSQL filter does, and uavsim's types
// are generated without one). Every uavsim participant registers the factory
// (Participant's constructor): an agent's reader filters with it, and the
// world's writer evaluates it for each agent's reader before sending
// (writer-side filtering), so an assignment goes to its agent only.
#pragma once

#include <string>

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace uavsim::dds {

inline constexpr const char* kInstanceFilterClass = "UAVSIM_INSTANCE_ID";
inline constexpr const char* kInstanceFilterExpression = "instance_id = %0";

// Passes a CDR payload (plain CDR, either byte order) whose first member is a
// string equal to `instance_id`; anything shorter or malformed fails.
class InstanceFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  explicit InstanceFilter(std::string instance_id) : instance_id_(std::move(instance_id)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& sample_info,
                const GUID_t& reader_guid) const override;
  const std::string& instance_id() const { return instance_id_; }

 private:
  std::string instance_id_;
};

class InstanceFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  // The one factory every participant registers (it keeps no state).
  static InstanceFilterFactory& Get();
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression, const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

}  // namespace uavsim::dds
