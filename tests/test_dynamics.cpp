// Vehicle models: quadrotor hover and step responses, limits and energy; fixed-wing limits and
// 4D tracking; the fixed-wing mission file.
#include <gtest/gtest.h>

#include <cmath>

#include "tau4d/core/random.hpp"
#include "tau4d/dynamics/fixedwing.hpp"
#include "tau4d/dynamics/mixer.hpp"
#include "tau4d/dynamics/quadrotor.hpp"
#include "tau4d/dynamics/quadrotor_model.hpp"
#include "tau4d/experiments/tracking.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/sim/simulation.hpp"
#include "tau4d/sim/simulation_plan.hpp"

namespace tau4d {
namespace {

TEST(Mixer, TheAllocationIsTheRotorGeometrysJacobian) {
  // Thrust and moments of rotor thrusts f, from the rotors' positions (X frame, arm l, rotor i at
  // 45° + 90°·i) and their drag torques: M = Σ r_i × (0, 0, f_i) + Σ ±c_Q f_i e3.
  const QuadrotorParams p;
  const Mixer mixer(p);
  Rng rng(3);
  std::uniform_real_distribution<double> thrust(0.0, p.rotor_thrust_max);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector4d f(thrust(rng), thrust(rng), thrust(rng), thrust(rng));
    Eigen::Vector4d expected = Eigen::Vector4d::Zero();
    for (int i = 0; i < 4; ++i) {
      const double theta = M_PI / 4 + i * M_PI / 2;
      const Vec3 r(p.arm_length * std::cos(theta), p.arm_length * std::sin(theta), 0.0);
      const Vec3 m = r.cross(Vec3(0, 0, f(i))) +
                     Vec3(0, 0, (i % 2 == 0 ? 1.0 : -1.0) * p.drag_torque_ratio * f(i));
      expected += Eigen::Vector4d(f(i), m.x(), m.y(), m.z());
    }
    EXPECT_LT((mixer.wrench(f) - expected).norm(), 1e-12);
  }
}

TEST(Mixer, WithinTheRotorsRangeItGivesTheWrenchAsked) {
  const QuadrotorParams p;
  const Mixer mixer(p);
  const RotorCommand c = mixer.allocate(15.0, Vec3(0.2, -0.3, 0.02));
  EXPECT_FALSE(c.saturated);
  EXPECT_LT((mixer.wrench(c.thrusts) - Eigen::Vector4d(15.0, 0.2, -0.3, 0.02)).norm(), 1e-12);
}

TEST(Mixer, SaturationKeepsTheThrustAndGivesUpYawFirst) {
  const QuadrotorParams p;
  const Mixer mixer(p);
  // Moderate roll and pitch with far more yaw than the rotors can give: roll, pitch and thrust
  // stay exact, yaw is cut to what is left, every rotor within its range.
  const RotorCommand c = mixer.allocate(20.0, Vec3(0.3, 0.2, 5.0));
  EXPECT_TRUE(c.saturated);
  const Eigen::Vector4d w = mixer.wrench(c.thrusts);
  EXPECT_NEAR(w(0), 20.0, 1e-12);
  EXPECT_NEAR(w(1), 0.3, 1e-12);
  EXPECT_NEAR(w(2), 0.2, 1e-12);
  EXPECT_GT(w(3), 0.0);
  EXPECT_LT(w(3), 5.0);
  // A roll moment beyond the rotors: roll and pitch are scaled together (their ratio kept), the
  // thrust kept, and yaw gets only what the rotors still have.
  const RotorCommand r = mixer.allocate(20.0, Vec3(40.0, 20.0, 1.0));
  const Eigen::Vector4d wr = mixer.wrench(r.thrusts);
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(wr(0), 20.0, 1e-12);
  EXPECT_NEAR(wr(1) / wr(2), 2.0, 1e-9);
  EXPECT_LT(wr(1), 40.0);
  EXPECT_GE(wr(3), 0.0);
  EXPECT_LT(wr(3), 1.0);
  for (const RotorCommand& cmd : {c, r}) {
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(cmd.thrusts(i), p.rotor_thrust_min);
      EXPECT_LE(cmd.thrusts(i), p.rotor_thrust_max);
    }
  }
}

