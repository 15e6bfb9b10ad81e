// The tau-MAQL planner and training protocol: determinism, model files, greedy plans that
// arrive exactly, and a policy that learns from the Eq. 13 reward.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "property.hpp"
#include "small_model.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/planners/event_trigger.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/swarm.hpp"
#include "tau4d/sim/conflicts.hpp"

namespace tau4d {
namespace {

std::vector<Scenario> cases(std::uint64_t seed, int first, int count) {
  std::vector<Scenario> out;
  for (int c = first; c < first + count; ++c)
    out.push_back(*generate_case(GeneratorConfig{}, seed, c));
  return out;
}

TEST(Maql, StateHasThirteenNormalisedInputs) {
  const Scenario sc = cases(1, 0, 1)[0];
  MaqlModel model = MaqlModel::create(MaqlConfig{}, 1);
  EXPECT_EQ(model.state_dim(), 13);
  EXPECT_EQ(model.agents.size(), 5u);  // one network per UAV by default
  MaqlConfig shared;
  shared.shared_network = true;
  EXPECT_EQ(MaqlModel::create(shared, 1).agents.size(), 1u);
  // Capture the state the planner sees at its first decision.
  struct Probe : DecisionPolicy {
    Eigen::VectorXd s;
    void decide(const SimulationView& v, std::span<const std::size_t> d,
                std::span<Decision> out) override {
      if (s.size() == 0) s = maql_state(v, d[0], MaqlConfig{});
      for (auto& o : out) o.k = Vec3::Constant(0.3);
    }
  } probe;
  simulate(sc, probe);
  ASSERT_EQ(probe.s.size(), 13);
  const UavSpec& u = sc.uavs[0];
  EXPECT_NEAR(probe.s(0), (u.waypoints[0].position.x() - u.start.position.x()) / 25.0, 1e-12);
  EXPECT_NEAR(probe.s(3), u.waypoints[0].velocity.x() / sc.v_max,
              1e-12);                    // hovering start: Δv = v_T
  EXPECT_NEAR(probe.s(12), 1.0, 1e-12);  // T_go/T at the start
  EXPECT_LE(probe.s.cwiseAbs().maxCoeff(), 5.0);
}

TEST(Maql, TrainingIsDeterministicAndTheModelRoundTrips) {
  TrainOptions options;
  options.episodes = 15;
  options.seed = 9;
  const auto train_cases = cases(1, 0, 2);
  const TrainResult a = train_maql(train_cases, options), b = train_maql(train_cases, options);
  const std::string text = model_to_json(a.model);
  EXPECT_EQ(text, model_to_json(b.model));
  ASSERT_EQ(a.log.size(), 30u);
  for (std::size_t i = 0; i < a.log.size(); ++i) EXPECT_EQ(a.log[i].cost_mean, b.log[i].cost_mean);
  const MaqlModel back = parse_model(text, "m.json");
  EXPECT_EQ(model_to_json(back), text);
  options.seed = 10;
  EXPECT_NE(model_to_json(train_maql(train_cases, options).model), text);
}

TEST(Maql, TheDecisionModeRoundTripsAndBadModesAreRejected) {
  MaqlModel model = test::small_model();
  model.config.decisions = MaqlDecisions::kEvent;
  model.config.events.check_interval = 0.25;
  model.config.events.samples = 12;
  const MaqlModel back = parse_model(model_to_json(model), "m.json");
  EXPECT_EQ(back.config.decisions, MaqlDecisions::kEvent);
  EXPECT_EQ(back.config.events.check_interval, 0.25);
  EXPECT_EQ(back.config.events.samples, 12);
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(model_to_json(model));
  doc["config"]["decisions"] = "sometimes";
  try {
    (void)parse_model(doc.dump(), "m.json");
    ADD_FAILURE() << "an unknown decision mode was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "config.decisions");
  }
}

// Two UAVs fly straight at each other; their one-shot plans meet head on.
Scenario head_on() {
  CrossingConfig c;
  c.uavs = 2;
  c.a_max.reset();
  c.j_max.reset();
  return crossing_case(c, 3, 0);
}

TEST(MaqlEvents, APredictedConflictAsksForADecisionAndAClearPlanDoesNot) {
  const Scenario sc = head_on();
  MaqlPlanner planner(test::small_model(), MaqlDecisions::kEvent);
  EXPECT_EQ(planner.mode(), "event");
  const SimulationConfig sim =
      maql_simulation_config(SimulationConfig{}, test::small_model().config);
  const SimulationResult r = simulate(sc, planner, sim);
  EXPECT_GT(planner.event_decisions(), 0);
  EXPECT_GT(r.uavs[0].decisions.size() + r.uavs[1].decisions.size(), 2u);
  for (const UavResult& u : r.uavs) {
    for (const DecisionRecord& d : u.decisions) {  // never in the last quiet_time of the leg
      if (d.time > 0.0) {
        EXPECT_LE(d.time, 20.0 - test::small_model().config.events.quiet_time);
      }
    }
  }
  EXPECT_LE(r.metrics.arrival_position_error_max, 1e-6);

  // A lone UAV has nothing to predict: one decision, as in one-shot mode.
  Scenario lone = sc;
  lone.uavs.resize(1);
  MaqlPlanner alone(test::small_model(), MaqlDecisions::kEvent);
  const SimulationResult one = simulate(lone, alone, sim);
  EXPECT_EQ(alone.event_decisions(), 0);
  EXPECT_EQ(one.uavs[0].decisions.size(), 1u);
}

TEST(MaqlEvents, EventDecisionsWidenTheClosestApproachesOfCrossings) {
  const SimulationConfig sim =
      maql_simulation_config(SimulationConfig{}, test::small_model().config);
  CrossingConfig c;
  c.uavs = 8;
  c.a_max.reset();
  c.j_max.reset();
  double once_closest = 0.0, event_closest = 0.0, event_cost = -1.0;
  for (int index = 0; index < 4; ++index) {
    const Scenario sc = crossing_case(c, 11, index);
    MaqlPlanner once(test::small_model()), events(test::small_model(), MaqlDecisions::kEvent);
    const SimulationResult a = simulate(sc, once, sim), b = simulate(sc, events, sim);
    EXPECT_EQ(once.event_decisions(), 0);
    once_closest += a.metrics.min_separation;
    event_closest += b.metrics.min_separation;
    EXPECT_GE(b.metrics.min_separation, sc.r_safe) << sc.name;
    EXPECT_LE(b.metrics.arrival_position_error_max, 1e-6);
    if (index == 0) event_cost = b.metrics.cost_mean;
  }
  EXPECT_GT(event_closest, once_closest + 0.5);  // measured: 7.8 m against 6.0 m over the four
  MaqlPlanner again(test::small_model(), MaqlDecisions::kEvent);  // deterministic
  EXPECT_EQ(simulate(crossing_case(c, 11, 0), again, sim).metrics.cost_mean, event_cost);
}

/// The scenario's UAVs at their starts, each with its I-tau-G plan at k = 0.3 broadcast.
std::vector<UavView> flying_at_start(const Scenario& sc, const SimulationConfig& sim) {
  std::vector<UavView> views(sc.uavs.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    views[i].active = true;
    views[i].state = {0.0, sc.uavs[i].start.position, Vec3::Zero(), Vec3::Zero()};
    views[i].goal = sc.uavs[i].waypoints[0];
    views[i].plan = ItaugTrajectory(views[i].state, views[i].goal, Vec3::Constant(0.3), sim.guard);
    views[i].leg_start_time = -1.0;  // decided before now: the plan is known
  }
  return views;
}

TEST(MaqlEvents, TheForecastFindsTheClosestApproachBetweenSamples) {
  // Two plans that cross between two prediction samples: the continuous check sees the crossing.
  Scenario sc = head_on();
  SimulationConfig sim;
  const std::vector<UavView> views = flying_at_start(sc, sim);
  SimulationView view{&sc, &sim, 0.0, views};
  NeighbourForecast forecast;
  forecast.predict(view, 0, 3);  // samples at 0, 6.7, 13.3 and 20 s; they pass at 10 s
  ASSERT_FALSE(forecast.empty());
  EXPECT_LT(forecast.separation(views[0].plan), 1e-6);
}

TEST(MaqlEvents, ANeighbourWhoseLegStartsNowIsLeftOutOfTheForecast) {
  // It decides at this instant: its broadcast plan is only the prediction of its executed k.
  Scenario sc = head_on();
  SimulationConfig sim;
  std::vector<UavView> views = flying_at_start(sc, sim);
  views[0].leg_start_time = 0.0;
  const SimulationView view{&sc, &sim, 0.0, views};
  NeighbourForecast of_1, of_0;
  of_1.predict(view, 1, 20, true);
  EXPECT_TRUE(of_1.empty());
  EXPECT_TRUE(of_1.gives_way_to_a_deciding_neighbour());
  views[1].leg_start_time = 0.0;
  of_0.predict(view, 0, 20, true);  // UAV 0 gives way to nobody
  EXPECT_TRUE(of_0.empty());
  EXPECT_FALSE(of_0.gives_way_to_a_deciding_neighbour());
}

TEST(MaqlEvents, AUavGivesWayOnlyToNeighboursOfALowerIndex) {
  // Two plans that meet head-on: with give-way by index UAV 0 sees no conflict with the
  // neighbours it gives way to (none), UAV 1 does; both see it against every neighbour.
  Scenario sc = head_on();
  SimulationConfig sim;
  const std::vector<UavView> views = flying_at_start(sc, sim);
  const SimulationView view{&sc, &sim, 0.0, views};
  for (std::size_t i = 0; i < 2; ++i) {
    NeighbourForecast by_index, every;
    by_index.predict(view, i, 20, true);
    every.predict(view, i, 20, false);
    EXPECT_EQ(by_index.keeps(views[i].plan, sc.r_safe, ForecastScope::kGivenWayTo), i == 0);
    EXPECT_FALSE(by_index.keeps(views[i].plan, sc.r_safe, ForecastScope::kEveryNeighbour));
    EXPECT_FALSE(every.keeps(views[i].plan, sc.r_safe, ForecastScope::kGivenWayTo));
    EXPECT_EQ(by_index.gives_way_to_every_neighbour(), i == 1);
  }
}

/// The closest approach of `plan` to every other UAV's plan with every pair of samples measured
/// (the forecast's times; between samples as two uniformly moving points).
double closest_of_every_pair(const SimulationView& view, std::size_t i, const ItaugTrajectory& plan,
                             int samples) {
  double nearest = std::numeric_limits<double>::infinity();
  const double from = view.time, until = view.uavs[i].goal.time;
  for (std::size_t j = 0; j < view.uavs.size(); ++j) {
    if (j == i) continue;
    Vec3 p0 = Vec3::Zero(), q0 = Vec3::Zero();
    for (int g = 0; g <= samples; ++g) {
      const double t = from + (until - from) * g / samples;
      const Vec3 p = plan.position(t), q = view.uavs[j].plan.position(t);
      nearest =
          std::min(nearest, g == 0 ? (q - p).norm() : min_distance_moving_points(p0, p, q0, q));
      p0 = p;
      q0 = q;
    }
  }
  return nearest;
}

TEST(MaqlEvents, TheBoundedNeighbourCheckAnswersAsTheExactSeparation) {
  // keeps() skips a neighbour while the displacements since its last measured distance cannot
  // bring it within the distance: its verdict must be that of the exact closest approach, and
  // the shield's shared samples must give the plan's own positions.
  Rng rng(test::seed() + 57);
  Scenario sc = head_on();
  sc.r_comm = 1e9;
  SimulationConfig sim;
  int kept = 0, broken = 0;
  for (long c = 0; c < test::cases() / 10; ++c) {
    std::vector<UavView> views(2 + uniform_index(rng, 7));
    std::vector<Vec3> ks;
    for (UavView& v : views) {
      v.active = true;
      v.state = {0.0, uniform_vec3(rng, -15.0, 15.0), uniform_vec3(rng, -2.0, 2.0), Vec3::Zero()};
      v.goal = {uniform(rng, 5.0, 30.0), uniform_vec3(rng, -3.0, 3.0),
                uniform_vec3(rng, -1.0, 1.0)};
      ks.push_back(uniform_vec3(rng, 0.05, 0.45));
      v.plan = ItaugTrajectory(v.state, v.goal, ks.back(), sim.guard);
      v.leg_start_time = -1.0;
    }
    const SimulationView view{&sc, &sim, 0.0, views};
    NeighbourForecast forecast;
    forecast.predict(view, 0, 20);
    const ItaugTrajectory& plan = views[0].plan;
    CandidatePlans samples;
    samples.reset(views[0].state, views[0].goal, sim.guard, 20);
    samples.select(uniform_vec3(rng, 0.05, 0.45));  // another candidate first: it is forgotten
    (void)samples.position(20);
    samples.select(ks[0]);
    // separation() skips the neighbours that cannot come nearer than the nearest so far: the
    // minimum of every pair, to the bit, with the plan sampled here or from shared samples.
    const double every_pair = closest_of_every_pair(view, 0, plan, 20);
    ASSERT_EQ(forecast.separation(plan), every_pair) << "case " << c;
    BroadcastSamples shared;
    NeighbourForecast sharing;
    sharing.predict(view, 0, 20, false, &shared);
    ASSERT_EQ(sharing.separation(plan), every_pair) << "case " << c;
    const double distance = uniform(rng, 0.0, 12.0);
    const bool exact = every_pair >= distance;
    ASSERT_EQ(sharing.keeps(plan, distance), exact) << "case " << c;
    ASSERT_EQ(forecast.keeps(plan, distance), exact) << "case " << c;
    ASSERT_EQ(forecast.keeps(samples, distance), exact) << "case " << c;
    // Another candidate against the same forecast, after it learnt where the first came close.
    const ItaugTrajectory another(views[0].state, views[0].goal, uniform_vec3(rng, 0.05, 0.45),
                                  sim.guard);
    ASSERT_EQ(forecast.keeps(another, distance), forecast.separation(another) >= distance)
        << "case " << c;
    // The clearance tiers of a UAV that gives way to the lower indices, two candidates in turn.
    const std::size_t middle = views.size() / 2;
    NeighbourForecast by_index;
    by_index.predict(view, middle, 20, true);
    CandidatePlans candidates;
    candidates.reset(views[middle].state, views[middle].goal, sim.guard, 20);
    for (int candidate = 0; candidate < 2; ++candidate) {
      candidates.select(uniform_vec3(rng, 0.05, 0.45));
      const ItaugTrajectory& p = candidates.plan();
      const Clearance expected = by_index.separation(p, 0.0, ForecastScope::kGivenWayTo) < distance
                                     ? Clearance::kNone
                                 : by_index.separation(p) < distance ? Clearance::kGivenWayTo
                                                                     : Clearance::kEveryNeighbour;
      ASSERT_EQ(by_index.clearance(candidates, distance), expected) << "case " << c;
    }
    for (int g = 0; g <= 20; g += 5) {
      const double t = samples.time(g);
      ASSERT_EQ(samples.position(g), plan.position(t));
      ASSERT_EQ(samples.plan().velocity(t), plan.velocity(t));
      ASSERT_EQ(plan.position(t)[1], plan.axis(1).evaluate(t).position);
    }
    (exact ? kept : broken) += 1;
  }
  EXPECT_GT(kept, test::cases() / 100);  // both verdicts are exercised
  EXPECT_GT(broken, test::cases() / 100);
}

TEST(MaqlEvents, SharedBroadcastSamplesAreThoseOfThePlanAskedFor) {
  // The samples one instant shares are the plan's own, for the plan and times asked for: another
  // plan of the same UAV, other times or another instant are sampled afresh.
  SimulationConfig sim;
  const Scenario sc = head_on();
  const std::vector<UavView> views = flying_at_start(sc, sim);
  const ItaugTrajectory& plan = views[0].plan;
  const ItaugTrajectory other(views[0].state, views[0].goal, Vec3::Constant(0.2), sim.guard);
  const std::vector<double> times{0.0, 5.0, 10.0}, later{1.0, 5.0, 10.0};
  BroadcastSamples shared;
  const auto expect_samples = [&](const ItaugTrajectory& p, const std::vector<double>& t,
                                  double now) {
    const std::span<const Vec3> got = shared.of(0, p, t, now);
    ASSERT_EQ(got.size(), t.size());
    for (std::size_t g = 0; g < t.size(); ++g) EXPECT_EQ(got[g], p.position(t[g]));
  };
  expect_samples(plan, times, 0.0);
  expect_samples(other, times, 0.0);
  expect_samples(plan, later, 0.0);
  expect_samples(plan, times, 0.0);  // found again
  expect_samples(other, times, 0.5);
  EXPECT_NE(plan.position(5.0), other.position(5.0));  // the plans differ where it is checked
  // A forecast made with shared samples is the forecast made without them.
  const SimulationView view{&sc, &sim, 0.0, views};
  NeighbourForecast alone, with_shared;
  alone.predict(view, 1, 20);
  with_shared.predict(view, 1, 20, false, &shared);
  EXPECT_EQ(alone.separation(views[1].plan), with_shared.separation(views[1].plan));
}

TEST(MaqlEvents, TheTrafficInputIsTheClosestApproachToTheNeighboursGivenWayTo) {
  // Head on, UAV 1 gives way to UAV 0; UAV 0 gives way to nobody (input 1). The inputs a training
  // planner meets are recorded in the model's range.
  MaqlConfig config;
  config.traffic_input = true;
  MaqlModel model = MaqlModel::create(config, 3);
  ASSERT_EQ(model.state_dim(), 14);
  EXPECT_EQ(maql_input_name(model.config, 13), "traffic");
  EXPECT_EQ(maql_input_name(MaqlConfig{}, 13), "?");
  Rng rng(5);
  MaqlPlanner learner(model, rng, 0.0);
  (void)simulate(head_on(), learner, maql_simulation_config(SimulationConfig{}, config));
  ASSERT_EQ(model.trained_inputs.lo.size(), 14);
  EXPECT_EQ(model.trained_inputs.lo[13], 0.0);  // UAV 0 decides at the same instant: unknown
  EXPECT_EQ(model.trained_inputs.hi[13], 1.0);

  // UAV 1 takes off 2 s later on a lane 3 m to the side: UAV 0's plan is known, and the input is
  // the closest approach of UAV 1's predicted plan to it.
  Scenario later = head_on();
  later.r_comm = 30.0;
  const Vec3 along = later.uavs[0].waypoints[0].position - later.uavs[0].start.position;
  const Vec3 side = 3.0 * Vec3(0.0, along.z(), -along.y()).normalized();  // ⟂ along
  later.uavs[1].start.time = 2.0;
  later.uavs[1].start.position += side;
  later.uavs[1].waypoints[0].position += side;
  ASSERT_TRUE(validate(later).empty());
  MaqlModel fresh = MaqlModel::create(config, 3);
  MaqlPlanner learner_later(fresh, rng, 0.0);
  const SimulationResult r =
      simulate(later, learner_later, maql_simulation_config(SimulationConfig{}, config));
  const SimulationConfig sim;
  const ItaugTrajectory plan_0(r.uavs[0].samples.front(), later.uavs[0].waypoints[0],
                               r.uavs[0].decisions.front().k, sim.guard);
  const ItaugTrajectory plan_1(later.uavs[1].start, later.uavs[1].waypoints[0],
                               CouplingCoefficients::Constant(0.3), sim.guard);
  double closest = kInfinity;
  for (int g = 0; g <= 1800; ++g) {
    const double t = 2.0 + 0.01 * g;
    closest = std::min(closest, (plan_1.position(t) - plan_0.position(t)).norm());
  }
  ASSERT_GT(closest, 1.0);
  EXPECT_NEAR(fresh.trained_inputs.lo[13] * later.r_comm, closest, 0.25);
  const MaqlModel back = parse_model(model_to_json(model), "m.json");
  EXPECT_TRUE(back.config.traffic_input);
  EXPECT_EQ(back.state_dim(), 14);
}

TEST(Maql, TheShieldInTrainingReplacesExploredActionsThatBreakTheLimits) {
  // The same exploration (the shield draws no random number) with and without the shield: at the
  // leg's start an explored k whose I-tau-G plan breaks v_max or a_max is replaced by one whose
  // plan keeps them; one that keeps them is flown as it is.
  CrossingConfig c;
  c.uavs = 8;
  c.v_max = 2.5;
  int replaced = 0, kept = 0;
  for (int index = 0; index < 6; ++index) {
    const Scenario sc = crossing_case(c, 21, index);
    std::vector<UavResult> runs[2];
    for (const bool shield : {false, true}) {
      MaqlConfig config;
      config.shield_in_training = shield;
      MaqlModel model = MaqlModel::create(config, 4);
      Rng rng(6 + index);
      MaqlPlanner learner(model, rng, 0.0);
      runs[shield ? 1 : 0] =
          simulate(sc, learner, maql_simulation_config(SimulationConfig{}, config)).uavs;
    }
    for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
      const KinematicState start{0.0, sc.uavs[i].start.position, Vec3::Zero(), Vec3::Zero()};
      const auto within = [&](const Vec3& k) {
        const ItaugTrajectory plan(start, sc.uavs[i].waypoints[0], k, SimulationConfig{}.guard);
        return plan.speed_within(sc.v_max) && plan.acceleration_within(*sc.a_max);
      };
      const Vec3 explored = runs[0][i].decisions.at(0).k, flown = runs[1][i].decisions.at(0).k;
      if (within(explored)) {
        EXPECT_EQ(flown, explored) << sc.name << " UAV " << i;
        ++kept;
      } else {
        EXPECT_TRUE(within(flown)) << sc.name << " UAV " << i;
        ++replaced;
      }
    }
  }
  EXPECT_GT(replaced, 0);  // both branches are exercised
  EXPECT_GT(kept, 0);
}

TEST(Maql, SmallGroupsLearnInTheirOwnNetworksAndSwarmsInTheOthers) {
  // With small_group = 5 a UAV whose group has at most 5 UAVs decides (and learns) with networks
  // 0–4, one in a larger group with networks 5–9: one episode of a 4-UAV crossing (every UAV in
  // a group of 4) changes only networks 0–3, one of an 8-UAV crossing only networks 5–9. The
  // same with the traffic input and events, where the group is the decision's forecast's.
  MaqlConfig config;
  config.small_group = 5;
  const auto changed_networks = [&](const MaqlModel& fresh, int uavs) {
    const nlohmann::json before = nlohmann::json::parse(model_to_json(fresh))["networks"];
    CrossingConfig c;
    c.uavs = uavs;
    const Scenario sc = crossing_case(c, 5, 0);
    MaqlModel model = fresh;
    Rng rng(3);
    MaqlPlanner learner(model, rng, 0.0);
    (void)simulate(sc, learner, maql_simulation_config(SimulationConfig{}, fresh.config));
    const nlohmann::json after = nlohmann::json::parse(model_to_json(model))["networks"];
    std::vector<int> changed;
    for (int n = 0; n < 10; ++n)
      if (after[n] != before[n]) changed.push_back(n);
    return changed;
  };
  const MaqlModel fresh = MaqlModel::create(config, 4);
  ASSERT_EQ(fresh.agents.size(), 10u);
  EXPECT_EQ(changed_networks(fresh, 4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(changed_networks(fresh, 8), (std::vector<int>{5, 6, 7, 8, 9}));
  MaqlConfig in_flight = config;
  in_flight.traffic_input = true;
  in_flight.decisions = MaqlDecisions::kEvent;
  const MaqlModel with_forecast = MaqlModel::create(in_flight, 4);
  EXPECT_EQ(changed_networks(with_forecast, 4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(changed_networks(with_forecast, 8), (std::vector<int>{5, 6, 7, 8, 9}));
  // The model file says how many networks the configuration implies.
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(model_to_json(fresh));
  EXPECT_EQ(parse_model(doc.dump(), "m.json").agents.size(), 10u);
  doc["config"]["small_group"] = 0;
  try {
    (void)parse_model(doc.dump(), "m.json");
    ADD_FAILURE() << "10 networks were accepted for a configuration of 5";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "networks");
  }
}

TEST(Maql, CorruptModelsAreRejectedWithAPath) {
  TrainOptions options;
  options.episodes = 1;
  const std::string text = model_to_json(train_maql(cases(1, 0, 1), options).model);
  auto path_of = [](const std::string& t) {
    try {
      (void)parse_model(t, "m.json");
    } catch (const InputError& e) {
      return e.path();
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(path_of(text), "<accepted>");
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text);
  auto edited = [&](auto&& f) {
    auto d = doc;
    f(d);
    return d.dump();
  };
  EXPECT_EQ(path_of(edited([](auto& d) { d["format"] = "tau4d.plan/1"; })), "format");
  EXPECT_EQ(path_of(edited([](auto& d) { d["state_dim"] = 12; })), "state_dim");
  EXPECT_EQ(path_of(edited([](auto& d) { d["networks"].erase(0); })), "networks");
  EXPECT_EQ(path_of(edited([](auto& d) { d["networks"][1]["layers"][0]["weights"][3].erase(0); })),
            "networks[1].layers[0].weights[3]");
  EXPECT_EQ(path_of(edited([](auto& d) { d["networks"][0]["layers"][2]["bias"][0] = "x"; })),
            "networks[0].layers[2].bias[0]");
  EXPECT_EQ(path_of(edited([](auto& d) { d["config"]["wires"] = 4; })),
            "networks[0].layers[2].weights");
  EXPECT_EQ(path_of(edited([](auto& d) { d["config"]["hiddn"] = 4; })), "config.hiddn");
  EXPECT_NE(path_of(text.substr(0, text.size() / 2)),
            "<accepted>");  // truncated: rejected, no crash
}

TEST(Maql, GreedyPlansArriveExactlyWithinTheSpeedLimitAndTimeEachDecision) {
  TrainOptions options;
  options.episodes = 40;
  TrainResult trained = train_maql(cases(1, 0, 3), options);
  MaqlPlanner planner(trained.model);
  const SimulationConfig sim = maql_simulation_config(SimulationConfig{}, trained.model.config);
  for (const Scenario& sc : cases(1, 10, 8)) {
    const SimulationResult r = simulate(sc, planner, sim);
    EXPECT_LE(r.metrics.arrival_position_error_max, 1e-6);
    EXPECT_LE(r.metrics.arrival_velocity_error_max, 1e-6);
    EXPECT_FALSE(r.metrics.speed_limit_exceeded) << sc.name;
    for (const UavResult& u : r.uavs) {
      ASSERT_FALSE(u.decisions.empty());
      for (const DecisionRecord& d : u.decisions) {
        EXPECT_GT(d.decision_time_s, 0.0);  // timed; how fast is for the benchmarks
        for (int a = 0; a < 3; ++a) {
          EXPECT_GT(d.k[a], 0.0);
          EXPECT_LE(d.k[a], trained.model.config.k_max + 1e-12);
        }
      }
    }
  }
}

TEST(Maql, LearningLowersTheTrainingCost) {
  // On one case, the greedy policy after training must beat the untrained network's choice.
  const auto train_cases = cases(2, 0, 1);
  TrainOptions options;
  options.episodes = 200;
  TrainResult trained = train_maql(train_cases, options);
  MaqlModel untrained = MaqlModel::create(options.maql, options.seed);
  const SimulationConfig sim = maql_simulation_config(SimulationConfig{}, options.maql);
  MaqlPlanner before(untrained), after(trained.model);
  const double cost_before = simulate(train_cases[0], before, sim).metrics.cost_mean;
  const double cost_after = simulate(train_cases[0], after, sim).metrics.cost_mean;
  EXPECT_LT(cost_after, cost_before);
}

}  // namespace
}  // namespace tau4d
