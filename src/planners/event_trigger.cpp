#include "tau4d/planners/event_trigger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tau4d/sim/conflicts.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {

std::span<const Vec3> BroadcastSamples::of(std::size_t uav, const ItaugTrajectory& plan,
                                           std::span<const double> times, double now) {
  if (now != now_) {
    now_ = now;
    ++stamp_;
  }
  if (slots_.size() <= uav) slots_.resize(uav + 1);
  Slot& slot = slots_[uav];
  if (slot.stamp != stamp_) {
    slot.stamp = stamp_;
    slot.used = 0;
  }
  for (std::size_t e = 0; e < slot.used; ++e) {
    const Entry& entry = slot.entries[e];
    if (entry.plan == plan &&
        std::equal(times.begin(), times.end(), entry.times.begin(), entry.times.end()))
      return entry.points;
  }
  if (slot.entries.size() == slot.used) slot.entries.emplace_back();
  Entry& entry = slot.entries[slot.used++];
  entry.plan = plan;
  entry.times.assign(times.begin(), times.end());
  entry.points.clear();
  for (const double t : times) entry.points.push_back(plan.position(t));
  return entry.points;
}

void NeighbourForecast::predict(const SimulationView& view, std::size_t i, int samples,
                                bool give_way_by_index, BroadcastSamples* shared) {
  ids_.clear();
  shared_ = shared;
  uav_ = i;
  now_ = view.time;
  view.neighbours(i, view.scenario->r_comm, ids_);
  group_size_ = 1 + static_cast<int>(ids_.size());
  const auto gives_way_to = [&](std::size_t j) { return !give_way_by_index || j < i; };
  deciding_given_way_ = false;
  std::erase_if(ids_, [&](std::size_t j) {
    const bool deciding = std::abs(view.uavs[j].leg_start_time - view.time) <= kInstantTolerance;
    if (deciding && gives_way_to(j)) deciding_given_way_ = true;
    return deciding;
  });
  neighbours_ = ids_.size();  // ascending: those of a lower index first
  given_way_ = static_cast<std::size_t>(std::count_if(ids_.begin(), ids_.end(), gives_way_to));
  times_.clear();
  points_.clear();
  hint_sample_ = 0;
  const double from = view.time, until = view.uavs[i].goal.time;
  if (neighbours_ == 0 || until <= from) {
    neighbours_ = 0;
    return;
  }
  const int n = std::max(2, samples);
  for (int g = 0; g <= n; ++g) times_.push_back(from + (until - from) * g / n);
  points_.resize(times_.size() * neighbours_);
  for (std::size_t c = 0; c < neighbours_; ++c) {
    const ItaugTrajectory& plan = view.uavs[ids_[c]].plan;
    if (shared != nullptr) {
      const std::span<const Vec3> at = shared->of(ids_[c], plan, times_, view.time);
      for (std::size_t g = 0; g < times_.size(); ++g) points_[g * neighbours_ + c] = at[g];
    } else {
      for (std::size_t g = 0; g < times_.size(); ++g)
        points_[g * neighbours_ + c] = plan.position(times_[g]);
    }
  }
  steps_.clear();
  for (std::size_t e = 0; e < points_.size(); ++e) {
    steps_.push_back(e < neighbours_ ? 0.0 : (points_[e] - points_[e - neighbours_]).norm());
  }
}

/// A neighbour whose lower bound (below) exceeds the nearest approach so far by this much is not
/// measured on a step: far more than the rounding of a measured distance, so the minimum found is
/// the one every pair measured would give.
constexpr double kSkipMargin = 1e-6;  // m

/// Lowers the bounds of neighbours [0, count) by the moves from sample g − 1 to g (own `moved`,
/// theirs in steps_) and lists in due_ those now below `threshold`; returns how many. Two loops
/// without branches: the compiler makes the first two neighbours per instruction, and the list
/// spares the measuring loop a branch that no predictor guesses.
std::size_t NeighbourForecast::lower_bounds(std::size_t g, double moved, double threshold,
                                            std::size_t count) const {
  const double* step = &steps_[g * neighbours_];
  double* bound = bound_.data();
  for (std::size_t j = 0; j < count; ++j) bound[j] = bound[j] - moved - step[j];
  std::size_t* due = due_.data();
  std::size_t n = 0;
  for (std::size_t j = 0; j < count; ++j) {
    due[n] = j;
    n += bound[j] < threshold ? 1 : 0;
  }
  return n;
}

