#include "tau4d/dynamics/quadrotor.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>

#include "flight_loop.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/dynamics/quadrotor_model.hpp"
#include "tau4d/dynamics/se3_controller.hpp"

namespace tau4d {

namespace {

/// One flight: the model, the SE(3) controller and the mixer (zero-order hold between updates),
/// an Ornstein–Uhlenbeck wind and noisy feedback, driven by fly_reference().
class QuadrotorFlight {
 public:
  using State = QuadrotorState;

  QuadrotorFlight(const SampledReference& reference, const QuadrotorConfig& cfg, std::uint64_t seed,
                  FlightResult& result)
      : reference_(reference),
        cfg_(cfg),
        model_(cfg.params),
        controller_(cfg.params, cfg.gains),
        rng_(mix_seed(seed, 5)),
        result_(result),
        wind_(cfg.wind_mean) {
    const double dt = 1.0 / cfg.integration_rate;
    wind_decay_ = std::exp(-dt / cfg.wind_gust_time);
    wind_kick_ = cfg.wind_gust_std * std::sqrt(1.0 - wind_decay_ * wind_decay_);
  }

  /// On the reference's first state, attitude along the required specific force, hover thrusts.
  State initial_state() {
    const QuadrotorParams& P = cfg_.params;
    const KinematicState s0 = reference_.samples().front();
    const Vec3 e3 = Vec3::UnitZ();
    State x{};
    set3(x, 0, s0.position);
    set3(x, 3, s0.velocity);
    const Vec3 f0 = s0.acceleration + P.gravity * e3;
    const Eigen::Quaterniond q0 = Eigen::Quaterniond::FromTwoVectors(e3, f0.normalized());
    x[6] = q0.w(), x[7] = q0.x(), x[8] = q0.y(), x[9] = q0.z();
    for (std::size_t i = 0; i < 4; ++i) x[13 + i] = P.mass * f0.norm() / 4.0;
    rotor_command_ = Eigen::Vector4d::Constant(P.mass * f0.norm() / 4.0);
    return x;
  }

  void control(double t, const State& s) {
    const KinematicState ref = reference_.at(t);
    Vec3 p = get3(s, 0), v = get3(s, 3);
    if (cfg_.position_noise_std > 0) p += cfg_.position_noise_std * normal_vec3(rng_);
    if (cfg_.velocity_noise_std > 0) v += cfg_.velocity_noise_std * normal_vec3(rng_);
    const Eigen::Matrix3d R = attitude(s).normalized().toRotationMatrix();
    const double h = 0.01;  // the reference's jerk by central differences
    const Vec3 jerk =
        (reference_.at(t + h).acceleration - reference_.at(t - h).acceleration) / (2 * h);
    const Wrench wrench = controller_.command(ref, jerk, p, v, R, get3(s, 10));
    const RotorCommand rotors = model_.mixer().allocate(wrench.thrust, wrench.moment);
    rotor_command_ = rotors.thrusts;
    result_.max_rotor_thrust = std::max(result_.max_rotor_thrust, rotors.thrusts.maxCoeff());
    result_.saturated_steps += rotors.saturated;
    result_.max_tilt =
        std::max(result_.max_tilt, std::acos(std::clamp((R * Vec3::UnitZ()).z(), -1.0, 1.0)));
  }

  void before_step(double /*h*/) {
    if (cfg_.wind_gust_std > 0) {
      for (int a = 0; a < 3; ++a) gust_[a] = wind_decay_ * gust_[a] + wind_kick_ * normal01(rng_);
    }
    wind_ = cfg_.wind_mean + gust_;
  }

  void derivative(const State& s, State& ds) const {
    model_.derivative(s, ds, rotor_command_, wind_);
  }

  static void after_step(State& x) {
    const Eigen::Quaterniond q = attitude(x).normalized();
    x[6] = q.w(), x[7] = q.x(), x[8] = q.y(), x[9] = q.z();
  }

  void record(double t, const State& x) {
    result_.states.push_back(
        {t, get3(x, 0), get3(x, 3), model_.acceleration(x, rotor_command_, wind_)});
  }

 private:
  const SampledReference& reference_;
  const QuadrotorConfig& cfg_;
  QuadrotorModel model_;
  Se3Controller controller_;
  Rng rng_;
  FlightResult& result_;
  Eigen::Vector4d rotor_command_ = Eigen::Vector4d::Zero();
  Vec3 wind_, gust_ = Vec3::Zero();
  double wind_decay_ = 1.0, wind_kick_ = 0.0;
};

}  // namespace

FlightResult fly_quadrotor(const SampledReference& reference, const QuadrotorConfig& cfg,
                           std::uint64_t seed) {
  const auto wall_start = std::chrono::steady_clock::now();
  FlightResult result;
  QuadrotorFlight flight(reference, cfg, seed, result);
  QuadrotorState x = flight.initial_state();
  fly_reference(reference, flight, x, 1.0 / cfg.integration_rate, 1.0 / cfg.control_rate);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tau4d
