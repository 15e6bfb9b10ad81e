#include "tau4d/sim/stepped_simulation.hpp"

#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

SteppedSimulation::SteppedSimulation(Scenario scenario, const SimulationConfig& config,
                                     DecisionPolicy& policy)
    : scenario_(std::move(scenario)), config_(config), policy_(policy) {
  grid_ = make_grid(scenario_, config_);
  state_ = std::make_unique<SimulationState>(scenario_, config_);
  for (UavResult& u : state_->result.uavs) u.samples.reserve(grid_.size());
}

SteppedSimulation::~SteppedSimulation() = default;

const SimulationView& SteppedSimulation::view() const { return state_->view; }

const SimulationResult& SteppedSimulation::result() const { return state_->result; }

std::vector<std::size_t> SteppedSimulation::run_to_decision() {
  deciding_.clear();
  while (!done_) {
    SimulationState& st = *state_;
    const double t = grid_[point_].time;
    if (!prepared_) {
      const bool last = point_ + 1 == grid_.size();
      st.view.time = t;
      take_off(st, t);
      index_fleet(st, last ? 0.0 : grid_[point_ + 1].time - t);
      if (last) {
        finish(st);
        done_ = true;
        break;
      }
      enter_terminal_phases(st);
      prepared_ = true;
    }
    deciding_ = deciding_uavs(st, policy_, grid_[point_].decision);
    if (!deciding_.empty()) break;
    finish_point();
  }
  return deciding_;
}

void SteppedSimulation::step() {
  if (done_) return;
  if (!prepared_) run_to_decision();
  if (done_) return;
  decide_for(*state_, policy_, deciding_);
  finish_point();
}

void SteppedSimulation::finish_point() {
  SimulationState& st = *state_;
  const double t = grid_[point_].time, t1 = grid_[point_ + 1].time;
  advance(st, t, t1);
  account(st, t1 - t);
  end_legs(st, policy_, t1);
  ++point_;
  prepared_ = false;
}

}  // namespace tau4d
