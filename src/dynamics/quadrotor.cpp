#include "tau4d/dynamics/quadrotor.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>

#include "tau4d/core/random.hpp"

namespace tau4d {

namespace {

using State = std::array<double, 17>;  // p(3) v(3) q(w,x,y,z) ω_body(3) rotor thrust(4)

Vec3 get3(const State& x, std::size_t i) { return {x[i], x[i + 1], x[i + 2]}; }
void set3(State& x, std::size_t i, const Vec3& v) {
  x[i] = v.x();
  x[i + 1] = v.y();
  x[i + 2] = v.z();
}
Eigen::Quaterniond get_q(const State& x) { return {x[6], x[7], x[8], x[9]}; }

Vec3 vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

/// Thrust and moments → rotor thrusts for the X configuration (rotors at 45°, 135°, 225°, 315°,
/// spinning +, −, +, −).
struct Mixer {
  Eigen::Matrix4d allocation, inverse;
  explicit Mixer(const QuadrotorParams& p) {
    for (int i = 0; i < 4; ++i) {
      const double theta = M_PI / 4 + i * M_PI / 2;
      allocation(0, i) = 1.0;
      allocation(1, i) = p.arm_length * std::sin(theta);
      allocation(2, i) = -p.arm_length * std::cos(theta);
      allocation(3, i) = (i % 2 == 0 ? 1.0 : -1.0) * p.drag_torque_ratio;
    }
    inverse = allocation.inverse();
  }
};

}  // namespace

FlightResult fly_quadrotor(const SampledReference& reference, const QuadrotorConfig& cfg,
                           std::uint64_t seed) {
  const auto wall_start = std::chrono::steady_clock::now();
  const QuadrotorParams& P = cfg.params;
  const Mixer mixer(P);
  const Vec3 e3 = Vec3::UnitZ();
  const Vec3 J = P.inertia;
  Rng rng(mix_seed(seed, 5));
  FlightResult result;

  // Initial state: on the reference, attitude along the required specific force, hover thrusts.
  const KinematicState s0 = reference.samples().front();
  State x{};
  set3(x, 0, s0.position);
  set3(x, 3, s0.velocity);
  const Vec3 f0 = s0.acceleration + P.gravity * e3;
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::FromTwoVectors(e3, f0.normalized());
  x[6] = q0.w(), x[7] = q0.x(), x[8] = q0.y(), x[9] = q0.z();
  for (int i = 0; i < 4; ++i) x[13 + static_cast<std::size_t>(i)] = P.mass * f0.norm() / 4.0;

  Eigen::Vector4d rotor_command = Eigen::Vector4d::Constant(P.mass * f0.norm() / 4.0);
  Vec3 wind = cfg.wind_mean;
  auto system = [&](const State& s, State& ds, double /*t*/) {
    const Eigen::Quaterniond q = get_q(s).normalized();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Vec3 v = get3(s, 3), w = get3(s, 10);
    const Eigen::Vector4d f(s[13], s[14], s[15], s[16]);
    const Eigen::Vector4d tm = mixer.allocation * f;  // thrust, Mx, My, Mz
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
      ds[13 + i] =
          (rotor_command(static_cast<Eigen::Index>(i)) - s[13 + i]) / P.motor_time_constant;
  };
  auto acceleration_of = [&](const State& s) {
    State ds{};
    system(s, ds, 0.0);
    return get3(ds, 3);
  };

  // The SE(3) controller (Lee et al. 2010), zero-order hold between updates.
  auto control = [&](double t, const State& s) {
    const KinematicState ref = reference.at(t);
    Vec3 p = get3(s, 0), v = get3(s, 3);
    if (cfg.position_noise_std > 0)
      p += cfg.position_noise_std * Vec3(normal01(rng), normal01(rng), normal01(rng));
    if (cfg.velocity_noise_std > 0)
      v += cfg.velocity_noise_std * Vec3(normal01(rng), normal01(rng), normal01(rng));
    const Eigen::Matrix3d R = get_q(s).normalized().toRotationMatrix();
    const Vec3 w = get3(s, 10);
    Vec3 F = P.mass * (-cfg.gains.position * (p - ref.position) -
                       cfg.gains.velocity * (v - ref.velocity) + P.gravity * e3 + ref.acceleration);
    // Tilt limit: keep the vertical component and shorten the horizontal one.
    if (F.z() < 0.1 * P.mass * P.gravity) F.z() = 0.1 * P.mass * P.gravity;
    const double horizontal = std::hypot(F.x(), F.y()),
                 horizontal_max = F.z() * std::tan(cfg.gains.max_tilt);
    if (horizontal > horizontal_max) {
      F.x() *= horizontal_max / horizontal;
      F.y() *= horizontal_max / horizontal;
    }
    const Vec3 b3 = F.normalized();
    Vec3 b2 = b3.cross(Vec3::UnitX());
    if (b2.norm() < 1e-6) b2 = b3.cross(Vec3::UnitY());
    b2.normalize();
    const Vec3 b1 = b2.cross(b3);
    Eigen::Matrix3d Rd;
    Rd.col(0) = b1, Rd.col(1) = b2, Rd.col(2) = b3;
    const double thrust =
        std::clamp(F.dot(R * e3), 4.0 * P.rotor_thrust_min, 4.0 * P.rotor_thrust_max);
    const Vec3 eR = 0.5 * vee(Rd.transpose() * R - R.transpose() * Rd);
    const Vec3 kR(cfg.gains.attitude, cfg.gains.attitude, cfg.gains.attitude_yaw);
    const Vec3 kW(cfg.gains.rate, cfg.gains.rate, cfg.gains.rate_yaw);
    // Jerk feed-forward: the desired body rate from the turning of the desired thrust direction,
    // Ω_d = R_dᵀ(b3 × ḃ3) with Ḟ ≈ m·j_ref (the reference's jerk).
    const double h = 0.01;
    const Vec3 jerk =
        (reference.at(t + h).acceleration - reference.at(t - h).acceleration) / (2 * h);
    const Vec3 F_dot = P.mass * jerk;
    const Vec3 b3_dot = (F_dot - F_dot.dot(b3) * b3) / F.norm();
    Vec3 omega_d = Rd.transpose() * b3.cross(b3_dot);
    // A plan's jerk can spike (the repulsion near an obstacle): feed forward at most this rate.
    if (omega_d.norm() > cfg.gains.max_feedforward_rate)
      omega_d *= cfg.gains.max_feedforward_rate / omega_d.norm();
    const Vec3 eW = w - R.transpose() * Rd * omega_d;
    const Vec3 moment = -kR.cwiseProduct(J.cwiseProduct(eR)) - kW.cwiseProduct(J.cwiseProduct(eW)) +
                        w.cross(J.cwiseProduct(w));
    // Saturation: keep the thrust, give up yaw first, then scale roll and pitch together.
    const Eigen::Vector4d base = mixer.inverse * Eigen::Vector4d(thrust, 0, 0, 0);
    const Eigen::Vector4d roll_pitch =
        mixer.inverse * Eigen::Vector4d(0, moment.x(), moment.y(), 0);
    const Eigen::Vector4d yaw = mixer.inverse * Eigen::Vector4d(0, 0, 0, moment.z());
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
    bool saturated = rp_scale < 1.0 || yaw_scale < 1.0;
    for (int i = 0; i < 4; ++i) {
      const double c = std::clamp(wanted(i), P.rotor_thrust_min, P.rotor_thrust_max);
      saturated = saturated || c != wanted(i);
      rotor_command(i) = c;
      result.max_rotor_thrust = std::max(result.max_rotor_thrust, c);
    }
    result.saturated_steps += saturated;
    result.max_tilt = std::max(result.max_tilt, std::acos(std::clamp((R * e3).z(), -1.0, 1.0)));
  };

  boost::numeric::odeint::runge_kutta4<State> stepper;
  const double dt = 1.0 / cfg.integration_rate;
  const double control_dt = 1.0 / cfg.control_rate;
  const double wind_decay = std::exp(-dt / cfg.wind_gust_time);
  const double wind_kick = cfg.wind_gust_std * std::sqrt(1.0 - wind_decay * wind_decay);
  double t = s0.time, next_control = t;
  Vec3 gust = Vec3::Zero();
  KinematicState out = s0;
  out.acceleration = acceleration_of(x);
  result.states.push_back(out);
  for (std::size_t k = 1; k < reference.samples().size(); ++k) {
    const double target = reference.samples()[k].time;
    while (t < target - 1e-12) {
      if (t >= next_control - 1e-12) {
        control(t, x);
        next_control += control_dt;
      }
      const double h = std::min(dt, target - t);
      if (cfg.wind_gust_std > 0) {
        for (int a = 0; a < 3; ++a) gust[a] = wind_decay * gust[a] + wind_kick * normal01(rng);
      }
      wind = cfg.wind_mean + gust;
      stepper.do_step(system, x, t, h);
      t += h;
      const Eigen::Quaterniond q = get_q(x).normalized();
      x[6] = q.w(), x[7] = q.x(), x[8] = q.y(), x[9] = q.z();
    }
    t = target;
    out.time = target;
    out.position = get3(x, 0);
    out.velocity = get3(x, 3);
    out.acceleration = acceleration_of(x);
    result.states.push_back(out);
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tau4d
