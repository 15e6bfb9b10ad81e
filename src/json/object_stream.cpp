#include "object_stream.hpp"

#include <algorithm>
#include <vector>

#include "json_util.hpp"

namespace tau4d::io {

namespace {

constexpr int kEnd = -1;

bool is_space(int c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

/// A cursor over a text that is whole in memory or comes a piece at a time. Positions are
/// offsets from the text's start; the bytes from the kept position on stay in the window.
class Scanner {
 public:
  Scanner(std::string_view whole, std::size_t readable, const MoreText& more)
      : window_(whole), readable_(readable), more_(whole.empty() ? &more : nullptr) {}

  int peek() {
    if (pos_ - base_ >= window_.size() && !refill()) return kEnd;
    return static_cast<unsigned char>(window_[pos_ - base_]);
  }
  void advance() { ++pos_; }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  void keep_from(std::size_t p) { kept_ = p; }
  [[nodiscard]] std::string_view view(std::size_t from, std::size_t to) const {
    return window_.substr(from - base_, to - from);
  }
  [[nodiscard]] std::size_t readable_from(std::size_t p) const {
    return (more_ != nullptr ? buffer_.capacity() : readable_) - (p - base_);
  }

  void skip_space() {
    while (is_space(peek())) advance();
  }
  /// A string from its opening quote; `escaped` says whether it holds a backslash.
  bool scan_string(bool& escaped);
  /// A value inside a container at `depth`.
  bool scan_value(int depth, int max_depth);

 private:
  bool scan_container(int depth, int max_depth);
  bool refill();

  std::string_view window_;
  std::size_t readable_;
  const MoreText* more_;
  std::string buffer_;
  std::size_t base_ = 0, pos_ = 0, kept_ = 0;
};

bool Scanner::refill() {
  if (more_ == nullptr || !*more_) return false;
  buffer_.erase(0, kept_ - base_);
  base_ = kept_;
  const bool got = (*more_)(buffer_);
  window_ = buffer_;
  return got && pos_ - base_ < window_.size();
}

bool Scanner::scan_string(bool& escaped) {
  escaped = false;
  advance();  // the opening quote
  bool after_backslash = false;
  for (int c = peek(); c != kEnd; c = peek()) {
    advance();
    if (after_backslash) {
      after_backslash = false;
    } else if (c == '\\') {
      after_backslash = escaped = true;
    } else if (c == '"') {
      return true;
    }
  }
  return false;
}

bool Scanner::scan_value(int depth, int max_depth) {
  const int c = peek();
  if (c == '{' || c == '[') return scan_container(depth, max_depth);
  bool escaped = false;
  if (c == '"') return scan_string(escaped);
  const std::size_t start = pos_;
  for (int b = peek(); b != kEnd && !is_space(b) && b != ',' && b != '}' && b != ']'; b = peek())
    advance();
  return pos_ > start;
}

/// Matches brackets outside strings, chunk by chunk; the bytes between are the parser's to judge.
bool Scanner::scan_container(int depth, int max_depth) {
  int open = 0;
  BracketScan scan;
  while (peek() != kEnd) {
    const char* p = window_.data() + (pos_ - base_);
    const char* const end = window_.data() + window_.size();
    for (; p < end; ++p) {
      const int step = scan.step(*p);
      if (step > 0 && depth + ++open > max_depth) return false;
      if (step < 0 && --open == 0) {
        pos_ = base_ + static_cast<std::size_t>(p - window_.data()) + 1;
        return true;
      }
    }
    pos_ = base_ + window_.size();
  }
  return false;
}

/// The streamed array's elements, from its opening bracket.
bool stream_array(Scanner& s, const OnElement& on_element, int max_depth) {
  s.advance();
  if (max_depth < 2) return false;
  s.skip_space();
  if (s.peek() == ']') {
    s.advance();
    return true;
  }
  for (std::size_t index = 0;; ++index) {
    s.skip_space();
    const std::size_t start = s.pos();
    s.keep_from(start);
    if (!s.scan_value(2, max_depth)) return false;
    on_element(s.view(start, s.pos()), index, s.readable_from(start));
    s.keep_from(s.pos());
    s.skip_space();
    const int c = s.peek();
    s.advance();
    if (c == ']') return true;
    if (c != ',') return false;
  }
}

/// One member: its key, then its value streamed (`key`) or copied into `rest`.
bool read_member(Scanner& s, std::string_view key, const OnElement& on_element,
                 std::vector<std::string>& names, std::string& rest, int max_depth) {
  s.skip_space();
  if (s.peek() != '"') return false;
  const std::size_t start = s.pos();
  s.keep_from(start);
  bool escaped = false;
  if (!s.scan_string(escaped) || escaped) return false;
  std::string name(s.view(start + 1, s.pos() - 1));
  if (std::find(names.begin(), names.end(), name) != names.end()) return false;
  s.skip_space();
  if (s.peek() != ':') return false;
  s.advance();
  s.skip_space();
  if (name == key) {
    if (s.peek() != '[') return false;
    if (rest.size() > 1) rest += ',';
    rest +=
        s.view(start, s.pos());  // the key stays, as an empty array: its elements are handed over
    rest += "[]";
    names.push_back(std::move(name));
    return stream_array(s, on_element, max_depth);
  }
  const std::size_t value = s.pos();
  if (!s.scan_value(1, max_depth)) return false;
  if (rest.size() > 1) rest += ',';
  rest += s.view(start, value);  // the key and its colon
  rest += s.view(value, s.pos());
  s.keep_from(s.pos());
  names.push_back(std::move(name));
  return true;
}

}  // namespace

bool stream_object(std::string_view whole, const MoreText& more, std::string_view key,
                   const OnElement& on_element, std::string& rest, int max_depth) {
  Scanner s(whole, whole.size(), more);
  rest.assign(1, '{');
  s.skip_space();
  if (s.peek() != '{' || max_depth < 1) return false;
  s.advance();
  s.skip_space();
  std::vector<std::string> names;
  if (s.peek() == '}') {
    s.advance();
  } else {
    for (;;) {
      if (!read_member(s, key, on_element, names, rest, max_depth)) return false;
      s.skip_space();
      const int c = s.peek();
      s.advance();
      if (c == '}') break;
      if (c != ',') return false;
    }
  }
  s.skip_space();
  rest += '}';
  return s.peek() == kEnd;
}

}  // namespace tau4d::io