/// Between two samples the distance to a neighbour falls by at most the two displacements
/// (‖Δp‖ + ‖Δq‖): a neighbour that cannot come nearer than the nearest approach so far is skipped.
template <typename PositionAt>
double NeighbourForecast::closest(PositionAt position_at, double enough, std::size_t count) const {
  double nearest = std::numeric_limits<double>::infinity();
  bound_.resize(neighbours_);  // a lower bound of the distance at the previous sample
  due_.resize(neighbours_);
  Vec3 previous = position_at(0);
  for (std::size_t j = 0; j < count; ++j) {
    bound_[j] = (points_[j] - previous).norm();
    nearest = std::min(nearest, bound_[j]);
  }
  if (nearest < enough) return nearest;
  for (std::size_t g = 1; g < times_.size(); ++g) {
    const Vec3 p = position_at(static_cast<int>(g));
    // Those that may come nearer than the nearest approach so far (which falls as they are met).
    const std::size_t n = lower_bounds(g, (p - previous).norm(),
                                       std::nextafter(nearest + kSkipMargin, kInfinity), count);
    for (std::size_t d = 0; d < n; ++d) {
      const std::size_t j = due_[d];
      if (bound_[j] > nearest + kSkipMargin) continue;
      const Vec3& q = points_[g * neighbours_ + j];
      nearest = std::min(
          nearest, min_distance_moving_points(previous, p, points_[(g - 1) * neighbours_ + j], q));
      bound_[j] = (q - p).norm();
    }
    if (nearest < enough) return nearest;
    previous = p;
  }
  return nearest;
}

/// Between two samples the distance to a neighbour falls by at most the two displacements
/// (‖Δp‖ + ‖Δq‖): a neighbour known to be far enough at one sample is skipped until that bound
/// comes within `distance`, and measured only then. Neighbours [0, must) must be kept clear of
/// (kNone at the first that is not); those in [must, count) are dropped at the first that is not
/// (then the answer is at best kGivenWayTo).
template <typename PositionAt>
Clearance NeighbourForecast::clearance_of(PositionAt position_at, double distance, std::size_t must,
                                          std::size_t count) const {
  bool dropped = false;
  // Neighbour j came too close: the answer when it is one to keep clear of or none is left.
  const auto too_close = [&](std::size_t j) -> std::optional<Clearance> {
    if (j < must) return Clearance::kNone;
    if (must == 0) return Clearance::kGivenWayTo;
    dropped = true;  // the others may still be kept clear of
    count = must;
    return std::nullopt;
  };
  // Where the last plan checked came too close first: the plans checked against one forecast are
  // mostly the shield's candidates, which differ only in k (the same verdict, found sooner).
  if (hint_sample_ > 0 && hint_neighbour_ < count) {
    const std::size_t g = hint_sample_, j = hint_neighbour_;
    if (min_distance_moving_points(
            position_at(static_cast<int>(g - 1)), position_at(static_cast<int>(g)),
            points_[(g - 1) * neighbours_ + j], points_[g * neighbours_ + j]) < distance) {
      if (const auto answer = too_close(j)) return *answer;
    }
  }
  bound_.resize(neighbours_);  // a lower bound of the distance at the previous sample
  due_.resize(neighbours_);
  Vec3 previous = position_at(0);
  for (std::size_t j = 0; j < count; ++j) {
    bound_[j] = (points_[j] - previous).norm();
    if (bound_[j] >= distance) continue;
    if (const auto answer = too_close(j)) return *answer;
  }
  for (std::size_t g = 1; g < times_.size(); ++g) {
    const Vec3 p = position_at(static_cast<int>(g));
    const std::size_t n = lower_bounds(g, (p - previous).norm(), distance, count);
    for (std::size_t d = 0; d < n && due_[d] < count; ++d) {  // a drop below shortens count
      const std::size_t j = due_[d];
      const Vec3& q = points_[g * neighbours_ + j];
      bool close =
          min_distance_moving_points(previous, p, points_[(g - 1) * neighbours_ + j], q) < distance;
      if (!close) {
        bound_[j] = (q - p).norm();
        close = bound_[j] < distance;
      }
      if (!close) continue;
      hint_sample_ = g;
      hint_neighbour_ = j;
      if (const auto answer = too_close(j)) return *answer;
    }
    previous = p;
  }
  return dropped ? Clearance::kGivenWayTo : Clearance::kEveryNeighbour;
}

