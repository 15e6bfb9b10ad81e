#include "tau4d/plan/plan_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "tau4d/core/parallel.hpp"
#include "tau4d/core/spatial_grid.hpp"
#include "tau4d/plan/hermite_segment.hpp"
#include "tau4d/problem/assignment.hpp"

namespace tau4d {

std::string_view to_string(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kSeparation:
      return "separation";
    case ViolationKind::kClearance:
      return "clearance";
    case ViolationKind::kVMax:
      return "v_max";
    case ViolationKind::kAMax:
      return "a_max";
    case ViolationKind::kVMin:
      return "v_min";
    case ViolationKind::kJMax:
      return "j_max";
    case ViolationKind::kSpace:
      return "space";
    case ViolationKind::kArrival:
      return "arrival";
    case ViolationKind::kKinematics:
      return "kinematics";
    case ViolationKind::kMissingUav:
      return "missing_uav";
    case ViolationKind::kSamples:
      return "samples";
    case ViolationKind::kAssignment:
      return "assignment";
  }
  return "unknown";
}

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kViolations:
      return "violations";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

int CheckReport::count(ViolationKind kind) const {
  return static_cast<int>(std::count_if(violations.begin(), violations.end(),
                                        [&](const Violation& v) { return v.kind == kind; }));
}

std::string violation_summary(const CheckReport& report) {
  std::string out;
  for (const ViolationKind k : kViolationKinds) {
    const int n = report.count(k);
    if (n == 0) continue;
    if (!out.empty()) out += ", ";
    out += std::string(to_string(k)) + " " + std::to_string(n);
  }
  return out;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Keeps, per UAV and quantity, the worst breach of one limit: `excess` orders the breaches.
class WorstBreaches {
 public:
  void offer(const Violation& v, double excess) {
    auto [it, fresh] = worst_.try_emplace(v.quantity, v, excess);
    if (!fresh && excess > it->second.second) it->second = {v, excess};
  }
  void flush_into(std::vector<Violation>& out) {
    for (auto& [q, ve] : worst_) out.push_back(ve.first);
    worst_.clear();
  }

 private:
  std::map<std::string, std::pair<Violation, double>> worst_;
};

bool finite_state(const KinematicState& s) {
  return std::isfinite(s.time) && s.position.allFinite() && s.velocity.allFinite() &&
         s.acceleration.allFinite();
}

/// What one sample step says about the motion, derived from its two samples alone.
struct StepMotion {
  double h = 0.0;                ///< s
  HermiteSegment segment;        ///< the interpolant
  Vec3 mean_velocity;            ///< Δp/h: any motion over the step has this mean velocity
  Vec3 mean_acceleration;        ///< Δv/h: any motion over the step reaches it (in the hull)
  double position_rounding = 0;  ///< m, what the sampled positions' roundoff may move Δp by
  double velocity_rounding = 0;  ///< m/s, likewise for Δv

  static StepMotion of(const KinematicState& a, const KinematicState& b) {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    StepMotion m;
    m.h = b.time - a.time;
    m.segment = HermiteSegment::between(a, b);
    m.mean_velocity = (b.position - a.position) / m.h;
    m.mean_acceleration = (b.velocity - a.velocity) / m.h;
    m.position_rounding = 4.0 * eps * (a.position.norm() + b.position.norm());
    m.velocity_rounding = 4.0 * eps * (a.velocity.norm() + b.velocity.norm());
    return m;
  }
  [[nodiscard]] bool finite() const {
    bool ok = mean_velocity.allFinite() && mean_acceleration.allFinite();
    for (const Vec3& c : segment.ctrl) ok = ok && c.allFinite();
    for (const Vec3& c : segment.velocity_ctrl()) ok = ok && c.allFinite();
    return ok && std::isfinite(position_rounding / (h * h));
  }
};

/// Samples usable for every other check: at least two, finite, strictly increasing in time by at
/// least `min_sample_step`, and every quantity derived from a step (Hermite control points, mean
/// velocity, mean and interpolated acceleration) finite.
bool check_samples(const PlannedUav& u, const CheckOptions& o, std::vector<Violation>& out) {
  auto bad = [&](std::string what, double time, double value) {
    out.push_back({ViolationKind::kSamples, u.id, "", std::move(what), time, 0.0, value});
    return false;
  };
  if (u.samples.size() < 2) return bad("sample count", 0.0, static_cast<double>(u.samples.size()));
  for (std::size_t k = 0; k < u.samples.size(); ++k) {
    const KinematicState& s = u.samples[k];
    if (!finite_state(s))
      return bad("non-finite sample " + std::to_string(k), std::isfinite(s.time) ? s.time : 0.0,
                 0.0);
    if (k == 0) continue;
    const KinematicState& p = u.samples[k - 1];
    if (!(s.time - p.time >= o.min_sample_step)) {
      return bad("sample " + std::to_string(k) + " less than min_sample_step after the previous",
                 s.time, s.time - p.time);
    }
    const StepMotion m = StepMotion::of(p, s);
    if (!m.finite())
      return bad("non-finite motion derived from step " + std::to_string(k), p.time, 0.0);
  }
  return true;
}

HermiteSegment segment(const PlannedUav& u, std::size_t k) {
  const KinematicState& a = u.samples[k];
  const KinematicState& b = u.samples[k + 1];
  return HermiteSegment::between(a, b);
}

/// The Hermite state at time t (t inside the sampled span).
std::pair<Vec3, Vec3> state_at(const PlannedUav& u, double t) {
  const auto it = std::upper_bound(u.samples.begin(), u.samples.end(), t,
                                   [](double x, const KinematicState& s) { return x < s.time; });
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - u.samples.begin(), 1)) - 1;
  k = std::min(k, u.samples.size() - 2);
  const HermiteSegment seg = segment(u, k);
  return {seg.position(t), seg.velocity(t)};
}

