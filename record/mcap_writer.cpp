#include "record/mcap_writer.hpp"

#include <array>
#include <stdexcept>

namespace uavsim::record {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Little-endian primitives and MCAP's length-prefixed strings and maps.
void PutLe(std::string& b, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void Put8(std::string& b, std::uint8_t v) { PutLe(b, v, 1); }
void Put16(std::string& b, std::uint16_t v) { PutLe(b, v, 2); }
void Put32(std::string& b, std::uint32_t v) { PutLe(b, v, 4); }
void Put64(std::string& b, std::uint64_t v) { PutLe(b, v, 8); }
void PutString(std::string& b, std::string_view s) {
  Put32(b, static_cast<std::uint32_t>(s.size()));
  b.append(s.data(), s.size());
}
void PutStringMap(std::string& b, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    PutString(body, k);
    PutString(body, v);
  }
  PutString(b, body);  // a map is its byte length, then its entries
}
void PutU16U64Map(std::string& b, const std::map<std::uint16_t, std::uint64_t>& m) {
  Put32(b, static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    Put16(b, k);
    Put64(b, v);
  }
}
std::string Record(std::uint8_t opcode, const std::string& content) {
  std::string r;
  r.reserve(content.size() + 9);
  Put8(r, opcode);
  Put64(r, content.size());
  r += content;
  return r;
}

const std::array<std::uint32_t, 256>& CrcTable() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint32_t Crc32(std::uint32_t crc, const void* data, std::size_t size) {
  const auto& table = CrcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFFU] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(std::ostream& out, const std::string& profile, const std::string& library,
                       std::size_t chunk_size_bytes)
    : out_(out), chunk_size_(chunk_size_bytes) {
  Emit(std::string_view(kMagic, sizeof kMagic));
  std::string header;
  PutString(header, profile);
  PutString(header, library);
  Emit(Record(kHeader, header));
}

void McapWriter::CheckOpen(const char* what) const {
  if (closed_) throw std::invalid_argument(std::string("McapWriter::") + what + ": the file is already closed");
}

void McapWriter::Emit(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("McapWriter: write failed at byte " + std::to_string(offset_));
  crc_ = Crc32(crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding, std::string_view data) {
  CheckOpen("AddSchema");
  if (schemas_.size() >= 65535) throw std::invalid_argument("McapWriter: more than 65535 schemas");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 is "no schema"
  schemas_.push_back({id, name, encoding, std::string(data)});
  std::string c;
  Put16(c, id);
  PutString(c, name);
  PutString(c, encoding);
  PutString(c, data);
  chunk_ += Record(kSchema, c);  // in the chunk, so a streaming reader has it before the messages
  return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  CheckOpen("AddChannel");
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("McapWriter: channel '" + topic + "' names unknown schema " +
                                std::to_string(schema_id));
  }
  if (channels_.size() >= 65535) throw std::invalid_argument("McapWriter: more than 65535 channels");
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_.push_back({id, schema_id, topic, message_encoding, metadata});
  std::string c;
  Put16(c, id);
  Put16(c, schema_id);
  PutString(c, topic);
  PutString(c, message_encoding);
  PutStringMap(c, metadata);
  chunk_ += Record(kChannel, c);
  channel_counts_[id];  // every channel appears in the statistics, with 0 messages if none
  return id;
}

void McapWriter::Write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                       std::string_view data) {
  CheckOpen("Write");
  if (channel_id >= channels_.size()) {
    throw std::invalid_argument("McapWriter: message on unknown channel " + std::to_string(channel_id));
  }
  std::string c;
  c.reserve(22 + data.size());
  Put16(c, channel_id);
  Put32(c, sequence_[channel_id]++);
  Put64(c, log_time_ns);
  Put64(c, publish_time_ns);
  c.append(data.data(), data.size());
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  chunk_ += Record(kMessage, c);
  if (!chunk_has_messages_ || log_time_ns < chunk_start_ns_) chunk_start_ns_ = log_time_ns;
  if (!chunk_has_messages_ || log_time_ns > chunk_end_ns_) chunk_end_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  chunk_has_messages_ = true;
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= chunk_size_) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (chunk_.empty()) return;
  ChunkIndex index{};
  index.start_ns = chunk_has_messages_ ? chunk_start_ns_ : 0;
  index.end_ns = chunk_has_messages_ ? chunk_end_ns_ : 0;
  index.offset = offset_;
  index.size = chunk_.size();
  std::string c;
  Put64(c, index.start_ns);
  Put64(c, index.end_ns);
  Put64(c, chunk_.size());  // uncompressed size
  Put32(c, Crc32(0, chunk_.data(), chunk_.size()));
  PutString(c, "");  // no compression
  Put64(c, chunk_.size());
  c += chunk_;
  const std::string chunk = Record(kChunk, c);
  index.length = chunk.size();
  Emit(chunk);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    std::string m;
    Put16(m, channel);
    Put32(m, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time_ns, at] : entries) {
      Put64(m, time_ns);
      Put64(m, at);
    }
    index.index_offsets[channel] = offset_;
    Emit(Record(kMessageIndex, m));
  }
  index.index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::Close() {
  CheckOpen("Close");
  FlushChunk();
  std::string data_end;
  Put32(data_end, crc_);  // of every byte before this record, magic included
  Emit(Record(kDataEnd, data_end));

  const std::uint64_t summary_start = offset_;
  crc_ = 0;  // from here on: the summary CRC
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](std::uint8_t opcode, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const std::string& r : records) Emit(r);
    groups.push_back({opcode, start, offset_ - start});
  };
  std::vector<std::string> records;
  for (const Schema& s : schemas_) {
    std::string c;
    Put16(c, s.id);
    PutString(c, s.name);
    PutString(c, s.encoding);
    PutString(c, s.data);
    records.push_back(Record(kSchema, c));
  }
  group(kSchema, records);
  records.clear();
  for (const Channel& ch : channels_) {
    std::string c;
    Put16(c, ch.id);
    Put16(c, ch.schema_id);
    PutString(c, ch.topic);
    PutString(c, ch.message_encoding);
    PutStringMap(c, ch.metadata);
    records.push_back(Record(kChannel, c));
  }
  group(kChannel, records);
  records.clear();
  {
    std::string c;
    Put64(c, message_count_);
    Put16(c, static_cast<std::uint16_t>(schemas_.size()));
    Put32(c, static_cast<std::uint32_t>(channels_.size()));
    Put32(c, 0);  // attachments
    Put32(c, 0);  // metadata
    Put32(c, static_cast<std::uint32_t>(chunk_indexes_.size()));
    Put64(c, start_ns_);
    Put64(c, end_ns_);
    PutU16U64Map(c, channel_counts_);
    records.push_back(Record(kStatistics, c));
  }
  group(kStatistics, records);
  records.clear();
  for (const ChunkIndex& i : chunk_indexes_) {
    std::string c;
    Put64(c, i.start_ns);
    Put64(c, i.end_ns);
    Put64(c, i.offset);
    Put64(c, i.length);
    PutU16U64Map(c, i.index_offsets);
    Put64(c, i.index_length);
    PutString(c, "");
    Put64(c, i.size);  // compressed size (no compression)
    Put64(c, i.size);  // uncompressed size
    records.push_back(Record(kChunkIndex, c));
  }
  group(kChunkIndex, records);

  const std::uint64_t summary_offset_start = offset_;
  for (const Group& g : groups) {
    std::string c;
    Put8(c, g.opcode);
    Put64(c, g.start);
    Put64(c, g.length);
    Emit(Record(kSummaryOffset, c));
  }
  // The footer's CRC covers the summary, the summary offsets and the footer
  // up to its own CRC field.
  std::string footer;
  Put8(footer, kFooter);
  Put64(footer, 8 + 8 + 4);
  Put64(footer, summary_start);
  Put64(footer, summary_offset_start);
  const std::uint32_t summary_crc = Crc32(crc_, footer.data(), footer.size());
  Put32(footer, summary_crc);
  Emit(footer);
  Emit(std::string_view(kMagic, sizeof kMagic));
  out_.flush();
  if (!out_) throw std::runtime_error("McapWriter: flush failed");
  closed_ = true;
}

}  // namespace uavsim::record
