#pragma once
// Fast reading of large JSON files (simdjson underneath; private to the io module), with the
// verdicts and messages of the strict reader, parse_json(): a text that simdjson refuses, or one
// with a repeated key or nesting deeper than the limit, is read again by parse_json(), which
// names the problem and its path (or, for what only simdjson refuses, such as an integer beyond
// 64 bits or a byte-order mark, gives the document it read). Its errors name paths within the
// text parsed.
#include <simdjson.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "tau4d/core/types.hpp"
#include "tau4d/io/errors.hpp"

namespace tau4d::io {

/// A JSON value of a FastDocument and where it sits ("uavs[2].start"), with io::Node's checks
/// and messages. Array elements are reached by iteration (simdjson's index is linear).
class FastNode {
 public:
  FastNode(simdjson::dom::element value, std::string path, const std::string& file)
      : value_(value), path_(std::move(path)), file_(&file) {}

  [[nodiscard]] simdjson::dom::element value() const { return value_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(*file_, path_, what); }

  [[nodiscard]] bool is_object() const { return value_.is_object(); }
  void expect_array() const;
  [[nodiscard]] bool has(const char* key) const;
  [[nodiscard]] FastNode child(const char* key) const;  ///< required member
  [[nodiscard]] std::size_t size() const;               ///< elements of an array or object

  [[nodiscard]] double number() const;  ///< a finite number
  [[nodiscard]] std::string string() const;
  [[nodiscard]] Vec3 vec3() const;  ///< an array of 3 finite numbers
  [[nodiscard]] std::int64_t integer() const;

  /// Calls f(FastNode) for each element of this array, in order.
  template <class F>
  void for_each(F&& f) const {
    expect_array();
    std::size_t i = 0;
    for (const simdjson::dom::element e : simdjson::dom::array(value_))
      f(FastNode(e, element_path(i++), *file_));
  }
  /// Calls f(key, FastNode) for each member of this object, in order.
  template <class F>
  void for_each_member(F&& f) const {
    for (const simdjson::dom::key_value_pair m : simdjson::dom::object(value_)) {
      const std::string key(m.key);
      f(key, FastNode(m.value, path_.empty() ? key : path_ + "." + key, *file_));
    }
  }

  /// The finite number `e`, the element at `index` of this array; its path is made only for a
  /// message, so that a long array of samples costs no strings.
  [[nodiscard]] double number_at(simdjson::dom::element e, std::size_t index) const;
  /// The same for an array of 3 finite numbers.
  [[nodiscard]] Vec3 vec3_at(simdjson::dom::element e, std::size_t index) const;

 private:
  [[nodiscard]] std::string element_path(std::size_t index) const {
    return path_ + "[" + std::to_string(index) + "]";
  }

  simdjson::dom::element value_;
  std::string path_;
  const std::string* file_;
};

/// A JSON parser for texts of one file; what it parses stays valid until its next parse.
class FastParser {
 public:
  explicit FastParser(const std::string& file) : file_(&file) {}
  FastParser(const FastParser&) = delete;
  FastParser& operator=(const FastParser&) = delete;

  /// Parses `text`, which sits at `path` of its file ("" for the whole). `readable`: the bytes
  /// readable from text.data() (a std::string's capacity); below text.size() +
  /// SIMDJSON_PADDING, the text is copied once. Throws InputError as parse_json() does.
  FastNode parse(std::string_view text, std::size_t readable, const std::string& path = "",
                 int max_depth = 64);

 private:
  simdjson::dom::element parse_strictly_again(std::string_view text, int max_depth);

  simdjson::dom::parser parser_;
  const std::string* file_;
};

}  // namespace tau4d::io
