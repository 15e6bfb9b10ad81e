#include "tau4d/planners/maql_shield.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/sim/conflicts.hpp"

namespace tau4d {

namespace {
/// Segments of a candidate plan in the shield's obstacle check (checked in continuous time).
constexpr int kObstacleIntervals = 20;
}  // namespace

bool MaqlShield::within_limits(const SimulationView& view, std::size_t i, CandidatePlans& samples) {
  // Cheapest and most often failing first: a sensed obstacle on the way, then the speed, then
  // the acceleration (each of those samples the plan some 50 times).
  if (!clear_of_obstacles(view, i, samples)) return false;  // from the samples: no plan made
  const ItaugTrajectory& plan = samples.plan();
  return plan.speed_within(view.scenario->v_max) &&
         (!view.scenario->a_max || plan.acceleration_within(*view.scenario->a_max)) &&
         above_v_min(*view.scenario, plan);
}

void MaqlShield::sense_obstacles(const SimulationView& view, std::size_t i) {
  const Scenario& sc = *view.scenario;
  sensed_.clear();
  for (const Sphere& o : sc.obstacles) {
    if (clearance(view.uavs[i].state.position, o) <= sc.r_avoid) sensed_.push_back(o);
  }
}

bool MaqlShield::clear_of_obstacles(const SimulationView& view, std::size_t i,
                                    CandidatePlans& samples) {
  if (sensed_.empty()) return true;
  const double needed = view.scenario->r_safe + config_.shield_margin;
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

bool MaqlShield::inside_obstacle_margin(const SimulationView& view, std::size_t i) const {
  const Vec3& here = view.uavs[i].state.position;
  const double needed = view.scenario->r_safe + config_.shield_margin;
  return std::any_of(sensed_.begin(), sensed_.end(),
                     [&](const Sphere& o) { return clearance(here, o) < needed; });
}

bool MaqlShield::above_v_min(const Scenario& sc, const ItaugTrajectory& plan) {
  if (!sc.v_min) return true;
  constexpr int kSpeedSamples = 40;
  for (int g = 0; g <= kSpeedSamples; ++g) {
    if (plan.velocity(plan.start_time() + plan.duration() * g / kSpeedSamples).norm() < *sc.v_min)
      return false;
  }
  return true;
}

CandidatePlans::Entries MaqlShield::entries_of(const Vec3& u) {
  return {path_.add(0, config_.k_of(u[0])), path_.add(1, config_.k_of(u[1])),
          path_.add(2, config_.k_of(u[2]))};
}

/// The shield's candidates in order: the policy's wire, the other wires by π (then by value),
/// then the points of a 3×3×3 grid of the action box nearest to the policy's choice. At a
/// re-decision (`current`: the action flown) all but the policy's wire come nearest to the
/// current action first: the smallest change that clears the neighbours.
const std::vector<MaqlShield::Candidate>& MaqlShield::candidates(const WireSet& wires_,
                                                                 const Candidate& policy,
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
void MaqlShield::nearest_first(std::vector<Candidate>& candidates, std::size_t from,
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
std::size_t MaqlShield::shielded_wire(const SimulationView& view, std::size_t i, WireSet& wires_,
                                      std::size_t first,
                                      const std::function<const NeighbourForecast*()>& forecast_of,
                                      const Vec3* current) {
  sense_obstacles(view, i);
  // Every candidate's first segment starts there: none can keep the clearance.
  if (inside_obstacle_margin(view, i)) return first;
  const NeighbourForecast* forecast = forecast_of ? forecast_of() : nullptr;
  const bool want_clear = forecast != nullptr && !forecast->empty();
  const double needed = view.scenario->r_safe + config_.events.conflict_margin;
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
  const std::vector<Candidate>& list = candidates(wires_, policy, current);
  for (auto c = list.begin() + 1; c != list.end(); ++c) {
    if (judge(*c)) return take(*c);
  }
  return best ? take(*best) : first;
}

}  // namespace tau4d
