#include "tau4d/world/conflicts.hpp"

#include <algorithm>

namespace tau4d {

double min_distance_moving_points(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  const Vec3 r0 = a0 - b0;
  const Vec3 dr = (a1 - a0) - (b1 - b0);
  const double dd = dr.squaredNorm();
  const double s = dd > 0.0 ? std::clamp(-r0.dot(dr) / dd, 0.0, 1.0) : 0.0;
  return (r0 + s * dr).norm();
}

double min_clearance_segment(const Vec3& p0, const Vec3& p1, const Sphere& sphere) {
  return min_distance_moving_points(p0, p1, sphere.center, sphere.center) - sphere.radius;
}

}  // namespace tau4d
