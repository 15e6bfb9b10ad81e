#include "tau4d/guidance/itaug_axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tau4d {

double feasible_k_cap(double rho, double velocity_gap, double duration) {
  if (rho * velocity_gap >= 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 * std::abs(rho) / (std::abs(velocity_gap) * duration);
}

double project_k(double k, double rho, double velocity_gap, double duration) {
  const double cap = feasible_k_cap(rho, velocity_gap, duration);
  return std::isfinite(cap) ? std::min(k, (1.0 - 1e-6) * cap) : k;
}

AxisLaw classify_axis(double rho, double dv, double T, double k, const DegeneracyGuard& guard) {
  if (std::abs(rho) <= guard.trivial_tol && std::abs(dv) * T <= guard.trivial_tol) {
    return {AxisMode::kTrivial, k, 0.0};
  }
  // Judged at the requested k, before the feasibility cap.
  const double a = rho != 0.0 ? k * dv * T / rho : std::numeric_limits<double>::infinity();
  if (!(a >= guard.a_min) || !std::isfinite(a)) return {AxisMode::kHermite, k, 0.0};
  if (a > 0.0) {
    // Opening gap: σ peaks at s = a/(2(1+a)) with σ_max = (2 + a)²/(4(1 + a)).
    // σ_max = 1 + x with x = a²/(4(1 + a)); since ln(1 + x) ≤ x, the log is needed only near the
    // limit.
    const double x = a * a / (4.0 * (1.0 + a));
    const double limit = k * std::log(guard.excursion_max);
    if (x > limit && !(std::log1p(x) <= limit)) return {AxisMode::kHermite, k, 0.0};
    return {AxisMode::kItaug, k, a};
  }
  const double kk = project_k(k, rho, dv, T);
  if (kk < guard.k_floor) return {AxisMode::kHermite, k, 0.0};
  return {AxisMode::kItaug, kk, kk * dv * T / rho};
}

ItaugAxis::ItaugAxis(double x0, double v0, double x_goal, double v_goal, double duration, double k,
                     const DegeneracyGuard& guard)
    : x_goal_(x_goal), v_goal_(v_goal), duration_(duration), k_(k) {
  const double T = duration;
  rho_ = x_goal - x0 - v_goal * T;
  const double dv = v_goal - v0;
  const AxisLaw law = classify_axis(rho_, dv, T, k, guard);
  mode_ = law.mode;
  if (mode_ == AxisMode::kTrivial) return;
  if (mode_ == AxisMode::kHermite) {
    // Cubic matching (x0, v0) at τ = 0 and (x_goal, v_goal) at τ = T.
    const double dx = x_goal - x0;
    h0_ = x0;
    h1_ = v0;
    h2_ = (3.0 * dx - T * (2.0 * v0 + v_goal)) / (T * T);
    h3_ = (-2.0 * dx + T * (v0 + v_goal)) / (T * T * T);
    return;
  }
  k_ = law.k;
  capped_ = k_ < k;
  a_ = law.a;
  mode_ = AxisMode::kItaug;
  n_minus_2_ = 1.0 / k_ - 2.0;
  one_plus_a_ = 1.0 + a_;
  c_ = (1.0 - k_) / k_;
  vel_gain_ = rho_ / (k_ * T);
  acc_gain_ = rho_ / (k_ * T * T);
}

AxisSample ItaugAxis::evaluate(double tau) const {
  tau = std::clamp(tau, 0.0, duration_);
  const double moving_target = x_goal_ + v_goal_ * (tau - duration_);
  switch (mode_) {
    case AxisMode::kTrivial:
      return {moving_target, v_goal_, 0.0};
    case AxisMode::kHermite:
      return {h0_ + tau * (h1_ + tau * (h2_ + tau * h3_)),
              h1_ + tau * (2.0 * h2_ + 3.0 * tau * h3_), 2.0 * h2_ + 6.0 * tau * h3_};
    case AxisMode::kItaug:
      break;
  }
  const double s = tau / duration_;
  const double sigma = std::max(0.0, (1.0 - s) * (1.0 + one_plus_a_ * s));
  const double dsigma = a_ - 2.0 * one_plus_a_ * s;
  const double p = std::pow(sigma, n_minus_2_);  // σ^{n−2}
  const double p1 = p * sigma;                   // σ^{n−1}
  return {moving_target - rho_ * p1 * sigma, v_goal_ - vel_gain_ * p1 * dsigma,
          -acc_gain_ * p * (c_ * dsigma * dsigma - 2.0 * one_plus_a_ * sigma)};
}

double ItaugAxis::position(double tau) const {
  if (mode_ != AxisMode::kItaug) return evaluate(tau).position;
  tau = std::clamp(tau, 0.0, duration_);
  const double moving_target = x_goal_ + v_goal_ * (tau - duration_);
  const double s = tau / duration_;
  const double sigma = std::max(0.0, (1.0 - s) * (1.0 + one_plus_a_ * s));
  const double p1 = std::pow(sigma, n_minus_2_) * sigma;  // σ^{n−1}, as evaluate() forms it
  return moving_target - rho_ * p1 * sigma;
}

double ItaugAxis::velocity(double tau) const {
  if (mode_ != AxisMode::kItaug) return evaluate(tau).velocity;
  const double s = std::clamp(tau, 0.0, duration_) / duration_;
  const double sigma = std::max(0.0, (1.0 - s) * (1.0 + one_plus_a_ * s));
  const double dsigma = a_ - 2.0 * one_plus_a_ * s;
  return v_goal_ - vel_gain_ * std::pow(sigma, n_minus_2_ + 1.0) * dsigma;
}

double ItaugAxis::jerk(double tau) const {
  if (mode_ == AxisMode::kTrivial) return 0.0;
  if (mode_ == AxisMode::kHermite) return 6.0 * h3_;
  const double s = std::clamp(tau, 0.0, duration_) / duration_;
  const double sigma = std::max(0.0, (1.0 - s) * (1.0 + one_plus_a_ * s));
  const double dsigma = a_ - 2.0 * one_plus_a_ * s;
  const double bracket = n_minus_2_ * dsigma * dsigma - 6.0 * one_plus_a_ * sigma;
  return -acc_gain_ * c_ / duration_ * std::pow(sigma, n_minus_2_ - 1.0) * dsigma * bracket;
}

namespace {
/// Roots in (0, 1) of c·σ'² + σσ'' = 0: s* = [a ± (a + 2)·r] / (2(1 + a)), r = 1/√(2c + 1) (§1.4).
int interior_roots(double a, double r, double* out) {
  int count = 0;
  if (a == -1.0) return 0;
  for (const double sign : {-1.0, 1.0}) {
    const double s = (a + sign * (a + 2.0) * r) / (2.0 * (1.0 + a));
    if (s > 0.0 && s < 1.0) out[count++] = s;
  }
  return count;
}
}  // namespace

int ItaugAxis::velocity_candidate_times(std::array<double, 4>& times) const {
  times.fill(-1.0);
  int count = 0;
  times[count++] = 0.0;
  times[count++] = duration_;
  if (mode_ == AxisMode::kHermite) {
    if (h3_ != 0.0) {
      const double t = -h2_ / (3.0 * h3_);
      if (t > 0.0 && t < duration_) times[count++] = t;
    }
  } else if (mode_ == AxisMode::kItaug) {
    double s[2];
    const int n = interior_roots(a_, std::sqrt(k_ / (2.0 - k_)), s);
    for (int i = 0; i < n; ++i) times[count++] = s[i] * duration_;
  }
  return count;
}

int ItaugAxis::acceleration_candidate_times(std::array<double, 5>& times) const {
  times.fill(-1.0);
  int count = 0;
  times[count++] = 0.0;
  times[count++] = duration_;
  if (mode_ != AxisMode::kItaug) return count;  // Hermite acceleration is linear in τ
  if (one_plus_a_ != 0.0) {
    const double s_flat = a_ / (2.0 * one_plus_a_);  // σ' = 0
    if (s_flat > 0.0 && s_flat < 1.0) times[count++] = s_flat * duration_;
  }
  double s[2];
  const int n = interior_roots(a_, std::sqrt(3.0 * k_ / (2.0 - k_)), s);
  for (int i = 0; i < n; ++i) times[count++] = s[i] * duration_;
  return count;
}

double ItaugAxis::max_abs_velocity() const {
  std::array<double, 4> times{};
  const int n = velocity_candidate_times(times);
  double best = 0.0;
  for (int i = 0; i < n; ++i) best = std::max(best, std::abs(velocity(times[i])));
  return best;
}

double ItaugAxis::max_abs_acceleration() const {
  std::array<double, 5> times{};
  const int n = acceleration_candidate_times(times);
  double best = 0.0;
  for (int i = 0; i < n; ++i) best = std::max(best, std::abs(evaluate(times[i]).acceleration));
  return best;
}

}  // namespace tau4d
