#pragma once
/// The geometric SE(3) tracking controller of Lee, Leok & McClamroch (2010) with the reference's
/// acceleration as feed-forward, a tilt limit, and the reference's jerk as a body-rate
/// feed-forward (capped).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tau4d/core/types.hpp"
#include "tau4d/dynamics/quadrotor_params.hpp"

namespace tau4d {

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

/// What the controller asks of the mixer.
struct Wrench {
  double thrust = 0.0;         ///< N, collective, within the rotors' range
  Vec3 moment = Vec3::Zero();  ///< N·m, body frame
};

class Se3Controller {
 public:
  Se3Controller(const QuadrotorParams& params, const QuadrotorGains& gains)
      : params_(params), gains_(gains) {}
  /// The wrench that tracks `reference` (with its jerk `jerk`) from position p, velocity v,
  /// attitude R and body rate w.
  [[nodiscard]] Wrench command(const KinematicState& reference, const Vec3& jerk, const Vec3& p,
                               const Vec3& v, const Eigen::Matrix3d& R, const Vec3& w) const;

 private:
  QuadrotorParams params_;
  QuadrotorGains gains_;
};

}  // namespace tau4d
