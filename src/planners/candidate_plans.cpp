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

std::size_t CandidatePlans::entry(int axis, double k) {
  const auto a = static_cast<std::size_t>(axis);
  for (std::size_t e = 0; e < used_[a]; ++e) {
    if (axes_[a][e].k == k) return e;
  }
  return add(axis, k);
}

std::size_t CandidatePlans::add(int axis, double k) {
  const auto a = static_cast<std::size_t>(axis);
  std::vector<Axis>& known = axes_[a];
  const std::size_t e = used_[a]++;
  if (known.size() == e) known.emplace_back();
  known[e].k = k;
  known[e].planned = false;
  return e;
}

void CandidatePlans::select(const Entries& entries) {
  for (std::size_t a = 0; a < 3; ++a) {
    Axis& axis = axes_[a][entries[a]];
    if (!axis.planned) {
      axis.law = ItaugTrajectory::plan_axis(start_, goal_, static_cast<int>(a), axis.k, guard_);
      axis.position.assign(times_.size(), std::numeric_limits<double>::quiet_NaN());
      axis.planned = true;
    }
    current_[a] = &axis;  // a later entry() may grow axes_[a]: select sets current_ again
  }
  plan_made_ = false;
}

void CandidatePlans::select(const CouplingCoefficients& k) {
  select(Entries{entry(0, k[0]), entry(1, k[1]), entry(2, k[2])});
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
