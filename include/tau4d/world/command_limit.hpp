#pragma once
/// The vehicle's limits on the integrated command (docs/ALGORITHMS.md §1.9). Where a UAV is
/// integrated (the repulsion acts or a blend runs), its acceleration command is what a vehicle
/// with the scenario's limits can fly: within j_max·(t − t_s) of the acceleration at the start t_s
/// of the sample step (so that no sampled jerk exceeds j_max), then within a_max in norm. The
/// closed form is not limited: its limits are the planners' constraints, and check_plan() judges
/// the result either way.
#include <optional>

#include "tau4d/core/types.hpp"

namespace tau4d {

/// `command` limited as above, `since_step_start` s after a step that began at `at_step_start`.
inline Vec3 limit_command(const Vec3& command, const Vec3& at_step_start, double since_step_start,
                          const std::optional<double>& a_max, const std::optional<double>& j_max) {
  Vec3 out = command;
  if (j_max) {
    const Vec3 change = out - at_step_start;
    const double reach = *j_max * since_step_start, size = change.norm();
    if (size > reach) out = at_step_start + change * (reach / size);
  }
  if (a_max && out.norm() > *a_max) out *= *a_max / out.norm();
  return out;
}

}  // namespace tau4d
