#pragma once
/// The quadrotor's mixer: rotor thrusts ↔ (collective thrust, body moments) for the X
/// configuration (rotors at 45°, 135°, 225°, 315°, spinning +, −, +, −), and the allocation of a
/// wanted thrust and moments within the rotors' limits.
#include <Eigen/Core>

#include "tau4d/core/types.hpp"
#include "tau4d/dynamics/quadrotor_params.hpp"

namespace tau4d {

struct RotorCommand {
  Eigen::Vector4d thrusts = Eigen::Vector4d::Zero();  ///< N per rotor, within the limits
  bool saturated = false;  ///< the wanted moments (or a rotor) had to be cut
};

class Mixer {
 public:
  explicit Mixer(const QuadrotorParams& params);
  /// (thrust, M_x, M_y, M_z) of the rotor thrusts f.
  [[nodiscard]] Eigen::Vector4d wrench(const Eigen::Vector4d& f) const { return allocation_ * f; }
  /// Rotor thrusts for `thrust` and `moment`: the thrust is kept, roll and pitch are scaled
  /// together as far as the rotors allow, yaw is given up first, and each rotor is clamped.
  [[nodiscard]] RotorCommand allocate(double thrust, const Vec3& moment) const;

 private:
  QuadrotorParams params_;
  Eigen::Matrix4d allocation_, inverse_;
};

}  // namespace tau4d
