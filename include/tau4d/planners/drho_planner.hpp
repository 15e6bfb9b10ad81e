#pragma once
/// I-tau-GDRHO, the paper's baseline (Yang et al. 2016), reconstructed as docs/ALGORITHMS.md §6.2:
/// at every replanning instant each UAV optimises its coupling coefficients over the remaining
/// horizon against its neighbours' latest broadcast plans (within R_c) and the obstacles it senses
/// (within R_avoid); the UAVs solve one after another (Gauss–Seidel sweeps), each broadcasting at
/// once. Replanning is driven by the sampling time (every decision interval) and by events (a
/// predicted conflict, a new neighbour or obstacle). Separation and speed are constraints.
#include <span>
#include <vector>

#include "tau4d/core/status.hpp"
#include "tau4d/planners/box_optimizer.hpp"
#include "tau4d/planners/planner.hpp"
#include "tau4d/planners/planner_names.hpp"

namespace tau4d {

class DrhoPrediction;  // one solve's predicted trajectory of a candidate k (drho_planner.cpp)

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
  [[nodiscard]] std::string_view name() const override { return kDrhoPlanner; }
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
    std::vector<std::size_t> neighbours, obstacles;  // in range at the last decision, ascending
    double extra_margin = 0.0;
  };
  /// The latest broadcast plan of every UAV during one decide(): the deciding UAVs' new plans,
  /// the others' as the view holds them.
  struct PlanBoard {
    const SimulationView* view = nullptr;
    std::vector<ItaugTrajectory> fresh;  // per deciding UAV
    std::vector<int> slot;               // per UAV: its index in `fresh`, or -1
    [[nodiscard]] const ItaugTrajectory& plan(std::size_t j) const {
      return slot[j] >= 0 ? fresh[static_cast<std::size_t>(slot[j])] : view->uavs[j].plan;
    }
  };
  /// The neighbours' broadcast positions at one solve's sample times (independent of its k).
  [[nodiscard]] std::vector<Vec3> neighbour_samples(const SimulationView& view, std::size_t uav,
                                                    const std::vector<std::size_t>& neighbours,
                                                    const PlanBoard& board) const;
  /// The box problem of one UAV's solve on its prediction: the Eq. 13 objective, the constraints,
  /// the action box tightened by the feasibility cap, the warm start and the grid seed.
  [[nodiscard]] BoxProblem problem_for(const SimulationView& view, std::size_t uav,
                                       DrhoPrediction& prediction, bool grid_seed) const;
  /// One UAV's optimisation against its neighbours' plans on the board.
  BoxSolution solve(const SimulationView& view, std::size_t uav,
                    const std::vector<std::size_t>& neighbours, const PlanBoard& board,
                    bool grid_seed) const;
  /// Solves UAV `uav` and broadcasts its plan on the board; returns max |Δk| (1 when first).
  double solve_one(const SimulationView& view, std::size_t uav,
                   const std::vector<std::size_t>& neighbours, bool first_sweep, PlanBoard& board,
                   Decision& out);
  void remember_ranges(const SimulationView& view, std::size_t uav);
  /// The neighbours of one solve: the max_neighbours nearest within R_c, in index order.
  [[nodiscard]] std::vector<std::size_t> nearest_neighbours(const SimulationView& view,
                                                            std::size_t uav) const;
  /// The order of one sweep as waves: a UAV's wave follows every earlier deciding UAV it shares
  /// a neighbour link with, so the UAVs of one wave solve in parallel and the sweep gives what
  /// solving one after another in index order gives.
  static std::vector<std::vector<std::size_t>> waves(
      std::span<const std::size_t> deciding, const std::vector<std::vector<std::size_t>>& links,
      std::size_t fleet);

  DrhoConfig config_;
  std::vector<Memory> memory_;
};

}  // namespace tau4d
