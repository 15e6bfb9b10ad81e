#include "tau4d/planners/maql_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "tau4d/guidance/itaug_axis.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/sim/conflicts.hpp"

namespace tau4d {

SimulationConfig maql_simulation_config(const SimulationConfig& base, const MaqlConfig& config) {
  SimulationConfig out = base;
  out.decision_interval = config.decision_interval > 0.0 ? config.decision_interval : 1e12;
  return out;
}

Eigen::VectorXd maql_state(const SimulationView& view, std::size_t i, const MaqlConfig& config,
                           double traffic) {
  const UavView& u = view.uavs[i];
  const double v_max = view.scenario->v_max;
  const double t_go = u.goal.time - view.time;
  const double leg = u.goal.time - u.leg_start_time;
  Eigen::VectorXd s(config.state_dim());
  for (int a = 0; a < 3; ++a) {
    s(a) = (u.goal.position[a] - u.state.position[a]) / config.position_scale;  // χ
    s(3 + a) = (u.goal.velocity[a] - u.state.velocity[a]) / v_max;              // Δẋ
    s(6 + a) = u.goal.velocity[a] / v_max;                                      // ẋ_T
    const double f = u.repulsion[a];
    s(9 + a) = std::copysign(std::log1p(std::abs(f)), f);  // F_rep
  }
  if (config.time_to_go_input) s(12) = leg > 0.0 ? t_go / leg : 0.0;
  if (config.traffic_input) s(s.size() - 1) = std::clamp(traffic, 0.0, 1.0);
  return s;
}

MaqlPlanner::MaqlPlanner(const MaqlModel& model) : MaqlPlanner(model, model.config.decisions) {}

MaqlPlanner::MaqlPlanner(const MaqlModel& model, MaqlDecisions decisions)
    : model_(model), mode_(decisions), trigger_(model.config.events) {
  make_workspaces();
}

void MaqlPlanner::make_workspaces() {
  for (const WfnnqAgent& a : model_.agents) workspaces_.push_back(a.network().make_workspace());
}

namespace {
/// An input counts as outside its trained range beyond this many widths of it on either side:
/// five training cases span a narrow box, and a test case a little beyond it is no news.
constexpr double kRangeSlack = 0.5;
/// The narrowest width a trained range counts with (the inputs are scaled to order 1): an input
/// trained at one value (T_go/T is 1 at every one-shot decision) is not "10⁶ widths beyond".
constexpr double kNarrowestRange = 0.1;
}  // namespace

void MaqlPlanner::note_range(const Eigen::VectorXd& s) {
  if (trainer_) {
    trainer_->widen(s);
    return;
  }
  const InputRange& range = model_.trained_inputs;
  if (range.empty() || range.lo.size() != s.size()) return;
  ++decisions_;
  if (outside_by_.size() != s.size()) outside_by_ = Eigen::VectorXd::Zero(s.size());
  bool outside = false;
  for (Eigen::Index a = 0; a < s.size(); ++a) {
    const double width = std::max(range.hi[a] - range.lo[a], kNarrowestRange);
    const double excess = std::max(range.lo[a] - s[a], s[a] - range.hi[a]) / width;
    if (excess > kRangeSlack) {
      outside = true;
      outside_by_[a] = std::max(outside_by_[a], excess);
    }
  }
  decisions_outside_ += outside ? 1 : 0;
}

std::vector<std::string> MaqlPlanner::warnings() const {
  if (decisions_outside_ == 0) return {};
  std::string text = "maql: " + std::to_string(decisions_outside_) + " of " +
                     std::to_string(decisions_) +
                     " decisions saw states outside the model's training range widened by half "
                     "its width (";
  bool first = true;
  for (Eigen::Index a = 0; a < outside_by_.size(); ++a) {
    if (outside_by_[a] <= 0.0) continue;
    char part[64];
    std::snprintf(part, sizeof part, "%s%s up to %.2g range widths beyond", first ? "" : ", ",
                  std::string(maql_input_name(model_.config, static_cast<int>(a))).c_str(),
                  outside_by_[a]);
    text += part;
    first = false;
  }
  return {text + "); its decisions there are extrapolations"};
}

MaqlPlanner::MaqlPlanner(MaqlModel& model, Rng& rng, double progress)
    : model_(model),
      mode_(model.config.decisions),
      trigger_(model.config.events),
      trainer_(std::in_place, model),
      explorer_(std::in_place, model.config, rng, progress) {
  make_workspaces();
}

std::size_t MaqlPlanner::network_of(const SimulationView& view, std::size_t i) const {
  const int small_group = model_.config.small_group;
  if (small_group <= 0) return i % model_.agents.size();
  const std::size_t per_set = model_.agents.size() / 2;
  // The decision's forecast, when it has one, has found the group already.
  const NeighbourForecast* forecast = made_forecast(view, i);
  const int group = forecast != nullptr ? forecast->group_size() : view.group_size(i);
  return i % per_set + (group > small_group ? per_set : 0);
}

std::size_t MaqlPlanner::shielded_wire(const SimulationView& view, std::size_t i,
                                       std::size_t first) {
  const bool event = mode_ == MaqlDecisions::kEvent;
  const UavView& uav = view.uavs[i];
  const MaqlConfig& c = model_.config;
  const Vec3 current(c.u_of(uav.k[0]), c.u_of(uav.k[1]), c.u_of(uav.k[2]));  // the action flown
  const bool redeciding = event && view.time > uav.leg_start_time;
  std::function<const NeighbourForecast*()> forecast;
  if (event) forecast = [&] { return &forecast_of(view, i); };
  return shield_.shielded_wire(view, i, wires_, first, forecast, redeciding ? &current : nullptr);
}

const NeighbourForecast* MaqlPlanner::made_forecast(const SimulationView& view,
                                                    std::size_t i) const {
  // The check that asked for this decision made it, else forecast_of did.
  if (const NeighbourForecast* made = trigger_.forecast_for(view, i)) return made;
  return forecast_made_ ? &forecast_ : nullptr;
}

const NeighbourForecast& MaqlPlanner::forecast_of(const SimulationView& view, std::size_t i) {
  if (const NeighbourForecast* made = made_forecast(view, i)) return *made;
  forecast_.predict(view, i, model_.config.events.samples, model_.config.events.give_way_by_index,
                    &trigger_.shared_samples());
  forecast_made_ = true;
  return forecast_;
}

double MaqlPlanner::traffic(const SimulationView& view, std::size_t i) {
  if (!model_.config.traffic_input) return 1.0;
  const NeighbourForecast& forecast = forecast_of(view, i);
  if (forecast.gives_way_to_a_deciding_neighbour()) return 0.0;  // its plan unknown: the worst
  const double r_c = view.scenario->r_comm;
  const double nearest = forecast.separation(view.uavs[i].plan, 0.0, ForecastScope::kGivenWayTo);
  return std::min(nearest, r_c) / r_c;
}

Vec3 MaqlPlanner::action(const SimulationView& view, std::size_t i, const WfnnqAgent& agent) {
  const MaqlConfig& c = model_.config;
  if (!explorer_) {
    std::size_t m = agent.test_wire(wires_);
    if (c.shield) m = shielded_wire(view, i, m);
    return wires_.u[m];
  }
  auto [m, u] = explorer_->choose(wires_);
  if (c.shield && c.shield_in_training) {
    wires_.u[m] = u;  // the explored action is the shield's first candidate
    u = wires_.u[shielded_wire(view, i, m)];
  }
  return u;
}

void MaqlPlanner::decide(const SimulationView& view, std::span<const std::size_t> deciding,
                         std::span<Decision> out) {
  const MaqlConfig& c = model_.config;
  for (std::size_t d = 0; d < deciding.size(); ++d) {
    const std::size_t i = deciding[d];
    forecast_made_ = false;  // forecast_of's forecast lasts one decision
    const auto start = std::chrono::steady_clock::now();  // training: its learning step too
    Eigen::VectorXd s = maql_state(view, i, c, traffic(view, i));
    if (trainer_) trainer_->close(view, i, s);  // the last decision's transition ends in s
    note_range(s);
    const std::size_t network = network_of(view, i);
    const WfnnqAgent& agent = model_.agents[network];
    agent.evaluate(s, workspaces_[network], wires_);
    const Vec3 u = action(view, i, agent);
    const Vec3 k(c.k_of(u[0]), c.k_of(u[1]), c.k_of(u[2]));
    out[d].k = k;
    if (mode_ == MaqlDecisions::kEvent) trigger_.decided(view, i);
    out[d].compute_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (trainer_) trainer_->open(view, i, std::move(s), k, network);
  }
}

bool MaqlPlanner::wants_replan(const SimulationView& view, std::size_t i) {
  return mode_ == MaqlDecisions::kEvent && trigger_.due(view, i);
}

void MaqlPlanner::observe(std::size_t uav, double step_cost, bool leg_done) {
  if (trainer_) trainer_->observe(uav, step_cost, leg_done);
}

}  // namespace tau4d
