#include "tau4d/dynamics/fixedwing.hpp"

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <cmath>

#include "flight_loop.hpp"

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

/// One flight: the point-mass model and its 4D guidance (a new command before every step),
/// driven by fly_reference().
class FixedWingRun {
 public:
  using State = std::array<double, 6>;

  FixedWingRun(const SampledReference& reference, const FixedWingConfig& cfg,
               FixedWingFlight& result)
      : reference_(reference), cfg_(cfg), result_(result) {}

  /// On the reference's first state (airspeed within the envelope).
  [[nodiscard]] State initial_state() const {
    const FixedWingParams& P = cfg_.params;
    const KinematicState s0 = reference_.samples().front();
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
    return x;
  }

  /// ẋ = (V cosγ cosψ, V cosγ sinψ, V sinγ, a_T, g/V (n cosφ − cosγ), g n sinφ / (V cosγ)).
  void derivative(const State& s, State& ds) const {
    const FixedWingParams& P = cfg_.params;
    const double g = P.gravity;
    const double V = s[3], gamma = s[4], psi = s[5];
    double dV = cmd_.tangential;
    if ((V <= P.airspeed_min && dV < 0) || (V >= P.airspeed_max && dV > 0))
      dV = 0.0;  // speed envelope
    ds[0] = V * std::cos(gamma) * std::cos(psi);
    ds[1] = V * std::cos(gamma) * std::sin(psi);
    ds[2] = V * std::sin(gamma);
    ds[3] = dV;
    ds[4] = g / V * (cmd_.load_factor * std::cos(cmd_.bank) - std::cos(gamma));
    ds[5] = g * cmd_.load_factor * std::sin(cmd_.bank) / (V * std::cos(gamma));
  }

  /// d/dt of the velocity vector from (V̇, γ̇, ψ̇).
  [[nodiscard]] Vec3 acceleration(const State& s) const {
    State ds{};
    derivative(s, ds);
    const double V = s[3], gamma = s[4], psi = s[5];
    const Vec3 t(std::cos(gamma) * std::cos(psi), std::cos(gamma) * std::sin(psi), std::sin(gamma));
    const Vec3 dt_dgamma(-std::sin(gamma) * std::cos(psi), -std::sin(gamma) * std::sin(psi),
                         std::cos(gamma));
    const Vec3 dt_dpsi(-std::cos(gamma) * std::sin(psi), std::cos(gamma) * std::cos(psi), 0.0);
    return Vec3(ds[3] * t + V * (ds[4] * dt_dgamma + ds[5] * dt_dpsi));
  }

  /// 4D guidance: commanded acceleration → (a_T, n, φ), within the envelope.
  void control(double time, const State& s) {
    const FixedWingParams& P = cfg_.params;
    const double g = P.gravity;
    const KinematicState ref = reference_.at(time);
    const Vec3 p(s[0], s[1], s[2]);
    const Vec3 v = velocity_of(s);
    const Vec3 a = ref.acceleration + cfg_.gains.position * (ref.position - p) +
                   cfg_.gains.velocity * (ref.velocity - v);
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
    result_.limited_steps += limited;
    result_.load_factor_max = std::max(result_.load_factor_max, c.load_factor);
    result_.bank_max = std::max(result_.bank_max, std::abs(c.bank));
    cmd_ = c;
  }

  void before_step(double /*h*/) {}

  void after_step(State& x) const {
    x[3] = std::clamp(x[3], cfg_.params.airspeed_min, cfg_.params.airspeed_max);
  }

  void record(double at, const State& x) {
    result_.states.push_back({at, Vec3(x[0], x[1], x[2]), velocity_of(x), acceleration(x)});
    result_.airspeed_min = std::min(result_.airspeed_min, x[3]);
    result_.airspeed_max = std::max(result_.airspeed_max, x[3]);
  }

 private:
  const SampledReference& reference_;
  const FixedWingConfig& cfg_;
  FixedWingFlight& result_;
  Command cmd_;
};

}  // namespace

FixedWingFlight fly_fixedwing(const SampledReference& reference, const FixedWingConfig& cfg) {
  const auto wall_start = std::chrono::steady_clock::now();
  FixedWingFlight result;
  FixedWingRun run(reference, cfg, result);
  State x = run.initial_state();
  run.control(reference.samples().front().time, x);  // the first command, before the first record
  fly_reference(reference, run, x, 1.0 / cfg.integration_rate, 0.0);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tau4d
