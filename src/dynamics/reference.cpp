#include "tau4d/dynamics/reference.hpp"

#include <algorithm>
#include <stdexcept>

namespace tau4d {

SampledReference::SampledReference(std::vector<KinematicState> samples)
    : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("SampledReference: no samples");
}

KinematicState SampledReference::at(double t) const {
  if (t <= samples_.front().time) return samples_.front();
  if (t >= samples_.back().time) return samples_.back();
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double x, const KinematicState& s) { return x < s.time; });
  const KinematicState& b = *it;
  const KinematicState& a = *(it - 1);
  const double h = b.time - a.time;
  const double s = (t - a.time) / h;
  const double s2 = s * s, s3 = s2 * s;
  KinematicState out;
  out.time = t;
  // Hermite basis on [0, 1] and its derivatives.
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
               d11 = 3 * s2 - 2 * s;
  out.position = h00 * a.position + h10 * h * a.velocity + h01 * b.position + h11 * h * b.velocity;
  out.velocity = (d00 * a.position + d01 * b.position) / h + d10 * a.velocity + d11 * b.velocity;
  out.acceleration = (1 - s) * a.acceleration + s * b.acceleration;
  return out;
}

}  // namespace tau4d
