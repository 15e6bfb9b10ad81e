#include "mcap_writer.hpp"

#include <zstd.h>

#include <stdexcept>

namespace tau4d::io {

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

template <class T>
void put(std::string& out, T value) {
  for (std::size_t b = 0; b < sizeof(T); ++b)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * b)) & 0xffu));
}

void put_string(std::string& out, std::string_view text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out.append(text);
}

std::string framed(std::uint8_t opcode, std::string_view body) {
  std::string out;
  out.push_back(static_cast<char>(opcode));
  put(out, static_cast<std::uint64_t>(body.size()));
  out.append(body);
  return out;
}

/// A map<uint16, uint64> as MCAP writes it: its byte length, then key-value pairs.
std::string map_field(const std::map<std::uint16_t, std::uint64_t>& map) {
  std::string out;
  put(out, static_cast<std::uint32_t>(map.size() * (2 + 8)));
  for (const auto& [key, value] : map) {
    put(out, key);
    put(out, value);
  }
  return out;
}

std::string zstd_compress(const std::string& records) {
  std::string out(ZSTD_compressBound(records.size()), '\0');
  const std::size_t n =
      ZSTD_compress(out.data(), out.size(), records.data(), records.size(), ZSTD_CLEVEL_DEFAULT);
  if (ZSTD_isError(n) != 0u)
    throw std::runtime_error(std::string("MCAP: zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

}  // namespace

McapWriter::McapWriter(Sink sink, const std::string& library, std::size_t chunk_bytes)
    : sink_(std::move(sink)), chunk_bytes_(chunk_bytes) {
  emit(std::string_view(kMagic, sizeof kMagic));
  std::string header;
  put_string(header, "");  // profile
  put_string(header, library);
  record(kHeader, header);
}

void McapWriter::emit(std::string_view bytes) {
  sink_(bytes);
  crc_.process_bytes(bytes.data(), bytes.size());
  offset_ += bytes.size();
}

void McapWriter::record(std::uint8_t opcode, std::string_view body) { emit(framed(opcode, body)); }

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0: "no schema"
  std::string body;
  put(body, id);
  put_string(body, name);
  put_string(body, encoding);
  put_string(body, data);
  record(kSchema, body);
  schema_records_.push_back(framed(kSchema, body));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema, const std::string& topic,
                                      const std::string& message_encoding) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  std::string body;
  put(body, id);
  put(body, schema);
  put_string(body, topic);
  put_string(body, message_encoding);
  put(body, static_cast<std::uint32_t>(0));  // metadata: an empty map
  record(kChannel, body);
  channel_records_.push_back(framed(kChannel, body));
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::add_message(std::uint16_t channel, std::uint64_t log_time_ns,
                             std::string_view data) {
  std::string body;
  put(body, channel);
  put(body, sequence_++);
  put(body, log_time_ns);
  put(body, log_time_ns);  // publish time
  body.append(data);
  if (chunk_.records.empty()) chunk_.start_time = chunk_.end_time = log_time_ns;
  chunk_.start_time = std::min(chunk_.start_time, log_time_ns);
  chunk_.end_time = std::max(chunk_.end_time, log_time_ns);
  chunk_.index[channel].emplace_back(log_time_ns, chunk_.records.size());
  chunk_.records += framed(kMessage, body);
  first_time_ = messages_ == 0 ? log_time_ns : std::min(first_time_, log_time_ns);
  last_time_ = messages_ == 0 ? log_time_ns : std::max(last_time_, log_time_ns);
  ++messages_;
  ++channel_counts_[channel];
  if (chunk_.records.size() >= chunk_bytes_) close_chunk();
}

/// The open chunk as a Chunk record, then one MessageIndex record per channel in it.
void McapWriter::close_chunk() {
  if (chunk_.records.empty()) return;
  ChunkIndex entry;
  entry.start_time = chunk_.start_time;
  entry.end_time = chunk_.end_time;
  entry.offset = offset_;
  const std::string compressed = zstd_compress(chunk_.records);
  boost::crc_32_type records_crc;
  records_crc.process_bytes(chunk_.records.data(), chunk_.records.size());
  std::string body;
  put(body, chunk_.start_time);
  put(body, chunk_.end_time);
  put(body, static_cast<std::uint64_t>(chunk_.records.size()));
  put(body, static_cast<std::uint32_t>(records_crc.checksum()));
  put_string(body, "zstd");
  put(body, static_cast<std::uint64_t>(compressed.size()));
  body += compressed;
  record(kChunk, body);
  entry.length = offset_ - entry.offset;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_.index) {
    entry.index_offsets[channel] = offset_;
    std::string index;
    put(index, channel);
    put(index, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) {
      put(index, time);
      put(index, at);
    }
    record(kMessageIndex, index);
  }
  entry.index_length = offset_ - indexes_start;
  entry.compressed = compressed.size();
  entry.uncompressed = chunk_.records.size();
  chunks_.push_back(std::move(entry));
  chunk_ = {};
}