double time_slack(double t) { return 1e-9 * std::max(1.0, std::abs(t)); }

/// The start state and every waypoint, at their times, within the arrival tolerance.
void check_prescribed(const PlannedUav& u, const UavSpec& spec, const CheckOptions& o,
                      CheckReport& r) {
  const double first = u.samples.front().time, last = u.samples.back().time;
  auto covered = [&](double t, const std::string& what) {
    if (t >= first - time_slack(t) && t <= last + time_slack(t)) return true;
    r.violations.push_back({ViolationKind::kSamples, u.id, "", what + " outside the sampled span",
                            t, 0.0, t < first ? first - t : t - last});
    return false;
  };
  auto compare = [&](const std::string& what, double t, const Vec3& p, const Vec3& v) {
    if (!covered(t, what)) return;
    const auto [pp, pv] = state_at(u, std::clamp(t, first, last));
    const double pe = (pp - p).norm(), ve = (pv - v).norm();
    r.arrival_position_error_max = std::max(r.arrival_position_error_max, pe);
    r.arrival_velocity_error_max = std::max(r.arrival_velocity_error_max, ve);
    if (!(pe <= o.arrival_tolerance)) {
      r.violations.push_back(
          {ViolationKind::kArrival, u.id, "", what + ".position", t, o.arrival_tolerance, pe});
    }
    if (!(ve <= o.arrival_tolerance)) {
      r.violations.push_back(
          {ViolationKind::kArrival, u.id, "", what + ".velocity", t, o.arrival_tolerance, ve});
    }
  };
  if (std::abs(first - spec.start.time) > time_slack(spec.start.time)) {
    r.violations.push_back({ViolationKind::kSamples, u.id, "",
                            "first sample time against start.time", first, spec.start.time, first});
  } else {
    compare("start", spec.start.time, spec.start.position, spec.start.velocity);
  }
  for (std::size_t w = 0; w < spec.waypoints.size(); ++w) {
    const Waypoint& wp = spec.waypoints[w];
    compare("waypoints[" + std::to_string(w) + "]", wp.time, wp.position, wp.velocity);
  }
  const double end = spec.waypoints.empty() ? first : spec.waypoints.back().time;
  if (last > end + time_slack(end)) {
    r.violations.push_back({ViolationKind::kSamples, u.id, "",
                            "samples beyond the last waypoint time", last, end, last});
  }
}

/// Exact per-axis range of one cubic Bézier coordinate (endpoints and derivative roots).
std::pair<double, double> axis_range(const HermiteSegment& seg, int axis) {
  const double p0 = seg.ctrl[0][axis], p1 = seg.ctrl[1][axis], p2 = seg.ctrl[2][axis],
               p3 = seg.ctrl[3][axis];
  double lo = std::min(p0, p3), hi = std::max(p0, p3);
  if (std::min({p1, p2}) >= lo && std::max({p1, p2}) <= hi) return {lo, hi};
  // B'(s)/3 = a s² + b s + c with a = p3 − 3p2 + 3p1 − p0, b = 2(p2 − 2p1 + p0), c = p1 − p0.
  const double a = p3 - 3 * p2 + 3 * p1 - p0, b = 2 * (p2 - 2 * p1 + p0), c = p1 - p0;
  auto at = [&](double s) {
    const double u = 1 - s;
    return u * u * u * p0 + 3 * u * u * s * p1 + 3 * u * s * s * p2 + s * s * s * p3;
  };
  auto take = [&](double s) {
    if (s > 0.0 && s < 1.0) lo = std::min(lo, at(s)), hi = std::max(hi, at(s));
  };
  if (std::abs(a) < 1e-14 * (std::abs(b) + std::abs(c) + 1e-300)) {
    if (b != 0.0) take(-c / b);
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      take((-b + sq) / (2 * a));
      take((-b - sq) / (2 * a));
    }
  }
  return {lo, hi};
}

/// Whether `value` breaks `limit` (relative slack `tol`, absolute `floor`): NaN breaks it.
bool above(double value, double limit, double tol, double floor = 0.0) {
  return !(value <= limit * (1 + tol) + floor);
}

