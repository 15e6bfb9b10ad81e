#pragma once
/// The tau-MAQL model: the learner's configuration, the per-UAV (or shared) WFNNQ networks and the
/// inputs they met in training. What a model file holds; the planner that runs it is
/// planners/maql_planner.hpp.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "tau4d/learning/wfnnq_agent.hpp"

namespace tau4d {

/// When the learned policy decides (docs/ALGORITHMS.md §5.10).
enum class MaqlDecisions {
  kOneShot,  ///< at the leg's start (and every decision_interval when one is set)
  kEvent,    ///< also on events: a predicted conflict, the repulsion setting in, a neighbour's plan
};
std::string_view to_string(MaqlDecisions decisions);
/// The mode named "one-shot" or "event"; none for any other text.
std::optional<MaqlDecisions> decisions_from_string(std::string_view text);

/// The settings of the event trigger (planners/event_trigger.hpp).
struct EventTriggerConfig {
  double check_interval = 0.5;   ///< s between two checks of one UAV
  double conflict_margin = 0.5;  ///< m above R_safe: a predicted approach this close is an event
  /// Conflicts count only with neighbours of a lower index, which give way to none of theirs
  /// with a higher one (prioritised give-way); false: with every neighbour.
  bool give_way_by_index = true;
  double quiet_time = 2.0;   ///< s before the waypoint time without events
  double plan_change = 1.0;  ///< m: a neighbour's plan moved this far at some sample
  int samples = 20;          ///< samples of the remaining leg in a prediction
};

/// The most weights and biases a model may have over all its networks: model files and run
/// configurations asking for more are refused before anything is allocated.
inline constexpr double kMaxModelParameters = 4e6;

struct MaqlConfig {
  MaqlConfig() {
    learner.hidden = {16, 16};
    learner.replay_capacity = 5000;
    learner.replay_batch = 4;
  }
  WfnnqConfig learner;  ///< defaults here: 16×16 hidden, replay 5000 × 4 (see DESIGN.md)
  /// s between decisions; 0 (default) decides once per leg, so that each episode is a contextual
  /// bandit (docs/ALGORITHMS.md §5.2's one-shot reading). The simulation's own decision_interval is
  /// replaced by this one whenever the maql planner runs.
  double decision_interval = 0.0;
  double k_min = 0.05;  ///< action box [k_min, k_max]³ (ũ = −1 … 1)
  double k_max = 0.45;
  bool shared_network = false;  ///< one network for all UAVs instead of one per UAV
  int networks = 5;             ///< networks when not shared (UAV i uses network i mod networks)
  /// When above 0, a UAV whose group (1 + the UAVs within R_c, at its decision) has more than this
  /// many UAVs decides with a second set of networks, and one in a smaller group with the first:
  /// sparse traffic and swarms then do not share one network's k (docs/ALGORITHMS.md §5.10).
  int small_group = 0;
  bool time_to_go_input = true;  ///< the 13th input T_go/T_leg (false: the paper's 12 inputs)
  /// The last input, the traffic on the UAV's way: the closest approach of its current plan to the
  /// broadcast plans of the neighbours it gives way to, over R_c (1 when none comes within R_c).
  /// The paper's inputs see a neighbour only once the repulsion acts, so at a leg's start a paper
  /// case and a crossing look alike to the network (docs/ALGORITHMS.md §5.4).
  bool traffic_input = false;
  double reward_scale = 1.0;   ///< κ: reward = −(step cost)/κ
  double explore_start = 0.2;  ///< ε-uniform over wires, decays geometrically to explore_end
  double explore_end = 0.02;
  double noise_start = 0.1;  ///< Gaussian noise on ũ, decays geometrically to noise_end
  double noise_end = 0.02;
  double position_scale = 25.0;  ///< m, χ is divided by this
  /// Potential-based reward shaping (Ng, Harada & Russell 1999) with Φ(s) = ω_l·‖χ‖/κ, the
  /// straight-line length still to fly: r' = r + γΦ(s') − Φ(s) (Φ = 0 at the leg's end). It leaves
  /// the optimal policy unchanged and removes the large state-dependent part of Q, so the network
  /// learns the effect of the action rather than how far the UAV still has to go.
  bool distance_shaping = true;
  /// Test-time safety shield: when the chosen wire's open-loop plan breaks v_max (or a_max, v_min)
  /// or comes within R_safe + shield_margin of a sensed obstacle (within R_avoid), the next wire by
  /// π is tried, then a 3×3×3 grid of the action box, nearest first.
  bool shield = true;
  double shield_margin = 0.5;  ///< m
  /// The shield also in training (Alshiekh et al. 2018's post-posed shield): the explored action
  /// is replaced as at test time and the learner learns from the action flown, so that it learns
  /// the value of what the shield lets through instead of conflicts the shield would prevent.
  bool shield_in_training = false;
  MaqlDecisions decisions = MaqlDecisions::kOneShot;
  /// The trigger of event decisions; in event mode the shield also keeps the plan R_safe +
  /// conflict_margin from the neighbours' broadcast plans where some wire can.
  EventTriggerConfig events;
  /// Networks in the model: one set (or one shared network), twice that with small_group.
  [[nodiscard]] int network_count() const {
    return (shared_network ? 1 : networks) * (small_group > 0 ? 2 : 1);
  }
  /// Weights and biases over all the model's networks.
  [[nodiscard]] double parameter_count() const;
  /// The state's inputs: the paper's 12, then T_go/T_leg and the traffic where chosen.
  [[nodiscard]] int state_dim() const {
    return 12 + (time_to_go_input ? 1 : 0) + (traffic_input ? 1 : 0);
  }
  /// The k of a normalised action ũ ∈ [−1, 1] in the action box [k_min, k_max] (clamped).
  [[nodiscard]] double k_of(double u) const {
    return k_min + 0.5 * (std::clamp(u, -1.0, 1.0) + 1.0) * (k_max - k_min);
  }
  /// The normalised action of k (clamped to [−1, 1]).
  [[nodiscard]] double u_of(double k) const {
    return std::clamp(2.0 * (k - k_min) / (k_max - k_min) - 1.0, -1.0, 1.0);
  }
};

/// The box of state vectors a policy met in training, per input (empty for models that predate it).
struct InputRange {
  Eigen::VectorXd lo, hi;
  [[nodiscard]] bool empty() const { return lo.size() == 0; }
  void widen(const Eigen::VectorXd& state);
};

/// The names of the state inputs of `config` (docs/ALGORITHMS.md §5.4), in order: chi_x … tgo,
/// traffic.
std::string_view maql_input_name(const MaqlConfig& config, int input);

/// The trained (or training) policy: configuration, seed, networks and the inputs it met.
struct MaqlModel {
  MaqlConfig config;
  std::uint64_t seed = 1;
  std::vector<WfnnqAgent> agents;
  InputRange trained_inputs;  ///< widened by every state a training planner decides on
  /// Fresh networks for `config`, initialised from `seed`.
  static MaqlModel create(const MaqlConfig& config, std::uint64_t seed);
  [[nodiscard]] int state_dim() const { return config.state_dim(); }
};

}  // namespace tau4d
