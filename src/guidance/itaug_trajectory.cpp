#include "tau4d/guidance/itaug_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

ItaugTrajectory::ItaugTrajectory(const KinematicState& start, const Waypoint& goal,
                                 const CouplingCoefficients& k, const DegeneracyGuard& guard)
    : start_time_(start.time), duration_(goal.time - start.time) {
  for (int i = 0; i < 3; ++i) {
    axes_[static_cast<std::size_t>(i)] = ItaugAxis(start.position[i], start.velocity[i],
                                                   goal.position[i], goal.velocity[i], duration_,
                                                   k[i], guard);
  }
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

double ItaugTrajectory::speed_bound() const {
  double sum = 0.0;
  for (const auto& axis : axes_) {
    const double m = axis.max_abs_velocity();
    sum += m * m;
  }
  return std::sqrt(sum);
}

bool ItaugTrajectory::speed_within(double v_max) const {
  return speed_bound() <= v_max || speed_max() <= v_max;
}

template <typename Norm2>
double ItaugTrajectory::norm_max(Norm2 norm2, bool velocity_candidates) const {
  constexpr int kGrid = 32;
  double best_tau = 0.0;
  double best = norm2(0.0);
  auto consider = [&](double tau) {
    const double value = norm2(tau);
    if (value > best) {
      best = value;
      best_tau = tau;
    }
  };
  for (int g = 1; g <= kGrid; ++g) consider(duration_ * g / kGrid);
  for (const auto& axis : axes_) {
    if (velocity_candidates) {
      std::array<double, 4> times{};
      const int n = axis.velocity_candidate_times(times);
      for (int i = 0; i < n; ++i) consider(times[static_cast<std::size_t>(i)]);
    } else {
      std::array<double, 5> times{};
      const int n = axis.acceleration_candidate_times(times);
      for (int i = 0; i < n; ++i) consider(times[static_cast<std::size_t>(i)]);
    }
  }
  // Golden-section refinement on the bracket of one grid cell either side of the best sample.
  const double h = duration_ / kGrid;
  double lo = std::max(0.0, best_tau - h), hi = std::min(duration_, best_tau + h);
  constexpr double kInvPhi = 0.6180339887498949;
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

CouplingCoefficients ItaugTrajectory::k() const { return {axes_[0].k(), axes_[1].k(), axes_[2].k()}; }

int ItaugTrajectory::fallback_axes() const {
  return static_cast<int>(std::count_if(axes_.begin(), axes_.end(), [](const ItaugAxis& a) {
    return a.mode() == AxisMode::kHermite;
  }));
}

}  // namespace tau4d