/// v_max, v_min and the stated a_max at each sample.
void check_sample_limits(const PlannedUav& u, const Scenario& sc, const CheckOptions& o,
                         WorstBreaches& worst, CheckReport& r) {
  for (const KinematicState& s : u.samples) {
    const double v = s.velocity.norm();
    r.speed_max = std::max(r.speed_max, v);
    r.speed_min = std::min(r.speed_min, v);
    if (above(v, sc.v_max, o.limit_tolerance))
      worst.offer({ViolationKind::kVMax, u.id, "", "speed", s.time, sc.v_max, v}, v - sc.v_max);
    if (sc.v_min && v < *sc.v_min * (1 - o.limit_tolerance)) {
      worst.offer({ViolationKind::kVMin, u.id, "", "speed", s.time, *sc.v_min, v}, *sc.v_min - v);
    }
    if (!u.has_acceleration) continue;
    const double a = s.acceleration.norm();
    r.acceleration_max = std::max(r.acceleration_max, a);
    if (sc.a_max && above(a, *sc.a_max, o.limit_tolerance)) {
      worst.offer({ViolationKind::kAMax, u.id, "", "acceleration", s.time, *sc.a_max, a},
                  a - *sc.a_max);
    }
  }
}

/// Speed on one step: the interpolant's extrema, and the mean speed ‖Δp‖/h that any motion over
/// the step reaches somewhere.
void check_step_speed(const PlannedUav& u, const StepMotion& m, const Scenario& sc,
                      const CheckOptions& o, WorstBreaches& worst, CheckReport& r) {
  const double t0 = m.segment.t0;
  const double vlim_interp = sc.v_max * (1 + o.interpolant_tolerance);
  const auto vctrl = m.segment.velocity_ctrl();
  const NormExtremum vmax = max_norm(vctrl, 1e-9 * sc.v_max, vlim_interp);
  r.speed_max = std::max(r.speed_max, vmax.value);
  if (above(vmax.value, sc.v_max, o.interpolant_tolerance)) {
    worst.offer({ViolationKind::kVMax, u.id, "", "interpolated speed", t0 + vmax.s * m.h, sc.v_max,
                 vmax.value},
                vmax.value - sc.v_max);
  }
  const double mean_speed = m.mean_velocity.norm();
  if (above(mean_speed, sc.v_max, o.limit_tolerance, m.position_rounding / m.h)) {
    worst.offer(
        {ViolationKind::kVMax, u.id, "", "mean speed of a sample step", t0, sc.v_max, mean_speed},
        mean_speed - sc.v_max);
  }
  if (!sc.v_min) return;
  const double floor = *sc.v_min * (1 - o.interpolant_tolerance);
  const NormExtremum vmin = min_norm(vctrl, Vec3::Zero(), 1e-9 * *sc.v_min, floor);
  r.speed_min = std::min(r.speed_min, vmin.value);
  if (vmin.value < floor) {
    worst.offer({ViolationKind::kVMin, u.id, "", "interpolated speed", t0 + vmin.s * m.h, *sc.v_min,
                 vmin.value},
                *sc.v_min - vmin.value);
  }
}

/// a_max on one step, as conditions every motion through the two samples must meet, whatever
/// the plan states: the mean acceleration ‖Δv‖/h is reached somewhere, and since
/// Δp − h(v0 + v1)/2 = ½∫a(s)(h − 2s)ds, the step needs an acceleration of at least
/// 4‖Δp − h(v0 + v1)/2‖/h² (a jump the velocities cannot explain within a_max).
void check_step_acceleration(const PlannedUav& u, std::size_t k, const StepMotion& m,
                             const Scenario& sc, const CheckOptions& o, WorstBreaches& worst,
                             CheckReport& r) {
  const double t0 = m.segment.t0;
  const double mean_acc = m.mean_acceleration.norm();
  r.acceleration_max = std::max(r.acceleration_max, mean_acc);
  if (!sc.a_max) return;
  if (above(mean_acc, *sc.a_max, o.limit_tolerance, m.velocity_rounding / m.h)) {
    worst.offer({ViolationKind::kAMax, u.id, "", "mean acceleration between samples", t0, *sc.a_max,
                 mean_acc},
                mean_acc - *sc.a_max);
  }
  const KinematicState& s0 = u.samples[k];
  const KinematicState& s1 = u.samples[k + 1];
  const Vec3 step = s1.position - s0.position;
  const double mismatch = (step - 0.5 * m.h * (s0.velocity + s1.velocity)).norm();
  const double needed = 4.0 * mismatch / (m.h * m.h);
  const double rounding = 4.0 * (m.position_rounding + m.h * m.velocity_rounding) / (m.h * m.h);
  if (above(needed, *sc.a_max, o.limit_tolerance, rounding)) {
    worst.offer({ViolationKind::kAMax, u.id, "", "acceleration the position step needs", t0,
                 *sc.a_max, needed},
                needed - *sc.a_max);
  }
}

/// j_max on one step's stated accelerations (Δa/h).
void check_step_stated_jerk(const PlannedUav& u, std::size_t k, const Scenario& sc,
                            const CheckOptions& o, WorstBreaches& worst) {
  const KinematicState& s0 = u.samples[k];
  const KinematicState& s1 = u.samples[k + 1];
  const double jerk = (s1.acceleration - s0.acceleration).norm() / (s1.time - s0.time);
  if (above(jerk, *sc.j_max, o.limit_tolerance)) {
    worst.offer({ViolationKind::kJMax, u.id, "", "jerk between samples", s0.time, *sc.j_max, jerk},
                jerk - *sc.j_max);
  }
}

