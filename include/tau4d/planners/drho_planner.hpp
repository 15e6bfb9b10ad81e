#pragma once
/// I-tau-GDRHO, the paper's baseline (Yang et al. 2016), reconstructed as docs/ALGORITHMS.md §6.2:
/// at every replanning instant each UAV optimises its coupling coefficients over the remaining
/// horizon against its neighbours' latest broadcast plans (within R_c) and the obstacles it senses
/// (within R_avoid); the UAVs solve one after another (Gauss–Seidel sweeps), each broadcasting at
/// once. Replanning is driven by the sampling time (every decision interval) and by events (a
/// predicted conflict, a new neighbour or obstacle). Separation and speed are constraints.
#include <vector>

#include "tau4d/core/status.hpp"
#include "tau4d/planners/box_optimizer.hpp"
#include "tau4d/planners/planner.hpp"

namespace tau4d {

struct DrhoConfig {
  double k_min = 0.05;  ///< bounds of every axis's k (tightened by the feasibility cap)
  double k_max = 0.45;
  int horizon_samples = 30;       ///< samples of the predicted trajectory per evaluation
  double margin = 0.3;            ///< m, constraints ask for R_safe + margin
  bool keep_in_space = true;      ///< the predicted trajectory stays inside the space box
  double space_margin = 0.3;      ///< m, kept from the box's faces
  bool constraints = true;        ///< variant (ii); false: penalty-only variant (i) with ω_u, ω_o
  int grid_points = 5;            ///< grid seed per axis on the first sweep
  int max_evaluations = 150;      ///< COBYLA evaluations per solve
  int max_sweeps = 2;             ///< Gauss–Seidel sweeps per replanning instant
  double sweep_tolerance = 1e-3;  ///< stop sweeping when max ‖Δk‖∞ is below this
  bool event_trigger = true;      ///< replan on predicted conflicts and new neighbours/obstacles
  double event_check_interval = 0.25;  ///< s between event checks of one UAV
  int event_samples = 20;              ///< samples of the conflict check
  /// At most this many neighbours (the nearest within R_c, ties by index) enter one UAV's
  /// solve, so a decision costs the same in a fleet of 1,000 as in the paper's five.
  int max_neighbours = 8;
};

class DrhoPlanner final : public Planner {
 public:
  explicit DrhoPlanner(const DrhoConfig& config = {}) : config_(config) {}
  [[nodiscard]] std::string_view name() const override { return "drho"; }
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override;
  bool wants_replan(const SimulationView& view, std::size_t uav) override;
  /// Starts UAV `uav`'s next solve from `k` (the repair layer passes the k its planner chose).
  void warm_start(std::size_t uav, const CouplingCoefficients& k);
  /// Extra margin (m) on UAV `uav`'s separation and clearance constraints.
  void set_extra_margin(std::size_t uav, double margin);

 private:
  struct Memory {
    bool known = false;
    CouplingCoefficients k = CouplingCoefficients::Constant(0.3);
    double last_decision = -kInfinity, last_check = -kInfinity;
    std::vector<char> neighbours, obstacles;  // what was in range at the last decision
    double extra_margin = 0.0;
  };
  /// One UAV's optimisation against `plans` (the latest broadcast plan of every UAV).
  BoxSolution solve(const SimulationView& view, std::size_t uav,
                    const std::vector<ItaugTrajectory>& plans, bool grid_seed) const;
  void remember_ranges(const SimulationView& view, std::size_t uav);
  /// The neighbours of one solve: the max_neighbours nearest within R_c, in index order.
  [[nodiscard]] std::vector<std::size_t> nearest_neighbours(const SimulationView& view,
                                                            std::size_t uav) const;

  DrhoConfig config_;
  std::vector<Memory> memory_;
};

}  // namespace tau4d
