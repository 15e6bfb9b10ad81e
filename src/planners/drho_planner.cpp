#include "tau4d/planners/drho_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "tau4d/core/parallel.hpp"
#include "tau4d/core/status.hpp"
#include "tau4d/guidance/itaug_axis.hpp"
#include "tau4d/guidance/terminal_polynomial.hpp"
#include "tau4d/sim/comm_graph.hpp"
#include "tau4d/sim/conflicts.hpp"
#include "tau4d/sim/cost.hpp"

namespace tau4d {

namespace {

/// What the objective and the constraints need of one candidate k's predicted trajectory.
struct PredictedQuantities {
  double objective = 0.0;
  double separation = kInfinity;  // min distance to the neighbours' broadcast plans
  double clearance = kInfinity;   // min surface distance to the sensed obstacles
  double speed_max = 0.0;
  double speed_min = kInfinity;
  double acceleration_max = 0.0;
  double jerk_max = 0.0;  // of the law (with its terminal phase), when the scenario sets j_max
  double space_excess = -kInfinity;  // max over samples of how far a coordinate lies beyond the box
};

/// The obstacles UAV i senses (within R_avoid of their surface), ascending.
std::vector<std::size_t> sensed_obstacles(const SimulationView& view, std::size_t i) {
  std::vector<std::size_t> out;
  view.obstacles_within(i, view.scenario->r_avoid, out);
  return out;
}

/// The remaining flight of a candidate k as the simulation flies it (docs/ALGORITHMS.md §1.8):
/// the closed form, and with smooth onsets the terminal phase's polynomial from the
/// predicted state at its start (or that plan alone when the terminal phase has begun).
class PredictedFlight {
 public:
  PredictedFlight(const UavView& u, double t0, const Vec3& k, const SimulationConfig& sim,
                  bool smooth)
      : main_(u.state, u.goal, k, sim.guard) {
    if (!smooth) return;
    switch_time_ = u.goal.time - terminal_phase(u.goal.time - u.leg_start_time, sim.smoothing);
    if (t0 >= switch_time_ - 1e-9) {  // begun: from the vehicle's own acceleration
      switch_time_ = t0;
      terminal_ = TerminalPolynomial(u.state, u.goal);
    } else {
      terminal_ = TerminalPolynomial(main_.evaluate(switch_time_), u.goal);
    }
  }

  [[nodiscard]] KinematicState evaluate(double t) const {
    return t >= switch_time_ ? terminal_.evaluate(t) : main_.evaluate(t);
  }

  /// The largest jerk (§1.7) at `samples` times over the closed form's part of the horizon, and
  /// the terminal plan's bound; the closed form's own end is left out where it is unbounded
  /// (k > 1/3).
  [[nodiscard]] double jerk_max(int samples) const {
    const double t0 = main_.start_time(), t_go = main_.duration();
    const bool end_bounded = main_.k().maxCoeff() <= 1.0 / 3.0;
    double best = 0.0;
    for (int g = 0; g <= samples; ++g) {
      const double t = t0 + t_go * g / samples;
      if (t >= switch_time_) break;
      if (g < samples || end_bounded) best = std::max(best, main_.jerk(t).norm());
    }
    if (switch_time_ < kInfinity) best = std::max(best, terminal_.jerk_bound());
    return best;
  }

