#include "maql_json.hpp"

namespace tau4d::io {

Json maql_config_json(const MaqlConfig& c) {
  const WfnnqConfig& l = c.learner;
  return {{"decision_interval", c.decision_interval},
          {"k_min", c.k_min},
          {"k_max", c.k_max},
          {"shared_network", c.shared_network},
          {"networks", c.networks},
          {"small_group", c.small_group},
          {"time_to_go_input", c.time_to_go_input},
          {"traffic_input", c.traffic_input},
          {"reward_scale", c.reward_scale},
          {"explore_start", c.explore_start},
          {"explore_end", c.explore_end},
          {"noise_start", c.noise_start},
          {"noise_end", c.noise_end},
          {"position_scale", c.position_scale},
          {"distance_shaping", c.distance_shaping},
          {"shield", c.shield},
          {"shield_margin", c.shield_margin},
          {"shield_in_training", c.shield_in_training},
          {"decisions", to_string(c.decisions)},
          {"event_check_interval", c.events.check_interval},
          {"event_conflict_margin", c.events.conflict_margin},
          {"event_give_way_by_index", c.events.give_way_by_index},
          {"event_quiet_time", c.events.quiet_time},
          {"event_plan_change", c.events.plan_change},
          {"event_samples", c.events.samples},
          {"wires", l.wires},
          {"hidden", l.hidden},
          {"smoothing", l.fit.smoothing},
          {"wire_epsilon", l.fit.epsilon},
          {"wire_step", l.wire_update.step},
          {"wire_iterations", l.wire_update.iterations},
          {"wire_tolerance", l.wire_update.tolerance},
          {"delta0", l.wolf.delta0},
          {"delta_decay", l.wolf.delta_decay},
          {"lose_ratio", l.wolf.lose_ratio},
          {"average_cap", l.wolf.average_cap},
          {"learning_rate", l.learning_rate},
          {"q_rate", l.q_rate},
          {"discount", l.discount},
          {"pi_min", l.pi_min},
          {"policy_loss_weight", l.policy_loss_weight},
          {"replay_capacity", l.replay_capacity},
          {"replay_batch", l.replay_batch},
          {"greedy_by_value", l.greedy_by_value}};
}

namespace {
void number_in(const Node& parent, const char* key, double& out, double lo, double hi,
               bool open_lo = false) {
  if (!parent.has(key)) return;
  const Node n = parent.child(key);
  const double v = n.number();
  if (v < lo || v > hi || (open_lo && v == lo)) {
    n.fail("must be in " + std::string(open_lo ? "(" : "[") + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
  }
  out = v;
}
void integer_in(const Node& parent, const char* key, int& out, int lo, int hi) {
  if (!parent.has(key)) return;
  const Node n = parent.child(key);
  const auto v = n.integer();
  if (v < lo || v > hi)
    n.fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  out = static_cast<int>(v);
}
void boolean(const Node& parent, const char* key, bool& out) {
  if (!parent.has(key)) return;
  const Node n = parent.child(key);
  if (!n.value().is_boolean()) n.fail("must be true or false");
  out = n.value().get<bool>();
}
}  // namespace

void read_maql_config(const Node& node, MaqlConfig& c) {
  node.expect_object({"decision_interval",
                      "k_min",
                      "k_max",
                      "shared_network",
                      "networks",
                      "small_group",
                      "time_to_go_input",
                      "traffic_input",
                      "reward_scale",
                      "explore_start",
                      "explore_end",
                      "noise_start",
                      "noise_end",
                      "position_scale",
                      "distance_shaping",
                      "shield",
                      "shield_margin",
                      "shield_in_training",
                      "decisions",
                      "event_check_interval",
                      "event_conflict_margin",
                      "event_give_way_by_index",
                      "event_quiet_time",
                      "event_plan_change",
                      "event_samples",
                      "wires",
                      "hidden",
                      "smoothing",
                      "wire_epsilon",
                      "wire_step",
                      "wire_iterations",
                      "wire_tolerance",
                      "delta0",
                      "delta_decay",
                      "lose_ratio",
                      "average_cap",
                      "learning_rate",
                      "q_rate",
                      "discount",
                      "pi_min",
                      "policy_loss_weight",
                      "replay_capacity",
                      "replay_batch",
                      "greedy_by_value"});
  WfnnqConfig& l = c.learner;
  number_in(node, "decision_interval", c.decision_interval, 0.0, 1e12);
  number_in(node, "k_min", c.k_min, 0.0, 0.5, true);
  number_in(node, "k_max", c.k_max, 0.0, 0.5, true);
  if (c.k_min >= c.k_max)
    node.child(node.has("k_max") ? "k_max" : "k_min").fail("k_min must be below k_max");
  boolean(node, "shared_network", c.shared_network);
  integer_in(node, "networks", c.networks, 1, 1000);
  integer_in(node, "small_group", c.small_group, 0, 1000000);
  boolean(node, "time_to_go_input", c.time_to_go_input);
  boolean(node, "traffic_input", c.traffic_input);
  boolean(node, "distance_shaping", c.distance_shaping);
  boolean(node, "shield", c.shield);
  number_in(node, "shield_margin", c.shield_margin, 0.0, 1e6);
  boolean(node, "shield_in_training", c.shield_in_training);
  if (node.has("decisions")) {
    const Node d = node.child("decisions");
    const auto mode = decisions_from_string(d.string());
    if (!mode) d.fail("must be \"one-shot\" or \"event\"");
    c.decisions = *mode;
  }
  number_in(node, "event_check_interval", c.events.check_interval, 1e-3, 1e6);
  number_in(node, "event_conflict_margin", c.events.conflict_margin, 0.0, 1e6);
  boolean(node, "event_give_way_by_index", c.events.give_way_by_index);
  number_in(node, "event_quiet_time", c.events.quiet_time, 0.0, 1e6);
  number_in(node, "event_plan_change", c.events.plan_change, 0.0, 1e6, true);
  integer_in(node, "event_samples", c.events.samples, 2, 1000);
  number_in(node, "reward_scale", c.reward_scale, 0.0, 1e9, true);
  number_in(node, "explore_start", c.explore_start, 0.0, 1.0, true);
  number_in(node, "explore_end", c.explore_end, 0.0, 1.0, true);
  number_in(node, "noise_start", c.noise_start, 0.0, 2.0, true);
  number_in(node, "noise_end", c.noise_end, 0.0, 2.0, true);
  number_in(node, "position_scale", c.position_scale, 0.0, 1e9, true);
  integer_in(node, "wires", l.wires, 2, 64);
  if (node.has("hidden")) {
    const Node h = node.child("hidden");
    h.expect_array();
    if (h.size() < 1 || h.size() > 8) h.fail("must list 1 to 8 layer sizes");
    l.hidden.clear();
    for (std::size_t i = 0; i < h.size(); ++i) {
      const auto v = h.at(i).integer();
      if (v < 1 || v > 4096) h.at(i).fail("must be an integer in [1, 4096]");
      l.hidden.push_back(static_cast<int>(v));
    }
  }
  number_in(node, "smoothing", l.fit.smoothing, 0.0, 1e6);
  number_in(node, "wire_epsilon", l.fit.epsilon, 0.0, 1.0, true);
  number_in(node, "wire_step", l.wire_update.step, 0.0, 1.0, true);
  integer_in(node, "wire_iterations", l.wire_update.iterations, 1, 100000);
  number_in(node, "wire_tolerance", l.wire_update.tolerance, 0.0, 1e6);
  number_in(node, "delta0", l.wolf.delta0, 0.0, 1.0);
  number_in(node, "delta_decay", l.wolf.delta_decay, 0.0, 1e12, true);
  number_in(node, "lose_ratio", l.wolf.lose_ratio, 1.0, 1e6);
  number_in(node, "average_cap", l.wolf.average_cap, 1.0, 1e12);
  number_in(node, "learning_rate", l.learning_rate, 0.0, 1.0, true);
  number_in(node, "q_rate", l.q_rate, 0.0, 1.0, true);
  number_in(node, "discount", l.discount, 0.0, 1.0);
  number_in(node, "pi_min", l.pi_min, 0.0, 0.5);
  number_in(node, "policy_loss_weight", l.policy_loss_weight, 0.0, 1e6);
  integer_in(node, "replay_capacity", l.replay_capacity, 0, 10000000);
  integer_in(node, "replay_batch", l.replay_batch, 0, 1000);
  boolean(node, "greedy_by_value", l.greedy_by_value);
  // Bound the networks' size before anything is allocated: a small file must not ask for gigabytes.
  if (const double parameters = c.parameter_count(); parameters > kMaxModelParameters) {
    node.fail(std::to_string(c.network_count()) + " network(s) of " +
              std::to_string(static_cast<long long>(parameters / c.network_count())) +
              " parameters each exceed the limit of " +
              std::to_string(static_cast<long long>(kMaxModelParameters)) + " in all");
  }
}

}  // namespace tau4d::io
