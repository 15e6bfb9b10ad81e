#pragma once
// A small MCAP writer (private to the io module): magic, Header, Schema, Channel and Message
// records in an unchunked data section, DataEnd, an empty summary, Footer, magic. Little-endian
// fields; strings are a uint32 length and bytes; CRCs are written as 0 ("not computed").
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace tau4d::io {

class McapWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  McapWriter(Sink sink, const std::string& library);
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema, const std::string& topic,
                            const std::string& message_encoding);
  void add_message(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data);
  /// DataEnd, Footer and the closing magic; nothing may be added after.
  void finish();

 private:
  void record(std::uint8_t opcode, const std::string& body);
  Sink sink_;
  std::uint16_t schemas_ = 0, channels_ = 0;
  std::uint32_t sequence_ = 0;
};

}  // namespace tau4d::io
