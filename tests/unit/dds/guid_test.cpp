// dds/guid: a participant is named by the hex text of its GUID prefix, and an
// endpoint handle names its participant.
#include "dds/guid.hpp"

#include <gtest/gtest.h>

namespace uavsim::dds {
namespace {

using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using eprosima::fastrtps::rtps::InstanceHandle_t;

GuidPrefix_t SomePrefix() {
  GuidPrefix_t p;
  for (std::size_t i = 0; i < GuidPrefix_t::size; ++i)
    p.value[i] = static_cast<eprosima::fastrtps::rtps::octet>(0xf0 + i);
  p.value[0] = 0x01;
  p.value[1] = 0x00;
  return p;
}

TEST(Guid, PrefixTextIs24LowerCaseHexDigitsInByteOrder) {
  EXPECT_EQ(PrefixText(SomePrefix()), "0100f2f3f4f5f6f7f8f9fafb");
  EXPECT_EQ(PrefixText(GuidPrefix_t()), std::string(24, '0'));
}

TEST(Guid, AnEndpointHandleNamesItsParticipant) {
  GUID_t writer;
  writer.guidPrefix = SomePrefix();
  writer.entityId = 0x00000103;
  InstanceHandle_t h;
  h = writer;
  EXPECT_EQ(PrefixOf(h), PrefixText(SomePrefix()));
  // Two endpoints of one participant: the same name.
  GUID_t reader = writer;
  reader.entityId = 0x00000204;
  InstanceHandle_t h2;
  h2 = reader;
  EXPECT_EQ(PrefixOf(h2), PrefixOf(h));
}

}  // namespace
}  // namespace uavsim::dds
