#pragma once
/// The tau-MAQL planner (paper §3): every UAV chooses its coupling coefficients with its own
/// WFNNQ learner (or one shared network) from the 13-input state of docs/ALGORITHMS.md §5.4,
/// through the shield (MaqlShield). A greedy planner only decides (and times each decision
/// alone); a training planner explores (MaqlExploration) and learns from the per-step reward
/// −(Eq. 13 increment)/κ (MaqlTrainer).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tau4d/core/random.hpp"
#include "tau4d/learning/maql_model.hpp"
#include "tau4d/learning/wfnnq_agent.hpp"
#include "tau4d/planners/candidate_plans.hpp"
#include "tau4d/planners/event_trigger.hpp"
#include "tau4d/planners/maql_shield.hpp"
#include "tau4d/planners/maql_trainer.hpp"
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
  /// The network UAV i decides with now: i mod networks, in the second set when its group is
  /// larger than small_group.
  [[nodiscard]] std::size_t network_of(const SimulationView& view, std::size_t i) const;
  /// The normalised action UAV i flies: the policy's test wire through the shield, or in
  /// training the exploration's draw (through the shield where it is on in training).
  Vec3 action(const SimulationView& view, std::size_t uav, const WfnnqAgent& agent);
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
  MaqlDecisions mode_ = MaqlDecisions::kOneShot;
  MaqlShield shield_{model_.config};
  EventTrigger trigger_;
  NeighbourForecast forecast_;              ///< forecast_of's
  bool forecast_made_ = false;              ///< forecast_ is the deciding UAV's
  std::vector<Mlp::Workspace> workspaces_;  ///< one per network, made with the planner
  void make_workspaces();
  std::optional<MaqlTrainer> trainer_;       ///< training planner only
  std::optional<MaqlExploration> explorer_;  ///< training planner only
  WireSet wires_;
  void note_range(const Eigen::VectorXd& state);
  int decisions_ = 0, decisions_outside_ = 0;
  Eigen::VectorXd outside_by_;  ///< per input, the largest excess in range widths
};

}  // namespace tau4d
