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
/// Segments of a candidate plan in the shield's obstacle check (checked in continuous time).
constexpr int kObstacleIntervals = 20;
}  // namespace

void MaqlPlanner::note_range(const Eigen::VectorXd& s) {
  if (learner_ != nullptr) {
    learner_->trained_inputs.widen(s);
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
      learner_(&model),
      rng_(&rng),
      mode_(model.config.decisions),
      trigger_(model.config.events) {
  const MaqlConfig& c = model.config;
  const double p = std::clamp(progress, 0.0, 1.0);
  explore_ = c.explore_start * std::pow(c.explore_end / c.explore_start, p);
  noise_ = c.noise_start * std::pow(c.noise_end / c.noise_start, p);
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

double MaqlPlanner::to_k(double u) const {
  const MaqlConfig& c = model_.config;
  return c.k_min + 0.5 * (std::clamp(u, -1.0, 1.0) + 1.0) * (c.k_max - c.k_min);
}

double MaqlPlanner::to_u(double k) const {
  const MaqlConfig& c = model_.config;
  return std::clamp(2.0 * (k - c.k_min) / (c.k_max - c.k_min) - 1.0, -1.0, 1.0);
}

double MaqlPlanner::potential(const SimulationView& view, std::size_t i) const {
  if (!model_.config.distance_shaping) return 0.0;
  const UavView& u = view.uavs[i];
  return view.config->cost.length * (u.goal.position - u.state.position).norm() /
         model_.config.reward_scale;
}

bool MaqlPlanner::within_limits(const SimulationView& view, std::size_t i,
                                CandidatePlans& samples) {
  // Cheapest and most often failing first: a sensed obstacle on the way, then the speed, then
  // the acceleration (each of those samples the plan some 50 times).
  if (!clear_of_obstacles(view, i, samples)) return false;  // from the samples: no plan made
  const ItaugTrajectory& plan = samples.plan();
  return plan.speed_within(view.scenario->v_max) &&
         (!view.scenario->a_max || plan.acceleration_within(*view.scenario->a_max)) &&
         above_v_min(*view.scenario, plan);
}

void MaqlPlanner::sense_obstacles(const SimulationView& view, std::size_t i) {
  const Scenario& sc = *view.scenario;
  sensed_.clear();
  for (const Sphere& o : sc.obstacles) {
    if (clearance(view.uavs[i].state.position, o) <= sc.r_avoid) sensed_.push_back(o);
  }
}

bool MaqlPlanner::clear_of_obstacles(const SimulationView& view, std::size_t i,
                                     CandidatePlans& samples) {
  if (sensed_.empty()) return true;
  const double needed = view.scenario->r_safe + model_.config.shield_margin;
  const auto segment_clear = [&](int g) {  // checked in continuous time
    const Vec3 from = g == 1 ? view.uavs[i].state.position : samples.position(g - 1);
    const Vec3 to = samples.position(g);
    return std::all_of(sensed_.begin(), sensed_.end(), [&](const Sphere& o) {
      return min_clearance_segment(from, to, o) >= needed;
    });
  };
  // Outward from the segment where the decision's last failing candidate met a sphere (else from
  // the first): the candidates differ only in k, and those that fail mostly fail there or next
  // to it (the same verdict, found sooner).
  const int n = samples.intervals(), from = std::clamp(obstacle_hint_, 1, n);
  // A sample inside a sphere's margin fails its segments: the hint segment's end is tried first
  // (3 axis samples, against the 6 of a segment).
  if (obstacle_hint_ > 0) {
    const Vec3 at = samples.position(from);
    if (std::any_of(sensed_.begin(), sensed_.end(),
                    [&](const Sphere& o) { return clearance(at, o) < needed; }))
      return false;
  }
  const auto fails = [&](int g) {
    if (segment_clear(g)) return false;
    obstacle_hint_ = g;
    return true;
  };
  for (int up = from, down = from - 1; up <= n || down >= 1; ++up, --down) {
    if ((up <= n && fails(up)) || (down >= 1 && fails(down))) return false;
  }
  return true;
}

bool MaqlPlanner::inside_obstacle_margin(const SimulationView& view, std::size_t i) const {
  const Vec3& here = view.uavs[i].state.position;
  const double needed = view.scenario->r_safe + model_.config.shield_margin;
  return std::any_of(sensed_.begin(), sensed_.end(),
                     [&](const Sphere& o) { return clearance(here, o) < needed; });
}

bool MaqlPlanner::above_v_min(const Scenario& sc, const ItaugTrajectory& plan) {
  if (!sc.v_min) return true;
  constexpr int kSpeedSamples = 40;
  for (int g = 0; g <= kSpeedSamples; ++g) {
    if (plan.velocity(plan.start_time() + plan.duration() * g / kSpeedSamples).norm() < *sc.v_min)
      return false;
  }
  return true;
}

CandidatePlans::Entries MaqlPlanner::entries_of(const Vec3& u) {
  return {path_.add(0, to_k(u[0])), path_.add(1, to_k(u[1])), path_.add(2, to_k(u[2]))};
}

/// The shield's candidates in order: the policy's wire, the other wires by π (then by value),
/// then the points of a 3×3×3 grid of the action box nearest to the policy's choice. At a
/// re-decision (`current`: the action flown) all but the policy's wire come nearest to the
/// current action first: the smallest change that clears the neighbours.
const std::vector<MaqlPlanner::Candidate>& MaqlPlanner::shield_candidates(const Candidate& policy,
                                                                          const Vec3* current) {
  const std::size_t first = policy.wire;
  order_.resize(wires_.pi.size());
  for (std::size_t w = 0; w < order_.size(); ++w) order_[w] = w;
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return wires_.pi[a] != wires_.pi[b] ? wires_.pi[a] > wires_.pi[b] : wires_.f[a] > wires_.f[b];
  });
  std::vector<Candidate>& out = candidates_;
  out.assign(1, policy);
  for (const std::size_t w : order_) {
    if (w != first) out.push_back({wires_.u[w], w, entries_of(wires_.u[w])});
  }
  const std::size_t grid_from = out.size();
  std::array<CandidatePlans::Entries, 3> grid{};  // the grid's entries, [u + 1][axis]
  for (int v = -1; v <= 1; ++v) grid.at(v + 1) = entries_of(Vec3::Constant(v));
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) {
      for (int c = -1; c <= 1; ++c) {
        out.push_back(
            {Vec3(a, b, c), kGridPoint, {grid.at(a + 1)[0], grid.at(b + 1)[1], grid.at(c + 1)[2]}});
      }
    }
  }
  // One sort: at a re-decision nearest to the current action, ties (the grid is symmetric) to
  // the wires first and the grid points nearest to the policy's choice; else the grid alone.
  if (current != nullptr) {
    nearest_first(out, 1, *current, grid_from, wires_.u[first]);
  } else {
    nearest_first(out, grid_from, wires_.u[first], out.size(), wires_.u[first]);
  }
  return out;
}

