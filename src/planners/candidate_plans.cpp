#include "tau4d/planners/candidate_plans.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tau4d {

void CandidatePlans::reset(const KinematicState& start, const Waypoint& goal,
                           const DegeneracyGuard& guard, int intervals) {
  start_ = start;
  goal_ = goal;
  guard_ = guard;
  intervals_ = std::max(1, intervals);
  used_.fill(0);
  plan_made_ = false;
  const double duration = goal.time - start.time;
  times_.resize(static_cast<std::size_t>(intervals_) + 1);
  taus_.resize(times_.size());
  for (int g = 0; g <= intervals_; ++g) {
    const auto at = static_cast<std::size_t>(g);
    times_[at] = start.time + duration * g / intervals_;  // as ItaugTrajectory's times
    taus_[at] = times_[at] - start.time;
  }
}

void CandidatePlans::select(const CouplingCoefficients& k) {
  for (std::size_t a = 0; a < 3; ++a) {
    std::vector<Axis>& known = axes_[a];
    const double k_axis = k[static_cast<int>(a)];
    std::size_t e = 0;
    while (e < used_[a] && known[e].k != k_axis) ++e;
    if (e == used_[a]) {
      if (known.size() == e) known.emplace_back();
      known[e].k = k_axis;
      known[e].law = ItaugTrajectory::plan_axis(start_, goal_, static_cast<int>(a), k_axis, guard_);
      known[e].position.assign(times_.size(), std::numeric_limits<double>::quiet_NaN());
      ++used_[a];
    }
    current_[a] = &known[e];  // a later select may grow `known`: it sets current_ again
  }
  plan_made_ = false;
}

const ItaugTrajectory& CandidatePlans::plan() {
  if (!plan_made_) {
    plan_ = ItaugTrajectory(start_.time, goal_.time - start_.time,
                            {current_[0]->law, current_[1]->law, current_[2]->law});
    plan_made_ = true;
  }
  return plan_;
}

}  // namespace tau4d
