#pragma once
/// A 6-DOF rigid-body quadrotor (paper §4.3's flyability check) with first-order motor lag and
/// per-rotor thrust limits, tracked by the geometric SE(3) controller of Lee, Leok & McClamroch
/// (2010) with the plan's position, velocity and acceleration as feed-forward; integrated by
/// Boost.Odeint's fixed-step RK4. Wind gusts and sensor noise are optional and seeded.
#include <cstdint>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/dynamics/reference.hpp"

namespace tau4d {

struct QuadrotorParams {
  double mass = 1.5;                         ///< kg
  Vec3 inertia = Vec3(0.029, 0.029, 0.055);  ///< kg·m², principal moments (body x, y, z)
  double arm_length = 0.225;                 ///< m, centre to rotor (X configuration)
  double thrust_coefficient = 1.0e-5;  ///< N/(rad/s)², f = c_T·Ω² (documents the rotor; the
                                       ///< model commands thrust directly)
  double drag_torque_ratio = 0.016;    ///< m, yaw torque per newton of rotor thrust (c_Q/c_T)
  double motor_time_constant = 0.02;   ///< s, first-order lag of each rotor's thrust
  double rotor_thrust_max = 9.0;       ///< N per rotor (thrust-to-weight ≈ 2.4)
  double rotor_thrust_min = 0.0;       ///< N per rotor
  double linear_drag = 0.05;           ///< kg/s, air drag on the relative velocity to the wind
  double gravity = 9.81;               ///< m/s²
};

struct QuadrotorGains {
  double position = 25.0;      ///< k_x / m, 1/s² (position loop ω_n = 5 rad/s)
  double velocity = 10.0;      ///< k_v / m, 1/s (ζ = 1)
  double attitude = 400.0;     ///< k_R / J per axis, 1/s² (attitude loop ω_n = 20 rad/s)
  double rate = 32.0;          ///< k_Ω / J per axis, 1/s (ζ = 0.8)
  double attitude_yaw = 16.0;  ///< yaw: k_R / J_z, 1/s² (rotor drag gives little yaw authority)
  double rate_yaw = 6.0;       ///< yaw: k_Ω / J_z, 1/s
  double max_tilt = 1.0;  ///< rad, the commanded thrust direction is kept within this of vertical
  double max_feedforward_rate = 1.0;  ///< rad/s, cap on the jerk feed-forward body rate Ω_d
};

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
