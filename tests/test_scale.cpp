// Tests of the fleet-scale pieces: the spatial grid, the optimal assignment, the simulation's
// stages against all-pairs sums, thread-count determinism, the swarm and tiled cases, and the
// near-pair verification against the exact fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <set>

#include "cli_fixture.hpp"
#include "property.hpp"
#include "tau4d/core/parallel.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/core/spatial_grid.hpp"
#include "tau4d/experiments/campaign.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/plan/plan_check.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/problem/assignment.hpp"
#include "tau4d/problem/presets.hpp"
#include "tau4d/problem/swarm.hpp"
#include "tau4d/sim/apf.hpp"
#include "tau4d/sim/simulation_stages.hpp"

namespace tau4d {
namespace {

TEST(SpatialGrid, QueriesEqualABruteForceScanInAscendingOrder) {
  Rng rng(test::seed());
  const long rounds = std::max(20L, test::cases() / 100);
  for (long round = 0; round < rounds; ++round) {
    const auto n = static_cast<std::size_t>(1 + uniform_index(rng, 300));
    const double spread = uniform(rng, 1.0, 500.0);
    std::vector<Vec3> points(n);
    std::vector<char> included(n);
    for (std::size_t i = 0; i < n; ++i) {
      points[i] = Vec3(uniform(rng, 0, spread), uniform(rng, 0, spread), uniform(rng, 0, spread));
      if (uniform01(rng) < 0.1) points[i] = points[uniform_index(rng, i + 1)];  // duplicates
      included[i] = uniform01(rng) < 0.8 ? 1 : 0;
    }
    SpatialGrid grid;
    grid.build(points, included, uniform(rng, 0.5, 50.0));
    for (int q = 0; q < 10; ++q) {
      const Vec3 p(uniform(rng, -20, spread + 20), uniform(rng, -20, spread + 20),
                   uniform(rng, -20, spread + 20));
      const double radius = uniform(rng, 0.0, 0.5 * spread);
      std::vector<std::size_t> found, expected;
      grid.query(p, radius, found);
      for (std::size_t i = 0; i < n; ++i) {
        if (included[i] && (points[i] - p).squaredNorm() <= radius * radius) expected.push_back(i);
      }
      ASSERT_EQ(found, expected) << "round " << round;
    }
  }
}

TEST(SpatialGrid, FarApartPointsKeepTheCellCountBounded) {
  std::vector<Vec3> points = {Vec3::Zero(), Vec3::Constant(1e7)};
  SpatialGrid grid;
  grid.build(points, {}, 1.0);
  EXPECT_GT(grid.cell_size(), 1e4);  // grown, not 1e21 cells
  std::vector<std::size_t> found;
  grid.query(Vec3::Constant(1e7), 1.0, found);
  EXPECT_EQ(found, std::vector<std::size_t>{1});
}

/// The cheapest permutation by trying them all.
double brute_force_assignment(const std::vector<double>& cost, std::size_t n) {
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = INFINITY;
  do {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) total += cost[i * n + perm[i]];
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Assignment, HungarianMatchesBruteForceOnRandomMatrices) {
  Rng rng(test::seed() + 1);
  const long rounds = std::max(50L, test::cases() / 20);
  for (long round = 0; round < rounds; ++round) {
    const auto n = static_cast<std::size_t>(1 + uniform_index(rng, 7));
    std::vector<double> cost(n * n);
    const bool integers = uniform01(rng) < 0.3;  // ties
    for (double& c : cost)
      c = integers ? static_cast<double>(uniform_index(rng, 4)) : uniform(rng, -5.0, 50.0);
    const std::vector<std::size_t> pick = optimal_assignment(cost, n);
    std::vector<std::size_t> sorted = pick;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i) << "not a permutation";
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) total += cost[i * n + pick[i]];
    ASSERT_NEAR(total, brute_force_assignment(cost, n), 1e-9) << "round " << round;
  }
}

/// Total squared distance of a pairing.
double pairing_cost(std::span<const Vec3> starts, std::span<const Vec3> goals,
                    const std::vector<std::size_t>& goal_of) {
  double total = 0.0;
  for (std::size_t i = 0; i < starts.size(); ++i)
    total += (goals[goal_of[i]] - starts[i]).squaredNorm();
  return total;
}

