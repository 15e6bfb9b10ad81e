#include "tau4d/sim/broadcast.hpp"

#include "tau4d/guidance/itaug_trajectory.hpp"

namespace tau4d {

Broadcast predict(const Scenario& sc, const Broadcast& last, std::uint32_t round, double t,
                  const DegeneracyGuard& guard) {
  Broadcast out = last;
  out.round = round;
  out.decision.reset();
  const std::vector<Waypoint>& waypoints = sc.uavs[last.uav].waypoints;
  KinematicState s = last.state;
  for (const Waypoint& w : waypoints) {
    if (w.time <= s.time + kInstantTolerance) continue;  // a leg already flown
    const ItaugTrajectory leg(s, w, last.k, guard);
    out.plan = {s, w, last.k};
    if (t < w.time - kInstantTolerance) {
      out.state = leg.evaluate(t);
      return out;
    }
    s = leg.evaluate(w.time);
    s.time = w.time;
  }
  s.time = t;  // past the last waypoint: it holds there
  out.state = s;
  return out;
}

bool same_plan(const PlanInputs& a, const PlanInputs& b) {
  return a.start.time == b.start.time && a.start.position == b.start.position &&
         a.start.velocity == b.start.velocity && a.goal.time == b.goal.time &&
         a.goal.position == b.goal.position && a.goal.velocity == b.goal.velocity && a.k == b.k;
}

}  // namespace tau4d