 private:
  ItaugTrajectory main_;
  TerminalPolynomial terminal_;
  double switch_time_ = kInfinity;
};

}  // namespace

/// The prediction of one UAV's solve (docs/ALGORITHMS.md §6.2): for a candidate k, its remaining
/// flight sampled at n + 1 times, its Eq. 13 cost by the simulation's own rules, and its
/// separation from the neighbours' broadcast plans and clearance from the sensed obstacles.
/// Memoised on the last k: the optimiser asks the objective and every constraint at one point.
class DrhoPrediction {
 public:
  /// `neighbour_positions`: (n + 1) samples per neighbour, in the order of `neighbours`.
  DrhoPrediction(const SimulationView& view, std::size_t i,
                 const std::vector<std::size_t>& neighbours, std::vector<Vec3> neighbour_positions,
                 const DrhoConfig& config)
      : view_(view),
        uav_(view.uavs[i]),
        n_(std::max(2, config.horizon_samples)),
        t0_(view.time),
        t_go_(uav_.goal.time - view.time),
        smooth_(smooth_onsets(*view.scenario, *view.config)),
        penalties_(!config.constraints),
        neighbour_positions_(std::move(neighbour_positions)),
        p_(static_cast<std::size_t>(n_ + 1)) {
    const Scenario& sc = *view.scenario;
    const auto stride = static_cast<std::size_t>(n_ + 1);
    for (std::size_t a = 0; a < neighbours.size(); ++a) {
      const std::size_t j = neighbours[a];
      weights_.push_back(comm_weight((view.uavs[j].state.position - uav_.state.position).norm(),
                                     sc.r_comm, sc.r_safe));
      neighbour_step_.push_back(longest_step(&neighbour_positions_[a * stride], stride));
    }
    for (const std::size_t o : sensed_obstacles(view, i)) obstacles_.push_back(&sc.obstacles[o]);
  }

  [[nodiscard]] int samples() const { return n_; }
  [[nodiscard]] bool has_neighbours() const { return !weights_.empty(); }
  [[nodiscard]] bool has_obstacles() const { return !obstacles_.empty(); }

  const PredictedQuantities& predict(const Point3& x) {
    if (x == cached_x_) return cached_;
    cached_x_ = x;
    cached_ = PredictedQuantities{};
    CostAccumulator cost(view_.config->cost);  // Eq. 13 of the prediction
    std::optional<PredictedFlight> flight;
    if (smooth_) {
      flight.emplace(uav_, t0_, Vec3(x[0], x[1], x[2]), *view_.config, smooth_);
      sample_flight([&](int g) { return flight->evaluate(t0_ + t_go_ / n_ * g); }, cost);
    } else {
      const std::array<const AxisSample*, 3> axes = {axis_samples(0, x[0]), axis_samples(1, x[1]),
                                                     axis_samples(2, x[2])};
      sample_flight([&](int g) { return state_from_axes(axes, g); }, cost);
    }
    add_neighbours(cost);
    add_obstacles();
    const Scenario& sc = *view_.scenario;
    if (penalties_) {
      if (cached_.separation < sc.r_safe) cost.add_uav_conflict();
      if (cached_.clearance < sc.r_safe) cost.add_obstacle_conflict();
    }
    cached_.speed_max = cost.terms().speed_max;
    if (sc.j_max) cached_.jerk_max = flight->jerk_max(n_);  // j_max makes the onsets smooth
    cached_.objective = cost.total();
    return cached_;
  }

 private:
  static constexpr int kAxisMemo = 8;

  /// One axis's law sampled at the horizon's n + 1 times for the value k, memoised on the last
  /// kAxisMemo values per axis: without smooth onsets the law is separable by axis (Eq. 5), so
  /// the grid seed's g³ points need 3g sampled axes. The same numbers as the whole flight's.
  const AxisSample* axis_samples(int axis, double k) {
    AxisMemo& memo = memo_[static_cast<std::size_t>(axis)];
    for (const AxisTable& table : memo.tables) {
      if (table.k == k) return table.samples.data();
    }
    AxisTable& table = memo.tables[static_cast<std::size_t>(memo.next)];
    memo.next = (memo.next + 1) % kAxisMemo;
    table.k = k;
    table.samples.resize(static_cast<std::size_t>(n_ + 1));
    const ItaugAxis law =
        ItaugTrajectory::plan_axis(uav_.state, uav_.goal, axis, k, view_.config->guard);
    const double dt = t_go_ / n_;
    for (int g = 0; g <= n_; ++g)  // τ as ItaugTrajectory::evaluate forms it
      table.samples[static_cast<std::size_t>(g)] = law.evaluate(t0_ + dt * g - uav_.state.time);
    return table.samples.data();
  }

  [[nodiscard]] KinematicState state_from_axes(const std::array<const AxisSample*, 3>& axes,
                                               int g) const {
    KinematicState state;
    state.time = t0_ + t_go_ / n_ * g;
    for (int a = 0; a < 3; ++a) {
      const AxisSample& s = axes[static_cast<std::size_t>(a)][g];
      state.position[a] = s.position;
      state.velocity[a] = s.velocity;
      state.acceleration[a] = s.acceleration;
    }
    return state;
  }

