#pragma once
/// The simulation of `simulate`, run one decision at a time by its caller (the Python module's
/// environment): `run_to_decision` runs the stages up to the next instant at which UAVs decide and
/// returns them; `step` lets the policy decide for them and runs on. Driven with the same policy,
/// it gives the plan `simulate` gives (tested against it).
#include <memory>
#include <vector>

#include "tau4d/sim/simulation.hpp"

namespace tau4d {

struct SimulationState;
struct GridPoint;

class SteppedSimulation {
 public:
  /// A mission of `scenario` (copied, must be valid and non-empty) under `config`; `policy`
  /// decides at every step() and observes every cost, and must outlive this object.
  SteppedSimulation(Scenario scenario, const SimulationConfig& config, DecisionPolicy& policy);
  ~SteppedSimulation();
  SteppedSimulation(const SteppedSimulation&) = delete;
  SteppedSimulation& operator=(const SteppedSimulation&) = delete;

  /// The UAVs (ascending indices) that decide at the next decision instant, reached by running
  /// the mission up to it; empty once the mission is over (then result() is final). The
  /// policy's wants_replan is asked once per instant, as in `simulate`.
  std::vector<std::size_t> run_to_decision();
  /// The policy decides for those UAVs; the mission runs on to the next grid point.
  void step();

  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] const SimulationView& view() const;
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const SimulationResult& result() const;

 private:
  void finish_point();

  Scenario scenario_;
  SimulationConfig config_;
  DecisionPolicy& policy_;
  std::vector<GridPoint> grid_;
  std::unique_ptr<SimulationState> state_;
  std::vector<std::size_t> deciding_;  // who decides at grid_[point_], once it is prepared
  std::size_t point_ = 0;
  bool prepared_ = false;  // the stages before the decisions ran at grid_[point_]
  bool done_ = false;
};

}  // namespace tau4d