/// Stably sorts candidates [from, end) by their distance to `anchor`, ties by their distance to
/// `tie_anchor` from `tie_from` on (those before it first), then by position: a sort of keys,
/// then the candidates moved once.
void MaqlPlanner::nearest_first(std::vector<Candidate>& candidates, std::size_t from,
                                const Vec3& anchor, std::size_t tie_from, const Vec3& tie_anchor) {
  keys_.clear();
  for (std::size_t a = from; a < candidates.size(); ++a) {
    const double tie = a >= tie_from ? (candidates[a].u - tie_anchor).squaredNorm() : -1.0;
    keys_.push_back({(candidates[a].u - anchor).squaredNorm(), tie, a});
  }
  std::sort(keys_.begin(), keys_.end(), [](const SortKey& x, const SortKey& y) {
    return x.distance != y.distance ? x.distance < y.distance
           : x.tie != y.tie         ? x.tie < y.tie
                                    : x.position < y.position;
  });
  sorted_.assign(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(from));
  for (const SortKey& key : keys_) sorted_.push_back(candidates[key.position]);
  candidates.swap(sorted_);
}

/// The wire the shield flies: the first candidate whose plan meets the limits, and in event mode
/// with neighbours the first that is also clear of every neighbour's broadcast plan (by R_safe
/// plus the event margin), else the first clear of those it gives way to, else the first within
/// the limits; the policy's wire when none meets the limits. One pass: the neighbour checks (in
/// traffic the ones that fail most) come first once a plan within the limits is known. A grid
/// point replaces the policy's wire and is returned as `first`.
std::size_t MaqlPlanner::shielded_wire(const SimulationView& view, std::size_t i,
                                       std::size_t first) {
  sense_obstacles(view, i);
  // Every candidate's first segment starts there: none can keep the clearance.
  if (inside_obstacle_margin(view, i)) return first;
  const NeighbourForecast* forecast =
      mode_ == MaqlDecisions::kEvent ? &forecast_of(view, i) : nullptr;
  const bool want_clear = forecast != nullptr && !forecast->empty();
  const double needed = view.scenario->r_safe + model_.config.events.conflict_margin;
  const UavView& uav = view.uavs[i];
  // The candidates differ only in k: their axes and samples are planned once per k and axis, and
  // the obstacle and neighbour checks share the samples.
  path_.reset(uav.state, uav.goal, view.config->guard, kObstacleIntervals);
  obstacle_hint_ = 0;
  const auto take = [&](const Candidate& c) {
    if (c.wire != kGridPoint) return c.wire;
    wires_.u[first] = c.u;
    return first;
  };
  // Levels of a candidate: 0 within the limits, 1 also clear of the neighbours it gives way to,
  // 2 clear of every neighbour (or there are none). A level-2 candidate is flown at once; else the
  // first of the best level found; only levels above it are looked for.
  const auto level_of = [](Clearance c) {
    return c == Clearance::kEveryNeighbour ? 2 : c == Clearance::kGivenWayTo ? 1 : 0;
  };
  int found = -1;
  std::optional<Candidate> best;
  const auto judge = [&](const Candidate& c) {  // true: fly c
    path_.select(c.entries);
    int level = 2;
    if (found < 0) {  // the limits first: nothing within them is known yet
      if (!within_limits(view, i, path_)) return false;
      if (want_clear) level = level_of(forecast->clearance(path_, needed));
    } else if (found == 0) {
      level = level_of(forecast->clearance(path_, needed));
      if (level == 0 || !within_limits(view, i, path_)) return false;
    } else {
      return forecast->keeps(path_, needed) && within_limits(view, i, path_);
    }
    if (level == 2) return true;
    if (level > found) {
      found = level;
      best = c;
    }
    return false;
  };
  // Before any list of candidates is built.
  const Candidate policy{wires_.u[first], first, entries_of(wires_.u[first])};
  if (judge(policy)) return first;
  const Vec3 current(to_u(uav.k[0]), to_u(uav.k[1]), to_u(uav.k[2]));  // the action flown
  const bool redeciding = mode_ == MaqlDecisions::kEvent && view.time > uav.leg_start_time;
  const std::vector<Candidate>& candidates =
      shield_candidates(policy, redeciding ? &current : nullptr);
  for (auto c = candidates.begin() + 1; c != candidates.end(); ++c) {
    if (judge(*c)) return take(*c);
  }
  return best ? take(*best) : first;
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

void MaqlPlanner::decide(const SimulationView& view, std::span<const std::size_t> deciding,
                         std::span<Decision> out) {
  if (pending_.size() < view.uavs.size()) pending_.resize(view.uavs.size());
  for (std::size_t d = 0; d < deciding.size(); ++d) {
    const std::size_t i = deciding[d];
    forecast_made_ = false;  // forecast_of's forecast lasts one decision
    Pending& p = pending_[i];
    const auto start = std::chrono::steady_clock::now();  // training: its learning step too
    Eigen::VectorXd s = maql_state(view, i, model_.config, traffic(view, i));
    if (rng_ != nullptr && p.open && p.rewarded) {  // the last decision's transition ends in s
      // r' = r + γΦ(s') − Φ(s) with Φ = −(distance to go): the potentials enter with that sign.
      const double shaped =
          p.reward - model_.config.learner.discount * potential(view, i) + p.potential;
      learner_->agents[p.network].learn(p.state, p.action, shaped, &s);
    }
    note_range(s);
    const std::size_t network = network_of(view, i);
    const WfnnqAgent& agent = model_.agents[network];
    agent.evaluate(s, workspaces_[network], wires_);
    std::size_t m = 0;
    Vec3 u;
    if (rng_ == nullptr) {
      m = agent.test_wire(wires_);
      if (model_.config.shield) m = shielded_wire(view, i, m);
      u = wires_.u[m];
    } else {
      // m ~ (1 − ε)·π + ε/n, then Gaussian noise on ũ.
      const double n = static_cast<double>(wires_.pi.size());
      double draw = uniform01(*rng_), acc = 0.0;
      m = wires_.pi.size() - 1;
      for (std::size_t w = 0; w < wires_.pi.size(); ++w) {
        acc += (1.0 - explore_) * wires_.pi[w] + explore_ / n;
        if (draw < acc) {
          m = w;
          break;
        }
      }
      u = wires_.u[m];
      for (int a = 0; a < 3; ++a) u[a] = std::clamp(u[a] + noise_ * normal01(*rng_), -1.0, 1.0);
      if (model_.config.shield && model_.config.shield_in_training) {
        wires_.u[m] = u;  // the explored action is the shield's first candidate
        u = wires_.u[shielded_wire(view, i, m)];
      }
    }
    Vec3 k(to_k(u[0]), to_k(u[1]), to_k(u[2]));
    out[d].k = k;
    if (mode_ == MaqlDecisions::kEvent) trigger_.decided(view, i);
    out[d].compute_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rng_ != nullptr) {
      // Store the executed action: the per-axis feasibility cap of the current state applies.
      const UavView& uv = view.uavs[i];
      const double t_go = uv.goal.time - view.time;
      Vec3 executed;
      for (int a = 0; a < 3; ++a) {
        const double rho = uv.goal.position[a] - uv.state.position[a] - uv.goal.velocity[a] * t_go;
        const double dv = uv.goal.velocity[a] - uv.state.velocity[a];
        const AxisLaw law = classify_axis(rho, dv, t_go, k[a], view.config->guard);
        executed[a] = to_u(law.k);
      }
      p.open = true;
      p.rewarded = false;
      p.state = std::move(s);
      p.action = executed;
      p.potential = potential(view, i);
      p.network = network;
    }
  }
}

bool MaqlPlanner::wants_replan(const SimulationView& view, std::size_t i) {
  return mode_ == MaqlDecisions::kEvent && trigger_.due(view, i);
}

void MaqlPlanner::observe(std::size_t uav, double step_cost, bool leg_done) {
  if (rng_ == nullptr || uav >= pending_.size()) return;
  Pending& p = pending_[uav];
  if (!p.open) return;
  p.reward = -step_cost / model_.config.reward_scale;
  p.rewarded = true;
  if (leg_done) {
    learner_->agents[p.network].learn(p.state, p.action, p.reward + p.potential,
                                      nullptr);  // Φ(end) = 0
    p.open = false;
  }
}

}  // namespace tau4d
