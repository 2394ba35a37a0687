// McapWriter: writes an indexed MCAP file (MCAP format version 0, written from
// the published specification): magic, header, the data section with
// uncompressed chunks each followed by its message indexes, a data-end record
// with the data section's CRC-32, then a summary section (schemas, channels,
// statistics, chunk indexes), summary offsets, the footer with the summary's
// CRC-32, and the closing magic.
//
// Inputs: schemas and channels (registered before the messages that use
// them), then messages with log and publish times in nanoseconds. Output:
// bytes on the given stream; Close() finishes the file (nothing readable as
// an indexed file is written before it).
//
// Bad input: a message on an unknown channel, a channel of an unknown schema,
// more than 65535 schemas or channels, or any call after Close() throws
// std::invalid_argument naming the value. A stream that fails throws
// std::runtime_error.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace uavsim::record {

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as MCAP uses it.
// `crc` is the value so far (0 to start).
std::uint32_t Crc32(std::uint32_t crc, const void* data, std::size_t size);

class McapWriter {
 public:
  // `profile` names the MCAP profile ("" for none), `library` the writer.
  McapWriter(std::ostream& out, const std::string& profile, const std::string& library,
             std::size_t chunk_size_bytes = 1 << 20);
  ~McapWriter() = default;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the schema id (1, 2, ...).
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding, std::string_view data);
  // Returns the channel id (0, 1, ...). `schema_id` 0 means "no schema".
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  void Write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns, std::string_view data);
  // Writes the last chunk, the summary and the footer. Required; the
  // destructor does not do it.
  void Close();

  std::uint64_t message_count() const { return message_count_; }

 private:
  struct Schema {
    std::uint16_t id;
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t id, schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length, size;
  };
  void Emit(std::string_view bytes);  // to the file, counted in the CRC and offset
  void FlushChunk();
  void CheckOpen(const char* what) const;

  std::ostream& out_;
  std::size_t chunk_size_;
  std::uint64_t offset_ = 0;
  std::uint32_t crc_ = 0;  // of every byte emitted so far
  bool closed_ = false;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  // The open chunk: its records, message times and per-channel index.
  std::string chunk_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  bool chunk_has_messages_ = false;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  // Statistics.
  std::uint64_t message_count_ = 0;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
};

}  // namespace uavsim::record
