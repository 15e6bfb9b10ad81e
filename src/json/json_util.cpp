#include "json_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace tau4d::io {

namespace {

/// Builds the document like nlohmann's DOM parser, but knows where it is, so that a parse error
/// (a number that overflows, a bad token) names the JSON path, and it rejects duplicate keys.
class PathTrackingBuilder {
 public:
  explicit PathTrackingBuilder(const std::string& file) : file_(file) {}
  Json take() { return std::move(root_); }

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool v) { return put(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t&) { return put(Json(v)); }
  bool string(Json::string_t& v) { return put(Json(v)); }
  bool binary(Json::binary_t& v) { return put(Json(v)); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(Json::string_t& k) {
    if (stack_.back()->contains(k)) throw InputError(file_, path_to(k), "duplicate key");
    key_ = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    std::string what = e.what();
    if (const auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    throw InputError(file_, stack_.empty() ? "" : path_to(key_), "invalid JSON: " + what);
  }

 private:
  std::string child_path(const Json& container) const {
    return container.is_array() ? paths_.back() + "[" + std::to_string(container.size()) + "]"
                                : path_to(key_);
  }
  std::string path_to(const std::string& k) const {
    if (stack_.back()->is_array())
      return paths_.back() + "[" + std::to_string(stack_.back()->size()) + "]";
    return paths_.back().empty() ? k : paths_.back() + "." + k;
  }
  Json* place(Json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    top[key_] = std::move(v);
    return &top[key_];
  }
  bool put(Json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(Json&& container) {
    const std::string p = stack_.empty() ? std::string() : child_path(*stack_.back());
    stack_.push_back(place(std::move(container)));
    paths_.push_back(p);
    return true;
  }
  bool close() {
    stack_.pop_back();
    paths_.pop_back();
    return true;
  }

  const std::string& file_;
  Json root_;
  std::vector<Json*> stack_;
  std::vector<std::string> paths_;
  std::string key_;
};

}  // namespace

Json parse_json(std::string_view text, const std::string& file, int max_depth) {
  // JSON text has no raw NUL anywhere; a reader that stops at one sees another document.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw InputError(file, "", "a NUL byte at offset " + std::to_string(nul) + " (not JSON text)");
  bool blank = true;
  for (const char c : text) blank = blank && (c == ' ' || c == '\n' || c == '\r' || c == '\t');
  if (blank) throw InputError(file, "", "empty file (expected a JSON document)");
  int depth = 0;
  BracketScan scan;
  for (const char c : text) {
    depth += scan.step(c);
    if (depth > max_depth)
      throw InputError(file, "",
                       "JSON nested deeper than " + std::to_string(max_depth) + " levels");
  }
  PathTrackingBuilder builder(file);
  Json::sax_parse(text.begin(), text.end(), &builder);
  return builder.take();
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
      throw InputError(*file_, path_.empty() ? item.key() : path_ + "." + item.key(),
                       "unknown key");
    }
  }
}

void Node::expect_keys(std::span<const std::string> allowed) const {
  if (!value_->is_object()) fail("must be an object, not " + type_name(*value_));
  for (const auto& item : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
      throw InputError(*file_, path_.empty() ? item.key() : path_ + "." + item.key(),
                       "unknown key");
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

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

void require_measured(const Json& j, const char* where) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isnan(v) || v == -std::numeric_limits<double>::infinity()) throw NonFiniteError(where);
  }
  if (j.is_structured()) {
    for (const Json& child : j) require_measured(child, where);
  }
}

void require_finite(const Json& j, const char* where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) throw NonFiniteError(where);
  if (j.is_structured()) {
    for (const Json& child : j) require_finite(child, where);
  }
}

Json to_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

}  // namespace tau4d::io