/// j_max from the sampled velocities of two consecutive steps. The mean acceleration Δv/h of a
/// step equals, per axis, the acceleration at some instant of it (mean value theorem), so for a
/// motion whose jerk stays within j_max, ‖Δ(Δv/h)‖ ≤ √3·j_max·(h₁ + h₂), whatever it states.
void check_velocity_jerk(const PlannedUav& u, const StepMotion& a, const StepMotion& b,
                         const Scenario& sc, const CheckOptions& o, WorstBreaches& worst) {
  const double span = a.h + b.h;
  const double jerk = (b.mean_acceleration - a.mean_acceleration).norm() / (std::sqrt(3.0) * span);
  const double rounding = (a.velocity_rounding / a.h + b.velocity_rounding / b.h) / span;
  if (above(jerk, *sc.j_max, o.limit_tolerance, rounding)) {
    worst.offer({ViolationKind::kJMax, u.id, "", "jerk from sampled velocities", b.segment.t0,
                 *sc.j_max, jerk},
                jerk - *sc.j_max);
  }
}

/// Kinematic consistency of one step: the position step against the stated velocities.
void check_step_kinematics(const PlannedUav& u, std::size_t k, const StepMotion& m,
                           const CheckOptions& o, WorstBreaches& worst) {
  const KinematicState& s0 = u.samples[k];
  const KinematicState& s1 = u.samples[k + 1];
  const Vec3 step = s1.position - s0.position;
  const double mismatch = (step - 0.5 * m.h * (s0.velocity + s1.velocity)).norm();
  double a_bound = m.mean_acceleration.norm();
  if (u.has_acceleration)
    a_bound = std::max({a_bound, s0.acceleration.norm(), s1.acceleration.norm()});
  const double allowed = o.kinematic_floor + 1e-12 * s0.position.norm() +
                         o.kinematic_factor * a_bound * m.h * m.h / 4.0;
  if (!(mismatch <= allowed)) {
    worst.offer({ViolationKind::kKinematics, u.id, "", "position step against velocities", s0.time,
                 allowed, mismatch},
                mismatch / allowed);
  }
}

/// The space box on one step's interpolant (exact per-axis range of the cubic).
void check_step_space(const PlannedUav& u, const StepMotion& m, const Scenario& sc,
                      WorstBreaches& worst) {
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = axis_range(m.segment, a);
    const double slack = 1e-9 * std::max(1.0, sc.space.max[a] - sc.space.min[a]);
    const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
    if (!(lo >= sc.space.min[a] - slack)) {
      worst.offer({ViolationKind::kSpace, u.id, "", std::string(axis) + " below space.min",
                   m.segment.t0, sc.space.min[a], lo},
                  sc.space.min[a] - lo);
    }
    if (!(hi <= sc.space.max[a] + slack)) {
      worst.offer({ViolationKind::kSpace, u.id, "", std::string(axis) + " above space.max",
                   m.segment.t0, sc.space.max[a], hi},
                  hi - sc.space.max[a]);
    }
  }
}

/// Speed, acceleration, jerk, speed floor, space and kinematic consistency of one UAV, judged on
/// the motion the samples imply, not on what the plan states about it.
void check_motion(const PlannedUav& u, const Scenario& sc, const CheckOptions& o, CheckReport& r) {
  WorstBreaches worst;
  check_sample_limits(u, sc, o, worst, r);
  std::optional<StepMotion> previous;
  for (std::size_t k = 0; k + 1 < u.samples.size(); ++k) {
    const StepMotion m = StepMotion::of(u.samples[k], u.samples[k + 1]);
    check_step_speed(u, m, sc, o, worst, r);
    check_step_acceleration(u, k, m, sc, o, worst, r);
    if (sc.j_max && u.has_acceleration) check_step_stated_jerk(u, k, sc, o, worst);
    if (sc.j_max && previous) check_velocity_jerk(u, *previous, m, sc, o, worst);
    check_step_kinematics(u, k, m, o, worst);
    check_step_space(u, m, sc, worst);
    previous = m;
  }
  worst.flush_into(r.violations);
}

/// Axis-aligned bounds of a track's control points per time window, to skip far pairs at once.
struct TrackBounds {
  double t0 = 0.0, width = 1.0;
  std::vector<Vec3> lo, hi;  ///< per window; empty windows have lo > hi
  [[nodiscard]] double gap(const TrackBounds& o, std::size_t w) const {
    if (w >= lo.size() || w >= o.lo.size()) return kInf;
    if ((lo[w].array() > hi[w].array()).any() || (o.lo[w].array() > o.hi[w].array()).any())
      return kInf;
    const Vec3 d = (lo[w] - o.hi[w]).cwiseMax(o.lo[w] - hi[w]).cwiseMax(0.0);
    return d.norm();
  }
};