TEST(QuadrotorModel, ItsDerivativeMatchesFiniteDifferencesOfTheExactMotion) {
  // Torque-free spin about a principal axis with hover thrust and no drag: the exact motion is
  // q(t) = q0 ⊗ (cos(|ω|t/2), sin(|ω|t/2) ω̂), ω constant, and v̇ = (T/m) R e3 − g e3. The model's
  // q̇ and v̇ must equal central differences of it.
  QuadrotorParams p;
  p.linear_drag = 0.0;
  const QuadrotorModel model(p);
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 w = 0.7 * Vec3::Unit(axis);
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
    const auto q_at = [&](double t) {
      return q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
    };
    QuadrotorState x{};
    const Eigen::Quaterniond q = q_at(0.0);
    x[6] = q.w(), x[7] = q.x(), x[8] = q.y(), x[9] = q.z();
    set3(x, 10, w);
    for (std::size_t i = 0; i < 4; ++i) x[13 + i] = 3.0;
    QuadrotorState dx{};
    const Eigen::Vector4d rotors = Eigen::Vector4d::Constant(3.0);
    model.derivative(x, dx, rotors, Vec3::Zero());
    const double h = 1e-5;
    const Eigen::Quaterniond qp = q_at(h), qm = q_at(-h);
    const Eigen::Vector4d fd((qp.w() - qm.w()) / (2 * h), (qp.x() - qm.x()) / (2 * h),
                             (qp.y() - qm.y()) / (2 * h), (qp.z() - qm.z()) / (2 * h));
    EXPECT_LT((fd - Eigen::Vector4d(dx[6], dx[7], dx[8], dx[9])).norm(), 1e-8) << axis;
    EXPECT_LT(get3(dx, 10).norm(), 1e-12) << axis;  // principal axis: no ω̇
    const Vec3 expected_acc =
        (12.0 / p.mass) * (q.toRotationMatrix() * Vec3::UnitZ()) - p.gravity * Vec3::UnitZ();
    EXPECT_LT((get3(dx, 3) - expected_acc).norm(), 1e-12) << axis;
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(dx[13 + i], 0.0);  // thrusts at their command
  }
}

std::vector<KinematicState> constant_reference(const Vec3& p, double duration, double dt = 0.05) {
  std::vector<KinematicState> out;
  for (int k = 0; k * dt <= duration + 1e-9; ++k) {
    KinematicState s;
    s.time = k * dt;
    s.position = p;
    out.push_back(s);
  }
  return out;
}

TEST(Quadrotor, HoversInPlace) {
  const FlightResult f = fly_quadrotor(SampledReference(constant_reference({1, 2, 3}, 10.0)));
  for (const KinematicState& s : f.states) {
    EXPECT_LT((s.position - Vec3(1, 2, 3)).norm(), 1e-6);
    EXPECT_LT(s.velocity.norm(), 1e-6);
  }
  // Hover thrust: each rotor carries a quarter of the weight.
  const QuadrotorParams p;
  EXPECT_NEAR(f.max_rotor_thrust, p.mass * p.gravity / 4.0, 1e-6);
  EXPECT_EQ(f.saturated_steps, 0);
}

