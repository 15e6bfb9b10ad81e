#include "tau4d/planners/priority_plan.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "tau4d/core/parallel.hpp"
#include "tau4d/plan/hermite_segment.hpp"

namespace tau4d {

namespace {

constexpr double kDefaultK = 0.3;
constexpr std::size_t kChunk = 16;  // segments per bounding box of a track

/// A flight as the check sees it: Hermite segments between its samples, boxed in chunks.
class Track {
 public:
  Track() = default;
  explicit Track(const std::vector<KinematicState>& samples) {
    for (std::size_t s = 0; s + 1 < samples.size(); ++s) {
      if (samples[s + 1].time - samples[s].time <= 0.0) continue;
      segments_.push_back(HermiteSegment::between(samples[s], samples[s + 1]));
    }
    for (std::size_t first = 0; first < segments_.size(); first += kChunk) {
      Chunk c{first, std::min(first + kChunk, segments_.size()), {}, {}};
      c.lo = c.hi = segments_[first].ctrl[0];
      for (std::size_t s = c.first; s < c.last; ++s) {
        for (const Vec3& p : segments_[s].ctrl) {
          c.lo = c.lo.cwiseMin(p);
          c.hi = c.hi.cwiseMax(p);
        }
      }
      chunks_.push_back(c);
      lo_ = chunks_.size() == 1 ? c.lo : lo_.cwiseMin(c.lo);
      hi_ = chunks_.size() == 1 ? c.hi : hi_.cwiseMax(c.hi);
    }
  }

  /// Whether the two flights come closer than `threshold` at any common instant.
  [[nodiscard]] bool comes_within(const Track& other, double threshold) const {
    if (chunks_.empty() || other.chunks_.empty()) return false;
    if ((other.lo_ - hi_).cwiseMax(lo_ - other.hi_).cwiseMax(0.0).norm() >= threshold) return false;
    std::size_t first = 0;  // the first of the other's chunks that may overlap a in time
    for (const Chunk& a : chunks_) {
      while (first < other.chunks_.size() && other.end(other.chunks_[first]) <= begin(a)) ++first;
      for (std::size_t j = first; j < other.chunks_.size(); ++j) {
        const Chunk& b = other.chunks_[j];
        if (other.begin(b) >= end(a)) break;
        const Vec3 gap = (b.lo - a.hi).cwiseMax(a.lo - b.hi).cwiseMax(0.0);
        if (gap.norm() >= threshold) continue;
        if (segments_within(a, other, b, threshold)) return true;
      }
    }
    return false;
  }

 private:
  struct Chunk {
    std::size_t first = 0, last = 0;
    Vec3 lo, hi;
  };
  [[nodiscard]] double begin(const Chunk& c) const { return segments_[c.first].t0; }
  [[nodiscard]] double end(const Chunk& c) const {
    const HermiteSegment& s = segments_[c.last - 1];
    return s.t0 + s.h;
  }

  [[nodiscard]] bool segments_within(const Chunk& a, const Track& other, const Chunk& b,
                                     double threshold) const {
    const Vec3 origin = Vec3::Zero();
    for (std::size_t i = a.first; i < a.last; ++i) {
      const HermiteSegment& p = segments_[i];
      for (std::size_t j = b.first; j < b.last; ++j) {
        const HermiteSegment& q = other.segments_[j];
        const double t0 = std::max(p.t0, q.t0), t1 = std::min(p.t0 + p.h, q.t0 + q.h);
        if (t1 <= t0) continue;
        const std::array<Vec3, 4> d = p.restricted(t0, t1).minus(q.restricted(t0, t1));
        if (min_norm(d, origin, 1e-4, threshold).value < threshold) return true;
      }
    }
    return false;
  }

  std::vector<HermiteSegment> segments_;
  std::vector<Chunk> chunks_;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();  ///< the box of every chunk
};

/// A candidate flight of one UAV: its waypoints (with at most one via-point added) and the k it
/// flies on each of their legs.
struct Flight {
  std::vector<Waypoint> waypoints;
  std::vector<CouplingCoefficients> k;
  bool via = false;
  double length = 0.0;  ///< m, of the polyline through its waypoints (the order of the family)
};

/// Each UAV flies, on each leg, the k its flight sets for that leg.
class ScriptedPolicy final : public DecisionPolicy {
 public:
  explicit ScriptedPolicy(std::vector<const Flight*> flights) : flights_(std::move(flights)) {}
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override {
    for (std::size_t d = 0; d < deciding.size(); ++d) {
      const Flight& f = *flights_[deciding[d]];
      const std::size_t leg = std::min(view.uavs[deciding[d]].leg, f.k.size() - 1);
      out[d].k = f.k[leg];
    }
  }

