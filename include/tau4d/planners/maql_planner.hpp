#pragma once
/// The tau-MAQL planner (paper §3): every UAV chooses its coupling coefficients with its own
/// WFNNQ learner (or one shared network) from the 13-input state of docs/ALGORITHMS.md §5.4. In
/// training mode it explores and learns from the per-step reward −(Eq. 13 increment)/κ; in greedy
/// mode it only decides (and times each decision alone).
#include <memory>
#include <string>
#include <vector>

#include "tau4d/core/random.hpp"
#include "tau4d/learning/wfnnq_agent.hpp"
#include "tau4d/planners/planner.hpp"

namespace tau4d {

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
  bool shared_network = false;   ///< one network for all UAVs instead of one per UAV
  int networks = 5;              ///< networks when not shared (UAV i uses network i mod networks)
  bool time_to_go_input = true;  ///< the 13th input T_go/T_leg (false: the paper's 12 inputs)
  double reward_scale = 1.0;     ///< κ: reward = −(step cost)/κ
  double explore_start = 0.2;    ///< ε-uniform over wires, decays geometrically to explore_end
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
};

/// The box of state vectors a policy met in training, per input (empty for models that predate it).
struct InputRange {
  Eigen::VectorXd lo, hi;
  [[nodiscard]] bool empty() const { return lo.size() == 0; }
  void widen(const Eigen::VectorXd& state);
};

/// The names of the state inputs (docs/ALGORITHMS.md §5.4), in order: chi_x … tgo.
std::string_view maql_input_name(int input);

/// The trained (or training) policy: configuration, seed, networks and the inputs it met.
struct MaqlModel {
  MaqlConfig config;
  std::uint64_t seed = 1;
  std::vector<WfnnqAgent> agents;
  InputRange trained_inputs;  ///< widened by every state a training planner decides on
  /// Fresh networks for `config`, initialised from `seed`.
  static MaqlModel create(const MaqlConfig& config, std::uint64_t seed);
  [[nodiscard]] int state_dim() const { return config.time_to_go_input ? 13 : 12; }
};

/// The simulation configuration the maql planner runs with: `base` with its decision interval.
SimulationConfig maql_simulation_config(const SimulationConfig& base, const MaqlConfig& config);

/// The state of docs/ALGORITHMS.md §5.4 for UAV i: χ/L, Δv/v_max, v_T/v_max, sign·log1p|F_rep|,
/// T_go/T.
Eigen::VectorXd maql_state(const SimulationView& view, std::size_t uav, const MaqlConfig& config);

class MaqlPlanner final : public Planner {
 public:
  /// Greedy (test-time) planner on a trained model, which it only reads: planners on many
  /// threads may share one model (each keeps its own network workspaces).
  explicit MaqlPlanner(const MaqlModel& model);
  /// Training planner: explores with `rng` and trains `model`; `progress` ∈ [0, 1] sets the
  /// exploration decay.
  MaqlPlanner(MaqlModel& model, Rng& rng, double progress);

  [[nodiscard]] std::string_view name() const override { return "maql"; }
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override;
  void observe(std::size_t uav, double step_cost, bool leg_done) override;
  /// When states fell outside the model's trained input range (widened by half its width on each
  /// side): how many decisions, and which inputs by how much (in widths of their trained range).
  [[nodiscard]] std::vector<std::string> warnings() const override;

 private:
  struct Pending {
    bool open = false;
    bool rewarded = false;
    Eigen::VectorXd state;
    Vec3 action = Vec3::Zero();  // executed, normalised
    double reward = 0.0;
    double potential = 0.0;  // Φ(s) of the shaping
  };
  [[nodiscard]] const WfnnqAgent& agent_for(std::size_t uav) const;
  [[nodiscard]] std::size_t network_of(std::size_t uav) const;
  [[nodiscard]] double to_k(double u) const;
  [[nodiscard]] double to_u(double k) const;
  [[nodiscard]] double potential(const SimulationView& view, std::size_t uav) const;
  [[nodiscard]] bool plan_is_safe(const SimulationView& view, std::size_t uav, const Vec3& u) const;
  [[nodiscard]] std::size_t shielded_wire(const SimulationView& view, std::size_t uav,
                                          std::size_t first);

  const MaqlModel& model_;
  MaqlModel* learner_ = nullptr;  ///< the model being trained (training planner only)
  Rng* rng_ = nullptr;
  std::vector<Mlp::Workspace> workspaces_;  ///< one per network, made on first use
  double explore_ = 0.0, noise_ = 0.0;
  std::vector<Pending> pending_;
  WireSet wires_;
  void note_range(const Eigen::VectorXd& state);
  int decisions_ = 0, decisions_outside_ = 0;
  Eigen::VectorXd outside_by_;  ///< per input, the largest excess in range widths
};

}  // namespace tau4d
