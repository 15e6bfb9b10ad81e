// Tests of the world module: Eqs. 1–2, Eq. 8, continuous-time conflicts, the simulation and its
// Eq. 13 accounting, and the case generator.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "property.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/sim/apf.hpp"
#include "tau4d/sim/comm_graph.hpp"
#include "tau4d/sim/conflicts.hpp"
#include "tau4d/sim/simulation.hpp"
#include "tau4d/sim/stepped_simulation.hpp"

namespace tau4d {
namespace {

TEST(CommGraph, WeightsFollowEquationTwoWithTheSeedsSign) {
  EXPECT_DOUBLE_EQ(comm_weight(1.0, 20.0, 1.0), 1.0);   // at R_safe
  EXPECT_DOUBLE_EQ(comm_weight(20.0, 20.0, 1.0), 0.0);  // at R_c
  EXPECT_DOUBLE_EQ(comm_weight(20.5, 20.0, 1.0), 0.0);  // out of range
  EXPECT_DOUBLE_EQ(comm_weight(10.5, 20.0, 1.0), 0.5);
  EXPECT_GT(comm_weight(0.5, 20.0, 1.0), 1.0);  // keeps growing inside R_safe
  const std::vector<Vec3> p = {{0, 0, 0}, {10.5, 0, 0}, {40, 0, 0}};
  const Eigen::MatrixXd L = comm_laplacian(p, 20.0, 1.0);
  EXPECT_DOUBLE_EQ(L(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(L(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(L(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(L(0, 0), -0.5);  // the seed's diagonal: Σ ω_ij ≤ 0
  EXPECT_NEAR(L.row(0).sum(), 0.0, 1e-15);
}

TEST(Apf, RepulsionIsZeroAtTheRangeAndSaturatesInsideRSafe) {
  const ApfParams apf;
  EXPECT_DOUBLE_EQ(repulsion_magnitude(15.0, 1.0, 15.0, apf), 0.0);
  EXPECT_DOUBLE_EQ(repulsion_magnitude(16.0, 1.0, 15.0, apf), 0.0);
  const double peak = apf.zeta / apf.epsilon - apf.zeta / (14.0 * 14.0 + apf.epsilon);
  EXPECT_DOUBLE_EQ(repulsion_magnitude(1.0, 1.0, 15.0, apf), peak);
  EXPECT_DOUBLE_EQ(repulsion_magnitude(0.2, 1.0, 15.0, apf), peak);
  double previous = peak;
  for (double d = 1.1; d < 15.0; d += 0.1) {
    const double f = repulsion_magnitude(d, 1.0, 15.0, apf);
    EXPECT_LE(f, previous);
    EXPECT_GE(f, 0.0);
    previous = f;
  }
  const std::vector<Vec3> others = {{3, 0, 0}};
  const std::vector<Sphere> obstacles = {{{0, 0, -5}, 2.0}};
  const Vec3 f = repulsion(Vec3::Zero(), others, obstacles, 1.0, 15.0, apf);
  EXPECT_LT(f.x(), 0.0);  // pushed away from the UAV at +x
  EXPECT_GT(f.z(), 0.0);  // and up, away from the obstacle below
  EXPECT_NEAR(f.y(), 0.0, 1e-15);
  EXPECT_NEAR(f.x(), -repulsion_magnitude(3.0, 1.0, 15.0, apf), 1e-15);
  EXPECT_NEAR(f.z(), repulsion_magnitude(3.0, 1.0, 15.0, apf), 1e-15);
}

TEST(Conflicts, ClosestApproachMatchesBruteForce) {
  Rng rng(mix_seed(test::seed(), 11));
  for (int i = 0; i < 2000; ++i) {
    Vec3 a0, a1, b0, b1;
    for (int k = 0; k < 3; ++k) {
      a0[k] = uniform(rng, -5, 5), a1[k] = uniform(rng, -5, 5);
      b0[k] = uniform(rng, -5, 5), b1[k] = uniform(rng, -5, 5);
    }
    double brute = 1e300;
    for (int g = 0; g <= 10000; ++g) {
      const double s = g / 10000.0;
      brute = std::min(brute, ((a0 + s * (a1 - a0)) - (b0 + s * (b1 - b0))).norm());
    }
    const double exact = min_distance_moving_points(a0, a1, b0, b1);
    ASSERT_LE(exact, brute + 1e-12);
    ASSERT_GE(exact, brute - 1e-4);
  }
  const Sphere s{{0, 0, 0}, 1.0};
  EXPECT_NEAR(min_clearance_segment({-5, 2, 0}, {5, 2, 0}, s), 1.0, 1e-15);
  EXPECT_NEAR(min_clearance_segment({2, 0, 0}, {5, 0, 0}, s), 1.0, 1e-15);
}

Scenario lone_uav(double t0, const Vec3& v0, const Waypoint& goal) {
  Scenario sc;
  sc.name = "lone";
  sc.space.min = Vec3::Constant(-100);
  sc.space.max = Vec3::Constant(100);
  UavSpec u;
  u.id = "uav1";
  u.start.time = t0;
  u.start.position = {1, 2, 3};
  u.start.velocity = v0;
  u.waypoints.push_back(goal);
  sc.uavs.push_back(u);
  return sc;
}

TEST(Simulation, LoneUavFliesTheExactClosedForm) {
  Rng rng(mix_seed(test::seed(), 12));
  for (int trial = 0; trial < 50; ++trial) {
    const double t0 = uniform(rng, -10.0, 10.0);
    const Vec3 v0(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Waypoint goal{t0 + uniform(rng, 5.0, 30.0),
                        Vec3(uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -20, 20)),
                        Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1))};
    const Scenario sc = lone_uav(t0, v0, goal);
    const Vec3 k(uniform(rng, 0.1, 0.45), uniform(rng, 0.1, 0.45), uniform(rng, 0.1, 0.45));
    ItaugPlanner planner(k);
    const SimulationResult r = simulate(sc, planner);
    const ItaugTrajectory reference(sc.uavs[0].start, goal, k);
    const auto& samples = r.uavs[0].samples;
    ASSERT_GE(samples.size(), 2u);
    EXPECT_DOUBLE_EQ(samples.front().time, t0);
    EXPECT_DOUBLE_EQ(samples.back().time, goal.time);
    for (const KinematicState& s : samples) {
      ASSERT_LE((s.position - reference.position(s.time)).norm(), 1e-6)
          << "trial " << trial << " t=" << s.time << " fallbacks " << r.metrics.fallbacks << " k "
          << r.uavs[0].decisions.back().k.transpose() << " ref k " << reference.k().transpose()
          << " modes " << int(reference.axis(0).mode()) << int(reference.axis(1).mode())
          << int(reference.axis(2).mode());
    }
    EXPECT_LE((samples.back().position - goal.position).norm(), 1e-9);
    EXPECT_LE((samples.back().velocity - goal.velocity).norm(), 1e-9);
    EXPECT_EQ(r.metrics.uav_conflicts, 0);
  }
}

/// Records every observed step cost, to check that they sum to Eq. 13.
class RecordingPlanner final : public Planner {
 public:
  explicit RecordingPlanner(Vec3 k) : inner_(k) {}
  std::string_view name() const override { return "recording"; }
  void decide(const SimulationView& v, std::span<const std::size_t> d,
              std::span<Decision> out) override {
    inner_.decide(v, d, out);
    for (const std::size_t i : d) decisions[i]++;
  }
  void observe(std::size_t uav, double step_cost, bool leg_done) override {
    sums[uav] += step_cost;
    if (leg_done) legs[uav]++;
  }
  std::map<std::size_t, double> sums;
  std::map<std::size_t, int> legs, decisions;

 private:
  ItaugPlanner inner_;
};

TEST(Simulation, StepCostsSumExactlyToEquationThirteen) {
  GeneratorConfig cfg;
  for (int c = 0; c < 5; ++c) {
    const auto sc = generate_case(cfg, 77, c);
    ASSERT_TRUE(sc.has_value());
    RecordingPlanner planner(Vec3(0.1, 0.3, 0.45));
    const SimulationResult r = simulate(*sc, planner);
    for (std::size_t i = 0; i < sc->uavs.size(); ++i) {
      EXPECT_NEAR(planner.sums[i], r.uavs[i].metrics.cost, 1e-9 * (1 + r.uavs[i].metrics.cost));
      EXPECT_EQ(planner.legs[i], 1);
      EXPECT_EQ(planner.decisions[i], 20);  // Δt_d = 1 s over T = 20 s
      EXPECT_EQ(r.uavs[i].samples.size(), 401u);
      EXPECT_LE(r.uavs[i].metrics.arrival_position_error, 1e-9);
      EXPECT_LE(r.uavs[i].metrics.arrival_velocity_error, 1e-9);
      EXPECT_GE(r.uavs[i].metrics.cost, r.uavs[i].metrics.length);  // every term is ≥ 0
    }
  }
}

TEST(SteppedSimulation, DrivenDecisionByDecisionItIsTheSimulation) {
  for (int c = 0; c < 3; ++c) {
    Scenario sc = *generate_case(GeneratorConfig{}, 78, c);
    if (c == 2) {  // a second leg, smooth onsets and a jerk limit
      for (UavSpec& u : sc.uavs) u.waypoints.push_back({35.0, u.start.position, Vec3::Zero()});
      sc.j_max = 20.0;
    }
    ItaugPlanner whole(Vec3(0.2, 0.3, 0.4)), stepped(Vec3(0.2, 0.3, 0.4));
    const SimulationResult expected = simulate(sc, whole);
    SteppedSimulation sim(sc, SimulationConfig{}, stepped);
    int instants = 0;
    while (!sim.run_to_decision().empty()) {
      sim.step();
      ++instants;
    }
    EXPECT_EQ(instants, c == 2 ? 35 : 20);  // every second of the mission (t = 0, 1, …)
    ASSERT_TRUE(sim.done());
    const SimulationResult& got = sim.result();
    EXPECT_EQ(got.metrics.cost_mean, expected.metrics.cost_mean);
    for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
      ASSERT_EQ(got.uavs[i].samples.size(), expected.uavs[i].samples.size());
      for (std::size_t s = 0; s < got.uavs[i].samples.size(); ++s) {
        ASSERT_EQ(got.uavs[i].samples[s].position, expected.uavs[i].samples[s].position);
        ASSERT_EQ(got.uavs[i].samples[s].acceleration, expected.uavs[i].samples[s].acceleration);
      }
    }
  }
}

TEST(Simulation, ConflictsAreCountedOncePerPairAndCharged) {
  // Two UAVs swap places head-on, 0.6 m apart laterally: closer than R_safe when they pass.
  Scenario sc;
  sc.name = "head-on";
  sc.space.max = Vec3::Constant(25);
  for (int i = 0; i < 2; ++i) {
    UavSpec u;
    u.id = i == 0 ? "a" : "b";
    const double y = 12.5 + (i == 0 ? 0.3 : -0.3);
    u.start.position = i == 0 ? Vec3(2, y, 12.5) : Vec3(23, y, 12.5);
    u.waypoints.push_back({20.0, i == 0 ? Vec3(23, y, 12.5) : Vec3(2, y, 12.5), Vec3::Zero()});
    sc.uavs.push_back(u);
  }
  SimulationConfig cfg;
  cfg.repulsion = RepulsionMode::kFeatureOnly;  // no push: they pass 0.6 m apart
  ItaugPlanner planner;
  const SimulationResult r = simulate(sc, planner, cfg);
  EXPECT_EQ(r.metrics.uav_conflicts, 1);
  EXPECT_NEAR(r.metrics.min_separation, 0.6, 1e-9);
  for (const auto& u : r.uavs) {
    EXPECT_EQ(u.metrics.terms.uav_conflicts, 1);
    EXPECT_GE(u.metrics.cost, cfg.cost.uav_conflict);
  }
  // With the repulsion acting (option B) the push widens the gap and both still arrive.
  ItaugPlanner planner2;
  const SimulationResult pushed = simulate(sc, planner2);
  EXPECT_GT(pushed.metrics.min_separation, 0.6 + 0.1);
  EXPECT_LE(pushed.metrics.arrival_position_error_max, 1e-9);
  EXPECT_LE(pushed.metrics.arrival_velocity_error_max, 1e-9);
}

TEST(Simulation, MultiLegAndStaggeredStarts) {
  Scenario sc;
  sc.name = "legs";
  sc.space.max = Vec3::Constant(100);
  for (int i = 0; i < 2; ++i) {
    UavSpec u;
    u.id = "u" + std::to_string(i);
    u.start.time = 0.5 + 3.3 * i;
    u.start.position = Vec3(10 + 40 * i, 10, 10);
    u.waypoints.push_back({u.start.time + 10.7, Vec3(30 + 40 * i, 20, 15), Vec3(1, 0, 0)});
    u.waypoints.push_back({u.start.time + 25.0, Vec3(30 + 40 * i, 40, 20), Vec3(0, 1, 0)});
    sc.uavs.push_back(u);
  }
  ASSERT_TRUE(validate(sc).empty());
  ItaugPlanner planner;
  const SimulationResult r = simulate(sc, planner);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& s = r.uavs[i].samples;
    EXPECT_DOUBLE_EQ(s.front().time, sc.uavs[i].start.time);
    EXPECT_DOUBLE_EQ(s.back().time, sc.uavs[i].waypoints.back().time);
    bool passed_first = false;
    for (const auto& k : s) {
      if (k.time == sc.uavs[i].waypoints[0].time) {
        passed_first = true;
        EXPECT_LE((k.position - sc.uavs[i].waypoints[0].position).norm(), 1e-9);
      }
    }
    EXPECT_TRUE(passed_first);
    EXPECT_LE(r.uavs[i].metrics.arrival_position_error, 1e-9);
    EXPECT_LE(r.uavs[i].metrics.arrival_velocity_error, 1e-9);
    EXPECT_EQ(r.uavs[i].decisions.front().time, sc.uavs[i].start.time);
  }
}

/// Fixed k = 0.3, recording, at every decision at a leg's start, how far each deciding UAV's plan
/// before the decision is from its state now and from its leg's goal at the goal's time, and
/// whether it is the plan of the UAV's executed k.
class PlanBeforeDecision : public DecisionPolicy {
 public:
  void decide(const SimulationView& view, std::span<const std::size_t> deciding,
              std::span<Decision> out) override {
    for (const std::size_t i : deciding) {
      const UavView& u = view.uavs[i];
      if (std::abs(view.time - u.leg_start_time) > 1e-9) continue;  // not at a leg's start
      from_state.push_back((u.plan.position(view.time) - u.state.position).norm());
      from_goal.push_back((u.plan.position(u.goal.time) - u.goal.position).norm());
      predicted.push_back(u.plan == ItaugTrajectory(u.state, u.goal, u.k, view.config->guard));
    }
    for (Decision& d : out) d.k = CouplingCoefficients::Constant(0.3);
  }
  std::vector<double> from_state, from_goal;
  std::vector<bool> predicted;
};

TEST(Simulation, BeforeItDecidesAUavsPlanIsTheOneItsNeighboursPredict) {
  // At take-off and at a leg switch a UAV broadcasts, until its decision, I-tau-G from its state
  // to the new goal with its executed k (not an empty plan, not the last leg's).
  Scenario sc;
  sc.name = "legs";
  sc.space.max = Vec3::Constant(100);
  UavSpec u;
  u.id = "u0";
  u.start.position = Vec3(10, 10, 10);
  u.waypoints.push_back({10.0, Vec3(30, 20, 15), Vec3(1, 0, 0)});
  u.waypoints.push_back({25.0, Vec3(30, 40, 20), Vec3(0, 1, 0)});
  sc.uavs.push_back(u);
  ASSERT_TRUE(validate(sc).empty());
  PlanBeforeDecision planner;
  (void)simulate(sc, planner);
  ASSERT_EQ(planner.from_goal.size(), 2u);
  for (std::size_t d = 0; d < 2; ++d) {
    EXPECT_LE(planner.from_state[d], 1e-9) << d;
    EXPECT_LE(planner.from_goal[d], 1e-6) << d;
    EXPECT_TRUE(planner.predicted[d]) << d;
  }
}

TEST(Simulation, IsDeterministic) {
  const auto sc = generate_case(GeneratorConfig{}, 5, 3);
  ASSERT_TRUE(sc.has_value());
  ItaugPlanner p1, p2;
  const SimulationResult a = simulate(*sc, p1), b = simulate(*sc, p2);
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    ASSERT_EQ(a.uavs[i].samples.size(), b.uavs[i].samples.size());
    for (std::size_t m = 0; m < a.uavs[i].samples.size(); ++m) {
      ASSERT_EQ(a.uavs[i].samples[m].position, b.uavs[i].samples[m].position);
    }
    EXPECT_EQ(a.uavs[i].metrics.cost, b.uavs[i].metrics.cost);
  }
}

TEST(Generator, CasesAreValidFeasibleAndReproducible) {
  GeneratorConfig cfg;
  for (int c = 0; c < 40; ++c) {
    const auto a = generate_case(cfg, 1, c), b = generate_case(cfg, 1, c);
    ASSERT_TRUE(a.has_value());
    EXPECT_TRUE(validate(*a).empty());
    EXPECT_TRUE(speed_feasible_for_action_box(*a, cfg.k_min, cfg.k_max));
    ASSERT_EQ(a->uavs.size(), 5u);
    EXPECT_EQ(a->obstacles.size(), 3u);
    const Vec3 vt = a->uavs[0].waypoints[0].velocity;
    for (std::size_t i = 0; i < a->uavs.size(); ++i) {
      EXPECT_EQ(a->uavs[i].start.position, b->uavs[i].start.position);
      EXPECT_EQ(a->uavs[i].start.velocity, Vec3::Zero());  // hovering starts
      EXPECT_EQ(a->uavs[i].waypoints[0].velocity, vt);     // one common goal velocity
      EXPECT_LE(vt.norm(), cfg.goal_speed_max);
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GE((a->uavs[i].start.position - a->uavs[j].start.position).norm(),
                  cfg.start_spacing);
        EXPECT_GE((a->uavs[i].waypoints[0].position - a->uavs[j].waypoints[0].position).norm(),
                  cfg.formation_spacing_min - 1e-9);
      }
      for (const Sphere& s : a->obstacles) {
        EXPECT_GE(clearance(a->uavs[i].start.position, s), cfg.r_safe + cfg.obstacle_margin);
        EXPECT_GE(clearance(a->uavs[i].waypoints[0].position, s), cfg.r_safe + cfg.obstacle_margin);
      }
    }
  }
  EXPECT_NE(generate_case(cfg, 1, 0)->uavs[0].start.position,
            generate_case(cfg, 2, 0)->uavs[0].start.position);
}

TEST(Generator, FixedWingPresetGivesCruisingFormationCases) {
  const GeneratorConfig cfg = fixedwing_preset();
  for (int c = 0; c < 5; ++c) {
    const auto sc = generate_case(cfg, 3, c);
    ASSERT_TRUE(sc.has_value());
    EXPECT_TRUE(validate(*sc).empty());
    ASSERT_TRUE(sc->a_max.has_value());
    EXPECT_EQ(sc->uavs.size(), 3u);
    for (const UavSpec& u : sc->uavs) {
      EXPECT_NEAR(u.start.velocity.norm(), cfg.cruise_speed, 1e-9);
      const Waypoint& g = u.waypoints[0];
      const double average = (g.position - u.start.position).norm() / (g.time - u.start.time);
      EXPECT_GE(average, cfg.average_speed_min);
      EXPECT_LE(average, cfg.average_speed_max);
      EXPECT_GE(g.velocity.norm(), cfg.goal_speed_min - 1e-9);
      EXPECT_NEAR(g.velocity.z(), 0.0, 1e-12);  // level goal velocity
    }
  }
}

// The vector draws have one order on every compiler (g++ evaluates call arguments right to left,
// clang left to right): the last component first.
TEST(Random, VectorDrawsTakeTheLastComponentFirst) {
  Rng a(mix_seed(11, 4)), b(mix_seed(11, 4));
  const Vec3 u = uniform_vec3(a, -2.0, 3.0);
  const double z = uniform(b, -2.0, 3.0), y = uniform(b, -2.0, 3.0), x = uniform(b, -2.0, 3.0);
  EXPECT_EQ(u, Vec3(x, y, z));
  const Vec3 n = normal_vec3(a);
  const double nz = normal01(b), ny = normal01(b), nx = normal01(b);
  EXPECT_EQ(n, Vec3(nx, ny, nz));
  EXPECT_NE(u.x(), u.z());
}

TEST(Generator, ImpossibleRequestsReturnNothing) {
  GeneratorConfig cfg;
  cfg.size = 5.0;
  cfg.uavs = 40;
  cfg.max_attempts = 20;
  EXPECT_FALSE(generate_case(cfg, 1, 0).has_value());
}

TEST(ScenarioValidation, ReportsEveryKindOfProblem) {
  const auto base = generate_case(GeneratorConfig{}, 3, 0);
  ASSERT_TRUE(base.has_value());
  auto first_path = [](const Scenario& s) {
    const auto p = validate(s);
    return p.empty() ? std::string() : p.front().path;
  };
  Scenario s = *base;
  s.r_avoid = 0.5;
  EXPECT_EQ(first_path(s), "r_avoid");
  s = *base;
  s.uavs[2].waypoints[0].time = -1.0;
  EXPECT_EQ(first_path(s), "uavs[2].waypoints[0].time");
  s = *base;
  s.uavs[1].id = s.uavs[0].id;
  EXPECT_EQ(first_path(s), "uavs[1].id");
  s = *base;
  s.uavs[0].start.position = s.obstacles[0].center;
  EXPECT_EQ(first_path(s), "uavs[0].start.position");
  s = *base;
  s.uavs[3].waypoints[0].position.x() = 30.0;
  EXPECT_EQ(first_path(s), "uavs[3].waypoints[0].position");
  s = *base;
  s.obstacles[1].radius = 0.0;
  EXPECT_EQ(first_path(s), "obstacles[1].radius");
  s = *base;
  s.uavs.clear();
  EXPECT_EQ(first_path(s), "uavs");
}

}  // namespace
}  // namespace tau4d
