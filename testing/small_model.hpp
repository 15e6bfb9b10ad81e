#pragma once
// A small tau-MAQL model for the tests and the benchmarks that run the maql planner (testing/ is
// their shared support): trained once per binary on two paper cases of seed 11, 10 episodes each.
#include "tau4d/experiments/training.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d::test {

inline const MaqlModel& small_model() {
  static const MaqlModel model = [] {
    std::vector<Scenario> cases{*generate_case(GeneratorConfig{}, 11, 0),
                                *generate_case(GeneratorConfig{}, 11, 1)};
    TrainOptions options;
    options.episodes = 10;
    return train_maql(cases, options).model;
  }();
  return model;
}

}  // namespace tau4d::test
