#include "tau4d/world/apf.hpp"

#include <algorithm>

namespace tau4d {

double repulsion_magnitude(double distance, double r_safe, double r_avoid, const ApfParams& apf) {
  if (distance >= r_avoid) return 0.0;
  const double gap = std::max(distance - r_safe, 0.0);
  const double edge = r_avoid - r_safe;
  return std::max(0.0, apf.zeta / (gap * gap + apf.epsilon) - apf.zeta / (edge * edge + apf.epsilon));
}

namespace {
void add_push(Vec3& force, const Vec3& away, double magnitude) {
  if (magnitude <= 0.0) return;
  const double norm = away.norm();
  if (norm > 0.0) force += (magnitude / norm) * away;
  else force.z() += magnitude;  // coincident: push up, a fixed deterministic direction
}
}  // namespace

Vec3 repulsion(const Vec3& position, std::span<const Vec3> others, std::span<const Sphere> obstacles,
               double r_safe, double r_avoid, const ApfParams& apf) {
  Vec3 force = Vec3::Zero();
  for (const Vec3& q : others) {
    const Vec3 away = position - q;
    const double d = away.norm();
    if (d < r_avoid) add_push(force, away, repulsion_magnitude(d, r_safe, r_avoid, apf));
  }
  for (const Sphere& s : obstacles) {
    const Vec3 away = position - s.center;
    const double d = away.norm() - s.radius;
    if (d < r_avoid) add_push(force, away, repulsion_magnitude(d, r_safe, r_avoid, apf));
  }
  return force;
}

}  // namespace tau4d
