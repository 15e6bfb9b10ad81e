#pragma once
/// The quadrotor's physical parameters (a 1.5 kg X-frame).
#include "tau4d/core/types.hpp"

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

}  // namespace tau4d
