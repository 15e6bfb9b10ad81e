#pragma once
// One table per configuration struct (private to io): each setting's key, range, default and
// member are declared once, and the reader, the writer and docs/CONFIG.md all come from it.
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "json_util.hpp"

namespace tau4d::io {

/// One setting: its key ("apf.zeta" for a key of a section), its range as the docs print it, and
/// how it is written and read.
template <class C>
struct ConfigField {
  std::string key;
  std::string range;
  std::function<Json(const C&)> write;
  std::function<void(const Node&, C&)> read;  ///< the setting's own node, checked
};

template <class C>
using ConfigTable = std::vector<ConfigField<C>>;

/// "[lo, hi]", or "(lo, hi]" when the low end is open.
inline std::string range_text(double lo, double hi, bool open_lo) {
  return std::string(open_lo ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]";
}

/// A finite number in [lo, hi] (or (lo, hi]); `get(c)` names the member.
template <class C, class Get>
ConfigField<C> number_field(std::string key, Get get, double lo, double hi, bool open_lo = false) {
  return {std::move(key), range_text(lo, hi, open_lo), [get](const C& c) { return Json(get(c)); },
          [get, lo, hi, open_lo](const Node& n, C& c) {
            const double v = n.number();
            if ((open_lo ? !(v > lo) : !(v >= lo)) || !(v <= hi))
              n.fail("must be in " + range_text(lo, hi, open_lo));
            get(c) = v;
          }};
}

template <class C, class Get>
ConfigField<C> integer_field(std::string key, Get get, long lo, long hi) {
  return {
      std::move(key), "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
      [get](const C& c) { return Json(get(c)); },
      [get, lo, hi](const Node& n, C& c) {
        const auto v = n.integer();
        if (v < lo || v > hi)
          n.fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        get(c) = static_cast<std::remove_reference_t<decltype(get(c))>>(v);
      }};
}

template <class C, class Get>
ConfigField<C> boolean_field(std::string key, Get get) {
  return {std::move(key), "true or false", [get](const C& c) { return Json(get(c)); },
          [get](const Node& n, C& c) {
            if (!n.value().is_boolean()) n.fail("must be true or false");
            get(c) = n.value().template get<bool>();
          }};
}

/// A setting named by text: `to_text` and `from_text` (empty optional: not a name) convert.
template <class C, class Get, class ToText, class FromText>
ConfigField<C> choice_field(std::string key, Get get, ToText to_text, FromText from_text,
                            std::string names) {
  return {std::move(key), names, [get, to_text](const C& c) { return Json(to_text(get(c))); },
          [get, from_text, names](const Node& n, C& c) {
            const auto value = from_text(n.string());
            if (!value) n.fail("must be " + names);
            get(c) = *value;
          }};
}

/// The leaf of a key ("zeta" of "apf.zeta") and its section ("apf"; empty at the top).
inline std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return {"", key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

/// Every setting of `c` as JSON, a section's keys in a nested object.
template <class C>
Json write_table(const ConfigTable<C>& table, const C& c) {
  Json out = Json::object();
  for (const ConfigField<C>& f : table) {
    const auto [section, leaf] = split_key(f.key);
    (section.empty() ? out : out[section])[leaf] = f.write(c);
  }
  return out;
}

/// The keys of `table` directly under `section` ("" for the top level), sections included.
template <class C>
std::vector<std::string> keys_under(const ConfigTable<C>& table, const std::string& section) {
  std::set<std::string> keys;
  for (const ConfigField<C>& f : table) {
    const auto [s, leaf] = split_key(f.key);
    if (section.empty())
      keys.insert(s.empty() ? leaf : s);
    else if (s == section)
      keys.insert(leaf);
  }
  return {keys.begin(), keys.end()};
}

/// Applies the settings present in `node` to `c`; unknown keys (beyond `extra`, keys the caller
/// reads itself) are an error at every level. `shortcut(section_node, section, c)` may take a
/// section written as a single value (smoothing: true) and return true.
template <class C>
void read_table(const Node& node, const ConfigTable<C>& table, C& c,
                const std::vector<std::string>& extra = {},
                const std::function<bool(const Node&, const std::string&, C&)>& shortcut = {}) {
  std::vector<std::string> top = keys_under(table, "");
  top.insert(top.end(), extra.begin(), extra.end());
  node.expect_keys(top);
  std::set<std::string> taken;  // sections given as a single value
  for (const ConfigField<C>& f : table) {
    const auto [section, leaf] = split_key(f.key);
    if (section.empty()) {
      if (node.has(leaf.c_str())) f.read(node.child(leaf.c_str()), c);
      continue;
    }
    if (!node.has(section.c_str()) || taken.count(section) > 0) continue;
    const Node s = node.child(section.c_str());
    if (shortcut && !s.value().is_object() && shortcut(s, section, c)) {
      taken.insert(section);
      continue;
    }
    s.expect_keys(keys_under(table, section));
    if (s.has(leaf.c_str())) f.read(s.child(leaf.c_str()), c);
  }
}

}  // namespace tau4d::io

#include "tau4d/learning/maql_model.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d::io {

/// The top-level settings of `tau4d.config/1` (and a plan's "config").
const ConfigTable<SimulationConfig>& simulation_table();
/// The "maql" section, and a model's "config".
const ConfigTable<MaqlConfig>& maql_table();
/// The "drho" section.
const ConfigTable<DrhoConfig>& drho_table();

/// A run configuration (`tau4d.config/1`) of these settings; the maql and drho sections only
/// where given.
Json run_config_json(const SimulationConfig& simulation, const MaqlConfig* maql = nullptr,
                     const DrhoConfig* drho = nullptr);

/// A result file's "provenance": tau4d's version and git revision, the host's CPU and cores,
/// and `config`, the resolved configuration of the run.
Json provenance_json(Json config);

}  // namespace tau4d::io