  /// The samples of the flight (`state_at(g)`), its motion cost, speeds, acceleration and
  /// excursion from the box.
  template <class StateAt>
  void sample_flight(StateAt&& state_at, CostAccumulator& cost) {
    const Box& space = view_.scenario->space;
    const double dt = t_go_ / n_;
    double previous_speed = 0.0, amax2 = 0.0;
    for (int g = 0; g <= n_; ++g) {
      const KinematicState s = state_at(g);
      p_[static_cast<std::size_t>(g)] = s.position;
      const double speed = s.velocity.norm();
      if (g > 0) cost.add_motion(dt, previous_speed, speed);
      previous_speed = speed;
      cached_.speed_min = std::min(cached_.speed_min, speed);
      amax2 = std::max(amax2, s.acceleration.squaredNorm());
      cached_.space_excess = std::max(
          cached_.space_excess,
          std::max((space.min - s.position).maxCoeff(), (s.position - space.max).maxCoeff()));
    }
    cached_.acceleration_max = std::sqrt(amax2);
  }

  /// The proximity cost (the trapezoid of proximity_step, sample by sample) and the separation.
  void add_neighbours(CostAccumulator& cost) {
    const double dt = t_go_ / n_, eps = view_.config->cost.proximity_eps;
    const auto stride = static_cast<std::size_t>(n_ + 1);
    const double own_step = longest_step(p_.data(), stride);
    double nearest2 = kInfinity;
    for (std::size_t a = 0; a < weights_.size(); ++a) {
      const Vec3* q = &neighbour_positions_[a * stride];
      const double steps = own_step + neighbour_step_[a], longest2 = steps * steps;
      double integral = 0.0, previous = 0.0, previous_d2 = 0.0;
      for (std::size_t g = 0; g < stride; ++g) {
        const double d2 = (p_[g] - q[g]).squaredNorm();
        const double value = 1.0 / (d2 + eps);
        if (g > 0) {
          integral += 0.5 * dt * (value + previous);
          if (!farther_than(nearest2, previous_d2, d2, longest2) &&
              !farther_than(nearest2, previous_d2, d2,
                            ((p_[g] - p_[g - 1]) - (q[g] - q[g - 1])).squaredNorm()))
            nearest2 = std::min(
                nearest2, min_squared_distance_moving_points(p_[g - 1], p_[g], q[g - 1], q[g]));
        }
        previous = value;
        previous_d2 = d2;
      }
      cost.add_proximity(weights_[a], integral);
    }
    cached_.separation = std::sqrt(nearest2);  // one root: the same minimum
  }

  /// Whether two points moving uniformly, at squared distances a and b at the ends of an interval
  /// and with a relative displacement over it of squared length at most dd, stay farther apart
  /// than √nearest2: the squared distance is (1 − s)a + sb − s(1 − s)‖Δr‖² ≥ min(a, b) − dd/4,
  /// with a slack far above the rounding, so that skipping the exact minimum never changes the
  /// one kept. dd is ‖Δr‖² itself, or (the two tracks' longest steps summed)², a bound on it.
  static bool farther_than(double nearest2, double a, double b, double dd) {
    return std::min(a, b) - 0.25 * dd > nearest2 + 1e-9 * (a + b + dd);
  }

  /// The longest step between successive samples of a track of n points.
  static double longest_step(const Vec3* track, std::size_t n) {
    double longest2 = 0.0;
    for (std::size_t g = 1; g < n; ++g)
      longest2 = std::max(longest2, (track[g] - track[g - 1]).squaredNorm());
    return std::sqrt(longest2);
  }

  /// The clearance: per obstacle one root of the nearest squared distance, the same minimum as
  /// min_clearance_segment() over the segments.
  void add_obstacles() {
    if (obstacles_.empty()) return;
    const double step = longest_step(p_.data(), p_.size()), step2 = step * step;
    for (const Sphere* o : obstacles_) {
      double nearest2 = kInfinity, previous_d2 = (p_[0] - o->center).squaredNorm();
      for (std::size_t g = 1; g < p_.size(); ++g) {
        const double d2 = (p_[g] - o->center).squaredNorm();
        if (!farther_than(nearest2, previous_d2, d2, step2))
          nearest2 = std::min(
              nearest2, min_squared_distance_moving_points(p_[g - 1], p_[g], o->center, o->center));
        previous_d2 = d2;
      }
      cached_.clearance = std::min(cached_.clearance, std::sqrt(nearest2) - o->radius);
    }
  }