 private:
  std::vector<const Flight*> flights_;
};

double polyline_length(const Vec3& start, const std::vector<Waypoint>& waypoints) {
  double length = 0.0;
  Vec3 from = start;
  for (const Waypoint& w : waypoints) {
    length += (w.position - from).norm();
    from = w.position;
  }
  return length;
}

/// Two unit vectors orthogonal to `dir` (unit) and to each other, chosen deterministically.
std::pair<Vec3, Vec3> normal_basis(const Vec3& dir) {
  Eigen::Index smallest = 0;
  dir.cwiseAbs().minCoeff(&smallest);
  const Vec3 e1 = dir.cross(Vec3::Unit(smallest)).normalized();
  return {e1, dir.cross(e1)};
}

/// The via-points of one leg from (p0, t0) to waypoint w: beside the straight path at each offset
/// and direction, at each fraction of its length and time, and on the path passed early or late.
std::vector<Waypoint> via_points(const Scenario& sc, const Vec3& p0, double t0, const Waypoint& w,
                                 double dt, const PriorityOptions& o) {
  std::vector<Waypoint> out;
  const Vec3 chord = w.position - p0;
  const double length = chord.norm(), duration = w.time - t0;
  if (length < 1e-6) return out;
  const Vec3 dir = chord / length;
  const auto [e1, e2] = normal_basis(dir);
  auto add = [&](double along, double when, const Vec3& offset) {
    const double steps = std::round(when * duration / dt);
    const double t = t0 + steps * dt;
    if (t - t0 < kMinLegDuration || w.time - t < kMinLegDuration) return;
    const Vec3 p = p0 + along * chord + offset;
    if ((p - sc.space.min).minCoeff() < sc.r_safe || (sc.space.max - p).minCoeff() < sc.r_safe)
      return;
    for (const Sphere& s : sc.obstacles) {
      if (clearance(p, s) < 2.0 * sc.r_safe) return;
    }
    const double path = (p - p0).norm() + (w.position - p).norm();
    const double speed = std::min(1.5 * path / duration, 0.8 * sc.v_max);
    out.push_back({t, p, speed * dir});
  };
  for (const double f : o.fractions) {
    for (const double offset : o.offsets) {
      const double r = std::max(offset * length, 2.0 * sc.r_safe);
      for (int d = 0; d < o.directions; ++d) {
        const double a = 2.0 * std::numbers::pi * d / o.directions;
        add(f, f, r * (std::cos(a) * e1 + std::sin(a) * e2));
      }
    }
  }
  add(0.3, 0.5, Vec3::Zero());
  add(0.7, 0.5, Vec3::Zero());
  return out;
}

/// UAV u's family of flights, in the order they are tried: its preferred k and the k grid on the
/// straight legs, then every via-point of every leg at the preferred k, shortest first.
std::vector<Flight> flight_family(const Scenario& sc, const UavSpec& u,
                                  const CouplingCoefficients& preferred, double dt,
                                  const PriorityOptions& o) {
  const std::size_t legs = u.waypoints.size();
  std::vector<Flight> family;
  auto direct = [&](const CouplingCoefficients& k) {
    family.push_back({u.waypoints, std::vector<CouplingCoefficients>(legs, k), false, 0.0});
  };
  direct(preferred);
  for (const double k : o.k_grid) {
    if ((preferred - CouplingCoefficients::Constant(k)).cwiseAbs().maxCoeff() > 1e-12)
      direct(CouplingCoefficients::Constant(k));
  }
  const std::size_t first_via = family.size();
  for (std::size_t leg = 0; leg < legs && family.size() < o.max_flights; ++leg) {
    const Vec3 p0 = leg == 0 ? u.start.position : u.waypoints[leg - 1].position;
    const double t0 = leg == 0 ? u.start.time : u.waypoints[leg - 1].time;
    for (const Waypoint& via : via_points(sc, p0, t0, u.waypoints[leg], dt, o)) {
      if (family.size() >= o.max_flights) break;
      Flight f{u.waypoints, std::vector<CouplingCoefficients>(legs + 1, preferred), true, 0.0};
      f.waypoints.insert(f.waypoints.begin() + static_cast<std::ptrdiff_t>(leg), via);
      family.push_back(std::move(f));
    }
  }
  for (Flight& f : family) f.length = polyline_length(u.start.position, f.waypoints);
  std::stable_sort(family.begin() + static_cast<std::ptrdiff_t>(first_via), family.end(),
                   [](const Flight& a, const Flight& b) { return a.length < b.length; });
  if (family.size() > o.max_flights)
    family.erase(family.begin() + static_cast<std::ptrdiff_t>(o.max_flights), family.end());
  return family;
}

/// What every flight of a plan_by_priority() run is flown and judged with.
struct Context {
  const Scenario& sc;
  Scenario frame;  ///< sc without its UAVs: cheap to copy for a flight alone
  const SimulationConfig& cfg;
  const PriorityOptions& o;
  const CheckOptions& check;
  double threshold;  ///< m, R_safe + the separation margin
  std::span<const CouplingCoefficients> preferred;
  std::size_t budget;  ///< candidate flights the whole stage may fly
};

/// UAV i's family, made when its turn comes (one family at a time is held).
std::vector<Flight> family_of(const Context& c, std::size_t i) {
  const CouplingCoefficients k =
      i < c.preferred.size() ? c.preferred[i] : CouplingCoefficients::Constant(kDefaultK);
  return flight_family(c.sc, c.sc.uavs[i], k, c.cfg.sample_dt, c.o);
}

/// One UAV's candidate flown alone.
SimulationResult fly_alone(const Context& c, std::size_t i, const Flight& flight) {
  Scenario scripted = c.frame;
  scripted.uavs = {c.sc.uavs[i]};
  scripted.uavs[0].waypoints = flight.waypoints;
  ScriptedPolicy policy({&flight});
  return simulate(scripted, policy, c.cfg);
}

/// Whether UAV i's flight keeps, on its own, the limits, the space, its own waypoints and the
/// obstacle margin.
bool keeps_own_checks(const Context& c, std::size_t i, const SimulationResult& flown) {
  Scenario alone = c.frame;
  alone.uavs = {c.sc.uavs[i]};
  const PlanVerdict verdict = judge_plan(alone, flown, c.check);
  return verdict.check.ok() && verdict.check.min_clearance >= c.sc.r_safe + c.o.clearance_margin;
}

/// The flights of one pass through `order`: each UAV the first candidate of its family that keeps
/// its own checks and stays `threshold` from every flight already taken; failing that, the
/// candidate keeping its own checks that comes close to the fewest of them.
struct Pass {
  std::vector<Flight> flights;      ///< per UAV, the flight taken
  std::vector<std::size_t> unsafe;  ///< UAVs without a safe candidate, in order
  int candidates = 0;
};

/// What the passes share: the flights flown so far, and the UAVs no flight of whose family kept
/// their own checks (they fly their first candidate from then on).
struct Search {
  std::size_t spent = 0;
  std::vector<char> hopeless;
};

/// How many of the `taken` tracks `track` comes within `threshold` of (stops at `stop`).
int conflicts(const Track& track, const std::vector<Track>& tracks,
              const std::vector<std::size_t>& taken, double threshold, int stop) {
  int n = 0;
  for (const std::size_t j : taken) {
    if (track.comes_within(tracks[j], threshold) && ++n >= stop) break;
  }
  return n;
}

/// The first safe candidate of UAV i, tried in batches of a few in parallel (the choice is the
/// lowest safe index, whatever the thread count); else the least conflicting one.
std::size_t choose(const Context& c, std::size_t i, const std::vector<Flight>& family,
                   const std::vector<Track>& tracks, const std::vector<std::size_t>& taken,
                   Track& chosen, Search& search) {
  constexpr std::size_t kBatch = 4;
  std::size_t best = 0;
  int best_conflicts = std::numeric_limits<int>::max();
  const std::size_t tries =
      search.hopeless[i] ? 1 : std::min(family.size(), c.budget - std::min(c.budget, search.spent));
  bool any_own = false;
  for (std::size_t first = 0; first < tries; first += kBatch) {
    const std::size_t n = std::min(kBatch, tries - first);
    std::vector<Track> batch(n);
    std::vector<int> found(n, -1);  // -1: fails its own checks, or no fewer conflicts
    parallel_for(n, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t b = begin; b < end; ++b) {  // the cheaper test first
        const SimulationResult flown = fly_alone(c, i, family[first + b]);
        batch[b] = Track(flown.uavs.front().samples);
        const int n_conflicts = conflicts(batch[b], tracks, taken, c.threshold, best_conflicts);
        if (n_conflicts < best_conflicts && keeps_own_checks(c, i, flown)) found[b] = n_conflicts;
      }
    });
    search.spent += n;
    for (std::size_t b = 0; b < n; ++b) {
      any_own = any_own || found[b] >= 0;
      if (found[b] < 0 || found[b] >= best_conflicts) continue;
      best = first + b;
      best_conflicts = found[b];
      chosen = std::move(batch[b]);
      if (best_conflicts == 0) return best;
    }
  }
  if (best_conflicts == std::numeric_limits<int>::max()) {
    chosen = Track(fly_alone(c, i, family[0]).uavs.front().samples);
    ++search.spent;
  }
  if (!any_own && tries == family.size()) search.hopeless[i] = 1;
  return best;
}