TEST(Quadrotor, StepResponseSettlesWithoutBlowingUp) {
  // The reference jumps 1 m east at t = 0 (an infeasible step): the closed loop must settle.
  auto ref = constant_reference({1, 0, 5}, 8.0);
  QuadrotorConfig cfg;
  std::vector<KinematicState> start = ref;
  start.front().position = Vec3(0, 0, 5);  // the vehicle starts 1 m away
  const FlightResult g = fly_quadrotor(SampledReference(start), cfg);
  double overshoot = 0.0;
  for (const KinematicState& s : g.states) overshoot = std::max(overshoot, s.position.x() - 1.0);
  EXPECT_LT(overshoot, 0.25);                                          // damped: little overshoot
  EXPECT_LT((g.states.back().position - Vec3(1, 0, 5)).norm(), 0.01);  // settled within 8 s
  EXPECT_LT(std::abs(g.states.back().position.z() - 5.0), 0.01);
  EXPECT_LE(g.max_tilt, cfg.gains.max_tilt + 0.15);  // the commanded tilt limit, plus overshoot
  EXPECT_LE(g.max_rotor_thrust, cfg.params.rotor_thrust_max + 1e-12);
}

TEST(Quadrotor, FreeFallWithMotorsAtMinimumConservesEnergy) {
  // With every rotor forced to zero thrust and no drag, kinetic + potential energy is constant.
  QuadrotorConfig cfg;
  cfg.params.rotor_thrust_max = 0.0;
  cfg.params.linear_drag = 0.0;
  std::vector<KinematicState> ref = constant_reference({0, 0, 100}, 2.0);
  for (auto& s : ref) s.velocity = Vec3(2, 0, 0);
  ref.front().velocity = Vec3(2, 0, 0);
  const FlightResult f = fly_quadrotor(SampledReference(ref), cfg);
  const double e0 = 0.5 * f.states.front().velocity.squaredNorm() +
                    cfg.params.gravity * f.states.front().position.z();
  for (const KinematicState& s : f.states) {
    const double e = 0.5 * s.velocity.squaredNorm() + cfg.params.gravity * s.position.z();
    EXPECT_NEAR(e, e0, 1e-3 * e0);  // the motors decay from hover thrust within a few τ, then coast
  }
  EXPECT_NEAR(f.states.back().position.z(), 100.0 - 0.5 * 9.81 * 4.0, 0.5);
}

TEST(Quadrotor, TracksAPlanWithinTheTargets) {
  Scenario sc;
  sc.name = "solo";
  sc.space.max = Vec3::Constant(25);
  UavSpec u;
  u.id = "q";
  u.start.position = Vec3(2, 3, 4);
  u.waypoints.push_back({20.0, Vec3(20, 18, 15), Vec3(0.5, 0.2, 0)});
  sc.uavs.push_back(u);
  ItaugPlanner planner;
  const SimulationResult plan = simulate(sc, planner);
  const TrackResult r = track_plan(plan_data(sc, plan, "itaug"), TrackOptions{});
  EXPECT_LT(r.metrics.tracking_error_max, 0.2);
  EXPECT_LT(r.metrics.arrival_position_error, 0.1);
  EXPECT_GT(r.flown_seconds, 0.0);  // speed is measured in bench/, never asserted here
}

TEST(FixedWing, RespectsItsLimitsAndTracksAStraightClimb) {
  std::vector<KinematicState> ref;
  for (int k = 0; k <= 1200; ++k) {
    KinematicState s;
    s.time = 0.05 * k;
    s.velocity = Vec3(170, 0, 5);
    s.position = Vec3(0, 0, 1000) + s.time * s.velocity;
    ref.push_back(s);
  }
  const FixedWingFlight f = fly_fixedwing(SampledReference(ref));
  EXPECT_LT((f.states.back().position - ref.back().position).norm(), 1.0);
  // A reference that demands a 10 g turn: the commands stay within the limits.
  std::vector<KinematicState> turn;
  for (int k = 0; k <= 400; ++k) {
    KinematicState s;
    s.time = 0.05 * k;
    const double w = 0.5;  // rad/s at 170 m/s: 85 m/s² lateral
    s.position = Vec3(340 * std::sin(w * s.time), 340 * (1 - std::cos(w * s.time)), 1000);
    s.velocity = Vec3(170 * std::cos(w * s.time), 170 * std::sin(w * s.time), 0);
    s.acceleration = Vec3(-85 * std::sin(w * s.time), 85 * std::cos(w * s.time), 0);
    turn.push_back(s);
  }
  FixedWingConfig cfg;
  const FixedWingFlight g = fly_fixedwing(SampledReference(turn), cfg);
  EXPECT_LE(g.load_factor_max, cfg.params.load_factor_max + 1e-12);
  EXPECT_LE(g.bank_max, cfg.params.bank_max + 1e-12);
  EXPECT_GE(g.airspeed_min, cfg.params.airspeed_min - 1e-9);
  EXPECT_LE(g.airspeed_max, cfg.params.airspeed_max + 1e-9);
  EXPECT_GT(g.limited_steps, 0);
}

