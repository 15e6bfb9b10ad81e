#include "tau4d/dynamics/se3_controller.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

namespace {

Vec3 vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

/// The desired attitude whose z axis is b3, heading along x.
Eigen::Matrix3d attitude_along(const Vec3& b3) {
  Vec3 b2 = b3.cross(Vec3::UnitX());
  if (b2.norm() < 1e-6) b2 = b3.cross(Vec3::UnitY());
  b2.normalize();
  const Vec3 b1 = b2.cross(b3);
  Eigen::Matrix3d Rd;
  Rd.col(0) = b1, Rd.col(1) = b2, Rd.col(2) = b3;
  return Rd;
}

}  // namespace

Wrench Se3Controller::command(const KinematicState& ref, const Vec3& jerk, const Vec3& p,
                              const Vec3& v, const Eigen::Matrix3d& R, const Vec3& w) const {
  const QuadrotorParams& P = params_;
  const QuadrotorGains& G = gains_;
  const Vec3 e3 = Vec3::UnitZ();
  const Vec3 J = P.inertia;
  Vec3 F = P.mass * (-G.position * (p - ref.position) - G.velocity * (v - ref.velocity) +
                     P.gravity * e3 + ref.acceleration);
  // Tilt limit: keep the vertical component and shorten the horizontal one.
  if (F.z() < 0.1 * P.mass * P.gravity) F.z() = 0.1 * P.mass * P.gravity;
  const double horizontal = std::hypot(F.x(), F.y()), horizontal_max = F.z() * std::tan(G.max_tilt);
  if (horizontal > horizontal_max) {
    F.x() *= horizontal_max / horizontal;
    F.y() *= horizontal_max / horizontal;
  }
  const Vec3 b3 = F.normalized();
  const Eigen::Matrix3d Rd = attitude_along(b3);
  Wrench out;
  out.thrust = std::clamp(F.dot(R * e3), 4.0 * P.rotor_thrust_min, 4.0 * P.rotor_thrust_max);
  const Vec3 eR = 0.5 * vee(Rd.transpose() * R - R.transpose() * Rd);
  const Vec3 kR(G.attitude, G.attitude, G.attitude_yaw);
  const Vec3 kW(G.rate, G.rate, G.rate_yaw);
  // Jerk feed-forward: the desired body rate from the turning of the desired thrust direction,
  // Ω_d = R_dᵀ(b3 × ḃ3) with Ḟ ≈ m·j_ref.
  const Vec3 F_dot = P.mass * jerk;
  const Vec3 b3_dot = (F_dot - F_dot.dot(b3) * b3) / F.norm();
  Vec3 omega_d = Rd.transpose() * b3.cross(b3_dot);
  // A plan's jerk can spike (the repulsion near an obstacle): feed forward at most this rate.
  if (omega_d.norm() > G.max_feedforward_rate) omega_d *= G.max_feedforward_rate / omega_d.norm();
  const Vec3 eW = w - R.transpose() * Rd * omega_d;
  out.moment = -kR.cwiseProduct(J.cwiseProduct(eR)) - kW.cwiseProduct(J.cwiseProduct(eW)) +
               w.cross(J.cwiseProduct(w));
  return out;
}

}  // namespace tau4d
