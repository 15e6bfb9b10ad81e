#include "tau4d/planners/plan_samples.hpp"

#include <algorithm>

namespace tau4d {

void PlanSamples::reset(const ItaugTrajectory& plan, int intervals) {
  plan_ = &plan;
  intervals_ = std::max(1, intervals);
  positions_.clear();
}

double PlanSamples::time(int g) const {
  return plan_->start_time() + plan_->duration() * g / intervals_;
}

const Vec3& PlanSamples::position(int g) {
  while (static_cast<int>(positions_.size()) <= g) {
    positions_.push_back(plan_->position(time(static_cast<int>(positions_.size()))));
  }
  return positions_[static_cast<std::size_t>(g)];
}

}  // namespace tau4d
