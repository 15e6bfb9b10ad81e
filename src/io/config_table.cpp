// The configuration tables (config_table.hpp): every setting of the simulation, the learner and
// the optimiser with its range. Defaults are the structs' own.
#include "config_table.hpp"

namespace tau4d::io {

namespace {

/// Every weight and scale that has no tighter natural range.
constexpr double kMaxValue = 1e9;

std::optional<RepulsionMode> repulsion_from_text(const std::string& s) {
  if (s == "acceleration") return RepulsionMode::kAcceleration;
  if (s == "feature") return RepulsionMode::kFeatureOnly;
  return std::nullopt;
}
std::string repulsion_text(RepulsionMode m) {
  return m == RepulsionMode::kAcceleration ? "acceleration" : "feature";
}

ConfigTable<SimulationConfig> make_simulation_table() {
  using C = SimulationConfig;
  // clang-format off
  return {
    number_field<C>("decision_interval", [](auto& c) -> auto& { return c.decision_interval; }, 1e-3, 1e12),
    number_field<C>("sample_dt", [](auto& c) -> auto& { return c.sample_dt; }, 1e-3, 10.0),
    integer_field<C>("integration_substeps", [](auto& c) -> auto& { return c.integration_substeps; }, 1, 1000),
    choice_field<C>("repulsion", [](auto& c) -> auto& { return c.repulsion; }, repulsion_text,
                    repulsion_from_text, "\"acceleration\" or \"feature\""),
    number_field<C>("hold_time", [](auto& c) -> auto& { return c.hold_time; }, 0.0, 10.0),
    number_field<C>("hold_fraction", [](auto& c) -> auto& { return c.hold_fraction; }, 0.0, 0.5),
    boolean_field<C>("smoothing.enabled", [](auto& c) -> auto& { return c.smoothing.enabled; }),
    number_field<C>("smoothing.onset_jerk", [](auto& c) -> auto& { return c.smoothing.onset_jerk; }, 1e-3, 1e7),
    number_field<C>("smoothing.jerk_share", [](auto& c) -> auto& { return c.smoothing.jerk_share; }, 0.0, 1.0, true),
    number_field<C>("smoothing.catch_up", [](auto& c) -> auto& { return c.smoothing.catch_up; }, 1.0, 100.0),
    number_field<C>("smoothing.min_time", [](auto& c) -> auto& { return c.smoothing.min_time; }, 0.0, 100.0),
    number_field<C>("smoothing.max_fraction", [](auto& c) -> auto& { return c.smoothing.max_fraction; }, 0.0, 0.5, true),
    number_field<C>("smoothing.terminal_time", [](auto& c) -> auto& { return c.smoothing.terminal_time; }, 0.0, 1e6),
    number_field<C>("smoothing.terminal_fraction", [](auto& c) -> auto& { return c.smoothing.terminal_fraction; }, 0.0, 0.5),
    number_field<C>("smoothing.terminal_k", [](auto& c) -> auto& { return c.smoothing.terminal_k; }, 0.01, 0.5),
    number_field<C>("apf.zeta", [](auto& c) -> auto& { return c.apf.zeta; }, 0.0, 1e6),
    number_field<C>("apf.epsilon", [](auto& c) -> auto& { return c.apf.epsilon; }, 1e-6, 1e6),
    boolean_field<C>("apf.speed_governor", [](auto& c) -> auto& { return c.apf.speed_governor; }),
    number_field<C>("apf.governor_band", [](auto& c) -> auto& { return c.apf.governor_band; }, 0.0, 1.0, true),
    number_field<C>("apf.wall_range", [](auto& c) -> auto& { return c.apf.wall_range; }, 0.0, 1e6),
    number_field<C>("cost.w_length", [](auto& c) -> auto& { return c.cost.length; }, 0.0, kMaxValue),
    number_field<C>("cost.w_speed", [](auto& c) -> auto& { return c.cost.speed; }, 0.0, kMaxValue),
    number_field<C>("cost.w_proximity", [](auto& c) -> auto& { return c.cost.proximity; }, 0.0, kMaxValue),
    number_field<C>("cost.eps_proximity", [](auto& c) -> auto& { return c.cost.proximity_eps; }, 1e-6, kMaxValue),
    number_field<C>("cost.w_uav_conflict", [](auto& c) -> auto& { return c.cost.uav_conflict; }, 0.0, kMaxValue),
    number_field<C>("cost.w_obstacle_conflict", [](auto& c) -> auto& { return c.cost.obstacle_conflict; }, 0.0, kMaxValue),
  };
  // clang-format on
}

/// The learner's network shape: 1 to 8 layer sizes, each in [1, 4096].
ConfigField<MaqlConfig> hidden_field() {
  return {"hidden", "1 to 8 integers in [1, 4096]",
          [](const MaqlConfig& c) { return Json(c.learner.hidden); },
          [](const Node& h, MaqlConfig& c) {
            h.expect_array();
            if (h.size() < 1 || h.size() > 8) h.fail("must list 1 to 8 layer sizes");
            c.learner.hidden.clear();
            for (std::size_t i = 0; i < h.size(); ++i) {
              const auto v = h.at(i).integer();
              if (v < 1 || v > 4096) h.at(i).fail("must be an integer in [1, 4096]");
              c.learner.hidden.push_back(static_cast<int>(v));
            }
          }};
}

ConfigTable<MaqlConfig> make_maql_table() {
  using C = MaqlConfig;
  const auto decisions_text = [](MaqlDecisions d) { return std::string(to_string(d)); };
  const auto decisions_from = [](const std::string& s) { return decisions_from_string(s); };
  // clang-format off
  ConfigTable<C> t = {
    number_field<C>("decision_interval", [](auto& c) -> auto& { return c.decision_interval; }, 0.0, 1e12),
    number_field<C>("k_min", [](auto& c) -> auto& { return c.k_min; }, 0.0, 0.5, true),
    number_field<C>("k_max", [](auto& c) -> auto& { return c.k_max; }, 0.0, 0.5, true),
    boolean_field<C>("shared_network", [](auto& c) -> auto& { return c.shared_network; }),
    integer_field<C>("networks", [](auto& c) -> auto& { return c.networks; }, 1, 1000),
    integer_field<C>("small_group", [](auto& c) -> auto& { return c.small_group; }, 0, 1000000),
    boolean_field<C>("time_to_go_input", [](auto& c) -> auto& { return c.time_to_go_input; }),
    boolean_field<C>("traffic_input", [](auto& c) -> auto& { return c.traffic_input; }),
    number_field<C>("reward_scale", [](auto& c) -> auto& { return c.reward_scale; }, 0.0, 1e9, true),
    number_field<C>("explore_start", [](auto& c) -> auto& { return c.explore_start; }, 0.0, 1.0, true),
    number_field<C>("explore_end", [](auto& c) -> auto& { return c.explore_end; }, 0.0, 1.0, true),
    number_field<C>("noise_start", [](auto& c) -> auto& { return c.noise_start; }, 0.0, 2.0, true),
    number_field<C>("noise_end", [](auto& c) -> auto& { return c.noise_end; }, 0.0, 2.0, true),
    number_field<C>("position_scale", [](auto& c) -> auto& { return c.position_scale; }, 0.0, 1e9, true),
    boolean_field<C>("distance_shaping", [](auto& c) -> auto& { return c.distance_shaping; }),
    boolean_field<C>("shield", [](auto& c) -> auto& { return c.shield; }),
    number_field<C>("shield_margin", [](auto& c) -> auto& { return c.shield_margin; }, 0.0, 1e6),
    boolean_field<C>("shield_in_training", [](auto& c) -> auto& { return c.shield_in_training; }),
    choice_field<C>("decisions", [](auto& c) -> auto& { return c.decisions; }, decisions_text,
                    decisions_from, "\"one-shot\" or \"event\""),
    number_field<C>("event_check_interval", [](auto& c) -> auto& { return c.events.check_interval; }, 1e-3, 1e6),
    number_field<C>("event_conflict_margin", [](auto& c) -> auto& { return c.events.conflict_margin; }, 0.0, 1e6),
    boolean_field<C>("event_give_way_by_index", [](auto& c) -> auto& { return c.events.give_way_by_index; }),
    number_field<C>("event_quiet_time", [](auto& c) -> auto& { return c.events.quiet_time; }, 0.0, 1e6),
    number_field<C>("event_plan_change", [](auto& c) -> auto& { return c.events.plan_change; }, 0.0, 1e6, true),
    integer_field<C>("event_samples", [](auto& c) -> auto& { return c.events.samples; }, 2, 1000),
    integer_field<C>("wires", [](auto& c) -> auto& { return c.learner.wires; }, 2, 64),
    hidden_field(),
    number_field<C>("smoothing", [](auto& c) -> auto& { return c.learner.fit.smoothing; }, 0.0, 1e6),
    number_field<C>("wire_epsilon", [](auto& c) -> auto& { return c.learner.fit.epsilon; }, 0.0, 1.0, true),
    number_field<C>("wire_step", [](auto& c) -> auto& { return c.learner.wire_update.step; }, 0.0, 1.0, true),
    integer_field<C>("wire_iterations", [](auto& c) -> auto& { return c.learner.wire_update.iterations; }, 1, 100000),
    number_field<C>("wire_tolerance", [](auto& c) -> auto& { return c.learner.wire_update.tolerance; }, 0.0, 1e6),
    number_field<C>("delta0", [](auto& c) -> auto& { return c.learner.wolf.delta0; }, 0.0, 1.0),
    number_field<C>("delta_decay", [](auto& c) -> auto& { return c.learner.wolf.delta_decay; }, 0.0, 1e12, true),
    number_field<C>("lose_ratio", [](auto& c) -> auto& { return c.learner.wolf.lose_ratio; }, 1.0, 1e6),
    number_field<C>("average_cap", [](auto& c) -> auto& { return c.learner.wolf.average_cap; }, 1.0, 1e12),
    number_field<C>("learning_rate", [](auto& c) -> auto& { return c.learner.learning_rate; }, 0.0, 1.0, true),
    number_field<C>("q_rate", [](auto& c) -> auto& { return c.learner.q_rate; }, 0.0, 1.0, true),
    number_field<C>("discount", [](auto& c) -> auto& { return c.learner.discount; }, 0.0, 1.0),
    number_field<C>("pi_min", [](auto& c) -> auto& { return c.learner.pi_min; }, 0.0, 0.5),
    number_field<C>("policy_loss_weight", [](auto& c) -> auto& { return c.learner.policy_loss_weight; }, 0.0, 1e6),
    integer_field<C>("replay_capacity", [](auto& c) -> auto& { return c.learner.replay_capacity; }, 0, 10000000),
    integer_field<C>("replay_batch", [](auto& c) -> auto& { return c.learner.replay_batch; }, 0, 1000),
    boolean_field<C>("greedy_by_value", [](auto& c) -> auto& { return c.learner.greedy_by_value; }),
  };
  // clang-format on
  return t;
}

ConfigTable<DrhoConfig> make_drho_table() {
  using C = DrhoConfig;
  // clang-format off
  return {
    number_field<C>("k_min", [](auto& c) -> auto& { return c.k_min; }, 0.0, 0.5, true),
    number_field<C>("k_max", [](auto& c) -> auto& { return c.k_max; }, 0.0, 0.5, true),
    integer_field<C>("horizon_samples", [](auto& c) -> auto& { return c.horizon_samples; }, 2, 1000),
    number_field<C>("margin", [](auto& c) -> auto& { return c.margin; }, 0.0, 1e6),
    boolean_field<C>("keep_in_space", [](auto& c) -> auto& { return c.keep_in_space; }),
    number_field<C>("space_margin", [](auto& c) -> auto& { return c.space_margin; }, 0.0, 1e6),
    boolean_field<C>("constraints", [](auto& c) -> auto& { return c.constraints; }),
    integer_field<C>("grid_points", [](auto& c) -> auto& { return c.grid_points; }, 0, 20),
    integer_field<C>("max_evaluations", [](auto& c) -> auto& { return c.max_evaluations; }, 1, 100000),
    integer_field<C>("max_sweeps", [](auto& c) -> auto& { return c.max_sweeps; }, 1, 100),
    number_field<C>("sweep_tolerance", [](auto& c) -> auto& { return c.sweep_tolerance; }, 0.0, 1.0),
    boolean_field<C>("event_trigger", [](auto& c) -> auto& { return c.event_trigger; }),
    number_field<C>("event_check_interval", [](auto& c) -> auto& { return c.event_check_interval; }, 1e-3, 1e6),
    integer_field<C>("event_samples", [](auto& c) -> auto& { return c.event_samples; }, 2, 1000),
    integer_field<C>("max_neighbours", [](auto& c) -> auto& { return c.max_neighbours; }, 1, 10000),
  };
  // clang-format on
}

}  // namespace

const ConfigTable<SimulationConfig>& simulation_table() {
  static const ConfigTable<SimulationConfig> table = make_simulation_table();
  return table;
}

const ConfigTable<MaqlConfig>& maql_table() {
  static const ConfigTable<MaqlConfig> table = make_maql_table();
  return table;
}

const ConfigTable<DrhoConfig>& drho_table() {
  static const ConfigTable<DrhoConfig> table = make_drho_table();
  return table;
}

}  // namespace tau4d::io
