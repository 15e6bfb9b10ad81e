// tau4d train: tau-MAQL trained on the first cases of a folder or of a campaign preset.
#include <fmt/core.h>

#include <cstdio>

#include "../progress.hpp"
#include "commands.hpp"
#include "tau4d/experiments/campaign.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/results/trainlog_io.hpp"

namespace tau4d::cli {

namespace {

struct TrainArgs {
  std::string folder;           ///< --cases
  std::string preset;           ///< --preset (a campaign preset), instead of a folder
  std::uint64_t case_seed = 1;  ///< --case-seed: the preset's cases are campaign's with this seed
  std::string out, config;
  int first = 5, episodes = 200;
  std::uint64_t seed = 1;
  bool quiet = false;
};

void bind(CLI::App* c, TrainArgs& a) {
  auto* folder = c->add_option("--cases", a.folder, "folder of scenario files (sorted by name)");
  auto* preset = c->add_option(
      "--preset", a.preset,
      "instead of --cases: the first cases of `tau4d campaign --preset P` (paper, dense, crossing, "
      "mixed)");
  folder->excludes(preset);
  c->add_option("--case-seed", a.case_seed,
                "with --preset: the campaign seed of the cases (evaluate on another)")
      ->capture_default_str();
  c->add_option("--out", a.out, "model file to write (the log goes to MODEL.log.json)")->required();
  c->add_option("--first", a.first, "number of training cases")->capture_default_str();
  c->add_option("--episodes", a.episodes, "episodes per case")->capture_default_str();
  c->add_option("--seed", a.seed, "seed of the networks and the exploration")
      ->capture_default_str();
  c->add_option("--config", a.config, "run configuration (tau4d.config/1, its maql section)");
  c->add_flag("--quiet", a.quiet, "no progress output");
  c->footer(
      "Example: tau4d train --cases cases --out model.json --first 5 --episodes 200 --seed 1\n"
      "         tau4d train --preset mixed --first 9 --episodes 60 --out model.json");
}

std::vector<Scenario> training_cases(const TrainArgs& a) {
  std::vector<Scenario> cases;
  if (!a.preset.empty()) {
    if (const std::string problem = campaign_preset_problem(a.preset); !problem.empty())
      throw UsageError("--preset: " + problem);
    for (int i = 0; i < a.first; ++i)
      cases.push_back(campaign_case(a.preset, a.case_seed, i).first);
    return cases;
  }
  const std::vector<std::string> files = scenario_files(a.folder, "--cases");
  if (static_cast<int>(files.size()) < a.first) {
    throw UsageError(fmt::format("--cases: {} holds {} scenario file(s), --first asks for {}",
                                 a.folder, files.size(), a.first));
  }
  for (int i = 0; i < a.first; ++i)
    cases.push_back(read_scenario_file(files[static_cast<std::size_t>(i)]));
  return cases;
}

int train(const TrainArgs& a) {
  if (a.folder.empty() == a.preset.empty())
    throw UsageError("train: give --cases FOLDER or --preset P");
  if (a.first < 1) throw UsageError("--first: must be at least 1");
  if (a.episodes < 1) throw UsageError("--episodes: must be at least 1");
  RunConfig cfg;
  if (!a.config.empty()) apply_config_file(a.config, cfg);
  const std::vector<Scenario> cases = training_cases(a);
  TrainOptions options;
  options.episodes = a.episodes;
  options.seed = a.seed;
  options.maql = cfg.maql;
  options.simulation = cfg.simulation;
  Progress progress("train", a.quiet);
  const TrainResult result = train_maql(cases, options, [&](int done, int total) {
    progress.update(done, total, fmt::format("case {}/{}", (done - 1) / a.episodes + 1, a.first));
  });
  write_pair_atomic(a.out, model_to_json(result.model), a.out + ".log.json",
                    trainlog_to_json(result, options));
  if (!a.quiet) {
    std::fprintf(stderr,
                 "wrote %s and %s.log.json: %d episodes in %.1f s; last case cost %.3f ± %.3f "
                 "(std/mean %.3f, %s)\n",
                 a.out.c_str(), a.out.c_str(), a.first * a.episodes, result.seconds,
                 result.last_case_mean, result.last_case_std,
                 result.last_case_std / result.last_case_mean,
                 result.converged ? "converged" : "NOT converged");
  }
  return 0;
}

}  // namespace

Command add_train(CLI::App& app) {
  return make_command<TrainArgs>(
      app.add_subcommand(
          "train", "train tau-MAQL on the first cases of a folder or a preset, one after another"),
      bind, train);
}

}  // namespace tau4d::cli
