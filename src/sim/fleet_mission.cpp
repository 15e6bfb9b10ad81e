#include "tau4d/sim/fleet_mission.hpp"

#include <cmath>

#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

namespace {

/// The recorder's policy: it never decides and its observations go nowhere.
class NoPolicy final : public DecisionPolicy {
 public:
  void decide(const SimulationView& /*view*/, std::span<const std::size_t> /*deciding*/,
              std::span<Decision> /*out*/) override {}
};

/// A mirror's current data as a broadcast (for a UAV never heard from).
Broadcast as_broadcast(const SimulationState& st, std::size_t j, std::uint32_t round) {
  Broadcast b;
  b.uav = static_cast<std::uint32_t>(j);
  b.round = round;
  b.state = st.views[j].state;
  b.k = st.views[j].k;
  b.plan = st.runtime[j].plan_inputs;
  return b;
}

}  // namespace

MirroredMission::MirroredMission(Scenario scenario, const SimulationConfig& config,
                                 std::optional<std::size_t> own)
    : scenario_(std::move(scenario)), config_(config), own_(own) {
  grid_ = make_grid(scenario_, config_);
  state_ = std::make_unique<SimulationState>(scenario_, config_);
  if (own_) state_->fly_only({*own_});
  for (UavResult& u : state_->result.uavs) u.samples.reserve(own_ ? 1 : grid_.size());
  if (own_) state_->result.uavs[*own_].samples.reserve(grid_.size());
}

MirroredMission::~MirroredMission() = default;

std::size_t MirroredMission::rounds() const { return grid_.size(); }

double MirroredMission::time(std::size_t round) const { return grid_[round].time; }

void MirroredMission::mirror(std::span<const std::optional<Broadcast>> newest, bool record) {
  SimulationState& st = *state_;
  const auto round = static_cast<std::uint32_t>(point_);
  const double t = grid_[point_].time;
  if (record) {  // at the decisions' grid point, before the states move on
    for (std::size_t j = 0; j < st.views.size(); ++j) {
      if (j == own_ || !st.views[j].active || !newest[j] || newest[j]->round != round) continue;
      if (!newest[j]->decision) continue;
      freeze_weights(st, j);
      st.result.uavs[j].decisions.push_back(*newest[j]->decision);
    }
  }
  for (std::size_t j = 0; j < st.views.size(); ++j) {
    UavView& u = st.views[j];
    if (j == own_ || !u.active) continue;
    const Broadcast b =
        newest[j] && newest[j]->round == round
            ? *newest[j]
            : predict(scenario_, newest[j] ? *newest[j] : as_broadcast(st, j, round), round, t,
                      config_.guard);
    UavRuntime& rt = st.runtime[j];
    rt.previous = u.state;
    u.state = b.state;
    u.state.time = t;
    u.k = b.k;
    if (!same_plan(b.plan, rt.plan_inputs)) {
      u.plan = ItaugTrajectory(b.plan.start, b.plan.goal, b.plan.k, config_.guard);
      rt.plan_inputs = b.plan;
    }
  }
}

void MirroredMission::run_point(DecisionPolicy& policy, bool fly) {
  SimulationState& st = *state_;
  const double t = grid_[point_].time;
  if (point_ > 0) {
    account(st, t - grid_[point_ - 1].time);
    end_legs(st, policy, t);
  }
  const bool last = point_ + 1 == grid_.size();
  const double t1 = last ? t : grid_[point_ + 1].time;
  st.view.time = t;
  take_off(st, t);
  index_fleet(st, t1 - t);
  if (last) {
    finish(st);
    done_ = true;
    return;
  }
  if (fly) {
    enter_terminal_phases(st);
    decide(st, policy, grid_[point_].decision);
    advance(st, t, t1);
  }
  ++point_;
}

AgentMission::AgentMission(Scenario scenario, const SimulationConfig& config,
                           DecisionPolicy& policy, std::size_t uav)
    : MirroredMission(std::move(scenario), config, uav), policy_(policy) {
  if (!scenario_.uavs.empty()) run_point(policy_, true);
}

Broadcast AgentMission::broadcast() const {
  const SimulationState& st = *state_;
  Broadcast b = as_broadcast(st, *own_, static_cast<std::uint32_t>(point_));
  const std::vector<DecisionRecord>& decisions = st.result.uavs[*own_].decisions;
  if (point_ > 0 && !decisions.empty() &&
      std::abs(decisions.back().time - grid_[point_ - 1].time) <= kInstantTolerance)
    b.decision = decisions.back();
  return b;
}

void AgentMission::next(std::span<const std::optional<Broadcast>> newest) {
  if (done_) return;
  mirror(newest, false);
  run_point(policy_, true);
}

const UavResult& AgentMission::result() const { return state_->result.uavs[*own_]; }

MissionRecorder::MissionRecorder(Scenario scenario, const SimulationConfig& config)
    : MirroredMission(std::move(scenario), config, std::nullopt),
      observer_(std::make_unique<NoPolicy>()) {
  if (!scenario_.uavs.empty()) run_point(*observer_, false);
}

MissionRecorder::~MissionRecorder() = default;

void MissionRecorder::record(std::span<const std::optional<Broadcast>> newest) {
  if (done_) return;
  mirror(newest, true);
  run_point(*observer_, false);
}

const SimulationResult& MissionRecorder::result() const { return state_->result; }

}  // namespace tau4d
