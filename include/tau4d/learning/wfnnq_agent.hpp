#pragma once
/// The wire-fitting neural-network Q-learner (WFNNQ, paper §3.1, Fig. 3) with WoLF-PHC over its
/// wires (paper §3.2, docs/ALGORITHMS.md §4.3). A network maps a state to n wires, each an action
/// u_m ∈ [−1, 1]³, a value f_m and the policy heads π_m, π̄_m. One learning step (Eq. 10) moves the
/// wires toward the Q-learning target (Eq. 12), updates π̄ and π (Eqs. 14–16), then trains the
/// network toward the moved wires.
#include <Eigen/Core>
#include <vector>

#include "tau4d/core/random.hpp"
#include "tau4d/core/types.hpp"
#include "tau4d/learning/mlp.hpp"
#include "tau4d/learning/wire_fitting.hpp"
#include "tau4d/learning/wolf_phc.hpp"

namespace tau4d {

struct WfnnqConfig {
  int state_dim = 13;                  ///< network inputs
  int wires = 9;                       ///< n, 2..64
  std::vector<int> hidden = {64, 64};  ///< tanh hidden layers
  WireFitParams fit;                   ///< c, ε of Eq. 9
  WireUpdateParams wire_update;        ///< Eq. 12 iteration
  WolfPhcParams wolf;                  ///< Eqs. 14–16
  double learning_rate = 1e-3;         ///< Adam step
  double q_rate = 0.5;                 ///< α of Eq. 10, (0, 1]
  double discount = 0.95;              ///< γ of Eq. 10, [0, 1]
  double pi_min = 1e-3;                ///< policy heads are clipped to [π_min, 1], then normalised
  double policy_loss_weight = 1.0;     ///< weight of the π, π̄ targets in the network loss
  int replay_capacity = 0;             ///< transitions kept for replay (0: no replay buffer)
  int replay_batch = 0;                ///< replayed transitions per new one (targets recomputed)
  bool greedy_by_value = false;        ///< test-time wire: highest f instead of highest π
};

/// The layer sizes of one network of `config`: config.state_dim inputs, the hidden layers, the
/// wires' outputs.
[[nodiscard]] std::vector<int> wfnnq_layer_sizes(const WfnnqConfig& config);
/// Weights and biases of one network of `config`.
[[nodiscard]] double wfnnq_parameters(const WfnnqConfig& config);

/// The wires of one state, decoded from the network output.
struct WireSet {
  std::vector<Vec3> u;
  std::vector<double> f, pi, pi_average;
};

class WfnnqAgent {
 public:
  WfnnqAgent() = default;
  /// A fresh network: wire actions spread over the action box, values 0, uniform policies.
  WfnnqAgent(const WfnnqConfig& config, Rng& init_rng);
  /// Rebuilds an agent around trained parameters (model loading).
  WfnnqAgent(const WfnnqConfig& config, Mlp network, long updates);

  /// Decodes the wires of state s (the learner's own workspace).
  void evaluate(const Eigen::VectorXd& s, WireSet& out);
  /// The same as a const policy: the activations go to the caller's workspace
  /// (network().make_workspace()), so one trained agent serves many planners and threads.
  void evaluate(const Eigen::VectorXd& s, Mlp::Workspace& workspace, WireSet& out) const;
  /// Test-time choice: the wire with the highest π, ties broken by f.
  [[nodiscard]] static std::size_t greedy_wire(const WireSet& wires);
  /// One learning step on (s, u, r, s'); `next` is null at the terminal step (no bootstrap).
  void learn(const Eigen::VectorXd& s, const Vec3& action, double reward,
             const Eigen::VectorXd* next);
  /// The test-time wire of `wires` under this agent's configuration.
  [[nodiscard]] std::size_t test_wire(const WireSet& wires) const;

  [[nodiscard]] const Mlp& network() const { return network_; }
  [[nodiscard]] const WfnnqConfig& config() const { return config_; }
  [[nodiscard]] long updates() const { return updates_; }

 private:
  void decode(const Eigen::VectorXd& out, WireSet& wires) const;
  void learn_one(const Eigen::VectorXd& s, const Vec3& action, double reward,
                 const Eigen::VectorXd* next, bool policy_step);

  struct Transition {
    Eigen::VectorXd state, next;
    Vec3 action;
    double reward;
    bool terminal;
  };
  std::vector<Transition> replay_;
  std::size_t replay_next_ = 0;

  WfnnqConfig config_;
  Mlp network_;
  Adam optimiser_;
  Mlp::Workspace workspace_;
  Mlp::Gradient gradient_;
  WireSet wires_, next_wires_;
  Eigen::VectorXd d_output_;
  long updates_ = 0;
  Rng replay_rng_{0};
};

}  // namespace tau4d