  const SimulationView& view_;
  const UavView& uav_;
  int n_;
  double t0_, t_go_;
  bool smooth_, penalties_;
  std::vector<double> weights_;
  std::vector<Vec3> neighbour_positions_;
  std::vector<double> neighbour_step_;  // the longest step of each neighbour's samples
  std::vector<const Sphere*> obstacles_;
  std::vector<Vec3> p_;  // the samples of the last k
  struct AxisTable {
    double k = -1.0;  // no k is negative
    std::vector<AxisSample> samples;
  };
  struct AxisMemo {
    std::array<AxisTable, kAxisMemo> tables;
    int next = 0;
  };
  std::array<AxisMemo, 3> memo_;
  Point3 cached_x_{-1, -1, -1};
  PredictedQuantities cached_;
};

namespace {

/// The constraints of variant (ii) on a prediction: separation and clearance of `needed`, v_max,
/// the space box, and v_min, a_max and the law's share of j_max where the scenario sets them.
void add_constraints(BoxProblem& problem, DrhoPrediction& prediction, const SimulationView& view,
                     const DrhoConfig& config, double needed) {
  const Scenario& sc = *view.scenario;
  auto add = [&](auto excess) {
    problem.constraints.push_back(
        [&prediction, excess](const Point3& x) { return excess(prediction.predict(x)); });
  };
  using Q = const PredictedQuantities&;
  if (prediction.has_neighbours()) add([needed](Q q) { return needed - q.separation; });
  if (prediction.has_obstacles()) add([needed](Q q) { return needed - q.clearance; });
  add([v_max = sc.v_max](Q q) { return q.speed_max - v_max; });
  if (config.keep_in_space)
    add([margin = config.space_margin](Q q) { return q.space_excess + margin; });
  if (sc.v_min) add([v_min = *sc.v_min](Q q) { return v_min - q.speed_min; });
  if (sc.a_max) add([a_max = *sc.a_max](Q q) { return q.acceleration_max - a_max; });
  if (sc.j_max) {  // the law's share of j_max; the onsets keep the rest (§1.8)
    const double law_jerk = (1.0 - view.config->smoothing.jerk_share) * *sc.j_max;
    add([law_jerk](Q q) { return q.jerk_max - law_jerk; });
  }
}

}  // namespace

std::vector<std::size_t> DrhoPlanner::nearest_neighbours(const SimulationView& view,
                                                         std::size_t i) const {
  std::vector<std::size_t> in_range;
  view.neighbours(i, view.scenario->r_comm, in_range);
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (const std::size_t j : in_range) {
    by_distance.emplace_back((view.uavs[j].state.position - view.uavs[i].state.position).norm(), j);
  }
  const auto m =
      std::min(by_distance.size(), static_cast<std::size_t>(std::max(1, config_.max_neighbours)));
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(m),
                    by_distance.end());
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < m; ++a) out.push_back(by_distance[a].second);
  std::sort(out.begin(), out.end());  // index order, as before the bound
  return out;
}

std::vector<Vec3> DrhoPlanner::neighbour_samples(const SimulationView& view, std::size_t i,
                                                 const std::vector<std::size_t>& neighbours,
                                                 const PlanBoard& board) const {
  const int n = std::max(2, config_.horizon_samples);
  const double t0 = view.time, t_go = view.uavs[i].goal.time - view.time;
  std::vector<Vec3> out;
  out.reserve(neighbours.size() * static_cast<std::size_t>(n + 1));
  for (const std::size_t j : neighbours) {
    for (int g = 0; g <= n; ++g) out.push_back(board.plan(j).position(t0 + t_go * g / n));
  }
  return out;
}

