// The instance-id content filter on real serialized assignments: it passes
// exactly the samples whose key is the reader's instance id, in either byte
// order, and fails anything malformed; the factory takes only its own class,
// expression and one parameter.
#include "dds/instance_filter.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/core/LoanableSequence.hpp>

#include "uavsim.h"
#include "uavsimPubSubTypes.h"

namespace uavsim::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

SerializedPayload_t Serialized(const std::string& instance_id) {
  wire::Assign a;
  a.instance_id(instance_id);
  a.run_id(42);
  a.scenario_yaml(std::string(3000, 'x'));
  wire::AssignPubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&a)());
  EXPECT_TRUE(type.serialize(&a, &payload));
  return payload;
}

bool Passes(const InstanceFilter& f, const SerializedPayload_t& p) {
  return f.evaluate(p, IContentFilter::FilterSampleInfo{}, eprosima::fastrtps::rtps::GUID_t{});
}

TEST(InstanceFilter, PassesOnlyTheAssignmentOfItsInstance) {
  const InstanceFilter f("host/1234/0badcafe");
  EXPECT_TRUE(Passes(f, Serialized("host/1234/0badcafe")));
  EXPECT_FALSE(Passes(f, Serialized("host/1234/0badcaff")));
  EXPECT_FALSE(Passes(f, Serialized("host/1234/0badcaf")));    // a prefix of ours
  EXPECT_FALSE(Passes(f, Serialized("host/1234/0badcafe0")));  // ours is a prefix of it
  EXPECT_FALSE(Passes(f, Serialized("")));
  EXPECT_TRUE(Passes(InstanceFilter(""), Serialized("")));
}

TEST(InstanceFilter, ReadsBothByteOrdersAndFailsMalformedPayloads) {
  const std::string id = "h/7/00000001";
  const InstanceFilter f(id);
  SerializedPayload_t p = Serialized(id);
  ASSERT_EQ(p.data[1], 0x01) << "little-endian CDR expected from this machine";
  // The same key in big-endian CDR.
  SerializedPayload_t be(p.length);
  be.length = p.length;
  std::memcpy(be.data, p.data, p.length);
  be.data[1] = 0x00;
  std::swap(be.data[4], be.data[7]);
  std::swap(be.data[5], be.data[6]);
  EXPECT_TRUE(Passes(f, be));
  // Truncated: the length says more characters than the payload holds.
  SerializedPayload_t cut(p.length);
  cut.length = 4 + 4 + static_cast<std::uint32_t>(id.size());  // no room for the NUL
  std::memcpy(cut.data, p.data, cut.length);
  EXPECT_FALSE(Passes(f, cut));
  cut.length = 6;
  EXPECT_FALSE(Passes(f, cut));
  // Not plain CDR (XCDR2 encapsulation ids are 0x0006..0x000b).
  SerializedPayload_t x2 = Serialized(id);
  x2.data[1] = 0x07;
  EXPECT_FALSE(Passes(f, x2));
  // The string not terminated where its length says.
  SerializedPayload_t nul = Serialized(id);
  nul.data[8 + id.size()] = 'z';
  EXPECT_FALSE(Passes(f, nul));
}

TEST(InstanceFilterFactory, MakesFiltersOfItsClassExpressionAndOneParameter) {
  InstanceFilterFactory& factory = InstanceFilterFactory::Get();
  eprosima::fastdds::dds::LoanableSequence<const char*, std::true_type> params;
  params.length(1);
  params[0] = "'h/1/2'";
  IContentFilter* filter = nullptr;
  EXPECT_EQ(factory.create_content_filter("DDSSQL", "Assign", nullptr, kInstanceFilterExpression, params, filter),
            ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(factory.create_content_filter(kInstanceFilterClass, "Assign", nullptr, "slot = %0", params, filter),
            ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(filter, nullptr);
  ASSERT_EQ(
      factory.create_content_filter(kInstanceFilterClass, "Assign", nullptr, kInstanceFilterExpression, params, filter),
      ReturnCode_t::RETCODE_OK);
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(static_cast<InstanceFilter*>(filter)->instance_id(), "h/1/2") << "quotes are not part of the id";
  // New parameters (a null expression): the instance now filters for them.
  params[0] = "h/9/9";
  ASSERT_EQ(factory.create_content_filter(kInstanceFilterClass, "Assign", nullptr, nullptr, params, filter),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(static_cast<InstanceFilter*>(filter)->instance_id(), "h/9/9");
  params.length(0);
  EXPECT_EQ(factory.create_content_filter(kInstanceFilterClass, "Assign", nullptr, nullptr, params, filter),
            ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(static_cast<InstanceFilter*>(filter)->instance_id(), "h/9/9") << "an error keeps the instance";
  EXPECT_EQ(factory.delete_content_filter(kInstanceFilterClass, filter), ReturnCode_t::RETCODE_OK);
}

}  // namespace
}  // namespace uavsim::dds