double NeighbourForecast::separation(const ItaugTrajectory& plan, double enough,
                                     ForecastScope scope) const {
  if (count(scope) == 0) return std::numeric_limits<double>::infinity();
  if (shared_ != nullptr) return closest(own_at_times(plan), enough, count(scope));
  return closest(at_times(plan), enough, count(scope));
}

bool NeighbourForecast::keeps(const ItaugTrajectory& plan, double distance,
                              ForecastScope scope) const {
  const std::size_t n = count(scope);
  if (n == 0) return true;
  if (shared_ != nullptr)
    return clearance_of(own_at_times(plan), distance, n, n) != Clearance::kNone;
  return clearance_of(at_times(plan), distance, n, n) != Clearance::kNone;
}

bool NeighbourForecast::keeps(CandidatePlans& samples, double distance, ForecastScope scope) const {
  const std::size_t n = count(scope);
  return clearance(samples, distance, n, n) != Clearance::kNone;
}

Clearance NeighbourForecast::clearance(CandidatePlans& samples, double distance) const {
  return clearance(samples, distance, given_way_, neighbours_);
}

Clearance NeighbourForecast::clearance(CandidatePlans& samples, double distance, std::size_t must,
                                       std::size_t count) const {
  if (neighbours_ == 0) return Clearance::kEveryNeighbour;
  const int n = samples.intervals();
  if (static_cast<std::size_t>(n) + 1 != times_.size() || samples.time(0) != times_.front() ||
      samples.time(n) != times_.back()) {
    const ItaugTrajectory& plan = samples.plan();
    return clearance_of(at_times(plan), distance, must, count);
  }
  return clearance_of([&](int g) { return samples.position(g); }, distance, must, count);
}

const NeighbourForecast* EventTrigger::forecast_for(const SimulationView& view,
                                                    std::size_t uav) const {
  if (uav >= memory_.size() || memory_[uav].forecast_time != view.time) return nullptr;
  return &memory_[uav].forecast;
}

EventTrigger::Memory& EventTrigger::memory_of(std::size_t uav) {
  if (memory_.size() <= uav) memory_.resize(uav + 1);
  return memory_[uav];
}

void EventTrigger::decided(const SimulationView& view, std::size_t i) {
  Memory& m = memory_of(i);
  m.known = true;
  m.snapshot_due = true;  // neighbours deciding at this instant broadcast their plans after it
  m.last_check = view.time;
  m.repulsed = view.uavs[i].repulsion.squaredNorm() > 0.0;
}

void EventTrigger::snapshot(const SimulationView& view, std::size_t i, Memory& m) const {
  m.snapshot_due = false;
  m.neighbours.clear();
  view.neighbours(i, view.scenario->r_comm, m.neighbours);
  m.neighbour_plans.clear();
  for (const std::size_t j : m.neighbours) m.neighbour_plans.push_back(view.uavs[j].plan);
}

bool EventTrigger::plans_moved(const SimulationView& view, const Memory& m, double until) const {
  const int n = std::max(2, config_.samples);
  for (std::size_t a = 0; a < m.neighbours.size(); ++a) {
    const ItaugTrajectory& now = view.uavs[m.neighbours[a]].plan;
    for (int g = 0; g <= n; g += n / 2) {  // now, halfway and at the waypoint time
      const double t = view.time + (until - view.time) * g / n;
      if ((now.position(t) - m.neighbour_plans[a].position(t)).norm() > config_.plan_change)
        return true;
    }
  }
  return false;
}

bool EventTrigger::due(const SimulationView& view, std::size_t i) {
  Memory& m = memory_of(i);
  const UavView& u = view.uavs[i];
  if (!m.known || u.goal.time - view.time < config_.quiet_time) return false;
  if (m.snapshot_due) {
    snapshot(view, i, m);
    return false;
  }
  if (view.time - m.last_check < config_.check_interval - 1e-9) return false;
  m.last_check = view.time;
  // The forecast first: the conflict check needs it and the decision an event asks for plans
  // against it, whichever event it is.
  m.forecast.predict(view, i, config_.samples, config_.give_way_by_index, &shared_);
  m.forecast_time = view.time;
  const bool repulsed = u.repulsion.squaredNorm() > 0.0;
  const bool newly_repulsed = repulsed && !m.repulsed;
  m.repulsed = repulsed;
  const bool event = newly_repulsed || plans_moved(view, m, u.goal.time) ||
                     !m.forecast.keeps(u.plan, view.scenario->r_safe + config_.conflict_margin,
                                       ForecastScope::kGivenWayTo);
  events_ += event ? 1 : 0;
  return event;
}

}  // namespace tau4d
