#include "record/json_text.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uavsim::record {
namespace {

TEST(JsonQuoted, PlainTextIsOnlyQuoted) {
  EXPECT_EQ(JsonQuoted(""), "\"\"");
  EXPECT_EQ(JsonQuoted("ring_8 A1"), "\"ring_8 A1\"");
}

TEST(JsonQuoted, QuoteAndBackslashAreEscaped) { EXPECT_EQ(JsonQuoted("a\"b\\c"), "\"a\\\"b\\\\c\""); }

TEST(JsonQuoted, ControlBytesBecomeUnicodeEscapes) {
  EXPECT_EQ(JsonQuoted(std::string("\n\t\x01\x1f", 4)), "\"\\u000a\\u0009\\u0001\\u001f\"");
  EXPECT_EQ(JsonQuoted(std::string("a\0b", 3)), "\"a\\u0000b\"");
}

TEST(JsonQuoted, Utf8AndHighBytesPassThrough) {
  EXPECT_EQ(JsonQuoted("τ r_res \xc3\xa9"), "\"τ r_res \xc3\xa9\"");
  EXPECT_EQ(JsonQuoted("\x7f\xff"), "\"\x7f\xff\"");
}

}  // namespace
}  // namespace uavsim::record
