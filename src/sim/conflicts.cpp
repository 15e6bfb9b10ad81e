#include "tau4d/sim/conflicts.hpp"

#include <algorithm>
#include <cmath>

#include "tau4d/core/status.hpp"

namespace tau4d {

double min_separation_of_tracks(const std::vector<KinematicState>& a,
                                const std::vector<KinematicState>& b, double* when) {
  double best = kInfinity;
  std::size_t j = 0;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    while (j < b.size() && b[j].time < a[i].time - 1e-9) ++j;
    if (j + 1 >= b.size()) break;
    if (std::abs(b[j].time - a[i].time) > 1e-9 || std::abs(b[j + 1].time - a[i + 1].time) > 1e-9)
      continue;
    const double d = min_distance_moving_points(a[i].position, a[i + 1].position, b[j].position,
                                                b[j + 1].position);
    if (d < best) {
      best = d;
      if (when != nullptr) *when = a[i].time;
    }
  }
  return best;
}

double min_clearance_segment(const Vec3& p0, const Vec3& p1, const Sphere& sphere) {
  return min_distance_moving_points(p0, p1, sphere.center, sphere.center) - sphere.radius;
}

}  // namespace tau4d