TrackBounds bounds_of(const PlannedUav& u, double t0, double width, std::size_t windows) {
  TrackBounds b{t0, width, std::vector<Vec3>(windows, Vec3::Constant(kInf)),
                std::vector<Vec3>(windows, Vec3::Constant(-kInf))};
  for (std::size_t k = 0; k + 1 < u.samples.size(); ++k) {
    const HermiteSegment seg = segment(u, k);
    const auto w0 = static_cast<std::size_t>(std::max(0.0, std::floor((seg.t0 - t0) / width)));
    const auto w1 = std::min(windows - 1, static_cast<std::size_t>(std::max(
                                              0.0, std::floor((seg.t0 + seg.h - t0) / width))));
    for (std::size_t w = w0; w <= w1 && w < windows; ++w) {
      for (const Vec3& c : seg.ctrl) {
        b.lo[w] = b.lo[w].cwiseMin(c);
        b.hi[w] = b.hi[w].cwiseMax(c);
      }
    }
  }
  return b;
}

/// The minimum distance of two tracks over their common span, pruned above `threshold`.
NormExtremum pair_minimum(const PlannedUav& a, const PlannedUav& b, const TrackBounds& ba,
                          const TrackBounds& bb, double threshold, double tol) {
  NormExtremum best{kInf, 0.0};
  const double t_lo = std::max(a.samples.front().time, b.samples.front().time);
  const double t_hi = std::min(a.samples.back().time, b.samples.back().time);
  if (!(t_hi > t_lo)) return best;
  std::size_t i = 0, j = 0;
  while (i + 1 < a.samples.size() && a.samples[i + 1].time <= t_lo) ++i;
  while (j + 1 < b.samples.size() && b.samples[j + 1].time <= t_lo) ++j;
  double t = t_lo;
  while (t < t_hi && i + 1 < a.samples.size() && j + 1 < b.samples.size()) {
    const double t_next = std::min({a.samples[i + 1].time, b.samples[j + 1].time, t_hi});
    const auto w = static_cast<std::size_t>(std::max(0.0, std::floor((t - ba.t0) / ba.width)));
    const auto w_end =
        static_cast<std::size_t>(std::max(0.0, std::floor((t_next - ba.t0) / ba.width)));
    const double limit = std::min(best.value, threshold);
    bool near = false;
    for (std::size_t v = w; v <= w_end && !near; ++v) near = ba.gap(bb, v) < limit;
    if (near && t_next > t) {
      HermiteSegment sa = segment(a, i), sb = segment(b, j);
      if (t > sa.t0 || t_next < sa.t0 + sa.h) sa = sa.restricted(t, t_next);
      if (t > sb.t0 || t_next < sb.t0 + sb.h) sb = sb.restricted(t, t_next);
      const auto rel = sa.minus(sb);
      const NormExtremum m = min_norm(rel, Vec3::Zero(), tol, limit);
      if (m.value < best.value) best = {m.value, t + m.s * (t_next - t)};
    }
    t = t_next;
    if (i + 1 < a.samples.size() && a.samples[i + 1].time <= t) ++i;
    if (j + 1 < b.samples.size() && b.samples[j + 1].time <= t) ++j;
  }
  return best;
}

/// Below this distance (m) minima are measured exactly among nearby pairs only; when nothing
/// comes that close, every pair is measured.
double near_cutoff(const Scenario& sc) { return std::max(3.0 * sc.r_safe, 10.0); }

/// One time window's boxes, as a broad phase sees them: the centre and half-diagonal of each
/// track's box, and which tracks have a box there at all.
struct WindowBoxes {
  std::vector<Vec3> centres;
  std::vector<double> half;
  std::vector<std::size_t> active;  ///< ascending
};

WindowBoxes window_boxes(const std::vector<TrackBounds>& bounds, std::size_t w) {
  WindowBoxes b{std::vector<Vec3>(bounds.size(), Vec3::Constant(kInf)),
                std::vector<double>(bounds.size(), kInf),
                {}};
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (w >= bounds[i].lo.size() || (bounds[i].lo[w].array() > bounds[i].hi[w].array()).any())
      continue;
    const Vec3 extent = bounds[i].hi[w] - bounds[i].lo[w];
    b.centres[i] = bounds[i].lo[w] + 0.5 * extent;
    b.half[i] = 0.5 * extent.norm();
    b.active.push_back(i);
  }
  return b;
}

/// The pairs (i < j) whose boxes come within `cutoff` in window `w`. The boxes' centres go into a
/// uniform grid (docs/DESIGN.md "Scale"): two boxes within `cutoff` have centres within their
/// half-diagonals plus `cutoff`, so each box looks only at the cells around it, O(N) per window at
/// a bounded density on any formation. A box far larger than the typical one (or one whose centre
/// overflows) is compared with every box instead, so that it does not widen every cell.
void window_pairs(const std::vector<TrackBounds>& bounds, std::size_t w, double cutoff,
                  std::vector<std::pair<std::size_t, std::size_t>>& out) {
  const WindowBoxes b = window_boxes(bounds, w);
  if (b.active.size() < 2) return;
  std::vector<double> halves;
  for (const std::size_t i : b.active) halves.push_back(b.half[i]);
  std::nth_element(halves.begin(), halves.begin() + halves.size() / 2, halves.end());
  const double large = std::max(4.0 * halves[halves.size() / 2], cutoff);
  std::vector<char> gridded(bounds.size(), 0);
  double half_max = 0.0;
  for (const std::size_t i : b.active) {
    gridded[i] = b.half[i] <= large && b.centres[i].allFinite() ? 1 : 0;
    if (gridded[i]) half_max = std::max(half_max, b.half[i]);
  }
  auto offer = [&](std::size_t i, std::size_t j) {
    if (bounds[i].gap(bounds[j], w) < cutoff) out.emplace_back(std::min(i, j), std::max(i, j));
  };
  SpatialGrid grid;
  grid.build(b.centres, gridded, 2.0 * half_max + cutoff);
  std::vector<std::size_t> found;
  for (const std::size_t i : b.active) {
    if (gridded[i]) {
      found.clear();
      const double reach = b.half[i] + half_max + cutoff;
      grid.query(b.centres[i], reach * (1.0 + 1e-12) + 1e-12, found);
      for (const std::size_t j : found) {
        if (j > i) offer(i, j);
      }
    } else {
      for (const std::size_t j : b.active) {
        if (j != i && (gridded[j] || j > i)) offer(i, j);
      }
    }
  }
}

