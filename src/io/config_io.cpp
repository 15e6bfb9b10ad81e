#include "tau4d/io/config_io.hpp"

#include "config_table.hpp"
#include "json_util.hpp"
#include "maql_json.hpp"
#include "tau4d/core/version.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/planners/planner_names.hpp"

namespace tau4d {

using io::Node;

namespace {

/// "smoothing": true | false, the short form of {"enabled": ...}.
bool smoothing_shortcut(const Node& n, const std::string& section, SimulationConfig& c) {
  if (section != "smoothing") return false;
  if (!n.value().is_boolean()) n.fail("must be true, false or an object");
  c.smoothing.enabled = n.value().get<bool>();
  return true;
}

}  // namespace

void apply_config_text(std::string_view text, const std::string& file, RunConfig& run) {
  const io::Json doc = io::parse_json(text, file);
  const Node root(doc, "", file);
  if (!root.value().is_object()) root.fail("must be an object");
  if (root.has("format") && root.child("format").string() != kConfigFormat)
    root.child("format").fail("must be \"" + std::string(kConfigFormat) + "\"");
  // The planners' own sections are named after them.
  const std::string maql(kMaqlPlanner), drho(kDrhoPlanner);
  const std::vector<std::string> sections{"format", maql, drho};
  io::read_table<SimulationConfig>(root, io::simulation_table(), run.simulation, sections,
                                   smoothing_shortcut);
  if (root.has(maql.c_str())) io::read_maql_config(root.child(maql.c_str()), run.maql);
  if (root.has(drho.c_str())) io::read_table(root.child(drho.c_str()), io::drho_table(), run.drho);
  if (run.drho.k_min >= run.drho.k_max) root.child(drho.c_str()).fail("k_min must be below k_max");
}

namespace io {

Json run_config_json(const SimulationConfig& simulation, const MaqlConfig* maql,
                     const DrhoConfig* drho) {
  Json out = write_table(simulation_table(), simulation);
  out["format"] = kConfigFormat;
  if (maql != nullptr) out[std::string(kMaqlPlanner)] = maql_config_json(*maql);
  if (drho != nullptr) out[std::string(kDrhoPlanner)] = write_table(drho_table(), *drho);
  return out;
}

Json provenance_json(Json config) {
  return {{"version", std::string(version())},
          {"git_revision", std::string(git_revision())},
          {"host", host_cpu()},
          {"cores", host_cores()},
          {"config", std::move(config)}};
}

}  // namespace io

namespace {

/// One section's table in Markdown: key, range, default.
template <class C>
std::string reference_table(const io::ConfigTable<C>& table, const std::string& prefix) {
  const io::Json defaults = io::write_table(table, C{});
  std::string out = "| key | range | default |\n|---|---|---|\n";
  for (const io::ConfigField<C>& f : table) {
    const auto [section, leaf] = io::split_key(f.key);
    const io::Json& value = section.empty() ? defaults.at(leaf) : defaults.at(section).at(leaf);
    out += "| `" + prefix + f.key + "` | " + f.range + " | `" + value.dump() + "` |\n";
  }
  return out;
}

}  // namespace

std::string config_reference() {
  return "# Run configuration (`tau4d.config/1`)\n\n"
         "Generated from the configuration tables (src/io/config_table.cpp); the test suite "
         "checks that this file matches them. Every key is optional: an absent key keeps its "
         "default, an unknown key is an error naming it. `smoothing` may also be `true` or "
         "`false` (its `enabled`). The same tables write a plan's `config` and "
         "`provenance.config` and a model's `config`, so a plan's `provenance.config` given to "
         "`--config` plans it again.\n\n"
         "## Simulation (top level)\n\n" +
         reference_table(io::simulation_table(), "") +
         "\n## `maql`: the learner (train; a model carries its own)\n\n" +
         reference_table(io::maql_table(), "maql.") + "\n## `drho`: the I-tau-GDRHO optimiser\n\n" +
         reference_table(io::drho_table(), "drho.");
}

std::string run_config_to_json(const SimulationConfig& simulation, const MaqlConfig* maql,
                               const DrhoConfig* drho) {
  return io::run_config_json(simulation, maql, drho).dump();
}

std::string maql_config_to_json(const MaqlConfig& maql) {
  return io::maql_config_json(maql).dump();
}

std::string provenance_to_json(const std::string& config_json) {
  return io::provenance_json(io::Json::parse(config_json)).dump();
}

std::string run_config_to_json(const RunConfig& run) {
  return io::run_config_json(run.simulation, &run.maql, &run.drho).dump(2) + "\n";
}

void apply_config_file(const std::string& path, RunConfig& cfg) {
  apply_config_text(read_text_file(path, kMaxConfigBytes), path, cfg);
}

}  // namespace tau4d
