#include "tau4d/planners/candidate_plans.hpp"

#include <algorithm>

namespace tau4d {

void CandidatePlans::reset(const KinematicState& start, const Waypoint& goal,
                           const DegeneracyGuard& guard, int intervals) {
  start_ = start;
  goal_ = goal;
  guard_ = guard;
  intervals_ = std::max(1, intervals);
  used_.fill(0);
}

const ItaugTrajectory& CandidatePlans::select(const CouplingCoefficients& k) {
  std::array<ItaugAxis, 3> laws;
  for (std::size_t a = 0; a < 3; ++a) {
    std::vector<Axis>& known = axes_[a];
    std::size_t e = 0;
    while (e < used_[a] && known[e].k != k[static_cast<int>(a)]) ++e;
    if (e == used_[a]) {
      if (known.size() == e) known.emplace_back();
      known[e].k = k[static_cast<int>(a)];
      known[e].law =
          ItaugTrajectory::plan_axis(start_, goal_, static_cast<int>(a), known[e].k, guard_);
      known[e].position.clear();
      ++used_[a];
    }
    current_[a] = e;
    laws[a] = known[e].law;
  }
  plan_ = ItaugTrajectory(start_.time, goal_.time - start_.time, laws);
  return plan_;
}

double CandidatePlans::time(int g) const {
  return plan_.start_time() + plan_.duration() * g / intervals_;
}

double CandidatePlans::sample(Axis& axis, int g) const {
  while (static_cast<int>(axis.position.size()) <= g) {
    const int next = static_cast<int>(axis.position.size());
    axis.position.push_back(axis.law.position(time(next) - plan_.start_time()));
  }
  return axis.position[static_cast<std::size_t>(g)];
}

Vec3 CandidatePlans::position(int g) {
  return {sample(axes_[0][current_[0]], g), sample(axes_[1][current_[1]], g),
          sample(axes_[2][current_[2]], g)};
}

}  // namespace tau4d