/// Pairs (i < j, ascending) whose tracks' boxes come within `cutoff` in some time window.
std::vector<std::pair<std::size_t, std::size_t>> near_pairs(const std::vector<TrackBounds>& bounds,
                                                            std::size_t windows, double cutoff) {
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> per_window(windows);
  parallel_for(windows, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t w = begin; w < end; ++w) window_pairs(bounds, w, cutoff, per_window[w]);
  });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& found : per_window) pairs.insert(pairs.end(), found.begin(), found.end());
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

/// The smallest distance of the pairs at eight instants of each pair's common span: an upper
/// bound on their continuous minimum.
double sampled_upper_bound(const std::vector<const PlannedUav*>& uavs,
                           const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<double> closest(pairs.size(), kInf);
  parallel_for(pairs.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const PlannedUav& a = *uavs[pairs[p].first];
      const PlannedUav& b = *uavs[pairs[p].second];
      const double t_lo = std::max(a.samples.front().time, b.samples.front().time);
      const double t_hi = std::min(a.samples.back().time, b.samples.back().time);
      if (!(t_hi >= t_lo)) continue;
      for (int k = 0; k <= 7; ++k) {
        const double t = t_lo + (t_hi - t_lo) * k / 7.0;
        closest[p] = std::min(closest[p], (state_at(a, t).first - state_at(b, t).first).norm());
      }
    }
  });
  return closest.empty() ? kInf : *std::min_element(closest.begin(), closest.end());
}

/// The exact minimum distance over every pair when none comes within `cutoff`: the pairs within
/// a reach that doubles until one of them comes closer than it (a pair outside the reach is at
/// least that far apart at every instant), or every pair once the reach takes them all in. On a
/// formation whose UAVs all keep more than `cutoff` apart this measures the neighbours, not the
/// N²/2 pairs.
double farther_minimum(const std::vector<const PlannedUav*>& uavs,
                       const std::vector<TrackBounds>& bounds, std::size_t windows, double cutoff,
                       const CheckOptions& o) {
  const std::size_t all = uavs.size() * (uavs.size() - 1) / 2;
  for (double reach = 2.0 * cutoff; std::isfinite(reach); reach *= 2.0) {
    const auto pairs = near_pairs(bounds, windows, reach);
    if (pairs.size() == all) break;
    // Resolved exactly below the closest distance seen at a few instants (an upper bound on the
    // minimum), so that the far pairs are pruned at once.
    const double seen = sampled_upper_bound(uavs, pairs);
    const double threshold = std::min(reach, seen * (1.0 + 1e-9) + 1e-9);
    std::vector<double> minima(pairs.size(), kInf);
    parallel_for(pairs.size(), 16, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        const auto [i, j] = pairs[p];
        minima[p] =
            pair_minimum(*uavs[i], *uavs[j], bounds[i], bounds[j], threshold, o.geometry_tolerance)
                .value;
      }
    });
    const double nearest = minima.empty() ? kInf : *std::min_element(minima.begin(), minima.end());
    if (nearest < reach) return nearest;
  }
  double nearest = kInf;  // the reach holds every pair: each measured below the best so far
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    for (std::size_t j = i + 1; j < uavs.size(); ++j) {
      const NormExtremum m = pair_minimum(*uavs[i], *uavs[j], bounds[i], bounds[j],
                                          std::max(nearest, cutoff), o.geometry_tolerance);
      nearest = std::min(nearest, m.value);
    }
  }
  return nearest;
}

