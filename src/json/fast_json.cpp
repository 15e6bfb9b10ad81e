#include "fast_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_set>
#include <vector>

#include "json_util.hpp"

namespace tau4d::io {

namespace {

using simdjson::dom::element;
using simdjson::dom::element_type;

const char* type_name(element e) {
  switch (e.type()) {
    case element_type::ARRAY:
      return "array";
    case element_type::OBJECT:
      return "object";
    case element_type::STRING:
      return "string";
    case element_type::BOOL:
      return "boolean";
    case element_type::NULL_VALUE:
      return "null";
    default:
      return "number";
  }
}

bool is_number(element e) {
  const element_type t = e.type();
  return t == element_type::INT64 || t == element_type::UINT64 || t == element_type::DOUBLE;
}

/// simdjson counts up to 2^24 - 1 elements in a container and saturates there.
constexpr std::size_t kSaturatedSize = 0xFFFFFF;

template <class Container>
std::size_t count(Container c) {
  if (c.size() < kSaturatedSize) return c.size();
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& item : c) ++n;
  return n;
}

bool repeats_a_key(simdjson::dom::object object) {
  constexpr std::size_t kPairwise = 16;
  if (count(object) <= kPairwise) {
    std::string_view seen[kPairwise];
    std::size_t n = 0;
    for (const simdjson::dom::key_value_pair m : object) {
      if (std::find(seen, seen + n, m.key) != seen + n) return true;
      seen[n++] = m.key;
    }
    return false;
  }
  std::unordered_set<std::string_view> seen;
  for (const simdjson::dom::key_value_pair m : object) {
    if (!seen.insert(m.key).second) return true;
  }
  return false;
}

/// What simdjson accepts and parse_json() refuses: a repeated key, or containers nested deeper
/// than `max_depth` (the root container is at depth 1).
bool strict_reader_refuses(element e, int depth, int max_depth) {
  if (e.type() == element_type::ARRAY) {
    if (depth > max_depth) return true;
    for (const element item : simdjson::dom::array(e)) {
      if ((item.is_array() || item.is_object()) &&
          strict_reader_refuses(item, depth + 1, max_depth))
        return true;
    }
    return false;
  }
  if (e.type() != element_type::OBJECT) return false;
  if (depth > max_depth || repeats_a_key(simdjson::dom::object(e))) return true;
  for (const simdjson::dom::key_value_pair m : simdjson::dom::object(e)) {
    if ((m.value.is_array() || m.value.is_object()) &&
        strict_reader_refuses(m.value, depth + 1, max_depth))
      return true;
  }
  return false;
}

}  // namespace

FastNode FastParser::parse(std::string_view text, std::size_t readable, const std::string& path,
                           int max_depth) {
  const bool padded = readable >= text.size() + simdjson::SIMDJSON_PADDING;
  const bool clean = std::memchr(text.data(), '\0', text.size()) == nullptr;
  simdjson::dom::element root;
  if (!clean || parser_.parse(text.data(), text.size(), !padded).get(root) != simdjson::SUCCESS ||
      strict_reader_refuses(root, 1, max_depth))
    root = parse_strictly_again(text, max_depth);
  return FastNode(root, path, *file_);
}

/// parse_json() throws with its message and path for what it refuses. What it accepts is
/// written out again in its own words (an integer beyond 64 bits becomes a double, a byte-order
/// mark goes) and read by simdjson from there.
simdjson::dom::element FastParser::parse_strictly_again(std::string_view text, int max_depth) {
  const std::string normal = parse_json(text, *file_, max_depth).dump();
  simdjson::dom::element root;
  const simdjson::error_code error = parser_.parse(normal).get(root);
  if (error != simdjson::SUCCESS)
    throw InputError(*file_, "", std::string("invalid JSON: ") + simdjson::error_message(error));
  return root;
}

void FastNode::expect_array() const {
  if (!value_.is_array()) fail(std::string("must be an array, not ") + type_name(value_));
}

bool FastNode::has(const char* key) const {
  return value_.is_object() &&
         simdjson::dom::object(value_).at_key(key).error() == simdjson::SUCCESS;
}

FastNode FastNode::child(const char* key) const {
  const std::string p = path_.empty() ? std::string(key) : path_ + "." + key;
  if (!value_.is_object()) fail(std::string("must be an object, not ") + type_name(value_));
  element found;
  if (simdjson::dom::object(value_).at_key(key).get(found) != simdjson::SUCCESS)
    throw InputError(*file_, p, "missing required field");
  return FastNode(found, p, *file_);
}

std::size_t FastNode::size() const {
  if (value_.is_array()) return count(simdjson::dom::array(value_));
  if (value_.is_object()) return count(simdjson::dom::object(value_));
  return 0;
}

double FastNode::number() const {
  if (!is_number(value_)) fail(std::string("must be a number, not ") + type_name(value_));
  const double v = double(value_);
  if (!std::isfinite(v)) fail("must be a finite number");
  return v;
}

std::int64_t FastNode::integer() const {
  const element_type t = value_.type();
  if (t == element_type::UINT64) return static_cast<std::int64_t>(std::uint64_t(value_));
  if (t != element_type::INT64) fail(std::string("must be an integer, not ") + type_name(value_));
  return std::int64_t(value_);
}

std::string FastNode::string() const {
  if (!value_.is_string()) fail(std::string("must be a string, not ") + type_name(value_));
  return std::string(std::string_view(value_));
}

Vec3 FastNode::vec3() const {
  if (!value_.is_array() || size() != 3) fail("must be an array of 3 numbers");
  Vec3 out;
  int i = 0;
  for (const element e : simdjson::dom::array(value_)) {
    out[i] = number_at(e, static_cast<std::size_t>(i));
    ++i;
  }
  return out;
}

double FastNode::number_at(element e, std::size_t index) const {
  if (is_number(e)) {
    const double v = double(e);
    if (std::isfinite(v)) return v;
  }
  return FastNode(e, element_path(index), *file_).number();
}

Vec3 FastNode::vec3_at(element e, std::size_t index) const {
  if (e.is_array()) {
    const simdjson::dom::array a(e);
    if (a.size() == 3) {
      Vec3 out;
      int i = 0;
      for (const element c : a) out[i++] = is_number(c) ? double(c) : std::nan("");
      if (out.allFinite()) return out;
    }
  }
  return FastNode(e, element_path(index), *file_).vec3();
}

}  // namespace tau4d::io
