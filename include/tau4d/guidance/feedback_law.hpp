#pragma once
/// I-tau-G as a feedback law (docs/ALGORITHMS.md §1.5): the acceleration of the trajectory
/// replanned from the current state, evaluated at its own start,
///
///   ẍ_cmd = −(1 − k)·ė²/e + 2ė/T_go + 2e/(k·T_go²),   e = x_T − ẋ_T·T_go − x,   ė = ẋ_T − ẋ.
///
/// Re-targeting at every evaluation absorbs disturbances (the APF push of Eq. 8), and with no
/// disturbance it reproduces the closed form exactly (time consistency).
#include "tau4d/core/types.hpp"
#include "tau4d/guidance/itaug_axis.hpp"

namespace tau4d {

/// One axis. k is projected onto the feasible set of the current state (a ≥ −2); degenerate
/// states use the Hermite fallback's initial acceleration 6e/T_go² + 4ė/T_go.
double feedback_acceleration(double position, double velocity, double goal_position,
                             double goal_velocity, double time_to_go, double k,
                             const DegeneracyGuard& guard = {});

/// Three axes at once.
Vec3 feedback_acceleration(const Vec3& position, const Vec3& velocity, const Waypoint& goal,
                           double time_to_go, const CouplingCoefficients& k,
                           const DegeneracyGuard& guard = {});

}  // namespace tau4d
