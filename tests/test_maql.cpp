// The tau-MAQL planner and training protocol: determinism, model files, greedy plans that
// arrive exactly, and a policy that learns from the Eq. 13 reward.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tau4d/experiments/training.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/world/generator.hpp"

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
