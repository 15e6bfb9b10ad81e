#pragma once
/// The quadrotor's rigid-body model: 6-DOF dynamics with first-order rotor lag, the state laid
/// out for Boost.Odeint.
#include <Eigen/Geometry>
#include <array>

#include "tau4d/core/types.hpp"
#include "tau4d/dynamics/mixer.hpp"
#include "tau4d/dynamics/quadrotor_params.hpp"

namespace tau4d {

/// p(3) v(3) q(w, x, y, z) ω_body(3) rotor thrust(4).
using QuadrotorState = std::array<double, 17>;

inline Vec3 get3(const QuadrotorState& x, std::size_t i) { return {x[i], x[i + 1], x[i + 2]}; }
inline void set3(QuadrotorState& x, std::size_t i, const Vec3& v) {
  x[i] = v.x();
  x[i + 1] = v.y();
  x[i + 2] = v.z();
}
inline Eigen::Quaterniond attitude(const QuadrotorState& x) { return {x[6], x[7], x[8], x[9]}; }

class QuadrotorModel {
 public:
  explicit QuadrotorModel(const QuadrotorParams& params) : params_(params), mixer_(params) {}

  /// ẋ for rotor thrust commands `rotors` (each rotor lags towards its command) in wind `wind`:
  /// v̇ = −g e3 + (T/m) R e3 − (c_d/m)(v − wind), J ω̇ = M − ω × Jω, q̇ = ½ q ⊗ (0, ω).
  void derivative(const QuadrotorState& s, QuadrotorState& ds, const Eigen::Vector4d& rotors,
                  const Vec3& wind) const;
  /// The linear acceleration v̇ of state s.
  [[nodiscard]] Vec3 acceleration(const QuadrotorState& s, const Eigen::Vector4d& rotors,
                                  const Vec3& wind) const;
  [[nodiscard]] const Mixer& mixer() const { return mixer_; }
  [[nodiscard]] const QuadrotorParams& params() const { return params_; }

 private:
  QuadrotorParams params_;
  Mixer mixer_;
};

}  // namespace tau4d
