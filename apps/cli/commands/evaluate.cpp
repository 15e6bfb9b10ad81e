// tau4d evaluate: every case after --skip planned by each planner (the paper's Tables 1-2).
#include <fmt/core.h>

#include <cstdio>

#include "../progress.hpp"
#include "commands.hpp"
#include "tau4d/experiments/evaluation.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/results/eval_io.hpp"

namespace tau4d::cli {

namespace {

struct EvaluateArgs {
  std::string cases, out, model, planners = "maql,drho", k = "0.3,0.3,0.3", config;
  int skip = 5, threads = 0;
  bool quiet = false, repair = false;
};

void bind(CLI::App* c, EvaluateArgs& a) {
  c->add_option("--cases", a.cases, "folder of scenario files (sorted by name)")->required();
  c->add_option("--out", a.out, "evaluation file to write (tau4d.eval/1)")->required();
  c->add_option("--model", a.model, "trained tau-MAQL model (for maql)");
  c->add_option("--skip", a.skip, "cases to skip (the training cases)")->capture_default_str();
  c->add_option("--planners", a.planners, "comma-separated: " + planner_name_list())
      ->capture_default_str();
  c->add_option("--k", a.k, "coefficients of the itaug reference")->capture_default_str();
  c->add_option("--config", a.config, "run configuration (tau4d.config/1)");
  c->add_option("--threads", a.threads,
                "worker threads (0: all cores); results do not depend on it");
  c->add_flag("--quiet", a.quiet, "no progress output");
  c->add_flag("--repair", a.repair, "add a row with the repair layer beside each planner");
  c->footer(
      "Example: tau4d evaluate --cases cases --model model.json --planners maql,drho,itaug --out "
      "eval.json");
}

/// The evaluation, its planners checked first (UsageError).
EvaluationResult run_evaluation(const std::vector<Scenario>& cases,
                                const EvaluationOptions& options, bool quiet) {
  if (options.planners.empty()) throw UsageError("--planners: name at least one planner");
  for (const std::string& p : options.planners) {
    if (!is_planner_name(p))
      throw UsageError("--planners: unknown planner '" + p + "' (" + planner_name_list() + ")");
    if (needs_model(p) && options.model == nullptr)
      throw UsageError("--model: evaluating " + p + " needs a trained model");
  }
  Progress progress("evaluate", quiet);
  return evaluate_planners(cases, options,
                           [&](int done, int total) { progress.update(done, total); });
}

int evaluate(const EvaluateArgs& a) {
  if (a.skip < 0) throw UsageError("--skip: must be at least 0");
  RunConfig cfg;
  if (!a.config.empty()) apply_config_file(a.config, cfg);
  const std::vector<std::string> files = scenario_files(a.cases, "--cases");
  if (static_cast<int>(files.size()) <= a.skip) {
    throw UsageError(fmt::format("--cases: {} holds {} scenario file(s), nothing after --skip {}",
                                 a.cases, files.size(), a.skip));
  }
  const std::vector<Scenario> cases = read_cases(files, static_cast<std::size_t>(a.skip));
  EvaluationOptions options;
  options.planners = split_list(a.planners);
  MaqlModel model;
  if (!a.model.empty()) {
    model = read_model_file(a.model);
    options.model = &model;
  }
  options.itaug_k = parse_k(a.k);
  options.simulation = cfg.simulation;
  options.drho = cfg.drho;
  options.threads = a.threads;
  options.repair = a.repair;
  const EvaluationResult result = run_evaluation(cases, options, a.quiet);
  write_file_atomic(a.out, evaluation_to_json(result, options));
  std::printf("%s", paper_tables(result).c_str());
  if (!a.quiet)
    std::fprintf(stderr, "wrote %s (%zu cases, %.1f s)\n", a.out.c_str(), cases.size(),
                 result.seconds);
  return 0;
}

}  // namespace

Command add_evaluate(CLI::App& app) {
  return make_command<EvaluateArgs>(
      app.add_subcommand("evaluate",
                         "plan every case after --skip with each planner: the paper's Tables 1-2"),
      bind, evaluate);
}

}  // namespace tau4d::cli