TEST(FixedWing, TheFormationMissionValidatesAndIsFlownOnTime) {
  const Scenario mission =
      read_scenario_file(TAU4D_SOURCE_DIR "/scenarios/fixedwing-formation.json");
  ASSERT_EQ(mission.uavs.size(), 3u);
  EXPECT_EQ(mission.uavs[1].start.time - mission.uavs[0].start.time, 30.0);
  ASSERT_TRUE(mission.a_max.has_value());
  // The rally: side by side, 500 m apart, 170 m/s, all at the same time.
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(mission.uavs[i].waypoints[0].time, mission.uavs[0].waypoints[0].time);
    EXPECT_NEAR(mission.uavs[i].waypoints[0].velocity.norm(), 170.0, 1e-9);
  }
  EXPECT_NEAR(
      (mission.uavs[1].waypoints[0].position - mission.uavs[0].waypoints[0].position).norm(), 500.0,
      1e-9);
  ASSERT_TRUE(mission.v_min.has_value());
  ItaugPlanner planner;
  const SimulationResult plan = simulate(mission, planner);
  EXPECT_FALSE(plan.metrics.accel_limit_exceeded);
  EXPECT_FALSE(plan.metrics.speed_limit_exceeded);
  EXPECT_FALSE(plan.metrics.speed_floor_violated);
  TrackOptions o;
  o.vehicle = Vehicle::kFixedWing;
  const TrackResult r = track_plan(plan_data(mission, plan, "itaug"), o);
  EXPECT_LT(r.metrics.arrival_time_error, 0.5);
  for (const TrackedUav& u : r.uavs) EXPECT_LT(u.waypoint_position_error_max, 20.0);
  EXPECT_GT(r.metrics.min_separation, 100.0);
  EXPECT_GE(r.fixedwing_airspeed_min, 120.0);
}

TEST(FixedWing, TauMaqlTrainedAtMissionScalePlansTheMissionWithinItsLimits) {
  const Scenario mission =
      read_scenario_file(TAU4D_SOURCE_DIR "/scenarios/fixedwing-formation.json");
  std::vector<Scenario> cases;
  for (int c = 0; c < 3; ++c) cases.push_back(*generate_case(fixedwing_preset(), 2, c));
  TrainOptions train;
  train.episodes = 40;
  train.maql.position_scale = fixedwing_preset().size;
  MaqlModel model = train_maql(cases, train).model;
  MaqlPlanner planner(model);
  const SimulationResult plan =
      simulate(mission, planner, maql_simulation_config(SimulationConfig{}, model.config));
  EXPECT_FALSE(plan.metrics.speed_limit_exceeded);
  EXPECT_FALSE(plan.metrics.accel_limit_exceeded);
  EXPECT_FALSE(plan.metrics.speed_floor_violated);
  EXPECT_LE(plan.metrics.arrival_position_error_max, 1e-6);
  TrackOptions o;
  o.vehicle = Vehicle::kFixedWing;
  const TrackResult r = track_plan(plan_data(mission, plan, "maql"), o);
  EXPECT_LT(r.metrics.arrival_time_error, 0.5);
  for (const TrackedUav& u : r.uavs) EXPECT_LT(u.waypoint_position_error_max, 20.0);
  EXPECT_GT(r.metrics.min_separation, 100.0);
}

}  // namespace
}  // namespace tau4d