void McapWriter::finish() {
  close_chunk();
  std::string data_end;
  put(data_end, static_cast<std::uint32_t>(crc_.checksum()));
  record(kDataEnd, data_end);
  write_summary();
  emit(std::string_view(kMagic, sizeof kMagic));
}

/// Schemas, channels, statistics and chunk indexes, each a group named by a SummaryOffset, then
/// the Footer whose CRC covers the summary up to its own CRC field.
void McapWriter::write_summary() {
  crc_.reset();
  const std::uint64_t summary_start = offset_;
  std::vector<std::string> statistics(1), chunk_indexes;
  put(statistics[0], messages_);
  put(statistics[0], static_cast<std::uint16_t>(schema_records_.size()));
  put(statistics[0], static_cast<std::uint32_t>(channel_records_.size()));
  put(statistics[0], static_cast<std::uint32_t>(0));  // attachments
  put(statistics[0], static_cast<std::uint32_t>(0));  // metadata
  put(statistics[0], static_cast<std::uint32_t>(chunks_.size()));
  put(statistics[0], first_time_);
  put(statistics[0], last_time_);
  statistics[0] += map_field(channel_counts_);
  statistics[0] = framed(kStatistics, statistics[0]);
  for (const ChunkIndex& c : chunks_) {
    std::string body;
    for (const std::uint64_t v : {c.start_time, c.end_time, c.offset, c.length}) put(body, v);
    body += map_field(c.index_offsets);
    put(body, c.index_length);
    put_string(body, "zstd");
    put(body, c.compressed);
    put(body, c.uncompressed);
    chunk_indexes.push_back(framed(kChunkIndex, body));
  }
  std::string offsets;
  const std::pair<std::uint8_t, const std::vector<std::string>*> groups[] = {
      {kSchema, &schema_records_},
      {kChannel, &channel_records_},
      {kStatistics, &statistics},
      {kChunkIndex, &chunk_indexes}};
  for (const auto& [opcode, records] : groups) {
    if (records->empty()) continue;
    const std::uint64_t start = offset_;
    for (const std::string& r : *records) emit(r);
    std::string body;
    put(body, opcode);
    put(body, start);
    put(body, offset_ - start);
    offsets += framed(kSummaryOffset, body);
  }
  const std::uint64_t summary_offset_start = offset_;
  emit(offsets);
  std::string footer;
  footer.push_back(static_cast<char>(kFooter));
  put(footer, static_cast<std::uint64_t>(8 + 8 + 4));
  put(footer, summary_start);
  put(footer, summary_offset_start);
  crc_.process_bytes(footer.data(), footer.size());
  put(footer, static_cast<std::uint32_t>(crc_.checksum()));
  sink_(footer);
  offset_ += footer.size();
}

}  // namespace tau4d::io