void check_separation(const std::vector<const PlannedUav*>& uavs,
                      const std::vector<TrackBounds>& bounds, std::size_t windows,
                      const Scenario& sc, const CheckOptions& o, CheckReport& r) {
  if (uavs.size() < 2) return;
  const double cutoff = std::max(near_cutoff(sc), sc.r_safe);
  const auto pairs = near_pairs(bounds, windows, cutoff);
  // Every pair is resolved exactly below `threshold`: R_safe, or the closest distance seen at a
  // few instants if that is larger (the true minimum lies at or below it, so it stays exact).
  const double seen = sampled_upper_bound(uavs, pairs);
  const double threshold = std::min(cutoff, std::max(sc.r_safe, seen * (1.0 + 1e-9) + 1e-9));
  std::vector<NormExtremum> minima(pairs.size());
  parallel_for(pairs.size(), 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const auto [i, j] = pairs[p];
      minima[p] =
          pair_minimum(*uavs[i], *uavs[j], bounds[i], bounds[j], threshold, o.geometry_tolerance);
    }
  });
  double nearest = kInf;
  for (const NormExtremum& m : minima) nearest = std::min(nearest, m.value);
  if (!(nearest < cutoff)) nearest = farther_minimum(uavs, bounds, windows, cutoff, o);
  r.min_separation = std::min(r.min_separation, nearest);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (minima[p].value < sc.r_safe) {
      const auto [i, j] = pairs[p];
      r.violations.push_back({ViolationKind::kSeparation, uavs[i]->id, uavs[j]->id, "distance",
                              minima[p].s, sc.r_safe, minima[p].value});
    }
  }
}

/// The obstacles whose surface the track's window boxes come within `cutoff` of (ascending).
std::vector<std::size_t> near_obstacles(const TrackBounds& b, const Scenario& sc,
                                        const SpatialGrid& index, double radius_max,
                                        double cutoff) {
  std::vector<std::size_t> out;
  for (std::size_t w = 0; w < b.lo.size(); ++w) {
    if ((b.lo[w].array() > b.hi[w].array()).any()) continue;
    const Vec3 centre = 0.5 * (b.lo[w] + b.hi[w]);
    const double half = 0.5 * (b.hi[w] - b.lo[w]).norm();
    const std::size_t first = out.size();
    index.query(centre, half + radius_max + cutoff, out);
    std::size_t kept = first;
    for (std::size_t k = first; k < out.size(); ++k) {
      const Sphere& s = sc.obstacles[out[k]];
      const Vec3 gap = (b.lo[w] - s.center).cwiseMax(s.center - b.hi[w]).cwiseMax(0.0);
      if (gap.norm() - s.radius < cutoff) out[kept++] = out[k];
    }
    out.resize(kept);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void check_clearance(const PlannedUav& u, const Scenario& sc, const std::vector<std::size_t>& near,
                     const CheckOptions& o, CheckReport& r) {
  for (const std::size_t ob : near) {
    const Sphere& s = sc.obstacles[ob];
    NormExtremum best{kInf, 0.0};
    for (std::size_t k = 0; k + 1 < u.samples.size(); ++k) {
      const HermiteSegment seg = segment(u, k);
      const double limit = std::min(best.value, std::max(r.min_clearance, sc.r_safe) + s.radius);
      const NormExtremum m = min_norm(seg.ctrl, s.center, o.geometry_tolerance, limit);
      if (m.value < best.value) best = {m.value, seg.t0 + m.s * seg.h};
    }
    const double c = best.value - s.radius;
    r.min_clearance = std::min(r.min_clearance, c);
    if (c < sc.r_safe) {
      r.violations.push_back({ViolationKind::kClearance, u.id,
                              "obstacles[" + std::to_string(ob) + "]", "surface distance", best.s,
                              sc.r_safe, c});
    }
  }
}

/// The scenario with the plan's stated goal assignment applied, where it is a permutation of
/// interchangeable UAVs (same start and waypoint times); otherwise the scenario as it is, and the
/// reasons in `r` (every UAV is then checked against its own goals).
Scenario assigned(const PlanData& plan, const Scenario& sc, CheckReport& r) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) index.emplace(sc.uavs[i].id, i);
  std::vector<std::size_t> goals_of(sc.uavs.size());
  for (std::size_t i = 0; i < goals_of.size(); ++i) goals_of[i] = i;
  std::vector<char> stated(sc.uavs.size(), 0), taken(sc.uavs.size(), 0);
  const std::size_t before = r.violations.size();
  auto reject = [&](const std::string& uav, const std::string& other, std::string why) {
    r.violations.push_back({ViolationKind::kAssignment, uav, other, std::move(why), 0, 0, 0});
  };
  for (const auto& [uav, waypoint_set] : plan.assignment) {
    const auto a = index.find(uav);
    const bool in_range =
        waypoint_set >= 0 && static_cast<std::size_t>(waypoint_set) < sc.uavs.size();
    const auto b = static_cast<std::size_t>(in_range ? waypoint_set : 0);
    const std::string goals = in_range ? sc.uavs[b].id : std::to_string(waypoint_set);
    if (a == index.end() || !in_range) {
      reject(uav, goals, "names a UAV or a waypoint set the scenario lacks");
    } else if (stated[a->second]++ || taken[b]++) {
      reject(uav, goals, "not a permutation (a UAV or a waypoint set listed twice)");
    } else if (!interchangeable(sc.uavs[a->second], sc.uavs[b])) {
      reject(uav, goals, "exchanges goals with different start or waypoint times");
    } else {
      goals_of[a->second] = b;
    }
  }
  for (std::size_t i = 0; i < goals_of.size() && r.violations.size() == before; ++i) {
    if (!stated[i] && taken[i]) reject(sc.uavs[i].id, "", "its goals are taken but it has none");
  }
  if (r.violations.size() != before) return sc;
  return with_assignment(sc, goals_of);
}

}  // namespace