Pass run_pass(const Context& c, const std::vector<std::size_t>& order, Search& search) {
  Pass pass;
  pass.flights.resize(c.sc.uavs.size());
  std::vector<Track> tracks(c.sc.uavs.size());
  std::vector<std::size_t> taken;
  for (const std::size_t i : order) {
    std::vector<Flight> family = family_of(c, i);
    Track chosen;
    const std::size_t before = search.spent;
    pass.flights[i] = std::move(family[choose(c, i, family, tracks, taken, chosen, search)]);
    pass.candidates += static_cast<int>(search.spent - before);
    tracks[i] = std::move(chosen);
    if (conflicts(tracks[i], tracks, taken, c.threshold, 1) > 0) pass.unsafe.push_back(i);
    taken.push_back(i);
  }
  return pass;
}

/// The simulation settings the flights are flown with: the law alone, one decision per leg.
SimulationConfig scripted_config(const Scenario& sc, const SimulationConfig& config) {
  SimulationConfig cfg = config;
  cfg.repulsion = RepulsionMode::kFeatureOnly;
  double span = 0.0;
  for (const UavSpec& u : sc.uavs) span = std::max(span, u.waypoints.back().time - u.start.time);
  cfg.decision_interval = std::max(cfg.decision_interval, span + 1.0);
  return cfg;
}

}  // namespace

