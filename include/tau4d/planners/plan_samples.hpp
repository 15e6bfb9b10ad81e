#pragma once
/// A candidate plan's positions at evenly spaced times, each computed once when first asked for:
/// the shield's obstacle check and its neighbour check sample the same times and share them.
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"

namespace tau4d {

class PlanSamples {
 public:
  /// Samples `plan` (which must outlive this) at `intervals` + 1 times from its start to its goal
  /// time; forgets the previous plan's samples but keeps their storage.
  void reset(const ItaugTrajectory& plan, int intervals);
  [[nodiscard]] const ItaugTrajectory& plan() const { return *plan_; }
  [[nodiscard]] int intervals() const { return intervals_; }
  /// The g-th time, s (g = 0 … intervals).
  [[nodiscard]] double time(int g) const;
  /// The position at time(g); the samples are computed in order, up to g, on first use.
  [[nodiscard]] const Vec3& position(int g);

 private:
  const ItaugTrajectory* plan_ = nullptr;
  int intervals_ = 1;
  std::vector<Vec3> positions_;  ///< the samples computed so far, from g = 0
};

}  // namespace tau4d
