// Example 1: one UAV, one 4D goal. A hovering UAV at (1, 2, 3) must be at (14, 15, 16) moving
// at 1 m/s east exactly at t = 20 s. The I-tau-G law (paper Eqs. 4–6) with k = 0.3 per axis
// gives the trajectory in closed form; we print it every 2 s and check the arrival.
#include <cstdio>

#include "tau4d/guidance/itaug_trajectory.hpp"

int main() {
  using namespace tau4d;
  KinematicState start;
  start.position = {1, 2, 3};
  const Waypoint goal{20.0, {14, 15, 16}, {1, 0, 0}};
  const ItaugTrajectory trajectory(start, goal, CouplingCoefficients::Constant(0.3));
  std::printf("  t [s]      x      y      z    |v| [m/s]\n");
  for (int i = 0; i <= 10; ++i) {
    const KinematicState s = trajectory.evaluate(2.0 * i);
    std::printf("%7.1f %6.2f %6.2f %6.2f %8.3f\n", s.time, s.position.x(), s.position.y(),
                s.position.z(), s.velocity.norm());
  }
  const KinematicState end = trajectory.evaluate(goal.time);
  const double position_error = (end.position - goal.position).norm();
  const double velocity_error = (end.velocity - goal.velocity).norm();
  std::printf("arrival errors: %.1e m, %.1e m/s; max speed %.3f m/s\n", position_error,
              velocity_error, trajectory.speed_max());
  return position_error < 1e-9 && velocity_error < 1e-9 ? 0 : 1;
}
