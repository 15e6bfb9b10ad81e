#pragma once
// An MCAP writer (private to the io module) for readers that seek: magic, Header, the Schema and
// Channel records, the messages in zstd-compressed Chunks each followed by its MessageIndex
// records, DataEnd with the data section's CRC, then a summary section (schemas, channels,
// Statistics, ChunkIndexes) with its SummaryOffsets, the Footer and the closing magic.
// Little-endian fields; strings are a uint32 length and bytes; CRCs are CRC-32 (zlib's), all
// computed.
#include <boost/crc.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tau4d::io {

class McapWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  /// `chunk_bytes`: a chunk is closed once its uncompressed records reach this size.
  McapWriter(Sink sink, const std::string& library, std::size_t chunk_bytes = 1u << 20);
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema, const std::string& topic,
                            const std::string& message_encoding);
  /// Messages of a channel come in nondecreasing log time.
  void add_message(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data);
  /// The last chunk, DataEnd, the summary, Footer and the closing magic; nothing may follow.
  void finish();

 private:
  struct ChunkIndex {
    std::uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length = 0, compressed = 0, uncompressed = 0;
  };
  struct OpenChunk {
    std::string records;
    std::uint64_t start_time = 0, end_time = 0;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  };

  void emit(std::string_view bytes);
  void record(std::uint8_t opcode, std::string_view body);
  void close_chunk();
  void write_summary();

  Sink sink_;
  std::size_t chunk_bytes_;
  std::uint64_t offset_ = 0;  // bytes emitted so far
  boost::crc_32_type crc_;    // of the section being written (data, then summary)
  std::vector<std::string> schema_records_, channel_records_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
  std::uint32_t sequence_ = 0;
  OpenChunk chunk_;
  std::vector<ChunkIndex> chunks_;
};

}  // namespace tau4d::io
