// tau4d paper: the paper job (run_paper_job) with its files written into one folder.
#include "tau4d/experiments/paper.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "../progress.hpp"
#include "commands.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/results/eval_io.hpp"
#include "tau4d/results/paper_io.hpp"
#include "tau4d/results/report_io.hpp"
#include "tau4d/results/track_io.hpp"
#include "tau4d/results/trainlog_io.hpp"
#include "tau4d/sim/simulation_plan.hpp"

namespace tau4d::cli {

namespace {

namespace fs = std::filesystem;

struct PaperArgs {
  std::string out = "out/paper", mission = "scenarios/fixedwing-formation.json";
  std::uint64_t seed = 1;
  int count = 100, first = 5, episodes = 200, threads = 0;
  bool quiet = false;
};

void bind(CLI::App* c, PaperArgs& a) {
  c->add_option("--out", a.out, "output folder")->capture_default_str();
  c->add_option("--seed", a.seed, "seed of the cases and the training")->capture_default_str();
  c->add_option("--count", a.count, "cases to generate")->capture_default_str();
  c->add_option("--first", a.first, "training cases")->capture_default_str();
  c->add_option("--episodes", a.episodes, "episodes per training case")->capture_default_str();
  c->add_option("--threads", a.threads, "worker threads of the evaluation (0: all cores)");
  c->add_flag("--quiet", a.quiet, "no progress output");
  c->add_option("--mission", a.mission, "fixed-wing mission scenario (paper §5)")
      ->capture_default_str();
  c->footer("Example: tau4d paper --out out/paper");
}

std::string in(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

/// cases/ (fresh: old files of another --count must not mix in), the model and its log.
void write_inputs(const PaperArgs& a, const PaperJob& job) {
  const std::string cases_dir = in(a.out, "cases");
  std::error_code ec;
  fs::remove_all(cases_dir, ec);
  for (const Scenario& sc : job.cases)
    write_file_atomic(in(cases_dir, sc.name + ".json"), scenario_to_json(sc));
  const std::string model_path = in(a.out, "model.json");
  write_pair_atomic(model_path, model_to_json(job.training.model), model_path + ".log.json",
                    trainlog_to_json(job.training, job.train_options));
}

/// The §5 mission's model, plans and flights.
void write_mission(const PaperArgs& a, const Scenario& mission, const MissionCheck& check) {
  write_file_atomic(in(a.out, "fixedwing-model.json"), model_to_json(check.model));
  for (const MissionFlight& f : check.flights) {
    const std::string stem = in(a.out, "fixedwing-" + f.planner);
    write_file_atomic(stem + ".plan.json",
                      plan_to_json(mission, f.planner, f.simulation, f.plan, f.verdict));
    write_file_atomic(stem + ".track.json", track_to_json(f.data, f.track, f.flown));
  }
}

/// The first test case's tau-MAQL plan and its quadrotor flight, and the report page of them with
/// the training log, the evaluation and the mission's drho flight. "" when the bundle is not built.
std::string write_report_page(const PaperArgs& a, const PaperJob& job) {
  const Scenario& first = job.cases[static_cast<std::size_t>(a.first)];
  const SimulationResult& plan = job.evaluation.plans.front()[0];
  const std::string plan_path = in(a.out, first.name + ".maql.plan.json");
  const SimulationConfig maql_sim =
      maql_simulation_config(SimulationConfig{}, job.training.model.config);
  write_file_atomic(plan_path, plan_to_json(first, std::string(kMaqlPlanner), maql_sim, plan,
                                            judge_plan(first, plan)));
  const PlanData data = plan_data(first, plan, std::string(kMaqlPlanner));
  const std::string track_path = in(a.out, first.name + ".maql.track.json");
  write_file_atomic(track_path, track_to_json(data, TrackOptions{}, track_plan(data, {})));
  std::vector<std::string> inputs = {plan_path, track_path, in(a.out, "model.json.log.json"),
                                     in(a.out, "eval.json")};
  if (fs::exists(in(a.out, "fixedwing-drho.track.json")))
    inputs.push_back(in(a.out, "fixedwing-drho.track.json"));
  std::error_code ec;
  if (!fs::exists(report_bundle_path(), ec)) return "";
  write_report(in(a.out, "report.html"), inputs, a.quiet);
  return in(a.out, "report.html");
}

int paper(const PaperArgs& a) {
  if (a.count <= a.first || a.first < 1)
    throw UsageError("--count must exceed --first, and --first be at least 1");
  const auto start = std::chrono::steady_clock::now();
  if (!a.quiet)
    std::fprintf(
        stderr, "tau4d paper: %d cases (seed %llu), train on %d x %d episodes, evaluate %d\n",
        a.count, static_cast<unsigned long long>(a.seed), a.first, a.episodes, a.count - a.first);
  PaperJobOptions options{a.seed, a.count, a.first, a.episodes, a.threads, std::nullopt};
  if (!a.mission.empty() && fs::exists(a.mission)) options.mission = read_scenario_file(a.mission);
  Progress train("train", a.quiet), evaluate("evaluate", a.quiet);
  PaperJob job;
  run_paper_job(options, job, [&](std::string_view stage, int done, int total) {
    (stage == "train" ? train : evaluate).update(done, total);
  });
  write_inputs(a, job);
  write_file_atomic(in(a.out, "eval.json"),
                    evaluation_to_json(job.evaluation, job.evaluation_options));
  if (job.mission) write_mission(a, *options.mission, *job.mission);
  const std::string tables = paper_job_tables(job, a.mission);
  write_file_atomic(in(a.out, "tables.txt"), tables);
  std::printf("%s", tables.c_str());
  const std::string report_path = write_report_page(a, job);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "\nAll results in %s (cases/, model.json, model.json.log.json, eval.json, tables.txt, "
      "fixedwing-*.json); %.1f s.\n",
      a.out.c_str(), seconds);
  if (!report_path.empty())
    std::printf("Report: %s\n", report_path.c_str());
  else
    std::printf(
        "Report skipped: the web bundle %s is not built (cd report/web && npm ci && npm run "
        "build).\n",
        report_bundle_path().c_str());
  return 0;
}

}  // namespace

Command add_paper(CLI::App& app) {
  return make_command<PaperArgs>(
      app.add_subcommand("paper",
                         "the main job: generate, train, evaluate against DRHO, print Tables 1-2"),
      bind, paper);
}

}  // namespace tau4d::cli
