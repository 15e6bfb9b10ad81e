#pragma once
// Strict JSON reading with error paths (private to the io module: nlohmann stays inside).
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tau4d/core/types.hpp"
#include "tau4d/io/errors.hpp"

namespace tau4d::io {

using Json = nlohmann::ordered_json;

/// Follows a JSON text byte by byte, strings and their escapes skipped: what each byte does to
/// the nesting of brackets. The bytes between are for a parser to judge.
class BracketScan {
 public:
  /// +1 for an opening bracket outside a string, −1 for a closing one, else 0.
  int step(char c) {
    if (in_string_) {
      if (after_backslash_)
        after_backslash_ = false;
      else if (c == '\\')
        after_backslash_ = true;
      else if (c == '"')
        in_string_ = false;
      return 0;
    }
    if (c == '"') in_string_ = true;
    return c == '[' || c == '{' ? 1 : c == ']' || c == '}' ? -1 : 0;
  }

 private:
  bool in_string_ = false, after_backslash_ = false;
};

/// Parses text, rejecting empty input and nesting deeper than `max_depth` before parsing.
Json parse_json(std::string_view text, const std::string& file, int max_depth = 64);

/// A JSON value and where it sits ("uavs[2].start"), for messages.
class Node {
 public:
  Node(const Json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  [[nodiscard]] const Json& value() const { return *value_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(*file_, path_, what); }

  /// Requires an object whose keys are all in `allowed`.
  void expect_object(std::initializer_list<std::string_view> allowed) const;
  /// The same for a list built at run time (a configuration table's keys).
  void expect_keys(std::span<const std::string> allowed) const;
  void expect_array() const;
  [[nodiscard]] bool has(const char* key) const;
  [[nodiscard]] Node child(const char* key) const;  ///< required member
  [[nodiscard]] Node at(std::size_t i) const;       ///< array element
  [[nodiscard]] std::size_t size() const;

  [[nodiscard]] double number() const;  ///< a finite number
  [[nodiscard]] std::string string() const;
  [[nodiscard]] Vec3 vec3() const;  ///< an array of 3 finite numbers
  [[nodiscard]] std::int64_t integer() const;

 private:
  const Json* value_;
  std::string path_;
  const std::string* file_;
};

/// A number as messages print it ("%.12g").
std::string number_text(double v);

/// Writes a Vec3 as a 3-element array.
Json to_json(const Vec3& v);

/// Throws NonFiniteError naming `where` when `j` holds a NaN or an infinity anywhere.
void require_finite(const Json& j, const char* where);
/// Throws NonFiniteError for a NaN or −∞ anywhere in `j`; +∞ ("nothing measured", written as
/// null, docs/DESIGN.md) is allowed.
void require_measured(const Json& j, const char* where);

/// A continuous minimum that had nothing to measure against (+huge) is written as null.
inline Json distance_or_null(double d) {
  return std::isfinite(d) ? Json(d) : Json(nullptr);
}  // also +inf

}  // namespace tau4d::io
