#include "tau4d/sim/apf.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

double repulsion_magnitude(double distance, double r_safe, double r_avoid, const ApfParams& apf) {
  if (distance >= r_avoid) return 0.0;
  const double gap = std::max(distance - r_safe, 0.0);
  const double edge = r_avoid - r_safe;
  return std::max(0.0,
                  apf.zeta / (gap * gap + apf.epsilon) - apf.zeta / (edge * edge + apf.epsilon));
}

namespace {
/// Adds F(d)·n̂ for a source at `away` = p − source, at surface distance d = |away| − radius.
void add_push(Vec3& force, const Vec3& away, double radius, double r_safe, double r_avoid,
              double edge_term, const ApfParams& apf) {
  const double reach = r_avoid + radius;
  const double dist2 = away.squaredNorm();
  if (dist2 >= reach * reach) return;
  const double norm = std::sqrt(dist2);
  const double gap = std::max(norm - radius - r_safe, 0.0);
  const double magnitude = apf.zeta / (gap * gap + apf.epsilon) - edge_term;
  if (magnitude <= 0.0) return;
  if (norm > 0.0)
    force += (magnitude / norm) * away;
  else
    force.z() += magnitude;  // coincident: push up, a fixed deterministic direction
}
}  // namespace

Vec3 repulsion(const Vec3& position, std::span<const Vec3> others,
               std::span<const Sphere> obstacles, double r_safe, double r_avoid,
               const ApfParams& apf) {
  const double edge = r_avoid - r_safe;
  const double edge_term = apf.zeta / (edge * edge + apf.epsilon);
  Vec3 force = Vec3::Zero();
  for (const Vec3& q : others) add_push(force, position - q, 0.0, r_safe, r_avoid, edge_term, apf);
  for (const Sphere& s : obstacles)
    add_push(force, position - s.center, s.radius, r_safe, r_avoid, edge_term, apf);
  return force;
}

Vec3 wall_repulsion(const Vec3& p, const Box& space, const ApfParams& apf) {
  Vec3 push = Vec3::Zero();
  if (apf.wall_range <= 0.0) return push;
  const double edge_term = apf.zeta / (apf.wall_range * apf.wall_range + apf.epsilon);
  auto magnitude = [&](double d) {
    if (d >= apf.wall_range) return 0.0;
    const double gap = std::max(d, 0.0);
    return apf.zeta / (gap * gap + apf.epsilon) - edge_term;
  };
  for (int a = 0; a < 3; ++a)
    push[a] = magnitude(p[a] - space.min[a]) - magnitude(space.max[a] - p[a]);
  return push;
}

Vec3 governed_repulsion(const Vec3& push, const Vec3& v, double v_max, const ApfParams& apf) {
  if (!apf.speed_governor) return push;
  const double speed = v.norm();
  const double band = apf.governor_band * v_max;
  if (speed <= 0.0 || speed < v_max - band) return push;
  const double along = push.dot(v) / speed;
  if (along <= 0.0) return push;
  const double keep = std::clamp((v_max - speed) / band, 0.0, 1.0);
  return push - ((1.0 - keep) * along / speed) * v;
}

}  // namespace tau4d