PlanOutcome plan_by_priority(const Scenario& sc, const SimulationConfig& config,
                             std::span<const CouplingCoefficients> preferred,
                             const PriorityOptions& options, const CheckOptions& check,
                             PrioritySummary* summary) {
  const SimulationConfig cfg = scripted_config(sc, config);
  const std::size_t budget = options.flights_per_uav * std::max<std::size_t>(1, sc.uavs.size());
  Context context{sc,        sc,    cfg, options, check, sc.r_safe + options.separation_margin,
                  preferred, budget};
  context.frame.uavs.clear();
  std::vector<std::size_t> order(sc.uavs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  PrioritySummary local;
  std::optional<Pass> best;
  Search search{0, std::vector<char>(sc.uavs.size(), 0)};
  for (int p = 0; p < std::max(1, options.passes) && search.spent < budget; ++p) {
    Pass pass = run_pass(context, order, search);
    local.passes = p + 1;
    local.candidates += pass.candidates;
    // The UAVs left unsafe go first next time, in the order they failed; the rest keep theirs.
    const std::vector<std::size_t> failed = pass.unsafe;
    if (!best || pass.unsafe.size() < best->unsafe.size()) best = std::move(pass);
    if (best->unsafe.empty()) break;
    std::vector<std::size_t> next(failed.begin(), failed.end());
    for (const std::size_t i : order) {
      if (std::find(failed.begin(), failed.end(), i) == failed.end()) next.push_back(i);
    }
    order = std::move(next);
  }
  Scenario scripted = sc;
  std::vector<const Flight*> flights;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    const Flight& f = best->flights[i];
    scripted.uavs[i].waypoints = f.waypoints;
    flights.push_back(&f);
    if (!f.via) continue;
    for (std::size_t w = 0; w < f.waypoints.size(); ++w) {
      if (w >= sc.uavs[i].waypoints.size() || f.waypoints[w].time != sc.uavs[i].waypoints[w].time) {
        local.via_points.push_back({sc.uavs[i].id, f.waypoints[w]});
        break;
      }
    }
  }
  for (const std::size_t i : best->unsafe) local.unsafe.push_back(sc.uavs[i].id);
  ScriptedPolicy policy(flights);
  PlanOutcome out;
  out.result = simulate(scripted, policy, cfg);
  out.verdict = judge_plan(sc, out.result, check);
  if (summary) *summary = local;
  return out;
}

}  // namespace tau4d
