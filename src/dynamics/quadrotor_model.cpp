#include "tau4d/dynamics/quadrotor_model.hpp"

namespace tau4d {

void QuadrotorModel::derivative(const QuadrotorState& s, QuadrotorState& ds,
                                const Eigen::Vector4d& rotors, const Vec3& wind) const {
  const QuadrotorParams& P = params_;
  const Vec3 e3 = Vec3::UnitZ();
  const Vec3 J = P.inertia;
  const Eigen::Quaterniond q = attitude(s).normalized();
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Vec3 v = get3(s, 3), w = get3(s, 10);
  const Eigen::Vector4d f(s[13], s[14], s[15], s[16]);
  const Eigen::Vector4d tm = mixer_.wrench(f);  // thrust, Mx, My, Mz
  const Vec3 acc =
      -P.gravity * e3 + (tm(0) / P.mass) * (R * e3) - (P.linear_drag / P.mass) * (v - wind);
  const Vec3 moment(tm(1), tm(2), tm(3));
  const Vec3 Jw = J.cwiseProduct(w);
  const Vec3 dw = (moment - w.cross(Jw)).cwiseQuotient(J);
  const Eigen::Quaterniond wq(0.0, w.x(), w.y(), w.z());
  const Eigen::Quaterniond dq = q * wq;
  set3(ds, 0, v);
  set3(ds, 3, acc);
  ds[6] = 0.5 * dq.w(), ds[7] = 0.5 * dq.x(), ds[8] = 0.5 * dq.y(), ds[9] = 0.5 * dq.z();
  set3(ds, 10, dw);
  for (std::size_t i = 0; i < 4; ++i)
    ds[13 + i] = (rotors(static_cast<Eigen::Index>(i)) - s[13 + i]) / P.motor_time_constant;
}

Vec3 QuadrotorModel::acceleration(const QuadrotorState& s, const Eigen::Vector4d& rotors,
                                  const Vec3& wind) const {
  QuadrotorState ds{};
  derivative(s, ds, rotors, wind);
  return get3(ds, 3);
}

}  // namespace tau4d
