#include "json_util.hpp"
#include "maql_json.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/files.hpp"

namespace tau4d {

using io::Node;

namespace {
/// Every number of a run configuration has a range, so that finite-but-huge values never reach
/// the simulation (they would overflow to infinities there).
constexpr double kMaxValue = 1e9;
void in_range(const Node& n, double& out, double lo, double hi, bool open_low) {
  const double v = n.number();
  if (open_low ? !(v > lo) : !(v >= lo))
    n.fail(std::string("must be ") + (open_low ? "greater than " : "at least ") +
           io::number_text(lo));
  if (v > hi) n.fail("must be at most " + io::number_text(hi));
  out = v;
}
void non_negative(const Node& n, double& out) { in_range(n, out, 0.0, kMaxValue, false); }

/// "smoothing": true | false | {"enabled", "onset_jerk", "jerk_share", "catch_up", "min_time",
/// "max_fraction", "terminal_time", "terminal_fraction", "terminal_k"}
void read_smoothing(const Node& n, SmoothingConfig& s) {
  if (n.value().is_boolean()) {
    s.enabled = n.value().get<bool>();
    return;
  }
  n.expect_object({"enabled", "onset_jerk", "jerk_share", "catch_up", "min_time", "max_fraction",
                   "terminal_time", "terminal_fraction", "terminal_k"});
  if (n.has("enabled")) {
    const Node e = n.child("enabled");
    if (!e.value().is_boolean()) e.fail("must be true or false");
    s.enabled = e.value().get<bool>();
  }
  if (n.has("onset_jerk")) in_range(n.child("onset_jerk"), s.onset_jerk, 1e-3, 1e7, false);
  if (n.has("jerk_share")) in_range(n.child("jerk_share"), s.jerk_share, 0.0, 1.0, true);
  if (n.has("catch_up")) in_range(n.child("catch_up"), s.catch_up, 1.0, 100.0, false);
  if (n.has("min_time")) in_range(n.child("min_time"), s.min_time, 0.0, 100.0, false);
  if (n.has("max_fraction")) in_range(n.child("max_fraction"), s.max_fraction, 0.0, 0.5, true);
  if (n.has("terminal_time")) in_range(n.child("terminal_time"), s.terminal_time, 0.0, 1e6, false);
  if (n.has("terminal_fraction"))
    in_range(n.child("terminal_fraction"), s.terminal_fraction, 0.0, 0.5, false);
  if (n.has("terminal_k")) in_range(n.child("terminal_k"), s.terminal_k, 0.01, 0.5, false);
}
}  // namespace

void apply_config_text(std::string_view text, const std::string& file, RunConfig& run) {
  SimulationConfig& cfg = run.simulation;
  const io::Json doc = io::parse_json(text, file);
  const Node root(doc, "", file);
  root.expect_object({"format", "decision_interval", "sample_dt", "integration_substeps",
                      "repulsion", "hold_time", "hold_fraction", "smoothing", "apf", "cost",
                      "maql"});
  if (root.has("maql")) io::read_maql_config(root.child("maql"), run.maql);
  if (root.has("format") && root.child("format").string() != kConfigFormat) {
    root.child("format").fail("must be \"" + std::string(kConfigFormat) + "\"");
  }
  if (root.has("decision_interval"))
    in_range(root.child("decision_interval"), cfg.decision_interval, 1e-3, 1e7, false);
  if (root.has("sample_dt")) in_range(root.child("sample_dt"), cfg.sample_dt, 1e-3, 10.0, false);
  if (root.has("integration_substeps")) {
    const Node n = root.child("integration_substeps");
    const auto v = n.integer();
    if (v < 1 || v > 1000) n.fail("must be an integer in [1, 1000]");
    cfg.integration_substeps = static_cast<int>(v);
  }
  if (root.has("repulsion")) {
    const Node n = root.child("repulsion");
    const std::string mode = n.string();
    if (mode == "acceleration")
      cfg.repulsion = RepulsionMode::kAcceleration;
    else if (mode == "feature")
      cfg.repulsion = RepulsionMode::kFeatureOnly;
    else
      n.fail("must be \"acceleration\" or \"feature\"");
  }
  if (root.has("hold_time")) in_range(root.child("hold_time"), cfg.hold_time, 0.0, 10.0, false);
  if (root.has("hold_fraction"))
    in_range(root.child("hold_fraction"), cfg.hold_fraction, 0.0, 0.5, false);
  if (root.has("smoothing")) read_smoothing(root.child("smoothing"), cfg.smoothing);
  if (root.has("apf")) {
    const Node apf = root.child("apf");
    apf.expect_object({"zeta", "epsilon", "speed_governor"});
    if (apf.has("zeta")) in_range(apf.child("zeta"), cfg.apf.zeta, 0.0, 1e6, false);
    if (apf.has("epsilon")) in_range(apf.child("epsilon"), cfg.apf.epsilon, 1e-6, 1e6, false);
    if (apf.has("speed_governor")) {
      const Node g = apf.child("speed_governor");
      if (!g.value().is_boolean()) g.fail("must be true or false");
      cfg.apf.speed_governor = g.value().get<bool>();
    }
  }
  if (root.has("cost")) {
    const Node c = root.child("cost");
    c.expect_object({"w_length", "w_speed", "w_proximity", "eps_proximity", "w_uav_conflict",
                     "w_obstacle_conflict"});
    if (c.has("w_length")) non_negative(c.child("w_length"), cfg.cost.length);
    if (c.has("w_speed")) non_negative(c.child("w_speed"), cfg.cost.speed);
    if (c.has("w_proximity")) non_negative(c.child("w_proximity"), cfg.cost.proximity);
    if (c.has("eps_proximity"))
      in_range(c.child("eps_proximity"), cfg.cost.proximity_eps, 1e-6, kMaxValue, false);
    if (c.has("w_uav_conflict")) non_negative(c.child("w_uav_conflict"), cfg.cost.uav_conflict);
    if (c.has("w_obstacle_conflict"))
      non_negative(c.child("w_obstacle_conflict"), cfg.cost.obstacle_conflict);
  }
}

void apply_config_file(const std::string& path, RunConfig& cfg) {
  apply_config_text(read_text_file(path, kMaxConfigBytes), path, cfg);
}

}  // namespace tau4d
