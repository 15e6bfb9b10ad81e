// Tests of what keeps plans flyable and honest about themselves: the learned policy's warning
// when it runs outside the inputs it was trained on, the model file's record of them, smooth
// onsets and ends, the jerk limit, the command limits, the presets' limits and the 2 g warning.
#include <gtest/gtest.h>

#include <algorithm>

#include "tau4d/experiments/training.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/swarm.hpp"
#include "tau4d/sim/command_limit.hpp"

namespace tau4d {
namespace {

const MaqlModel& trained() {
  static const MaqlModel model = [] {
    std::vector<Scenario> cases{*generate_case(GeneratorConfig{}, 21, 0),
                                *generate_case(GeneratorConfig{}, 21, 1)};
    TrainOptions options;
    options.episodes = 5;
    return train_maql(cases, options).model;
  }();
  return model;
}

std::vector<std::string> warnings_of(const MaqlModel& model, const Scenario& sc) {
  MaqlPlanner planner(model);
  return plan_scenario(sc, planner, maql_simulation_config({}, model.config)).verdict.warnings;
}

TEST(MaqlRange, TrainingRecordsTheInputsAndTheFileKeepsThem) {
  const MaqlModel& model = trained();
  ASSERT_FALSE(model.trained_inputs.empty());
  EXPECT_EQ(model.trained_inputs.lo.size(), model.state_dim());
  EXPECT_TRUE((model.trained_inputs.lo.array() <= model.trained_inputs.hi.array()).all());
  const MaqlModel back = parse_model(model_to_json(model), "model.json");
  EXPECT_EQ(back.trained_inputs.lo, model.trained_inputs.lo);
  EXPECT_EQ(back.trained_inputs.hi, model.trained_inputs.hi);
}

TEST(MaqlRange, AFleetFarOutsideTheTrainingCubeIsNamedInTheWarnings) {
  SwarmConfig cfg;
  cfg.uavs = 200;  // formation changes over ~80 m: far beyond a 25 m training cube
  std::vector<std::string> range;
  for (const std::string& w : warnings_of(trained(), swarm_case(cfg, 1, 0)))
    if (w.find("outside the model's training range") != std::string::npos) range.push_back(w);
  ASSERT_EQ(range.size(), 1u);
  EXPECT_NE(range[0].find("chi_"), std::string::npos) << range[0];
}

TEST(MaqlRange, NoWarningInsideTheRangeOrWithoutARecordedRange) {
  const Scenario sc = *generate_case(GeneratorConfig{}, 21, 0);
  MaqlModel wide = trained();
  wide.trained_inputs.lo.setConstant(-1e9);
  wide.trained_inputs.hi.setConstant(1e9);
  EXPECT_TRUE(warnings_of(wide, sc).empty());
  MaqlModel unrecorded = trained();
  unrecorded.trained_inputs = InputRange{};
  EXPECT_TRUE(warnings_of(unrecorded, sc).empty());
  MaqlModel narrow = trained();
  narrow.trained_inputs.lo.setConstant(0.0);
  narrow.trained_inputs.hi.setConstant(1e-3);
  EXPECT_EQ(warnings_of(narrow, sc).size(), 1u);
}

/// The "up to X range widths beyond" figure the warning gives for `input`, or -1 when not named.
double widths_beyond(const std::string& warning, const std::string& input) {
  const auto at = warning.find(input + " up to ");
  return at == std::string::npos ? -1.0 : std::stod(warning.substr(at + input.size() + 7));
}

TEST(MaqlRange, AnInputTrainedAtOneValueIsMeasuredInTenthsNotMillionths) {
  MaqlModel one_shot = trained();  // one-shot training: T_go/T is 1 at every decision
  ASSERT_EQ(one_shot.trained_inputs.lo[12], one_shot.trained_inputs.hi[12]);
  one_shot.config.decisions = MaqlDecisions::kEvent;  // decisions in flight: T_go/T below 1
  CrossingConfig c;
  c.uavs = 8;
  const std::vector<std::string> warnings = warnings_of(one_shot, crossing_case(c, 11, 0));
  ASSERT_EQ(warnings.size(), 1u);
  const double beyond = widths_beyond(warnings[0], "tgo");
  EXPECT_GT(beyond, 0.5) << warnings[0];   // T_go/T went below 1 − 0.05
  EXPECT_LE(beyond, 10.0) << warnings[0];  // |T_go/T − 1| ≤ 1 over a width of 0.1
}

TEST(MaqlRange, AMalformedRangeInAModelFileIsAnInputError) {
  std::string text = model_to_json(trained());
  const auto at = text.find("\"input_range\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "\"input_range\":{\"min\":[1],\"max\":[2]},\"unused\"");
  EXPECT_THROW((void)parse_model(text, "model.json"), std::exception);
}

/// The largest sampled jerk |Δa|/Δt of a simulated plan.
double sampled_jerk_max(const SimulationResult& r) {
  double best = 0.0;
  for (const UavResult& u : r.uavs) {
    for (std::size_t s = 0; s + 1 < u.samples.size(); ++s) {
      const KinematicState &a = u.samples[s], &b = u.samples[s + 1];
      best = std::max(best, (b.acceleration - a.acceleration).norm() / (b.time - a.time));
    }
  }
  return best;
}

SimulationResult fly_fixed_k(const Scenario& sc, bool smooth, double sample_dt = 0.05) {
  ItaugPlanner planner(CouplingCoefficients::Constant(0.4));
  SimulationConfig cfg;
  cfg.smoothing.enabled = smooth;
  cfg.sample_dt = sample_dt;
  return simulate(sc, planner, cfg);
}

TEST(OnsetWindow, LastsTheCatchUpTimeAtTheOnsetsJerkWithinItsBounds) {
  const SmoothingConfig cfg;
  const Vec3 from(0.0, 0.0, 0.0), to(2.0, -1.0, 0.5);
  const OnsetWindow window(3.0, 20.0, from, to, 4.0, cfg);
  EXPECT_NEAR(window.length(), cfg.catch_up * to.norm() / 4.0, 1e-12);
  EXPECT_TRUE(window.active(3.0));
  EXPECT_TRUE(window.active(3.0 + 0.99 * window.length()));
  EXPECT_FALSE(window.active(3.0 + window.length()));
  EXPECT_NEAR(OnsetWindow(0.0, 0.4, from, to, 1e-3, cfg).length(), 0.1, 1e-12);  // ≤ 25 % to go
  EXPECT_NEAR(OnsetWindow(0.0, 5.0, from, 1e-3 * to, 1e3, cfg).length(), cfg.min_time, 1e-12);
  EXPECT_EQ(OnsetWindow(0.0, 5.0, to, to, 1.0, cfg).length(), 0.0);  // nothing to catch up with
}

TEST(CommandLimit, KeepsTheSpeedThenTheStepsJerkThenTheAcceleration) {
  const Vec3 start(1.0, 0.0, 0.0), still = Vec3::Zero();
  const CommandLimits none{}, jerk{std::nullopt, std::nullopt, 20.0};
  EXPECT_EQ(limit_command(Vec3(5, 0, 0), still, start, 0.1, none), Vec3(5, 0, 0));
  EXPECT_NEAR((limit_command(Vec3(5, 0, 0), still, start, 0.1, jerk) - start).norm(), 2.0, 1e-12);
  EXPECT_NEAR(limit_command(Vec3(0, 30, 0), still, Vec3::Zero(), 10.0, {6.0, 8.0, 20.0}).norm(),
              8.0, 1e-12);
  EXPECT_EQ(limit_command(start, still, start, 0.0, {6.0, 8.0, 20.0}), start);
  // At v_max no push along the velocity is left; braking and turning are.
  const Vec3 v(6.0, 0.0, 0.0);
  const CommandLimits speed{6.0, std::nullopt, std::nullopt};
  EXPECT_EQ(limit_command(Vec3(2, 1, 0), v, still, 0.1, speed), Vec3(0, 1, 0));
  EXPECT_EQ(limit_command(Vec3(-2, 1, 0), v, still, 0.1, speed), Vec3(-2, 1, 0));
  EXPECT_EQ(limit_command(Vec3(2, 1, 0), 0.9 * v, still, 0.1, speed), Vec3(2, 1, 0));  // below
  const Vec3 half = limit_command(Vec3(2, 0, 0), 0.975 * v, still, 0.1, speed);  // in the band
  EXPECT_NEAR(half.x(), 1.0, 1e-9);
}

TEST(Smooth, FromAHoverTheAccelerationStartsAtZeroAndNeverSteps) {
  for (int index = 0; index < 4; ++index) {
    const Scenario sc = *generate_case(GeneratorConfig{}, 31, index);
    // Fine samples (5 ms): the raw law's step at take-off shows as a jerk far above the onset's.
    const SimulationResult raw = fly_fixed_k(sc, false, 0.005),
                           smooth = fly_fixed_k(sc, true, 0.005);
    const double onset_jerk = SmoothingConfig{}.onset_jerk;
    for (std::size_t i = 0; i < smooth.uavs.size(); ++i) {
      const UavResult& u = smooth.uavs[i];
      EXPECT_LE(u.samples.front().acceleration.norm(), 1e-9);
      const auto first_step_jerk = [](const UavResult& r) {
        return (r.samples[1].acceleration - r.samples[0].acceleration).norm() /
               (r.samples[1].time - r.samples[0].time);
      };
      EXPECT_LE(first_step_jerk(u), onset_jerk * (1.0 + 1e-9)) << u.id;
      EXPECT_GT(first_step_jerk(raw.uavs[i]), onset_jerk) << u.id;
      EXPECT_LE(u.metrics.arrival_position_error, 1e-9) << u.id;
      EXPECT_LE(u.metrics.arrival_velocity_error, 1e-9) << u.id;
    }
    EXPECT_NEAR(smooth.metrics.cost_mean, raw.metrics.cost_mean, 0.02 * raw.metrics.cost_mean);
  }
}

TEST(Smooth, TheAccelerationIsContinuousAtAWaypointAndAJerkLimitIsKept) {
  Scenario sc = *generate_case(GeneratorConfig{}, 32, 0);
  sc.uavs.resize(1);  // alone: no repulsion, only the law's own jerk
  sc.obstacles.clear();
  sc.uavs[0].waypoints.push_back({40.0, sc.uavs[0].start.position, Vec3::Zero()});  // and back
  sc.j_max = 1.0;  // on: smooth onsets come with a jerk limit
  ItaugPlanner planner(CouplingCoefficients::Constant(0.4));
  const PlanOutcome out = plan_scenario(sc, planner);
  EXPECT_EQ(out.verdict.status, PlanStatus::kOk) << out.verdict.check.violations.size();
  EXPECT_LE(sampled_jerk_max(out.result), 1.0 * (1.0 + 1e-9));  // onsets catch up at j_max
  for (const UavResult& u : out.result.uavs) {
    EXPECT_LE(u.metrics.arrival_position_error, 1e-9);
    EXPECT_LE(u.metrics.arrival_velocity_error, 1e-9);
  }
  sc.j_max.reset();  // off: the raw law steps its acceleration at the waypoint
  EXPECT_GT(sampled_jerk_max(fly_fixed_k(sc, false)), 1.0);
}

TEST(Smooth, UavsPushedIntoTheirWaypointsKeepTheJerkAndAccelerationLimits) {
  // Eight UAVs swap places around a sphere under fixed k: the repulsion pushes them until their
  // last seconds. Under a jerk limit the terminal polynomial, which sees the vehicle's
  // acceleration, keeps a_max and j_max; a rate-limited I-tau-G law there swung ever wider and
  // ended at hundreds of m/s². What the limits cost shows as arrival misses, never hidden.
  CrossingConfig crossing;
  crossing.central_obstacle = true;
  for (int index = 0; index < 2; ++index) {
    const Scenario sc = crossing_case(crossing, 5, index);
    ItaugPlanner planner(CouplingCoefficients::Constant(0.3));
    const PlanOutcome out = plan_scenario(sc, planner);
    for (const Violation& v : out.verdict.check.violations) {
      EXPECT_NE(v.kind, ViolationKind::kJMax) << v.uav << " at " << v.time;
      EXPECT_NE(v.kind, ViolationKind::kAMax) << v.uav << " at " << v.time;
    }
    EXPECT_LE(sampled_jerk_max(out.result), *sc.j_max * (1 + 1e-9));
    EXPECT_LE(out.result.metrics.acceleration_max, *sc.a_max * (1 + 1e-9));
    for (const UavResult& u : out.result.uavs) {
      if (u.metrics.arrival_position_error > CheckOptions{}.arrival_tolerance) {
        const bool reported = std::ranges::any_of(
            out.verdict.check.violations,
            [&](const Violation& v) { return v.kind == ViolationKind::kArrival && v.uav == u.id; });
        EXPECT_TRUE(reported) << u.id;
        EXPECT_NE(out.verdict.status, PlanStatus::kOk);
      }
    }
  }
}

TEST(Presets, MultirotorPresetsCarryRealisticLimitsAndThePaperPresetNone) {
  const Scenario paper = *generate_case(GeneratorConfig{}, 1, 0);
  EXPECT_FALSE(paper.a_max || paper.j_max);
  const Scenario dense = *generate_case(dense_preset(12), 1, 0);
  CrossingConfig crossing;
  SwarmConfig swarm;
  swarm.uavs = 20;
  for (const Scenario& sc : {dense, crossing_case(crossing, 1, 0), swarm_case(swarm, 1, 0)}) {
    ASSERT_TRUE(sc.a_max && sc.j_max) << sc.name;
    EXPECT_EQ(*sc.a_max, kMultirotorAMax);
    EXPECT_EQ(*sc.j_max, kMultirotorJMax);
  }
}

TEST(Smooth, DrhoKeepsTheJerkLimitOnADenseCase) {
  const Scenario sc = *generate_case(dense_preset(10), 4, 0);
  DrhoPlanner drho;
  const PlanOutcome out = plan_with_repair(sc, drho);
  for (const Violation& v : out.verdict.check.violations) {
    EXPECT_NE(v.kind, ViolationKind::kJMax) << v.uav << " at " << v.time;
    EXPECT_NE(v.kind, ViolationKind::kAMax) << v.uav << " at " << v.time;
  }
  EXPECT_EQ(out.verdict.status, PlanStatus::kOk);
  EXPECT_LE(sampled_jerk_max(out.result), *sc.j_max * (1 + 1e-9));
}

TEST(Warnings, AccelerationAboveTwoGWithoutAMaxIsWarnedAndWithAMaxJudged) {
  Scenario sc = *generate_case(GeneratorConfig{}, 33, 0);
  for (UavSpec& u : sc.uavs) u.waypoints.front().time = 1.5;  // a 1.5 s dash: far above 2 g
  ItaugPlanner planner(CouplingCoefficients::Constant(0.3));
  SimulationConfig cfg;
  PlanOutcome out = plan_scenario(sc, planner, cfg);
  ASSERT_FALSE(out.verdict.warnings.empty());
  EXPECT_NE(out.verdict.warnings.front().find("2 g"), std::string::npos);
  sc.a_max = 30.0;
  ItaugPlanner again(CouplingCoefficients::Constant(0.3));
  out = plan_scenario(sc, again, cfg);
  for (const std::string& w : out.verdict.warnings) EXPECT_EQ(w.find("2 g"), std::string::npos);
}

}  // namespace
}  // namespace tau4d
