#pragma once
/// The vehicle's limits on the integrated command (docs/ALGORITHMS.md §1.9). Where a UAV is
/// integrated (the repulsion acts or an onset runs), its acceleration command is what a vehicle
/// with the scenario's limits can fly: no push along the velocity at v_max, within j_max·(t − t_s)
/// of the acceleration at the start t_s of the sample step (so that no sampled jerk exceeds j_max),
/// then within a_max in norm. The
/// closed form is not limited: its limits are the planners' constraints, and check_plan() judges
/// the result either way.
#include <algorithm>
#include <optional>

#include "tau4d/core/types.hpp"

namespace tau4d {

/// The limits of the integrated command: the speed it keeps (the scenario's v_max where it sets
/// a_max or j_max), a_max and the jerk in force (j_max, or the onset's jerk in an onset window).
struct CommandLimits {
  std::optional<double> v_max, a_max, j_max;
};

/// The share of v_max above which the command's part along the velocity fades out (gone at v_max).
inline constexpr double kSpeedLimitBand = 0.05;

/// `command` limited as above for a vehicle at velocity `v`, `since_step_start` s after a step that
/// began at `at_step_start`. The speed limit: above (1 − kSpeedLimitBand)·v_max the command's part
/// along the velocity fades out and is gone at v_max (braking and turning stay).
inline Vec3 limit_command(const Vec3& command, const Vec3& v, const Vec3& at_step_start,
                          double since_step_start, const CommandLimits& limits) {
  Vec3 out = command;
  if (limits.v_max) {
    const double speed = v.norm(), along = out.dot(v);
    const double from = (1.0 - kSpeedLimitBand) * *limits.v_max;
    if (speed > from && along > 0.0) {
      const double fade = std::min(1.0, (speed - from) / (kSpeedLimitBand * *limits.v_max));
      out -= (fade * along / (speed * speed)) * v;
    }
  }
  if (limits.j_max) {
    const Vec3 change = out - at_step_start;
    const double reach = *limits.j_max * since_step_start, size = change.norm();
    if (size > reach) out = at_step_start + change * (reach / size);
  }
  if (limits.a_max && out.norm() > *limits.a_max) out *= *limits.a_max / out.norm();
  return out;
}

}  // namespace tau4d