TEST(Assignment, AuctionPairingIsWithinItsToleranceOfTheHungarianMethodAndProvesIt) {
  Rng rng(test::seed() + 2);
  const long rounds = std::max(12L, test::cases() / 2000);
  for (long round = 0; round < rounds; ++round) {
    const auto n = static_cast<std::size_t>(1 + uniform_index(rng, 300));
    std::vector<Vec3> starts, goals;
    const int kind = static_cast<int>(round % 4);
    for (std::size_t i = 0; i < n; ++i) {
      // Random blobs; a lattice shifted by whole spacings (ties everywhere); two far-apart clouds
      // split differently (most starts must fly across); every point the same.
      const Vec3 p(static_cast<double>(i % 7), static_cast<double>((i / 7) % 7),
                   static_cast<double>(i / 49));
      switch (kind) {
        case 0:
          starts.push_back(uniform_vec3(rng, 0, 50));
          goals.push_back(uniform_vec3(rng, 0, 50));
          break;
        case 1:
          starts.push_back(4.0 * p);
          goals.push_back(4.0 * (p + Vec3(1, 0, 0)));
          break;
        case 2:
          starts.push_back(uniform_vec3(rng, 0, 10) + Vec3(i % 2 ? 100 : 0, 0, 0));
          goals.push_back(uniform_vec3(rng, 0, 10) + Vec3(i % 3 ? 100 : 0, 0, 0));
          break;
        default:
          starts.emplace_back(3, 3, 3);
          goals.emplace_back(3, 3, 3);
      }
    }
    std::vector<double> cost(n * n);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) cost[a * n + b] = (goals[b] - starts[a]).squaredNorm();
    const double exact = pairing_cost(starts, goals, optimal_assignment(cost, n));
    for (const double tolerance : {1e-2, 1e-6}) {
      const Pairing p = auction_pairing(starts, goals, AuctionOptions{tolerance});
      std::vector<std::size_t> sorted = p.goal_of;
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i) << "not a permutation";
      const double total = pairing_cost(starts, goals, p.goal_of);
      const double slack = 1e-9 * (1.0 + exact);  // rounding of the sums
      EXPECT_NEAR(p.total, total, slack);
      EXPECT_GE(total, exact - slack);
      EXPECT_LE(total, exact / (1.0 - tolerance) + slack) << n << " points, kind " << kind;
      // The certificate: below the optimum, and within the tolerance of the total.
      EXPECT_LE(p.lower_bound, exact + slack) << n << " points, kind " << kind;
      EXPECT_GE(p.lower_bound, total - tolerance * total - slack) << n << " points, kind " << kind;
    }
  }
}

TEST(Assignment, AuctionPairingRefusesPointsItCannotPrice) {
  const std::vector<Vec3> far{Vec3(-1e200, 0, 0), Vec3(1e200, 0, 0)};
  EXPECT_THROW((void)auction_pairing(far, far), std::invalid_argument);
  const std::vector<Vec3> one{Vec3::Zero()};
  EXPECT_THROW((void)auction_pairing(one, far), std::invalid_argument);
  EXPECT_THROW((void)auction_pairing(one, one, AuctionOptions{0.0}), std::invalid_argument);
}

TEST(Assignment, GoalsSwapOnlyBetweenUavsWithTheSameTimes) {
  Scenario sc;
  sc.space = {Vec3::Constant(-100), Vec3::Constant(100)};
  auto uav = [](const char* id, Vec3 start, Vec3 goal, double t) {
    UavSpec u;
    u.id = id;
    u.start.position = start;
    u.waypoints.push_back({t, goal, Vec3::Zero()});
    return u;
  };
  sc.uavs = {uav("a", {0, 0, 0}, {50, 0, 0}, 20), uav("b", {50, 0, 0}, {0, 0, 0}, 20),
             uav("c", {0, 10, 0}, {50, 10, 0}, 25), uav("d", {50, 10, 0}, {0, 10, 0}, 20)};
  const std::vector<std::size_t> goals = assign_goals(sc);
  // a, b and d share their times: b takes a's... the nearest goals; c keeps its own.
  EXPECT_EQ(goals[2], 2u);
  EXPECT_EQ(goals[0], 1u);  // a at x=0 flies to x=0 (b's goal)
  const Scenario assigned = with_assignment(sc, goals);
  EXPECT_EQ(assigned.uavs[0].waypoints[0].position, Vec3(0, 0, 0));
  EXPECT_THROW((void)with_assignment(sc, {0, 0, 2, 3}), std::invalid_argument);
  EXPECT_THROW((void)with_assignment(sc, {2, 1, 0, 3}), std::invalid_argument);  // c's times
}

