#include "mcap_writer.hpp"

namespace tau4d::io {

namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

template <class T>
void put(std::string& out, T value) {
  for (std::size_t b = 0; b < sizeof(T); ++b)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * b)) & 0xffu));
}

void put_string(std::string& out, std::string_view text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out.append(text);
}

}  // namespace

McapWriter::McapWriter(Sink sink, const std::string& library) : sink_(std::move(sink)) {
  sink_(std::string_view(kMagic, sizeof kMagic));
  std::string header;
  put_string(header, "");  // profile
  put_string(header, library);
  record(0x01, header);
}

void McapWriter::record(std::uint8_t opcode, const std::string& body) {
  std::string out;
  out.push_back(static_cast<char>(opcode));
  put(out, static_cast<std::uint64_t>(body.size()));
  out += body;
  sink_(out);
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  const auto id = static_cast<std::uint16_t>(++schemas_);  // 0 means "no schema"
  std::string body;
  put(body, id);
  put_string(body, name);
  put_string(body, encoding);
  put_string(body, data);
  record(0x03, body);
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema, const std::string& topic,
                                      const std::string& message_encoding) {
  const auto id = channels_++;
  std::string body;
  put(body, id);
  put(body, schema);
  put_string(body, topic);
  put_string(body, message_encoding);
  put(body, static_cast<std::uint32_t>(0));  // metadata: an empty map
  record(0x04, body);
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
  record(0x05, body);
}

void McapWriter::finish() {
  std::string data_end;
  put(data_end, static_cast<std::uint32_t>(0));
  record(0x0F, data_end);
  std::string footer;
  put(footer, static_cast<std::uint64_t>(0));  // no summary section
  put(footer, static_cast<std::uint64_t>(0));  // no summary offset section
  put(footer, static_cast<std::uint32_t>(0));
  record(0x02, footer);
  sink_(std::string_view(kMagic, sizeof kMagic));
}

}  // namespace tau4d::io
