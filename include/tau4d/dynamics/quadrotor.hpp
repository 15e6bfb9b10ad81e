#pragma once
/// A 6-DOF rigid-body quadrotor (paper §4.3's flyability check) with first-order motor lag and
/// per-rotor thrust limits, tracked by the geometric SE(3) controller of Lee, Leok & McClamroch
/// (2010) with the plan's position, velocity and acceleration as feed-forward; integrated by
/// Boost.Odeint's fixed-step RK4. Wind gusts and sensor noise are optional and seeded.
#include <cstdint>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/dynamics/quadrotor_params.hpp"
#include "tau4d/dynamics/reference.hpp"
#include "tau4d/dynamics/se3_controller.hpp"

namespace tau4d {

struct QuadrotorConfig {
  QuadrotorParams params;
  QuadrotorGains gains;
  double integration_rate = 1000.0;  ///< Hz, RK4 steps (≥ 500)
  double control_rate = 500.0;       ///< Hz, controller updates (zero-order hold between)
  double wind_gust_std = 0.0;        ///< m/s, std of an Ornstein–Uhlenbeck wind (0: calm)
  double wind_gust_time = 2.0;       ///< s, correlation time of the wind
  Vec3 wind_mean = Vec3::Zero();     ///< m/s
  double position_noise_std = 0.0;   ///< m, white noise on the controller's position feedback
  double velocity_noise_std = 0.0;   ///< m/s, on its velocity feedback
};

/// The flown states at the reference's sample times, and what the vehicle did.
struct FlightResult {
  std::vector<KinematicState> states;  ///< at the reference sample times
  double max_rotor_thrust = 0.0;       ///< N, largest commanded (after clamping) rotor thrust
  int saturated_steps = 0;             ///< control updates with a rotor at a limit
  double max_tilt = 0.0;               ///< rad
  double wall_seconds = 0.0;           ///< time the simulation took
};

/// Flies one reference with the quadrotor, starting on the reference's first state (attitude
/// aligned with its acceleration). `seed` drives the wind and the sensor noise.
FlightResult fly_quadrotor(const SampledReference& reference, const QuadrotorConfig& config = {},
                           std::uint64_t seed = 1);

}  // namespace tau4d