TEST(SimulationStages, IndexedRepulsionEqualsTheSumOverEveryUav) {
  Rng rng(test::seed() + 2);
  for (int round = 0; round < 20; ++round) {
    const std::optional<Scenario> sc = tiled_case(40, test::seed(), round);
    ASSERT_TRUE(sc.has_value());
    const SimulationConfig cfg;
    SimulationState st(*sc, cfg);
    take_off(st, 0.0);
    for (UavView& u : st.views) {  // scatter them so that many are close
      u.state.position = Vec3(uniform(rng, 0, 40), uniform(rng, 0, 40), uniform(rng, 0, 40));
      u.state.velocity = Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
    }
    index_fleet(st, cfg.sample_dt);
    for (std::size_t i = 0; i < st.views.size(); ++i) {
      std::vector<Vec3> others;
      for (std::size_t j = 0; j < st.views.size(); ++j)
        if (j != i) others.push_back(st.views[j].state.position);
      const Vec3 all = repulsion(st.views[i].state.position, others, sc->obstacles, sc->r_safe,
                                 sc->r_avoid, cfg.apf);
      ASSERT_EQ(st.views[i].repulsion, all) << "round " << round << " uav " << i;
      ASSERT_EQ(st.view.group_size(i), [&] {
        int g = 1;
        for (std::size_t j = 0; j < st.views.size(); ++j)
          g += j != i &&
               (st.views[j].state.position - st.views[i].state.position).norm() <= sc->r_comm;
        return g;
      }());
    }
  }
}

TEST(SimulationStages, FreeFlightFollowsTheClosedFormAndAccountingAddsUp) {
  const std::optional<Scenario> sc = tiled_case(5, 3, 0);
  ASSERT_TRUE(sc.has_value());
  SimulationConfig cfg;
  cfg.repulsion = RepulsionMode::kFeatureOnly;  // every UAV flies its plan
  ItaugPlanner planner(CouplingCoefficients::Constant(0.3));
  SimulationState st(*sc, cfg);
  take_off(st, 0.0);
  index_fleet(st, 0.05);
  decide(st, planner, true);
  for (const UavRuntime& rt : st.runtime) EXPECT_TRUE(rt.plan_fresh);
  advance(st, 0.0, 0.05);
  account(st, 0.05);
  for (std::size_t i = 0; i < st.views.size(); ++i) {
    const KinematicState expected = st.views[i].plan.evaluate(0.05);
    EXPECT_EQ(st.views[i].state.position, expected.position);
    EXPECT_EQ(st.result.uavs[i].samples.size(), 2u);
    const double speed0 = sc->uavs[i].start.velocity.norm(), speed1 = expected.velocity.norm();
    EXPECT_NEAR(st.runtime[i].cost.terms().length, 0.025 * (speed0 + speed1), 1e-15);
  }
}

TEST(CostAccumulator, IncrementsSumToTheEquation13Total) {
  CostWeights w;
  w.uav_conflict = 7.0;
  CostAccumulator acc(w);
  double taken = 0.0;
  Rng rng(5);
  for (int k = 0; k < 100; ++k) {
    acc.add_motion(0.05, uniform(rng, 0, 6), uniform(rng, 0, 6));
    acc.add_proximity(uniform(rng, 0, 1), proximity_step(0.05, uniform(rng, 0, 9), 2.0, 0.1));
    if (k % 17 == 0) acc.add_uav_conflict();
    if (k % 10 == 0) taken += acc.take_increment();
  }
  taken += acc.take_increment();
  EXPECT_NEAR(taken, acc.total(), 1e-9 * acc.total());
  EXPECT_DOUBLE_EQ(acc.total(), acc.terms().total(w));
  EXPECT_EQ(acc.terms().uav_conflicts, 6);
}

/// Everything a plan holds but its wall-clock decision times.
void expect_same_plan(const SimulationResult& a, const SimulationResult& b, const char* what) {
  ASSERT_EQ(a.uavs.size(), b.uavs.size());
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    const UavResult &x = a.uavs[i], &y = b.uavs[i];
    ASSERT_EQ(x.samples.size(), y.samples.size()) << what;
    for (std::size_t k = 0; k < x.samples.size(); ++k) {
      ASSERT_EQ(x.samples[k].position, y.samples[k].position) << what << " uav " << i;
      ASSERT_EQ(x.samples[k].velocity, y.samples[k].velocity) << what;
      ASSERT_EQ(x.samples[k].acceleration, y.samples[k].acceleration) << what;
    }
    ASSERT_EQ(x.decisions.size(), y.decisions.size()) << what;
    for (std::size_t d = 0; d < x.decisions.size(); ++d)
      ASSERT_EQ(x.decisions[d].k, y.decisions[d].k) << what;
    ASSERT_EQ(x.metrics.cost, y.metrics.cost) << what;
    ASSERT_EQ(x.metrics.min_separation, y.metrics.min_separation) << what;
  }
}

