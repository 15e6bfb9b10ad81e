#include "json_util.hpp"

#include <cmath>

namespace tau4d::io {

Json parse_json(std::string_view text, const std::string& file, int max_depth) {
  bool blank = true;
  for (const char c : text) blank = blank && (c == ' ' || c == '\n' || c == '\r' || c == '\t');
  if (blank) throw InputError(file, "", "empty file (expected a JSON document)");
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        throw InputError(file, "", "JSON nested deeper than " + std::to_string(max_depth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (const auto pos = what.find("parse error"); pos != std::string::npos) what = what.substr(pos);
    throw InputError(file, "", "invalid JSON: " + what);
  }
}

namespace {
std::string type_name(const Json& v) { return v.type_name(); }
}  // namespace

void Node::expect_object(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail("must be an object, not " + type_name(*value_));
  for (const auto& item : value_->items()) {
    bool known = false;
    for (const std::string_view k : allowed) known = known || item.key() == k;
    if (!known) {
      throw InputError(*file_, path_.empty() ? item.key() : path_ + "." + item.key(), "unknown key");
    }
  }
}

void Node::expect_array() const {
  if (!value_->is_array()) fail("must be an array, not " + type_name(*value_));
}

bool Node::has(const char* key) const { return value_->is_object() && value_->contains(key); }

Node Node::child(const char* key) const {
  const std::string p = path_.empty() ? std::string(key) : path_ + "." + key;
  if (!value_->is_object()) fail("must be an object, not " + type_name(*value_));
  const auto it = value_->find(key);
  if (it == value_->end()) throw InputError(*file_, p, "missing required field");
  return Node(*it, p, *file_);
}

Node Node::at(std::size_t i) const {
  return Node((*value_)[i], path_ + "[" + std::to_string(i) + "]", *file_);
}

std::size_t Node::size() const { return value_->size(); }

double Node::number() const {
  if (!value_->is_number()) fail("must be a number, not " + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be a finite number");
  return v;
}

std::int64_t Node::integer() const {
  if (!value_->is_number_integer()) fail("must be an integer, not " + type_name(*value_));
  return value_->get<std::int64_t>();
}

std::string Node::string() const {
  if (!value_->is_string()) fail("must be a string, not " + type_name(*value_));
  return value_->get<std::string>();
}

Vec3 Node::vec3() const {
  if (!value_->is_array() || value_->size() != 3) fail("must be an array of 3 numbers");
  return {at(0).number(), at(1).number(), at(2).number()};
}

Json to_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

}  // namespace tau4d::io
