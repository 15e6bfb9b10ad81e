#pragma once
/// The tau-MAQL planner (paper §3): every UAV chooses its coupling coefficients with its own
/// WFNNQ learner (or one shared network) from the 13-input state of docs/ALGORITHMS.md §5.4. In
/// training mode it explores and learns from the per-step reward −(Eq. 13 increment)/κ; in greedy
/// mode it only decides (and times each decision alone).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tau4d/core/random.hpp"
#include "tau4d/learning/maql_model.hpp"
#include "tau4d/learning/wfnnq_agent.hpp"
#include "tau4d/planners/candidate_plans.hpp"
#include "tau4d/planners/event_trigger.hpp"
#include "tau4d/planners/maql_shield.hpp"
#include "tau4d/planners/planner.hpp"
#include "tau4d/planners/planner_names.hpp"

namespace tau4d {

/// The simulation configuration the maql planner runs with: `base` with its decision interval.
SimulationConfig maql_simulation_config(const SimulationConfig& base, const MaqlConfig& config);

/// The state of docs/ALGORITHMS.md §5.4 for UAV i: χ/L, Δv/v_max, v_T/v_max, sign·log1p|F_rep|,
/// T_go/T and, with `config.traffic_input`, `traffic` (the closest predicted approach over R_c).
Eigen::VectorXd maql_state(const SimulationView& view, std::size_t uav, const MaqlConfig& config,
                           double traffic = 1.0);

class MaqlPlanner final : public Planner {
 public:
  /// Greedy (test-time) planner on a trained model, which it only reads: planners on many
  /// threads may share one model (each keeps its own network workspaces).
  explicit MaqlPlanner(const MaqlModel& model);
  /// The same with the decision mode chosen here instead of the model's.
  MaqlPlanner(const MaqlModel& model, MaqlDecisions decisions);
  /// Training planner: explores with `rng` and trains `model`; `progress` ∈ [0, 1] sets the
  /// exploration decay.
  MaqlPlanner(MaqlModel& model, Rng& rng, double progress);

  [[nodiscard]] std::string_view name() const override { return kMaqlPlanner; }
  [[nodiscard]] std::string_view mode() const override { return to_string(mode_); }
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override;
  void observe(std::size_t uav, double step_cost, bool leg_done) override;
  /// Event mode: the trigger of docs/ALGORITHMS.md §5.10.
  bool wants_replan(const SimulationView& view, std::size_t uav) override;
  [[nodiscard]] MaqlDecisions decisions() const { return mode_; }
  /// Decisions asked for by events so far.
  [[nodiscard]] int event_decisions() const { return trigger_.events(); }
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
    double potential = 0.0;   // Φ(s) of the shaping
    std::size_t network = 0;  // the network that decided
  };
  /// The network UAV i decides with now: i mod networks, in the second set when its group is
  /// larger than small_group.
  [[nodiscard]] std::size_t network_of(const SimulationView& view, std::size_t i) const;
  [[nodiscard]] double potential(const SimulationView& view, std::size_t uav) const;
  /// The shield's wire for UAV i where the policy chose `first` (MaqlShield).
  std::size_t shielded_wire(const SimulationView& view, std::size_t uav, std::size_t first);
  /// UAV i's forecast of its neighbours now: the event check's when it made one, else made here
  /// once per decision.
  const NeighbourForecast& forecast_of(const SimulationView& view, std::size_t uav);
  /// The forecast of this decision when one is made already (by the event check or forecast_of).
  [[nodiscard]] const NeighbourForecast* made_forecast(const SimulationView& view,
                                                       std::size_t uav) const;
  /// The traffic input of docs/ALGORITHMS.md §5.4 (1 when the model has none).
  double traffic(const SimulationView& view, std::size_t uav);

  const MaqlModel& model_;
  MaqlModel* learner_ = nullptr;  ///< the model being trained (training planner only)
  Rng* rng_ = nullptr;
  MaqlDecisions mode_ = MaqlDecisions::kOneShot;
  MaqlShield shield_{model_.config};
  EventTrigger trigger_;
  NeighbourForecast forecast_;              ///< forecast_of's
  bool forecast_made_ = false;              ///< forecast_ is the deciding UAV's
  std::vector<Mlp::Workspace> workspaces_;  ///< one per network, made with the planner
  void make_workspaces();
  double explore_ = 0.0, noise_ = 0.0;
  std::vector<Pending> pending_;
  WireSet wires_;
  void note_range(const Eigen::VectorXd& state);
  int decisions_ = 0, decisions_outside_ = 0;
  Eigen::VectorXd outside_by_;  ///< per input, the largest excess in range widths
};

}  // namespace tau4d