TEST(Parallel, TheDynamicLoopCallsEveryIndexOnceOnAnyThreadCount) {
  for (const int threads : {1, 2, 8}) {
    const ThreadLimit limit(threads);
    for (const std::size_t n :
         {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      std::vector<std::atomic<int>> calls(n);
      parallel_for_each_dynamic(n, [&](std::size_t i) { ++calls[i]; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(calls[i].load(), 1) << i << " of " << n;
    }
  }
}

TEST(Campaign, ACasesShapeIsDrawnAsTheCaseIsMade) {
  for (int index = 0; index < 60; ++index) {
    const CampaignCaseShape shape = campaign_case_shape("mixed", 3, index);
    const auto [sc, cls] = campaign_case("mixed", 3, index);
    EXPECT_EQ(shape.case_class, cls) << index;
    EXPECT_EQ(shape.uavs, static_cast<int>(sc.uavs.size())) << index;
    if (cls == "crossing") EXPECT_EQ(shape.central_obstacle, !sc.obstacles.empty()) << index;
  }
}

TEST(Determinism, PlansAreTheSameForOneTwoAndEightThreads) {
  const std::optional<Scenario> sc = tiled_case(100, 7, 0);  // more UAVs than one parallel chunk
  ASSERT_TRUE(sc.has_value());
  std::vector<Scenario> train_cases{*tiled_case(5, 11, 0), *tiled_case(5, 11, 1)};
  TrainOptions options;
  options.episodes = 5;
  const MaqlModel model = train_maql(train_cases, options).model;
  for (const char* name : {"itaug", "maql", "drho"}) {
    PlannerChoice choice;
    choice.name = name;
    choice.model = &model;
    std::vector<PlanOutcome> outcomes;
    for (const int threads : {1, 2, 8}) {
      const ThreadLimit limit(threads);
      PreparedPlanner p = make_planner(choice, SimulationConfig{});
      outcomes.push_back(plan_scenario(*sc, *p.planner, p.simulation));
    }
    for (std::size_t t = 1; t < outcomes.size(); ++t) {
      expect_same_plan(outcomes[0].result, outcomes[t].result, name);
      EXPECT_EQ(outcomes[0].verdict.check.min_separation, outcomes[t].verdict.check.min_separation);
      EXPECT_EQ(outcomes[0].verdict.check.violations.size(),
                outcomes[t].verdict.check.violations.size());
    }
  }
}

TEST(SwarmCases, ShapesKeepTheirSpacingAndCasesAreValid) {
  for (int shape = 0; shape < 5; ++shape) {
    for (const int n : {1, 2, 7, 64, 300}) {
      const auto slots = shape_slots(static_cast<SwarmShape>(shape), n, 4.0, 9);
      ASSERT_EQ(slots.size(), static_cast<std::size_t>(n));
      double nearest = INFINITY;
      for (std::size_t a = 0; a < slots.size(); ++a) {
        for (std::size_t b = a + 1; b < slots.size(); ++b)
          nearest = std::min(nearest, (slots[a] - slots[b]).norm());
      }
      if (n > 1) {
        EXPECT_GE(nearest, 0.59 * 4.0) << to_string(static_cast<SwarmShape>(shape));
      }
    }
  }
  for (int index = 0; index < 10; ++index) {
    SwarmConfig cfg;
    cfg.uavs = 40;
    cfg.obstacles = index % 3;
    const Scenario sc = swarm_case(cfg, 3, index);
    EXPECT_TRUE(validate(sc).empty()) << sc.name;
    EXPECT_EQ(sc.obstacles.size(), static_cast<std::size_t>(index % 3));
    EXPECT_GE(sc.uavs[0].waypoints[0].time, cfg.arrival_time_min);
  }
}

TEST(TiledCases, KeepThePaperDensityAndTwentySeconds) {
  for (const int n : {1, 5, 23, 100, 1000}) {
    const std::optional<Scenario> sc = tiled_case(n, 2, 0);
    ASSERT_TRUE(sc.has_value()) << n;
    EXPECT_EQ(sc->uavs.size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(validate(*sc).empty());
    const Vec3 extent = sc->space.max - sc->space.min;
    const double per_uav = extent.prod() / n;
    const double tiles = std::ceil(n / 5.0);
    EXPECT_LE(per_uav, 1.5 * tiles * 25.0 * 25.0 * 25.0 / n) << n;  // few empty tiles
    EXPECT_EQ(sc->uavs.back().waypoints.back().time, 20.0);
  }
}

TEST(LatticeCases, EveryChangeKeepsTheLatticeSpacingAndCasesAreValid) {
  std::set<LatticeChange> seen;
  for (int index = 0; index < 16; ++index) {
    LatticeConfig cfg;
    cfg.uavs = 1 + (index * 37) % 150;
    const Scenario sc = lattice_case(cfg, 5, index);
    seen.insert(lattice_change(5, index));
    ASSERT_EQ(sc.uavs.size(), static_cast<std::size_t>(cfg.uavs)) << sc.name;
    EXPECT_TRUE(validate(sc).empty()) << sc.name;
    EXPECT_NE(sc.name.find(to_string(lattice_change(5, index))), std::string::npos);
    double nearest = INFINITY, farthest = 0.0;
    for (std::size_t a = 0; a < sc.uavs.size(); ++a) {
      const Waypoint& goal = sc.uavs[a].waypoints[0];
      farthest = std::max(farthest, (goal.position - sc.uavs[a].start.position).norm());
      for (std::size_t b = a + 1; b < sc.uavs.size(); ++b)
        nearest = std::min(nearest, (sc.uavs[a].start.position - sc.uavs[b].start.position).norm());
    }
    if (sc.uavs.size() > 1) {
      EXPECT_NEAR(nearest, cfg.spacing, 1e-9) << sc.name;
    }
    EXPECT_GE(sc.uavs[0].waypoints[0].time, cfg.arrival_time_min);
    if (sc.uavs.size() > 1) EXPECT_GT(farthest, 0.0) << sc.name;
    // Every UAV flies within v_max for every k of the action box, as given and as assigned.
    EXPECT_TRUE(speed_feasible_for_action_box(sc, cfg.k_min, cfg.k_max)) << sc.name;
    EXPECT_TRUE(
        speed_feasible_for_action_box(with_assignment(sc, assign_goals(sc)), cfg.k_min, cfg.k_max))
        << sc.name;
    EXPECT_EQ(lattice_case(cfg, 5, index).uavs.back().waypoints[0].position,
              sc.uavs.back().waypoints[0].position);  // the same seed, the same case
  }
  EXPECT_EQ(seen.size(), 4u);  // rotate, shrink, shift and transpose all occur
}

TEST(Presets, FleetScalePresetsTakeTwentyThousandUavsAndNoMore) {
  for (const char* preset : {"swarm", "lattice", "tiled"}) {
    EXPECT_NO_THROW(validate(PresetRequest{preset, kMaxFleetPresetUavs, 0})) << preset;
    EXPECT_THROW(validate(PresetRequest{preset, kMaxFleetPresetUavs + 1, 0}), std::invalid_argument)
        << preset;
  }
  EXPECT_THROW(validate(PresetRequest{"paper", 10001, 0}), std::invalid_argument);
  EXPECT_TRUE(is_preset_name("lattice"));
}

TEST(PlanCheck, NearPairPruningFallsBackToTheExactMinimumWhenNothingIsNear) {
  // Three hovering UAVs 40, 60 and 100 m apart: nothing within the near cutoff.
  Scenario sc;
  sc.space = {Vec3::Constant(-200), Vec3::Constant(200)};
  sc.obstacles.push_back({Vec3(0, 0, 70), 5.0});
  for (const double x : {0.0, 40.0, 100.0}) {
    UavSpec u;
    u.id = "u" + std::to_string(static_cast<int>(x));
    u.start.position = Vec3(x, 0, 0);
    u.waypoints.push_back({10.0, Vec3(x, 0, 0), Vec3::Zero()});
    sc.uavs.push_back(u);
  }
  ItaugPlanner planner(CouplingCoefficients::Constant(0.3));
  const PlanOutcome outcome = plan_scenario(sc, planner);
  EXPECT_NEAR(outcome.verdict.check.min_separation, 40.0, 1e-6);
  EXPECT_NEAR(outcome.verdict.check.min_clearance, 65.0, 1e-6);
  EXPECT_TRUE(outcome.verdict.check.ok());
}

TEST_F(Cli, LatticeTakesItsSpacingAndTransformAndRefusesThemElsewhere) {
  const RunResult made =
      run("generate --preset lattice --uavs 27 --spacing 8 --transform rotate "
          "--count 2 --seed 4 --out " +
          path("c").string());
  ASSERT_EQ(made.code, 0) << made.err;
  int files = 0;
  for (const auto& e : fs::directory_iterator(path("c"))) {
    ++files;
    EXPECT_NE(e.path().filename().string().find("lattice-rotate-27-"), std::string::npos);
    const Scenario sc = read_scenario_file(e.path().string());
    EXPECT_NEAR((sc.uavs[1].start.position - sc.uavs[0].start.position).norm(), 8.0, 1e-9);
  }
  EXPECT_EQ(files, 2);
  const RunResult spin =
      run("generate --preset lattice --uavs 8 --transform spin --count 1 "
          "--seed 1 --out " +
          path("d").string());
  EXPECT_EQ(spin.code, 2);
  EXPECT_NE(spin.err.find("--transform: must be rotate, shrink, shift or transpose"),
            std::string::npos)
      << spin.err;
  const RunResult elsewhere =
      run("generate --preset swarm --uavs 8 --spacing 5 --count 1 --seed 1 --out " +
          path("e").string());
  EXPECT_EQ(elsewhere.code, 2);
  EXPECT_NE(elsewhere.err.find("--spacing: only the lattice preset has it"), std::string::npos)
      << elsewhere.err;
  EXPECT_EQ(run("generate --preset lattice --uavs 8 --spacing 1 --count 1 --seed 1 --out " +
                path("f").string())
                .code,
            2);
}

TEST_F(Cli, SwarmPlannedWithAssignmentVerifiesAndATamperedAssignmentDoesNot) {
  ASSERT_EQ(
      run("generate --preset swarm --uavs 60 --count 1 --seed 4 --out " + path("c").string()).code,
      0);
  fs::path scenario;
  for (const auto& e : fs::directory_iterator(path("c"))) scenario = e.path();
  const RunResult planned =
      run("plan --scenario " + scenario.string() + " --planner itaug --assign --threads 2 --out " +
          path("p.json").string());
  ASSERT_EQ(planned.code, 0) << planned.err;
  EXPECT_NE(planned.err.find("assign: "), std::string::npos);
  const std::string plan = slurp(path("p.json"));
  ASSERT_NE(plan.find("\"assignment\""), std::string::npos);
  EXPECT_EQ(
      run("verify --plan " + path("p.json").string() + " --scenario " + scenario.string()).code, 0);
  EXPECT_EQ(run("verify --plan " + path("p.json").string()).code, 0);  // its own facts
  // Two UAVs claiming the same waypoint set: not a permutation.
  std::string tampered = plan;
  const auto map = tampered.find("\"assignment\":{");
  ASSERT_NE(map, std::string::npos);
  const auto first = tampered.find(':', tampered.find('"', map + 14) + 1) + 1;
  const auto first_end = tampered.find_first_of(",}", first);
  const auto second = tampered.find(':', first_end) + 1;
  const auto second_end = tampered.find_first_of(",}", second);
  tampered.replace(second, second_end - second, tampered.substr(first, first_end - first));
  write("t.json", tampered);
  const RunResult verified =
      run("verify --plan " + path("t.json").string() + " --scenario " + scenario.string());
  EXPECT_EQ(verified.code, 3);
  EXPECT_NE(verified.err.find("assignment"), std::string::npos) << verified.err;
}

TEST_F(Cli, PlanSampleDtAndThreadsAreValidated) {
  ASSERT_EQ(
      run("generate --preset tiled --uavs 12 --count 1 --seed 4 --out " + path("c").string()).code,
      0);
  const std::string sc = (path("c") / "tiled-12-000.json").string();
  EXPECT_EQ(run("plan --scenario " + sc + " --sample-dt 0 --out x.json").code, 2);
  EXPECT_EQ(run("plan --scenario " + sc + " --sample-dt 2 --out x.json").code, 2);
  EXPECT_EQ(run("plan --scenario " + sc + " --threads -1 --out x.json").code, 2);
  const RunResult coarse =
      run("plan --scenario " + sc + " --sample-dt 0.2 --out " + path("p.json").string());
  ASSERT_LE(coarse.code, 3) << coarse.err;
  const std::string text = slurp(path("p.json"));
  EXPECT_NE(text.find("\"sample_dt\":0.2"), std::string::npos);
}

}  // namespace
}  // namespace tau4d