BoxProblem DrhoPlanner::problem_for(const SimulationView& view, std::size_t i,
                                    DrhoPrediction& prediction, bool grid_seed) const {
  BoxProblem problem;
  problem.objective = [&prediction](const Point3& x) { return prediction.predict(x).objective; };
  const double extra = i < memory_.size() ? memory_[i].extra_margin : 0.0;
  if (config_.constraints)
    add_constraints(problem, prediction, view, config_,
                    view.scenario->r_safe + config_.margin + extra);
  // Bounds: the action box, its top tightened per axis by the feasibility cap, never below k_min
  // (docs/ALGORITHMS.md §6.2): where the cap is under k_min, the axis flies k_min's Hermite cubic
  // (the simulation's guard has k_floor = k_min).
  const UavView& u = view.uavs[i];
  const double t_go = u.goal.time - view.time;
  for (int a = 0; a < 3; ++a) {
    const auto A = static_cast<std::size_t>(a);
    const double rho = u.goal.position[a] - u.state.position[a] - u.goal.velocity[a] * t_go;
    const double dv = u.goal.velocity[a] - u.state.velocity[a];
    const double cap = (1.0 - 1e-6) * feasible_k_cap(rho, dv, t_go);
    problem.upper[A] = std::min(config_.k_max, std::max(config_.k_min, cap));
    problem.lower[A] = config_.k_min;
  }
  problem.use_warm_start = true;
  problem.warm_start = {0.3, 0.3, 0.3};
  if (i < memory_.size() && memory_[i].known) {
    for (std::size_t a = 0; a < 3; ++a)
      problem.warm_start[a] = memory_[i].k[static_cast<Eigen::Index>(a)];
  }
  problem.grid_points = grid_seed ? config_.grid_points : 0;
  problem.max_evaluations = config_.max_evaluations;
  return problem;
}

BoxSolution DrhoPlanner::solve(const SimulationView& view, std::size_t i,
                               const std::vector<std::size_t>& neighbours, const PlanBoard& board,
                               bool grid_seed) const {
  DrhoPrediction prediction(view, i, neighbours, neighbour_samples(view, i, neighbours, board),
                            config_);
  return minimize_in_box(problem_for(view, i, prediction, grid_seed));
}

void DrhoPlanner::warm_start(std::size_t uav, const CouplingCoefficients& k) {
  if (memory_.size() <= uav) memory_.resize(uav + 1);
  memory_[uav].known = true;
  memory_[uav].k = k;
}

void DrhoPlanner::set_extra_margin(std::size_t uav, double margin) {
  if (memory_.size() <= uav) memory_.resize(uav + 1);
  memory_[uav].extra_margin = margin;
}

void DrhoPlanner::remember_ranges(const SimulationView& view, std::size_t i) {
  Memory& m = memory_[i];
  m.neighbours.clear();
  view.neighbours(i, view.scenario->r_comm, m.neighbours);
  m.obstacles = sensed_obstacles(view, i);
}

std::vector<std::vector<std::size_t>> DrhoPlanner::waves(
    std::span<const std::size_t> deciding, const std::vector<std::vector<std::size_t>>& links,
    std::size_t fleet) {
  std::vector<int> wave_of(fleet, -1);  // of the deciding UAVs placed so far
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t d = 0; d < deciding.size(); ++d) {
    int wave = 0;
    for (const std::size_t j : links[d]) {
      if (wave_of[j] >= 0) wave = std::max(wave, wave_of[j] + 1);
    }
    wave_of[deciding[d]] = wave;
    if (static_cast<std::size_t>(wave) >= out.size())
      out.resize(static_cast<std::size_t>(wave) + 1);
    out[static_cast<std::size_t>(wave)].push_back(d);
  }
  return out;
}

