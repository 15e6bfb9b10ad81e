// Tests of what keeps plans flyable and honest about themselves: the learned policy's warning
// when it runs outside the inputs it was trained on, and the model file's record of them.
#include <gtest/gtest.h>

#include "tau4d/experiments/training.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/world/generator.hpp"
#include "tau4d/world/swarm.hpp"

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

TEST(MaqlRange, AMalformedRangeInAModelFileIsAnInputError) {
  std::string text = model_to_json(trained());
  const auto at = text.find("\"input_range\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "\"input_range\":{\"min\":[1],\"max\":[2]},\"unused\"");
  EXPECT_THROW((void)parse_model(text, "model.json"), std::exception);
}

}  // namespace
}  // namespace tau4d
