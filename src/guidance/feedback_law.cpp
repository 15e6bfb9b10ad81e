#include "tau4d/guidance/feedback_law.hpp"

#include <cmath>
#include <limits>

namespace tau4d {

double feedback_acceleration(double position, double velocity, double goal_position,
                             double goal_velocity, double time_to_go, double k,
                             const DegeneracyGuard& guard) {
  const double T = time_to_go;
  const double e = goal_position - goal_velocity * T - position;
  const double edot = goal_velocity - velocity;
  const AxisLaw law = classify_axis(e, edot, T, k, guard);
  if (law.mode == AxisMode::kTrivial) return 0.0;
  if (law.mode == AxisMode::kHermite) return 6.0 * e / (T * T) + 4.0 * edot / T;
  const double kk = law.k;
  return -(1.0 - kk) * edot * edot / e + 2.0 * edot / T + 2.0 * e / (kk * T * T);
}

Vec3 feedback_acceleration(const Vec3& position, const Vec3& velocity, const Waypoint& goal,
                           double time_to_go, const CouplingCoefficients& k,
                           const DegeneracyGuard& guard) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    out[i] = feedback_acceleration(position[i], velocity[i], goal.position[i], goal.velocity[i],
                                   time_to_go, k[i], guard);
  }
  return out;
}

}  // namespace tau4d
