#include "tau4d/dynamics/fixedwing.hpp"

#include <Eigen/Geometry>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>

namespace tau4d {

namespace {

using State = std::array<double, 6>;  // x, y, z, V, γ, ψ

struct Command {
  double tangential = 0.0, load_factor = 1.0, bank = 0.0;
};

Vec3 velocity_of(const State& s) {
  return {s[3] * std::cos(s[4]) * std::cos(s[5]), s[3] * std::cos(s[4]) * std::sin(s[5]),
          s[3] * std::sin(s[4])};
}

}  // namespace

FixedWingFlight fly_fixedwing(const SampledReference& reference, const FixedWingConfig& cfg) {
  const auto wall_start = std::chrono::steady_clock::now();
  const FixedWingParams& P = cfg.params;
  const double g = P.gravity;
  FixedWingFlight result;
  const KinematicState s0 = reference.samples().front();
  State x{s0.position.x(),
          s0.position.y(),
          s0.position.z(),
          std::clamp(s0.velocity.norm(), P.airspeed_min, P.airspeed_max),
          0.0,
          0.0};
  if (s0.velocity.norm() > 1e-9) {
    x[4] = std::asin(std::clamp(s0.velocity.z() / s0.velocity.norm(), -1.0, 1.0));
    x[5] = std::atan2(s0.velocity.y(), s0.velocity.x());
  }
  Command cmd;
  auto system = [&](const State& s, State& ds, double) {
    const double V = s[3], gamma = s[4], psi = s[5];
    double dV = cmd.tangential;
    if ((V <= P.airspeed_min && dV < 0) || (V >= P.airspeed_max && dV > 0))
      dV = 0.0;  // speed envelope
    ds[0] = V * std::cos(gamma) * std::cos(psi);
    ds[1] = V * std::cos(gamma) * std::sin(psi);
    ds[2] = V * std::sin(gamma);
    ds[3] = dV;
    ds[4] = g / V * (cmd.load_factor * std::cos(cmd.bank) - std::cos(gamma));
    ds[5] = g * cmd.load_factor * std::sin(cmd.bank) / (V * std::cos(gamma));
  };
  auto acceleration_of = [&](const State& s) {
    State ds{};
    system(s, ds, 0.0);
    const double V = s[3], gamma = s[4], psi = s[5];
    // d/dt of the velocity vector from (V̇, γ̇, ψ̇).
    const Vec3 t(std::cos(gamma) * std::cos(psi), std::cos(gamma) * std::sin(psi), std::sin(gamma));
    const Vec3 dt_dgamma(-std::sin(gamma) * std::cos(psi), -std::sin(gamma) * std::sin(psi),
                         std::cos(gamma));
    const Vec3 dt_dpsi(-std::cos(gamma) * std::sin(psi), std::cos(gamma) * std::cos(psi), 0.0);
    return Vec3(ds[3] * t + V * (ds[4] * dt_dgamma + ds[5] * dt_dpsi));
  };
  // 4D guidance: commanded acceleration → (a_T, n, φ).
  auto guide = [&](double time, const State& s) {
    const KinematicState ref = reference.at(time);
    const Vec3 p(s[0], s[1], s[2]);
    const Vec3 v = velocity_of(s);
    const Vec3 a = ref.acceleration + cfg.gains.position * (ref.position - p) +
                   cfg.gains.velocity * (ref.velocity - v);
    const Vec3 t = v / s[3];
    const Vec3 f = a + g * Vec3::UnitZ();  // specific force the aircraft must produce
    const Vec3 normal = f - f.dot(t) * t;  // produced by lift
    Vec3 up = Vec3::UnitZ() - t.z() * t;   // the wings-level lift direction
    up.normalize();
    const Vec3 left = up.cross(t);  // positive bank lifts toward the left: ψ̇ > 0
    const double lift_up = normal.dot(up), lift_left = normal.dot(left);
    Command c;
    c.tangential = a.dot(t);
    c.load_factor = std::hypot(lift_up, lift_left) / g;
    c.bank = std::atan2(lift_left, lift_up);
    if (lift_up < 0) {  // never fly inverted: a negative-g push instead of a roll past 90°
      c.bank = std::atan2(lift_left, std::abs(lift_up));
      c.load_factor = lift_up / g;
    }
    bool limited = false;
    auto clamp = [&](double value, double lo, double hi) {
      const double r = std::clamp(value, lo, hi);
      limited = limited || r != value;
      return r;
    };
    c.tangential = clamp(c.tangential, -P.tangential_decel_max, P.tangential_accel_max);
    c.bank = clamp(c.bank, -P.bank_max, P.bank_max);
    c.load_factor = clamp(c.load_factor, P.load_factor_min, P.load_factor_max);
    result.limited_steps += limited;
    result.load_factor_max = std::max(result.load_factor_max, c.load_factor);
    result.bank_max = std::max(result.bank_max, std::abs(c.bank));
    return c;
  };

  boost::numeric::odeint::runge_kutta4<State> stepper;
  const double dt = 1.0 / cfg.integration_rate;
  double time = s0.time;
  auto record = [&](double at) {
    KinematicState k;
    k.time = at;
    k.position = Vec3(x[0], x[1], x[2]);
    k.velocity = velocity_of(x);
    k.acceleration = acceleration_of(x);
    result.states.push_back(k);
    result.airspeed_min = std::min(result.airspeed_min, x[3]);
    result.airspeed_max = std::max(result.airspeed_max, x[3]);
  };
  cmd = guide(time, x);
  record(time);
  for (std::size_t k = 1; k < reference.samples().size(); ++k) {
    const double target = reference.samples()[k].time;
    while (time < target - 1e-12) {
      const double h = std::min(dt, target - time);
      cmd = guide(time, x);
      stepper.do_step(system, x, time, h);
      x[3] = std::clamp(x[3], P.airspeed_min, P.airspeed_max);
      time += h;
    }
    time = target;
    record(time);
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tau4d
