#include "tau4d/dynamics/mixer.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace tau4d {

Mixer::Mixer(const QuadrotorParams& p) : params_(p) {
  for (int i = 0; i < 4; ++i) {
    const double theta = M_PI / 4 + i * M_PI / 2;
    allocation_(0, i) = 1.0;
    allocation_(1, i) = p.arm_length * std::sin(theta);
    allocation_(2, i) = -p.arm_length * std::cos(theta);
    allocation_(3, i) = (i % 2 == 0 ? 1.0 : -1.0) * p.drag_torque_ratio;
  }
  inverse_ = allocation_.inverse();
}

RotorCommand Mixer::allocate(double thrust, const Vec3& moment) const {
  const QuadrotorParams& P = params_;
  const Eigen::Vector4d base = inverse_ * Eigen::Vector4d(thrust, 0, 0, 0);
  const Eigen::Vector4d roll_pitch = inverse_ * Eigen::Vector4d(0, moment.x(), moment.y(), 0);
  const Eigen::Vector4d yaw = inverse_ * Eigen::Vector4d(0, 0, 0, moment.z());
  auto largest_scale = [&](const Eigen::Vector4d& fixed, const Eigen::Vector4d& part) {
    double scale = 1.0;
    for (int i = 0; i < 4; ++i) {
      if (part(i) > 1e-12)
        scale = std::min(scale, std::max(0.0, (P.rotor_thrust_max - fixed(i)) / part(i)));
      if (part(i) < -1e-12)
        scale = std::min(scale, std::max(0.0, (P.rotor_thrust_min - fixed(i)) / part(i)));
    }
    return scale;
  };
  const double rp_scale = largest_scale(base, roll_pitch);
  const Eigen::Vector4d with_rp = base + rp_scale * roll_pitch;
  const double yaw_scale = largest_scale(with_rp, yaw);
  const Eigen::Vector4d wanted = with_rp + yaw_scale * yaw;
  RotorCommand out;
  out.saturated = rp_scale < 1.0 || yaw_scale < 1.0;
  for (int i = 0; i < 4; ++i) {
    const double c = std::clamp(wanted(i), P.rotor_thrust_min, P.rotor_thrust_max);
    out.saturated = out.saturated || c != wanted(i);
    out.thrusts(i) = c;
  }
  return out;
}

}  // namespace tau4d
