#pragma once
/// A 3-DOF point-mass fixed-wing aircraft (paper §5's high-subsonic UAVs): airspeed V, flight-path
/// angle γ and heading ψ, driven by a tangential acceleration (thrust minus drag), a load factor n
/// and a bank angle φ, each limited:
///
///   V̇ = a_T,   γ̇ = (g/V)(n cos φ − cos γ),   ψ̇ = g·n·sin φ/(V cos γ),
///   ẋ = V cos γ cos ψ,   ẏ = V cos γ sin ψ,   ż = V sin γ      (ENU; ψ from east,
///   counter-clockwise)
///
/// The 4D guidance tracks the plan in space and time: a commanded acceleration = the plan's
/// acceleration + PD on the position and velocity errors, split into its tangential part (speed
/// control, which keeps the timing) and its normal part (load factor and bank).
#include <vector>

#include "tau4d/core/status.hpp"
#include "tau4d/core/types.hpp"
#include "tau4d/dynamics/reference.hpp"

namespace tau4d {

struct FixedWingParams {
  double airspeed_min = 120.0;           ///< m/s
  double airspeed_max = 220.0;           ///< m/s
  double bank_max = 1.0471975511965976;  ///< rad (60°)
  double load_factor_max = 3.0;          ///< g
  double load_factor_min = -0.5;         ///< g
  double tangential_accel_max = 5.0;     ///< m/s², thrust minus drag at full power
  double tangential_decel_max = 5.0;     ///< m/s², idle and speed brakes
  double gravity = 9.81;                 ///< m/s²
};

struct FixedWingGains {
  double position = 0.04;  ///< 1/s², PD on the position error (ω_n = 0.2 rad/s)
  double velocity = 0.4;   ///< 1/s (ζ = 1)
};

struct FixedWingConfig {
  FixedWingParams params;
  FixedWingGains gains;
  double integration_rate = 50.0;  ///< Hz, RK4 steps; the guidance updates every step
};

struct FixedWingFlight {
  std::vector<KinematicState> states;                   ///< at the reference sample times
  double airspeed_min = kInfinity, airspeed_max = 0.0;  ///< m/s, flown
  double load_factor_max = 0.0;                         ///< g, commanded after limits
  double bank_max = 0.0;                                ///< rad
  int limited_steps = 0;                                ///< steps where a command hit a limit
  double wall_seconds = 0.0;
};

/// Flies one reference (its first state must have a speed within the airspeed limits).
FixedWingFlight fly_fixedwing(const SampledReference& reference,
                              const FixedWingConfig& config = {});

}  // namespace tau4d
