// loader/config_error: the one escaping rule and the one message shape.
#include "loader/config_error.hpp"

#include <gtest/gtest.h>

#include <string>

#include "loader/config_text.hpp"

namespace uavsim::loader {
namespace {

TEST(ConfigEscape, PrintableUtf8StaysControlBytesAreEscaped) {
  EXPECT_EQ(Escaped("A1 60\xC2\xB0 \xE2\x86\x92 \xF0\x9F\x9A\x81"), "A1 60\xC2\xB0 \xE2\x86\x92 \xF0\x9F\x9A\x81");
  EXPECT_EQ(Escaped("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(Escaped(std::string("nul\0!", 5)), "nul\\x00!");
  EXPECT_EQ(Escaped("del\x7f"), "del\\x7f");
  EXPECT_EQ(Escaped("\x1b[31m"), "\\x1b[31m");
  EXPECT_EQ(Escaped("c1 \xC2\x85"), "c1 \\u0085");  // U+0085 NEXT LINE, a C1 control
  // Not UTF-8: a lone continuation byte, a bad lead byte, a truncated
  // sequence, an overlong form, a surrogate; each offending byte on its own.
  EXPECT_EQ(Escaped("\x80"), "\\x80");
  EXPECT_EQ(Escaped("\xff"
                    "a"),
            "\\xffa");
  EXPECT_EQ(Escaped("\xE2\x86"), "\\xe2\\x86");
  EXPECT_EQ(Escaped("\xC0\xAF"), "\\xc0\\xaf");
  EXPECT_EQ(Escaped("\xED\xA0\x80"), "\\xed\\xa0\\x80");
  // Signed-char bytes >= 0x80 never reach a ctype function as negatives:
  // every byte value is handled (and escaped or kept) without UB.
  for (int b = 0; b < 256; ++b) {
    const std::string out = Escaped(std::string(1, static_cast<char>(b)));
    if (b >= 0x20 && b < 0x7f) {
      EXPECT_EQ(out, std::string(1, static_cast<char>(b)));
    } else {
      EXPECT_EQ(out[0], '\\') << b;
    }
  }
}

TEST(ConfigEscape, BackslashAndQuoteOnlyForYaml) {
  EXPECT_EQ(Escaped("say \"hi\" \\ ok"), "say \"hi\" \\ ok");
  EXPECT_EQ(Escaped("say \"hi\" \\ ok", kNoLimit, true), "say \\\"hi\\\" \\\\ ok");
}

TEST(ConfigEscape, CutAtACharacterBoundary) {
  EXPECT_EQ(Escaped("abcdef", 3), "abc...");
  EXPECT_EQ(Escaped("abc", 3), "abc");
  // Three characters: two-byte degree signs and an escape are never split.
  EXPECT_EQ(Escaped("\xC2\xB0\xC2\xB0\n\xC2\xB0", 3), "\xC2\xB0\xC2\xB0\\n...");
}

TEST(ConfigMessageShape, PlacePathRuleAndValue) {
  EXPECT_EQ(ConfigMessage(Place("f.yaml", 3, 7), "agents[0].name", "must not be empty", ""),
            "f.yaml:3:7: agents[0].name: must not be empty (got )");
  EXPECT_EQ(ConfigMessage(Place("f.yaml", 1, 1), "", "must be a mapping", "[1]"),
            "f.yaml:1:1: (document): must be a mapping (got [1])");
  EXPECT_EQ(ConfigMessage(Place("f.yaml", 2, 1), "a\nb", "duplicate agent name 'x\ny'"),
            "f.yaml:2:1: a\\nb: duplicate agent name 'x\\ny'");
  const std::string got = ConfigMessage("p", "k", "w", std::string(100, 'x'));
  EXPECT_EQ(got, "p: k: w (got " + std::string(60, 'x') + "...)");
}

TEST(Utf8Decode, LengthsAndRejections) {
  EXPECT_EQ(DecodeUtf8("a", 0).length, 1u);
  const Utf8Sequence deg = DecodeUtf8("\xC2\xB0", 0);
  EXPECT_EQ(deg.length, 2u);
  EXPECT_EQ(deg.code_point, 0xB0u);
  const Utf8Sequence max = DecodeUtf8("\xF4\x8F\xBF\xBF", 0);
  EXPECT_EQ(max.length, 4u);
  EXPECT_EQ(max.code_point, 0x10FFFFu);
  EXPECT_EQ(DecodeUtf8("\xF4\x90\x80\x80", 0).length, 0u);  // above U+10FFFF
  const Utf8Sequence truncated = DecodeUtf8("\xE2\x86", 0);
  EXPECT_EQ(truncated.length, 0u);
  EXPECT_TRUE(truncated.truncated);
  const Utf8Sequence bad_cont = DecodeUtf8(
      "\xE2"
      "a\x86",
      0);
  EXPECT_EQ(bad_cont.length, 0u);
  EXPECT_EQ(bad_cont.bad_byte, 1u);
}

}  // namespace
}  // namespace uavsim::loader