void DrhoPlanner::decide(const SimulationView& view, std::span<const std::size_t> deciding,
                         std::span<Decision> out) {
  const std::size_t fleet = view.uavs.size();
  if (memory_.size() < fleet) memory_.resize(fleet);
  // UAVs deciding now have no valid broadcast plan yet at a leg start: predict them with their
  // previous k (or 0.3) until they solve.
  PlanBoard board;
  board.view = &view;
  board.slot.assign(fleet, -1);
  std::vector<std::vector<std::size_t>> neighbours(deciding.size());
  for (std::size_t d = 0; d < deciding.size(); ++d) {
    const std::size_t i = deciding[d];
    const UavView& u = view.uavs[i];
    board.slot[i] = static_cast<int>(d);
    board.fresh.emplace_back(u.state, u.goal,
                             memory_[i].known ? memory_[i].k : CouplingCoefficients::Constant(0.3),
                             view.config->guard);
    neighbours[d] = nearest_neighbours(view, i);
  }
  // A link joins two deciding UAVs when either reads the other's plan.
  std::vector<std::vector<std::size_t>> links(deciding.size());
  for (std::size_t d = 0; d < deciding.size(); ++d) {
    for (const std::size_t j : neighbours[d]) {
      if (board.slot[j] < 0) continue;
      links[d].push_back(j);
      links[static_cast<std::size_t>(board.slot[j])].push_back(deciding[d]);
    }
  }
  const auto order = waves(deciding, links, fleet);
  for (std::size_t d = 0; d < deciding.size(); ++d) out[d] = Decision{};
  std::vector<double> change(deciding.size(), 0.0);
  for (int sweep = 0; sweep < std::max(1, config_.max_sweeps); ++sweep) {
    for (const std::vector<std::size_t>& wave : order) {
      parallel_for(wave.size(), 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t w = begin; w < end; ++w) {
          const std::size_t d = wave[w];
          change[d] = solve_one(view, deciding[d], neighbours[d], sweep == 0, board, out[d]);
        }
      });
    }
    if (*std::max_element(change.begin(), change.end()) < config_.sweep_tolerance) break;
  }
  for (const std::size_t i : deciding) {
    memory_[i].last_decision = view.time;
    memory_[i].last_check = view.time;
    remember_ranges(view, i);
  }
}

double DrhoPlanner::solve_one(const SimulationView& view, std::size_t i,
                              const std::vector<std::size_t>& neighbours, bool first_sweep,
                              PlanBoard& board, Decision& out) {
  const auto start = std::chrono::steady_clock::now();
  const BoxSolution sol = solve(view, i, neighbours, board, first_sweep);
  const CouplingCoefficients k(sol.x[0], sol.x[1], sol.x[2]);
  const UavView& u = view.uavs[i];
  board.fresh[static_cast<std::size_t>(board.slot[i])] =
      ItaugTrajectory(u.state, u.goal, k, view.config->guard);  // broadcast at once
  out.compute_time_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double change = memory_[i].known ? (k - memory_[i].k).cwiseAbs().maxCoeff() : 1.0;
  memory_[i].known = true;
  memory_[i].k = k;
  out.k = k;
  out.evaluations += sol.evaluations;
  out.constraint_violation = sol.violation;
  out.feasible = sol.feasible;
  out.stop = sol.stop;
  return change;
}

bool DrhoPlanner::wants_replan(const SimulationView& view, std::size_t i) {
  if (!config_.event_trigger || i >= memory_.size() || !memory_[i].known) return false;
  Memory& m = memory_[i];
  if (view.time - m.last_check < config_.event_check_interval - 1e-9) return false;
  m.last_check = view.time;
  const UavView& u = view.uavs[i];
  // A new neighbour or a newly sensed obstacle.
  std::vector<std::size_t> in_range;
  view.neighbours(i, view.scenario->r_comm, in_range);
  if (!std::includes(m.neighbours.begin(), m.neighbours.end(), in_range.begin(), in_range.end()))
    return true;
  const std::vector<std::size_t> obstacles = sensed_obstacles(view, i);
  if (!std::includes(m.obstacles.begin(), m.obstacles.end(), obstacles.begin(), obstacles.end()))
    return true;
  // A predicted conflict of the current plans over the remaining horizon.
  const double t_go = u.goal.time - view.time;
  if (t_go <= 0.0) return false;
  const int n = std::max(2, config_.event_samples);
  const double needed = view.scenario->r_safe + config_.margin;
  for (int g = 0; g <= n; ++g) {
    const double t = view.time + t_go * g / n;
    const Vec3 p = u.plan.position(t);
    for (const std::size_t j : in_range) {
      if ((view.uavs[j].plan.position(t) - p).norm() < needed) return true;
    }
    for (const std::size_t o : obstacles) {
      if (clearance(p, view.scenario->obstacles[o]) < needed) return true;
    }
  }
  return false;
}

}  // namespace tau4d
