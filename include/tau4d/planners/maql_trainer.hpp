#pragma once
/// Training tau-MAQL (paper §3.3, docs/ALGORITHMS.md §5): the exploration that wraps the learned
/// policy, and the trainer that turns decisions and per-step costs into WFNNQ transitions. The
/// greedy policy (MaqlPlanner) knows neither; a training planner holds one of each.
#include <cstddef>
#include <utility>
#include <vector>

#include "tau4d/core/random.hpp"
#include "tau4d/learning/maql_model.hpp"
#include "tau4d/learning/wfnnq_agent.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

/// The exploration over the policy π of the wires: a wire drawn from (1 − ε)·π + ε/n, then
/// Gaussian noise of σ on its normalised action, clamped to the box. ε and σ decay geometrically
/// from their start to their end values as training `progress` goes from 0 to 1.
class MaqlExploration {
 public:
  MaqlExploration(const MaqlConfig& config, Rng& rng, double progress);
  /// The wire drawn and its perturbed action.
  std::pair<std::size_t, Vec3> choose(const WireSet& wires);

 private:
  Rng& rng_;
  double explore_ = 0.0, noise_ = 0.0;
};

/// The transitions of a training episode, one open per UAV: opened at a decision (the state, the
/// executed action, the shaping potential Φ = −w_L·distance-to-go/κ), rewarded by the step costs
/// −cost/κ, and learnt at the UAV's next decision (with r + γΦ(s') − Φ(s)) or at its leg's end.
class MaqlTrainer {
 public:
  /// `model` must outlive the trainer; it is the one trained.
  explicit MaqlTrainer(MaqlModel& model) : model_(model) {}

  /// At UAV i's decision in state s: its open transition, if rewarded, ends in s and is learnt.
  void close(const SimulationView& view, std::size_t uav, const Eigen::VectorXd& state);
  /// After it: the decision's transition opens with the action executed (k after each axis's
  /// feasibility cap, normalised) and the network that decided.
  void open(const SimulationView& view, std::size_t uav, Eigen::VectorXd state, const Vec3& k,
            std::size_t network);
  /// A step's cost of UAV `uav`; at its leg's end the transition is learnt (Φ(end) = 0).
  void observe(std::size_t uav, double step_cost, bool leg_done);
  /// The trained input range grows to hold every state met.
  void widen(const Eigen::VectorXd& state) { model_.trained_inputs.widen(state); }

 private:
  struct Pending {
    bool open = false;
    bool rewarded = false;
    Eigen::VectorXd state;
    Vec3 action = Vec3::Zero();  // executed, normalised
    double reward = 0.0;
    double potential = 0.0;   // Φ(s) of the shaping
    std::size_t network = 0;  // the network that decided
  };
  [[nodiscard]] double potential(const SimulationView& view, std::size_t uav) const;

  MaqlModel& model_;
  std::vector<Pending> pending_;
};

}  // namespace tau4d
