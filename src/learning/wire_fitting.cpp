#include "tau4d/learning/wire_fitting.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

namespace {
double max_value(std::span<const double> f) { return *std::max_element(f.begin(), f.end()); }
}  // namespace

double wire_q(std::span<const Vec3> u, std::span<const double> f, const Vec3& action,
              const WireFitParams& params) {
  const double f_max = max_value(f);
  double S = 0.0, N = 0.0;
  for (std::size_t m = 0; m < u.size(); ++m) {
    const double w =
        1.0 / ((action - u[m]).squaredNorm() + params.smoothing * (f_max - f[m]) + params.epsilon);
    S += w;
    N += f[m] * w;
  }
  return N / S;
}

double wire_q_gradient(std::span<const Vec3> u, std::span<const double> f, const Vec3& action,
                       const WireFitParams& params, std::span<double> d_f, std::span<Vec3> d_u) {
  const double f_max = max_value(f);
  const double c = params.smoothing;
  double S = 0.0, N = 0.0;
  for (std::size_t m = 0; m < u.size(); ++m) {
    const double d = (action - u[m]).squaredNorm() + c * (f_max - f[m]) + params.epsilon;
    S += 1.0 / d;
    N += f[m] / d;
  }
  for (std::size_t m = 0; m < u.size(); ++m) {
    const double d = (action - u[m]).squaredNorm() + c * (f_max - f[m]) + params.epsilon;
    const double denom = (d * S) * (d * S);
    d_f[m] = ((d + c * f[m]) * S - c * N) / denom;
    d_u[m] = 2.0 * (action - u[m]) * (f[m] * S - N) / denom;
  }
  return N / S;
}

double wire_update(std::span<Vec3> u, std::span<double> f, const Vec3& action, double target,
                   const WireFitParams& params, const WireUpdateParams& update) {
  std::vector<double> d_f(u.size());
  std::vector<Vec3> d_u(u.size());
  double error = 0.0;
  for (int it = 0; it < update.iterations; ++it) {
    const double q = wire_q_gradient(u, f, action, params, d_f, d_u);
    error = target - q;
    if (std::abs(error) < update.tolerance) break;
    double norm2 = 0.0;
    for (std::size_t m = 0; m < u.size(); ++m) norm2 += d_f[m] * d_f[m] + d_u[m].squaredNorm();
    if (!(norm2 > 0.0)) break;
    const double scale = update.step * error / norm2;
    for (std::size_t m = 0; m < u.size(); ++m) {
      f[m] += scale * d_f[m];
      u[m] = (u[m] + scale * d_u[m]).cwiseMax(-1.0).cwiseMin(1.0);
    }
  }
  return std::abs(target - wire_q(u, f, action, params));
}

}  // namespace tau4d
