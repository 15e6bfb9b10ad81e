#pragma once
/// The plan checker (docs/DESIGN.md, "Plan checking"): an oracle that trusts nothing a plan says
/// about itself. Every check is re-derived from the samples and the scenario: which UAVs fly, their
/// start states and waypoints, the limits, and continuous-time separation and clearance on the
/// stated interpolation model (cubic Hermite from the sampled positions and velocities,
/// plan/hermite_segment.hpp). `tau4d verify` and `tau4d plan` both call it.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tau4d/plan/plan_data.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

enum class ViolationKind : std::uint8_t {
  kSeparation,  ///< two UAVs closer than r_safe
  kClearance,   ///< a UAV closer than r_safe to an obstacle's surface
  kVMax,        ///< speed above v_max (samples, interpolant, or the mean ‖Δp‖/h of a step)
  kAMax,     ///< acceleration above a_max (stated, the mean Δv/h of a step, or the interpolant's)
  kVMin,     ///< speed below v_min
  kJMax,     ///< jerk above j_max (Δa/h of the stated accelerations, or from the velocities)
  kSpace,    ///< outside the scenario's space box
  kArrival,  ///< a start state or waypoint missed beyond the tolerance
  kKinematics,  ///< positions that the stated velocities cannot explain (a jump)
  kMissingUav,  ///< a scenario UAV absent from the plan, or a plan UAV the scenario lacks
  kSamples,     ///< too few, non-finite, unordered samples, or a span that misses the mission
  kAssignment,  ///< a stated goal assignment that is not a permutation of interchangeable UAVs
};
inline constexpr std::array kViolationKinds = {
    ViolationKind::kSeparation, ViolationKind::kClearance, ViolationKind::kVMax,
    ViolationKind::kAMax,       ViolationKind::kVMin,      ViolationKind::kJMax,
    ViolationKind::kSpace,      ViolationKind::kArrival,   ViolationKind::kKinematics,
    ViolationKind::kMissingUav, ViolationKind::kSamples,   ViolationKind::kAssignment};
/// The name used in files: "separation", "clearance", "v_max", "a_max", "v_min", "j_max",
/// "space", "arrival", "kinematics", "missing_uav", "samples", "assignment".
std::string_view to_string(ViolationKind kind);

/// One broken limit: the worst instance of its kind for that UAV (and partner).
struct Violation {
  ViolationKind kind = ViolationKind::kSamples;
  std::string uav;       ///< the UAV's id
  std::string other;     ///< the other UAV (separation) or "obstacles[i]" (clearance); else empty
  std::string quantity;  ///< what was measured, e.g. "speed", "waypoints[0].position"
  double time = 0.0;     ///< s, where the worst value occurs
  double limit = 0.0;
  double value = 0.0;
};

struct CheckOptions {
  double arrival_tolerance = 1e-3;  ///< m and m/s allowed at starts and waypoints; finite, ≥ 0
  double limit_tolerance = 1e-9;    ///< relative slack on v_max, a_max, v_min, j_max
  double interpolant_tolerance =
      1e-6;  ///< relative slack on the interpolant's speed between samples
  /// A segment of length h is consistent when ‖Δp − h(v0 + v1)/2‖ ≤ floor + factor·A·h²/4, where
  /// A = max(‖Δv‖/h, ‖a0‖, ‖a1‖): A·h²/4 bounds the trapezoid error of any motion whose
  /// acceleration stays within A.
  double kinematic_factor = 4.0;
  double kinematic_floor = 1e-6;     ///< m
  double geometry_tolerance = 1e-7;  ///< m, accuracy of the continuous-time minima
  /// s, the smallest sample step judged: below it the derived velocities and accelerations lose
  /// their meaning to roundoff (a 6 m teleport inside a 1e-308 s step overflowed them to inf).
  /// The simulation merges instants closer than 1e-9 s, so its own steps are never below it.
  double min_sample_step = 1e-9;
};

struct CheckReport {
  std::vector<Violation> violations;                                ///< empty when the plan holds
  double min_separation = std::numeric_limits<double>::infinity();  ///< m, continuous
  double min_clearance = std::numeric_limits<double>::infinity();   ///< m, to obstacle surfaces
  double speed_max = 0.0, acceleration_max = 0.0;
  double speed_min = std::numeric_limits<double>::infinity();
  double arrival_position_error_max = 0.0, arrival_velocity_error_max = 0.0;
  [[nodiscard]] bool ok() const { return violations.empty(); }
  /// Violations of one kind.
  [[nodiscard]] int count(ViolationKind kind) const;
};

/// What a planning run concludes about its plan (the plan file's "status").
enum class PlanStatus : std::uint8_t {
  kOk,            ///< the plan passes every check
  kViolations,    ///< the plan breaks a limit (written anyway, with the list)
  kInfeasible,    ///< the repair layer ran out of budget with violations left
  kInvalidInput,  ///< the scenario failed validation; nothing was planned
};
/// "ok", "violations", "infeasible", "invalid_input".
std::string_view to_string(PlanStatus status);

struct PlanVerdict {
  PlanStatus status = PlanStatus::kOk;
  CheckReport check;
  std::vector<std::string> warnings;  ///< e.g. accelerations above 2 g with no a_max set
};

/// Checks `plan` against `scenario` (which must be valid). Never throws on plan content.
CheckReport check_plan(const PlanData& plan, const Scenario& scenario,
                       const CheckOptions& options = {});

/// The `samples` checks alone (count, finite values, increasing times at least min_sample_step
/// apart, finite derived motion), for a consumer that needs no scenario (`track`).
std::vector<Violation> sample_problems(const PlanData& plan, const CheckOptions& options = {});

/// "v_max 2, separation 1": the kinds present, in kViolationKinds order, with their counts.
std::string violation_summary(const CheckReport& report);

}  // namespace tau4d
