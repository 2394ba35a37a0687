// McapWriter: the CRC-32 against its check value, the file's framing (magic,
// header, footer offsets and the summary CRC recomputed here), the chunk
// size threshold, and the errors of bad calls. Reading the whole file with an
// independent reader is tests/web/mcap_export_test.cjs (@mcap/core).
#include "record/mcap_writer.hpp"

#include <cstring>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::record {
namespace {

std::uint64_t Le(const std::string& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

TEST(Crc32, CheckValue) {
  const char* s = "123456789";  // the CRC-32 check value of every catalogue
  EXPECT_EQ(Crc32(0, s, 9), 0xCBF43926U);
  // Incremental equals one pass.
  EXPECT_EQ(Crc32(Crc32(0, s, 4), s + 4, 5), 0xCBF43926U);
}

TEST(McapWriter, FramingOffsetsAndCrcs) {
  std::ostringstream out;
  McapWriter w(out, "", "test", 64);  // small chunks: several of them
  const auto schema = w.AddSchema("foxglove.Log", "jsonschema", "{}");
  const auto ch = w.AddChannel(schema, "/events", "json");
  for (int i = 0; i < 10; ++i) w.Write(ch, 1000 * i, 1000 * i, "{\"message\":\"hello\"}");
  w.Close();
  EXPECT_EQ(w.message_count(), 10U);
  const std::string f = out.str();
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(f.size(), 16U + 29U);
  EXPECT_EQ(f.substr(0, 8), magic);
  EXPECT_EQ(f.substr(f.size() - 8), magic);
  EXPECT_EQ(static_cast<unsigned char>(f[8]), 0x01);  // header first
  const std::size_t footer = f.size() - 8 - 29;
  ASSERT_EQ(static_cast<unsigned char>(f[footer]), 0x02);
  EXPECT_EQ(Le(f, footer + 1, 8), 20U);
  const std::uint64_t summary_start = Le(f, footer + 9, 8);
  const std::uint64_t summary_offset_start = Le(f, footer + 17, 8);
  ASSERT_LT(summary_start, summary_offset_start);
  ASSERT_LT(summary_offset_start, footer);
  // The data end record sits just before the summary; its CRC covers all before it.
  const std::size_t data_end = summary_start - 13;
  ASSERT_EQ(static_cast<unsigned char>(f[data_end]), 0x0F);
  EXPECT_EQ(Le(f, data_end + 9, 4), Crc32(0, f.data(), data_end));
  // The summary CRC: summary, summary offsets, the footer up to its CRC.
  EXPECT_EQ(Le(f, footer + 25, 4), Crc32(0, f.data() + summary_start, footer + 25 - summary_start));
  // The summary starts with the schema group.
  EXPECT_EQ(static_cast<unsigned char>(f[summary_start]), 0x03);
  // Several chunks were written (opcode 0x06 after the header).
  std::size_t at = 8, chunks = 0;
  while (at < data_end) {
    if (static_cast<unsigned char>(f[at]) == 0x06) ++chunks;
    at += 9 + Le(f, at + 1, 8);
  }
  EXPECT_EQ(at, data_end) << "records tile the data section";
  EXPECT_GE(chunks, 3U);
}

TEST(McapWriter, BadCalls) {
  std::ostringstream out;
  McapWriter w(out, "", "test");
  EXPECT_THROW(w.AddChannel(5, "/x", "json"), std::invalid_argument);  // no schema 5
  const auto ch = w.AddChannel(0, "/x", "json");                       // schemaless is allowed
  EXPECT_THROW(w.Write(ch + 1, 0, 0, "{}"), std::invalid_argument);
  w.Write(ch, 0, 0, "{}");
  w.Close();
  EXPECT_THROW(w.Write(ch, 0, 0, "{}"), std::invalid_argument);
  EXPECT_THROW(w.Close(), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::record
