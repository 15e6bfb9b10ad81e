#include "tau4d/guidance/itaug_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

ItaugTrajectory::ItaugTrajectory(const KinematicState& start, const Waypoint& goal,
                                 const CouplingCoefficients& k, const DegeneracyGuard& guard)
    : start_time_(start.time), duration_(goal.time - start.time) {
  for (int i = 0; i < 3; ++i)
    axes_[static_cast<std::size_t>(i)] = plan_axis(start, goal, i, k[i], guard);
}

ItaugTrajectory::ItaugTrajectory(double start_time, double duration,
                                 const std::array<ItaugAxis, 3>& axes)
    : axes_(axes), start_time_(start_time), duration_(duration) {}

ItaugAxis ItaugTrajectory::plan_axis(const KinematicState& start, const Waypoint& goal, int axis,
                                     double k, const DegeneracyGuard& guard) {
  return {start.position[axis],
          start.velocity[axis],
          goal.position[axis],
          goal.velocity[axis],
          goal.time - start.time,
          k,
          guard};
}

KinematicState ItaugTrajectory::evaluate(double t) const {
  KinematicState state;
  state.time = t;
  const double tau = t - start_time_;
  for (int i = 0; i < 3; ++i) {
    const AxisSample s = axes_[static_cast<std::size_t>(i)].evaluate(tau);
    state.position[i] = s.position;
    state.velocity[i] = s.velocity;
    state.acceleration[i] = s.acceleration;
  }
  return state;
}

Vec3 ItaugTrajectory::position(double t) const {
  const double tau = t - start_time_;
  return {axes_[0].position(tau), axes_[1].position(tau), axes_[2].position(tau)};
}

Vec3 ItaugTrajectory::velocity(double t) const {
  const double tau = t - start_time_;
  return {axes_[0].velocity(tau), axes_[1].velocity(tau), axes_[2].velocity(tau)};
}

Vec3 ItaugTrajectory::jerk(double t) const {
  const double tau = t - start_time_;
  return {axes_[0].jerk(tau), axes_[1].jerk(tau), axes_[2].jerk(tau)};
}

double ItaugTrajectory::speed_bound() const {
  return per_axis_bound([](const ItaugAxis& axis) { return axis.max_abs_velocity(); });
}

bool ItaugTrajectory::speed_within(double v_max) const {
  return speed_bound() <= v_max || speed_max() <= v_max;
}

double ItaugTrajectory::acceleration_bound() const {
  return per_axis_bound([](const ItaugAxis& axis) { return axis.max_abs_acceleration(); });
}

bool ItaugTrajectory::acceleration_within(double a_max) const {
  return acceleration_bound() <= a_max || acceleration_max() <= a_max;
}

template <typename MaxAbs>
double ItaugTrajectory::per_axis_bound(MaxAbs max_abs) const {
  double sum = 0.0;
  for (const auto& axis : axes_) {
    const double m = max_abs(axis);
    sum += m * m;
  }
  return std::sqrt(sum);
}

template <typename Norm2>
double ItaugTrajectory::norm_max(Norm2 norm2, bool velocity_candidates) const {
  // Samples: a uniform grid plus every axis's own extremum times.
  constexpr int kGrid = 32;
  std::array<std::pair<double, double>, kGrid + 1 + 15> samples{};
  std::size_t count = 0;
  for (int g = 0; g <= kGrid; ++g) samples[count++].first = duration_ * g / kGrid;
  for (const auto& axis : axes_) {
    std::array<double, 5> times{};
    std::array<double, 4> vtimes{};
    const int n = velocity_candidates ? axis.velocity_candidate_times(vtimes)
                                      : axis.acceleration_candidate_times(times);
    for (int i = 0; i < n; ++i) {
      const double tau = velocity_candidates ? vtimes[static_cast<std::size_t>(i)]
                                             : times[static_cast<std::size_t>(i)];
      if (tau > 0.0 && tau < duration_) samples[count++].first = tau;
    }
  }
  std::sort(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(count));
  double best = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    samples[i].second = norm2(samples[i].first);
    best = std::max(best, samples[i].second);
  }
  // Golden-section refinement inside the bracket of each local maximum of the samples (the ends
  // included: a peak can sit between an end and its neighbour).
  constexpr double kInvPhi = 0.6180339887498949;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t prev = i > 0 ? i - 1 : 0, next = i + 1 < count ? i + 1 : i;
    if (samples[i].second < samples[prev].second || samples[i].second < samples[next].second)
      continue;
    double lo = samples[prev].first, hi = samples[next].first;
    double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
    double f1 = norm2(x1), f2 = norm2(x2);
    for (int it = 0; it < 24; ++it) {
      if (f1 > f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - kInvPhi * (hi - lo), f1 = norm2(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + kInvPhi * (hi - lo), f2 = norm2(x2);
      }
    }
    best = std::max({best, f1, f2});
  }
  return std::sqrt(best);
}

double ItaugTrajectory::speed_max() const {
  return norm_max(
      [this](double tau) {
        const double vx = axes_[0].velocity(tau), vy = axes_[1].velocity(tau),
                     vz = axes_[2].velocity(tau);
        return vx * vx + vy * vy + vz * vz;
      },
      true);
}

double ItaugTrajectory::acceleration_max() const {
  return norm_max(
      [this](double tau) {
        const double ax = axes_[0].evaluate(tau).acceleration,
                     ay = axes_[1].evaluate(tau).acceleration,
                     az = axes_[2].evaluate(tau).acceleration;
        return ax * ax + ay * ay + az * az;
      },
      false);
}

CouplingCoefficients ItaugTrajectory::k() const {
  return {axes_[0].k(), axes_[1].k(), axes_[2].k()};
}

int ItaugTrajectory::fallback_axes() const {
  return static_cast<int>(std::count_if(axes_.begin(), axes_.end(), [](const ItaugAxis& a) {
    return a.mode() == AxisMode::kHermite;
  }));
}

}  // namespace tau4d