namespace {

/// Folds one UAV's partial report into the whole.
void merge_into(CheckReport& r, CheckReport&& part) {
  for (Violation& v : part.violations) r.violations.push_back(std::move(v));
  r.min_separation = std::min(r.min_separation, part.min_separation);
  r.min_clearance = std::min(r.min_clearance, part.min_clearance);
  r.speed_max = std::max(r.speed_max, part.speed_max);
  r.acceleration_max = std::max(r.acceleration_max, part.acceleration_max);
  r.speed_min = std::min(r.speed_min, part.speed_min);
  r.arrival_position_error_max =
      std::max(r.arrival_position_error_max, part.arrival_position_error_max);
  r.arrival_velocity_error_max =
      std::max(r.arrival_velocity_error_max, part.arrival_velocity_error_max);
}

/// One UAV of the plan: its scenario UAV, whether its samples can be checked, and what was found
/// before that.
struct PlanEntry {
  const PlannedUav* uav = nullptr;
  std::size_t spec = 0;
  bool usable = false;
  CheckReport part;
};

std::vector<PlanEntry> entries_of(const PlanData& plan, const Scenario& sc, const CheckOptions& o,
                                  std::vector<char>& seen) {
  std::unordered_map<std::string, std::size_t> scenario_index;
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) scenario_index.emplace(sc.uavs[i].id, i);
  std::vector<PlanEntry> entries;
  for (const PlannedUav& u : plan.uavs) {
    PlanEntry e;
    e.uav = &u;
    const auto it = scenario_index.find(u.id);
    if (it == scenario_index.end()) {
      e.part.violations.push_back(
          {ViolationKind::kMissingUav, u.id, "", "in the plan but not in the scenario", 0, 0, 0});
    } else if (seen[it->second]++) {
      e.part.violations.push_back(
          {ViolationKind::kMissingUav, u.id, "", "listed twice in the plan", 0, 0, 0});
    } else {
      e.spec = it->second;
      e.usable = check_samples(u, o, e.part.violations);
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

std::vector<Violation> sample_problems(const PlanData& plan, const CheckOptions& o) {
  std::vector<Violation> out;
  for (const PlannedUav& u : plan.uavs) check_samples(u, o, out);
  return out;
}

CheckReport check_plan(const PlanData& plan, const Scenario& scenario, const CheckOptions& o) {
  CheckReport r;
  std::optional<Scenario> reassigned;
  if (!plan.assignment.empty()) reassigned = assigned(plan, scenario, r);
  const Scenario& sc = reassigned ? *reassigned : scenario;
  std::vector<char> seen(sc.uavs.size(), 0);
  std::vector<PlanEntry> entries = entries_of(plan, sc, o, seen);
  double t0 = kInf, t1 = -kInf;
  for (const PlanEntry& e : entries) {
    if (!e.usable) continue;
    t0 = std::min(t0, e.uav->samples.front().time);
    t1 = std::max(t1, e.uav->samples.back().time);
  }
  const double width = t1 > t0 ? std::max(1e-3, (t1 - t0) / 64.0) : 1.0;
  const std::size_t windows =
      t1 > t0 ? static_cast<std::size_t>(std::floor((t1 - t0) / width)) + 1 : 1;
  std::vector<Vec3> centres;
  double radius_max = 0.0;
  for (const Sphere& s : sc.obstacles) {
    centres.push_back(s.center);
    radius_max = std::max(radius_max, s.radius);
  }
  SpatialGrid obstacle_index;
  obstacle_index.build(centres, {}, std::max(1.0, 2.0 * radius_max + near_cutoff(sc)));
  const double cutoff = std::max(near_cutoff(sc), sc.r_safe);
  std::vector<TrackBounds> bounds(entries.size());
  parallel_for(entries.size(), 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      PlanEntry& e = entries[k];
      if (!e.usable) continue;
      bounds[k] = bounds_of(*e.uav, t0, width, windows);
      check_prescribed(*e.uav, sc.uavs[e.spec], o, e.part);
      check_motion(*e.uav, sc, o, e.part);
      const auto near = near_obstacles(bounds[k], sc, obstacle_index, radius_max, cutoff);
      check_clearance(*e.uav, sc, near, o, e.part);
    }
  });
  std::vector<const PlannedUav*> usable;
  std::vector<TrackBounds> usable_bounds;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (entries[k].usable) {
      usable.push_back(entries[k].uav);
      usable_bounds.push_back(std::move(bounds[k]));
    }
    merge_into(r, std::move(entries[k].part));
  }
  if (!sc.obstacles.empty() && !(r.min_clearance < cutoff)) {  // nothing near: measure them all
    std::vector<std::size_t> all(sc.obstacles.size());
    for (std::size_t ob = 0; ob < all.size(); ++ob) all[ob] = ob;
    for (const PlannedUav* u : usable) check_clearance(*u, sc, all, o, r);
  }
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    if (!seen[i]) {
      const double t = sc.uavs[i].start.time;
      r.violations.push_back({ViolationKind::kMissingUav, sc.uavs[i].id, "",
                              "in the scenario but not in the plan", t, 0, 0});
    }
  }
  check_separation(usable, usable_bounds, windows, sc, o, r);
  return r;
}

}  // namespace tau4d
