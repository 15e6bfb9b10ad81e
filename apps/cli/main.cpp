// tau4d: multi-UAV 4D trajectory generation (Zhao, Fang & Yang, tau-MAQL) from the command line.
// Exit codes: 0 success, 1 internal error, 2 bad input or usage, 3 valid input but infeasible.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_common.hpp"
#include "fleet_commands.hpp"
#include "progress.hpp"
#include "ranks.hpp"
#include "tau4d/core/parallel.hpp"
#include "tau4d/core/version.hpp"
#include "tau4d/experiments/campaign.hpp"
#include "tau4d/experiments/evaluation.hpp"
#include "tau4d/experiments/paper.hpp"
#include "tau4d/experiments/training.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/export_io.hpp"
#include "tau4d/io/files.hpp"
#include "tau4d/io/model_io.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/planners/drho_planner.hpp"
#include "tau4d/planners/itaug_planner.hpp"
#include "tau4d/planners/maql_planner.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/results/campaign_io.hpp"
#include "tau4d/results/eval_io.hpp"
#include "tau4d/results/report_io.hpp"
#include "tau4d/results/track_io.hpp"
#include "tau4d/results/trainlog_io.hpp"
#include "tau4d/world/assignment.hpp"
#include "tau4d/world/generator.hpp"
#include "tau4d/world/plan_check.hpp"
#include "tau4d/world/plan_data.hpp"
#include "tau4d/world/presets.hpp"
#include "tau4d/world/swarm.hpp"

namespace {

using namespace tau4d;
using namespace tau4d::cli;

int cmd_generate(int count, std::uint64_t seed, const std::string& out_dir, int uavs, int obstacles,
                 bool quiet = false, const std::string& preset = "paper",
                 const std::optional<double>& spacing = std::nullopt,
                 const std::string& transform = "") {
  if (count < 0) throw UsageError("--count: must be at least 0");
  if (obstacles < 0) throw UsageError("--obstacles: must be at least 0");
  const PresetRequest request{preset, uavs, obstacles, spacing, transform};
  try {
    validate(request);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  for (int c = 0; c < count; ++c) {
    const std::optional<Scenario> sc = preset_case(request, seed, c);
    if (!sc) {
      throw InfeasibleError(fmt::format(
          "case {}: no admissible case found (too many UAVs or obstacles for the cube?)", c));
    }
    const std::string path = (std::filesystem::path(out_dir) / (sc->name + ".json")).string();
    write_file_atomic(path, scenario_to_json(*sc));
  }
  if (!quiet) std::fprintf(stderr, "wrote %d case(s) to %s\n", count, out_dir.c_str());
  return 0;
}

int cmd_validate(const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    (void)read_scenario_file(f);
    std::printf("ok %s\n", f.c_str());
  }
  return 0;
}

struct PlanOptions {
  bool assign = false;
  bool smooth = false;
  std::optional<double> sample_dt;  // unset: the configuration's
  int threads = 0;
  std::string decisions;  // maql: one-shot or event; empty: the model's
};

/// `--decisions` for maql (plan, campaign): the model's decision mode, overridden.
void apply_decisions(const std::string& text, MaqlModel& model) {
  if (text.empty()) return;
  const auto mode = decisions_from_string(text);
  if (!mode) throw UsageError("--decisions: must be one-shot or event, not '" + text + "'");
  model.config.decisions = *mode;
}

/// The scenario with goals assigned (or as read), and the assignment for the plan file.
Scenario assigned_scenario(const Scenario& read, bool assign, const std::string& path,
                           GoalAssignment& assignment) {
  if (!assign) return read;
  std::vector<std::size_t> goals_of;
  try {
    goals_of = assign_goals(read);
  } catch (const std::length_error& e) {
    throw UsageError(path + ": " + e.what());
  }
  std::size_t swapped = 0;
  for (std::size_t i = 0; i < goals_of.size(); ++i) {
    assignment.emplace_back(read.uavs[i].id, static_cast<std::int64_t>(goals_of[i]));
    swapped += goals_of[i] != i ? 1 : 0;
  }
  std::fprintf(stderr, "assign: %zu of %zu UAV(s) fly another UAV's goals\n", swapped,
               goals_of.size());
  return with_assignment(read, goals_of);
}

int cmd_plan(const std::string& scenario_path, const std::string& planner_name,
             const std::string& out, const std::string& k_text, const std::string& config_path,
             const std::string& model_path, const std::string& format, bool repair,
             const PlanOptions& options) {
  if (format != "json" && format != "csv")
    throw UsageError("--format: must be json or csv, not '" + format + "'");
  if (options.threads < 0) throw UsageError("--threads: must be at least 0");
  if (options.sample_dt && !(*options.sample_dt >= 0.005 && *options.sample_dt <= 1.0))
    throw UsageError("--sample-dt: must be in [0.005, 1] s");
  std::optional<ThreadLimit> limit;
  if (options.threads > 0) limit.emplace(options.threads);
  const Scenario read = read_scenario_file(scenario_path);
  RunConfig cfg;
  if (!config_path.empty()) apply_config_file(config_path, cfg);
  if (options.sample_dt) cfg.simulation.sample_dt = *options.sample_dt;
  if (options.smooth) cfg.simulation.smoothing.enabled = true;
  MaqlModel model;
  const PlannerChoice choice = choose_planner(planner_name, k_text, model_path, model);
  if (!options.decisions.empty() && choice.name != "maql")
    throw UsageError("--decisions: only the maql planner has modes");
  apply_decisions(options.decisions, model);
  const PreparedPlanner prepared = make_planner(choice, cfg.simulation);
  Planner& planner = *prepared.planner;
  const SimulationConfig& simulation = prepared.simulation;
  check_mission_size(read, simulation, scenario_path);  // before any assignment: times only
  GoalAssignment assignment;
  const Scenario sc = assigned_scenario(read, options.assign, scenario_path, assignment);
  RepairSummary repaired;
  const PlanOutcome outcome =
      repair ? plan_with_repair(sc, planner, simulation, RepairOptions{}, CheckOptions{}, &repaired)
             : plan_scenario(sc, planner, simulation);
  if (repair && repaired.rounds > 0) {
    std::fprintf(stderr, "repair: %d round(s), %zu UAV(s) re-decided by the optimiser\n",
                 repaired.rounds, repaired.repaired.size());
  }
  if (outcome.verdict.status == PlanStatus::kInvalidInput)
    throw UsageError(scenario_path + ": invalid scenario");
  if (format == "csv")
    write_plan_csv(out, outcome.result);
  else
    write_plan_json(out, sc, {planner.name(), planner.mode()}, simulation, outcome.result,
                    outcome.verdict, assignment);
  const PlanMetrics& m = outcome.result.metrics;
  const CheckReport& check = outcome.verdict.check;
  std::fprintf(stderr,
               "wrote %s: status %s%s%s, cost_mean %.3f, min separation %s, max speed %.3f "
               "m/s, max acceleration %.3f m/s², arrival error %.2e m\n",
               out.c_str(), std::string(to_string(outcome.verdict.status)).c_str(),
               check.ok() ? "" : " (", check.ok() ? "" : (violation_summary(check) + ")").c_str(),
               m.cost_mean, metres(check.min_separation).c_str(), check.speed_max,
               check.acceleration_max, check.arrival_position_error_max);
  for (const std::string& w : outcome.verdict.warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (check.ok()) return 0;
  print_violations(check);
  return 3;
}

/// The scenarios of `files` from index `from` on.
std::vector<Scenario> read_cases(const std::vector<std::string>& files, std::size_t from) {
  std::vector<Scenario> cases;
  for (std::size_t i = from; i < files.size(); ++i) cases.push_back(read_scenario_file(files[i]));
  return cases;
}

/// The scenario files of a folder, sorted by name.
std::vector<std::string> scenario_files(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw UsageError("--cases: " + dir + " is not a folder");
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Where `train` takes its cases: the first of a folder, or of a campaign preset.
struct TrainCases {
  std::string folder;      ///< --cases
  std::string preset;      ///< --preset (a campaign preset), instead of a folder
  std::uint64_t seed = 1;  ///< --case-seed: the preset's cases are campaign's with this seed
};

std::vector<Scenario> training_cases(const TrainCases& from, int first) {
  std::vector<Scenario> cases;
  if (!from.preset.empty()) {
    if (const std::string problem = campaign_preset_problem(from.preset); !problem.empty())
      throw UsageError("--preset: " + problem);
    for (int i = 0; i < first; ++i) cases.push_back(campaign_case(from.preset, from.seed, i).first);
    return cases;
  }
  const std::vector<std::string> files = scenario_files(from.folder);
  if (static_cast<int>(files.size()) < first) {
    throw UsageError(fmt::format("--cases: {} holds {} scenario file(s), --first asks for {}",
                                 from.folder, files.size(), first));
  }
  for (int i = 0; i < first; ++i)
    cases.push_back(read_scenario_file(files[static_cast<std::size_t>(i)]));
  return cases;
}

int cmd_train(const TrainCases& from, const std::string& out, int first, int episodes,
              std::uint64_t seed, const std::string& config_path, bool quiet) {
  if (first < 1) throw UsageError("--first: must be at least 1");
  if (episodes < 1) throw UsageError("--episodes: must be at least 1");
  RunConfig cfg;
  if (!config_path.empty()) apply_config_file(config_path, cfg);
  const std::vector<Scenario> cases = training_cases(from, first);
  TrainOptions options;
  options.episodes = episodes;
  options.seed = seed;
  options.maql = cfg.maql;
  options.simulation = cfg.simulation;
  cli::Progress progress("train", quiet);
  const TrainResult result = train_maql(cases, options, [&](int done, int total) {
    progress.update(done, total, fmt::format("case {}/{}", (done - 1) / episodes + 1, first));
  });
  write_pair_atomic(out, model_to_json(result.model), out + ".log.json",
                    trainlog_to_json(result, options));
  if (!quiet) {
    std::fprintf(stderr,
                 "wrote %s and %s.log.json: %d episodes in %.1f s; last case cost %.3f ± %.3f "
                 "(std/mean %.3f, %s)\n",
                 out.c_str(), out.c_str(), first * episodes, result.seconds, result.last_case_mean,
                 result.last_case_std, result.last_case_std / result.last_case_mean,
                 result.converged ? "converged" : "NOT converged");
  }
  return 0;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

int cmd_report(const std::string& out, const std::vector<std::string>& input_paths,
               bool quiet = false) {
  std::vector<ReportInput> inputs;
  for (const std::string& p : input_paths) inputs.push_back({p, read_text_file(p)});
  const std::string bundle_path = report_bundle_path();
  std::error_code ec;
  if (!std::filesystem::exists(bundle_path, ec)) {
    throw UsageError("the report's web bundle " + bundle_path +
                     " is not built (run: cd report/web && npm ci && npm run build, or set "
                     "TAU4D_REPORT_BUNDLE)");
  }
  const std::string bundle = read_text_file(bundle_path);
  write_file_atomic(out, report_html(inputs, bundle));
  if (!quiet) std::fprintf(stderr, "wrote %s (%zu input(s))\n", out.c_str(), inputs.size());
  return 0;
}

EvaluationResult run_evaluation(const std::vector<Scenario>& cases, EvaluationOptions& options,
                                bool quiet) {
  for (const std::string& p : options.planners) {
    if (p != "maql" && p != "drho" && p != "itaug") {
      throw UsageError("--planners: unknown planner '" + p + "' (maql, drho, itaug)");
    }
    if (p == "maql" && options.model == nullptr)
      throw UsageError("--model: evaluating maql needs a trained model");
  }
  if (options.planners.empty()) throw UsageError("--planners: name at least one planner");
  cli::Progress progress("evaluate", quiet);
  return evaluate_planners(cases, options,
                           [&](int done, int total) { progress.update(done, total); });
}

int cmd_evaluate(const std::string& cases_dir, const std::string& out,
                 const std::string& model_path, int skip, const std::string& planners,
                 const std::string& k_text, const std::string& config_path, int threads, bool quiet,
                 bool repair) {
  if (skip < 0) throw UsageError("--skip: must be at least 0");
  RunConfig cfg;
  if (!config_path.empty()) apply_config_file(config_path, cfg);
  const std::vector<std::string> files = scenario_files(cases_dir);
  if (static_cast<int>(files.size()) <= skip) {
    throw UsageError(fmt::format("--cases: {} holds {} scenario file(s), nothing after --skip {}",
                                 cases_dir, files.size(), skip));
  }
  const std::vector<Scenario> cases = read_cases(files, static_cast<std::size_t>(skip));
  EvaluationOptions options;
  options.planners = split_list(planners);
  MaqlModel model;
  if (!model_path.empty()) {
    model = read_model_file(model_path);
    options.model = &model;
  }
  options.itaug_k = parse_k(k_text);
  options.simulation = cfg.simulation;
  options.threads = threads;
  options.repair = repair;
  const EvaluationResult result = run_evaluation(cases, options, quiet);
  write_file_atomic(out, evaluation_to_json(result, options));
  std::printf("%s", paper_tables(result).c_str());
  if (!quiet)
    std::fprintf(stderr, "wrote %s (%zu cases, %.1f s)\n", out.c_str(), cases.size(),
                 result.seconds);
  return 0;
}

/// Paper §4.3: every test plan of tau-MAQL and of DRHO flown with the quadrotor, as a table.
std::string quadrotor_table(const std::vector<Scenario>& cases, const EvaluationResult& result,
                            const EvaluationOptions& options, int threads) {
  std::string tables;
  tables +=
      "\nQuadrotor check (paper §4.3): every test plan flown by the 6-DOF quadrotor with its SE(3) "
      "controller\n";
  tables +=
      fmt::format("{:<22}{:>8}{:>16}{:>15}{:>15}{:>15}{:>14}{:>12}\n", "", "plans", "track err max",
                  "arrival err", "arrival time", "min sep", "sep < R_safe", "real time");
  for (const std::size_t p : {std::size_t{0}, std::size_t{1}}) {
    const FleetTrackSummary q = quadrotor_check(cases, result, options, p, threads);
    tables +=
        fmt::format("{:<22}{:>8}{:>14.3f} m{:>13.3f} m{:>13.3f} s{:>13.3f} m{:>14}{:>11.0f}x\n",
                    p == 0 ? "tau-MAQL plans" : "I-tau-GDRHO plans", q.plans, q.tracking_error_max,
                    q.arrival_position_error_max, q.arrival_time_error_max, q.min_separation,
                    q.separation_violations, q.real_time_factor);
  }
  tables += fmt::format("{:<22}{:>8}{:>16}{:>15}{:>15}\n", "target", "", "<= 0.2 m", "<= 0.1 m",
                        "<= 0.05 s");

  return tables;
}

/// Paper §5: the fixed-wing formation mission planned, flown and written into out_dir, as a table.
std::string mission_table(const std::string& mission_path, const std::string& out_dir,
                          std::uint64_t seed, int episodes) {
  namespace fs = std::filesystem;
  std::string tables;
  if (!mission_path.empty() && fs::exists(mission_path)) {
    const Scenario mission = read_scenario_file(mission_path);
    tables +=
        "\nFixed-wing formation mission (paper §5): 3 UAVs, take-offs 30 s apart, rally side by "
        "side 500 m apart\n";
    tables +=
        "at 170 m/s, Δ then ∇ formation, lateral separation, return; flown by the 3-DOF aircraft "
        "model\n";
    tables += fmt::format("{:<22}{:>16}{:>18}{:>16}{:>15}{:>14}\n", "", "waypoint time",
                          "waypoint passage", "track err max", "min sep", "airspeed");
    const MissionCheck check = fixedwing_mission(mission, seed, episodes);
    write_file_atomic((fs::path(out_dir) / "fixedwing-model.json").string(),
                      model_to_json(check.model));
    for (const MissionFlight& f : check.flights) {
      const std::string stem = (fs::path(out_dir) / ("fixedwing-" + f.planner)).string();
      write_file_atomic(stem + ".plan.json",
                        plan_to_json(mission, f.planner, f.simulation, f.plan, f.verdict));
      write_file_atomic(stem + ".track.json", track_to_json(f.data, f.track, f.flown));
      tables +=
          fmt::format("{:<22}{:>14.3f} s{:>16.2f} m{:>14.2f} m{:>13.1f} m{:>7.0f}-{:.0f} m/s\n",
                      f.planner == "itaug"  ? "itaug k = 0.3"
                      : f.planner == "drho" ? "I-tau-GDRHO"
                                            : "tau-MAQL (fw model)",
                      f.flown.metrics.arrival_time_error, f.waypoint_passage_max,
                      f.flown.metrics.tracking_error_max, f.flown.metrics.min_separation,
                      f.flown.fixedwing_airspeed_min, f.flown.fixedwing_airspeed_max);
    }
    tables += fmt::format("{:<22}{:>16}{:>18}{:>16}{:>15}\n", "target (paper: 3.2 s)", "<= 0.5 s",
                          "<= 20 m", "", ">= 100 m");
  } else {
    tables += "\n(fixed-wing mission skipped: " + mission_path + " not found)\n";
  }
  return tables;
}

/// The report of a paper run: the first test case's tau-MAQL plan and its quadrotor flight, the
/// training log, the evaluation and the fixed-wing mission flown. Returns the page's path, or ""
/// when the web bundle is not built.
std::string paper_report(const std::string& out_dir, const std::vector<Scenario>& cases,
                         const EvaluationResult& result, const MaqlModel& model,
                         const std::string& model_path, const std::string& eval_path, bool quiet) {
  namespace fs = std::filesystem;
  const std::string plan_path =
      (fs::path(out_dir) / (cases.front().name + ".maql.plan.json")).string();
  const SimulationConfig maql_sim = maql_simulation_config(SimulationConfig{}, model.config);
  write_file_atomic(plan_path,
                    plan_to_json(cases.front(), "maql", maql_sim, result.plans.front()[0],
                                 judge_plan(cases.front(), result.plans.front()[0])));
  const PlanData first_plan = plan_data(cases.front(), result.plans.front()[0], "maql");
  const TrackResult first_flight = track_plan(first_plan, TrackOptions{});
  const std::string track_path =
      (fs::path(out_dir) / (cases.front().name + ".maql.track.json")).string();
  write_file_atomic(track_path, track_to_json(first_plan, TrackOptions{}, first_flight));
  std::vector<std::string> report_inputs = {plan_path, track_path, model_path + ".log.json",
                                            eval_path};
  const std::string mission_track = (fs::path(out_dir) / "fixedwing-drho.track.json").string();
  if (fs::exists(mission_track)) report_inputs.push_back(mission_track);
  std::string report_path = (fs::path(out_dir) / "report.html").string();
  std::error_code bundle_ec;
  const bool have_bundle = fs::exists(report_bundle_path(), bundle_ec);
  if (!have_bundle) return "";
  cmd_report(report_path, report_inputs, quiet);
  return report_path;
}

int cmd_paper(const std::string& out_dir, std::uint64_t seed, int count, int first, int episodes,
              int threads, bool quiet, const std::string& mission_path) {
  namespace fs = std::filesystem;
  if (count <= first || first < 1)
    throw UsageError("--count must exceed --first, and --first be at least 1");
  const auto start = std::chrono::steady_clock::now();
  const std::string cases_dir = (fs::path(out_dir) / "cases").string();
  if (!quiet)
    std::fprintf(stderr,
                 "tau4d paper: %d cases (seed %llu), train on %d x %d episodes, evaluate %d\n",
                 count, static_cast<unsigned long long>(seed), first, episodes, count - first);
  std::error_code ec;
  fs::remove_all(cases_dir, ec);  // a fresh case set: old files of another --count must not mix in
  cmd_generate(count, seed, cases_dir, 5, 3, quiet);
  const std::string model_path = (fs::path(out_dir) / "model.json").string();
  TrainCases from;
  from.folder = cases_dir;
  cmd_train(from, model_path, first, episodes, seed, "", quiet);
  const std::string eval_path = (fs::path(out_dir) / "eval.json").string();
  const std::vector<std::string> files = scenario_files(cases_dir);
  const std::vector<Scenario> cases = read_cases(files, static_cast<std::size_t>(first));
  const MaqlModel model = read_model_file(model_path);
  EvaluationOptions options;
  options.planners = {"maql", "drho", "itaug"};
  options.model = &model;
  options.threads = threads;
  options.keep_plans = true;
  options.repair = true;  // the repaired rows beside the raw planners (Table 2 keeps the raw ones)
  const EvaluationResult result = run_evaluation(cases, options, quiet);
  write_file_atomic(eval_path, evaluation_to_json(result, options));
  std::string tables = paper_tables(result);

  tables += quadrotor_table(cases, result, options, threads);
  tables += mission_table(mission_path, out_dir, seed, episodes);
  write_file_atomic((fs::path(out_dir) / "tables.txt").string(), tables);
  std::printf("%s", tables.c_str());

  const std::string report_path =
      paper_report(out_dir, cases, result, model, model_path, eval_path, quiet);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "\nAll results in %s (cases/, model.json, model.json.log.json, eval.json, tables.txt, "
      "fixedwing-*.json); %.1f s.\n",
      out_dir.c_str(), seconds);
  if (!report_path.empty())
    std::printf("Report: %s\n", report_path.c_str());
  else
    std::printf(
        "Report skipped: the web bundle %s is not built (cd report/web && npm ci && npm run "
        "build).\n",
        report_bundle_path().c_str());
  return 0;
}

/// Gust and sensor-noise deviations beyond any flight the controller could be judged on.
constexpr double kMaxWindStd = 30.0;   // m/s
constexpr double kMaxNoiseStd = 10.0;  // m and m/s

/// A plan is flown only when its samples pass the checker's sample checks and its flight, summed
/// over UAVs, is no longer than the longest plan `plan` writes (kMaxPlanSamples at 0.05 s).
void check_trackable(const PlanData& plan, const std::string& plan_path) {
  const std::vector<Violation> problems = sample_problems(plan);
  if (!problems.empty()) {
    throw InputError(plan_path, "uavs[" + problems.front().uav + "]",
                     problems.front().quantity + "; not flown (tau4d verify lists every check)");
  }
  double flown = 0.0;
  for (const PlannedUav& u : plan.uavs) flown += u.samples.back().time - u.samples.front().time;
  const double limit = kMaxPlanSamples * 0.05;
  if (!(flown <= limit)) {
    throw InputError(
        plan_path, "uavs",
        fmt::format("{:.3g} s of flight summed over UAVs exceeds the limit of {:.3g} s", flown,
                    limit));
  }
}

int cmd_track(const std::string& plan_path, const std::string& vehicle, const std::string& out,
              std::uint64_t seed, double wind, double noise) {
  const PlanData plan = read_plan_file(plan_path);
  TrackOptions options;
  if (vehicle == "quadrotor")
    options.vehicle = Vehicle::kQuadrotor;
  else if (vehicle == "fixedwing")
    options.vehicle = Vehicle::kFixedWing;
  else
    throw UsageError("--vehicle: must be quadrotor or fixedwing, not '" + vehicle + "'");
  if (!(wind >= 0 && wind <= kMaxWindStd)) throw UsageError("--wind: must be in [0, 30] m/s");
  if (!(noise >= 0 && noise <= kMaxNoiseStd)) throw UsageError("--noise: must be in [0, 10]");
  check_trackable(plan, plan_path);
  options.seed = seed;
  options.quadrotor.wind_gust_std = wind;
  options.quadrotor.position_noise_std = noise;
  options.quadrotor.velocity_noise_std = noise;
  const TrackResult result = track_plan(plan, options);
  write_file_atomic(out, track_to_json(plan, options, result));
  const TrackMetrics& m = result.metrics;
  std::fprintf(stderr,
               "wrote %s: tracking error max %.3f m, arrival %.3f m / %.3f s, min separation %s, "
               "%.0fx real time\n",
               out.c_str(), m.tracking_error_max, m.arrival_position_error, m.arrival_time_error,
               metres(m.min_separation).c_str(), result.real_time_factor);
  return 0;
}

/// The scenario a plan is checked against: the scenario file, or the facts the plan carries,
/// validated as a scenario's (exit 2 naming the plan's field).
Scenario scenario_for_check(const PlanData& plan, const std::string& plan_path,
                            const std::string& scenario_path) {
  if (!scenario_path.empty()) return read_scenario_file(scenario_path);
  if (!plan.limits.r_safe || !plan.limits.v_max) {
    throw UsageError(plan_path + ": the plan does not carry r_safe and v_max; pass --scenario");
  }
  Scenario sc = embedded_scenario(plan);
  const auto problems = validate(sc);
  if (!problems.empty())
    throw InputError(plan_path, problems.front().path, problems.front().message);
  return sc;
}

int cmd_verify(const std::string& plan_path, const std::string& scenario_path, double tolerance,
               const std::string& format, int threads) {
  if (!std::isfinite(tolerance) || tolerance < 0.0)
    throw UsageError("--tolerance: must be a finite number of at least 0");
  if (threads < 0) throw UsageError("--threads: must be at least 0");
  std::optional<ThreadLimit> limit;
  if (threads > 0) limit.emplace(threads);
  if (format != "text" && format != "json")
    throw UsageError("--format: must be text or json, not '" + format + "'");
  const PlanData plan = read_plan_file(plan_path);
  const Scenario sc = scenario_for_check(plan, plan_path, scenario_path);
  CheckOptions options;
  options.arrival_tolerance = tolerance;
  const CheckReport r = check_plan(plan, sc, options);
  if (format == "json") std::printf("%s", violations_to_json(r).c_str());
  if (r.ok()) {
    if (format == "text") {
      std::printf(
          "ok %s: min separation %s, min clearance %s, max speed %.4f m/s, max arrival "
          "error %.2e m\n",
          plan_path.c_str(), metres(r.min_separation, 4).c_str(),
          metres(r.min_clearance, 4).c_str(), r.speed_max, r.arrival_position_error_max);
    }
    return 0;
  }
  std::fprintf(stderr, "%s fails %zu check(s): %s\n", plan_path.c_str(), r.violations.size(),
               violation_summary(r).c_str());
  if (format == "text") print_violations(r, 1000);
  return 3;
}

struct ExportPaths {
  std::string plan, scenario, format, out;
};

int cmd_export(const ExportPaths& paths, double tolerance, std::optional<double> rate) {
  const std::string& format = paths.format;
  const std::string& out = paths.out;
  if (format != "crazyswarm" && format != "px4" && format != "mcap")
    throw UsageError("--format: must be crazyswarm, px4 or mcap, not '" + format + "'");
  if (!(tolerance >= 1e-6 && tolerance <= 1.0))
    throw UsageError("--tolerance: must be in [1e-6, 1] m");
  if (rate && !(*rate >= 1.0 && *rate <= 1000.0))
    throw UsageError("--rate: must be in [1, 1000] Hz");
  const PlanData plan = read_plan_file(paths.plan);
  // Only a plan that holds goes to a vehicle: judged as verify judges it, first.
  const CheckReport check = check_plan(plan, scenario_for_check(plan, paths.plan, paths.scenario));
  if (!check.ok()) {
    std::fprintf(stderr, "%s fails %zu check(s): %s; nothing exported\n", paths.plan.c_str(),
                 check.violations.size(), violation_summary(check).c_str());
    print_violations(check);
    return 3;
  }
  if (format == "crazyswarm") {
    const ExportSummary s = export_crazyswarm(plan, out, tolerance);
    if (s.files == 0) {
      std::fprintf(stderr,
                   "max deviation %.3g m exceeds --tolerance %.3g m where one sample interval "
                   "cannot do better; nothing exported\n",
                   s.max_deviation, tolerance);
      return 3;
    }
    std::fprintf(stderr, "wrote %zu file(s) to %s: %zu polynomial pieces, max deviation %.3g m\n",
                 s.files, out.c_str(), s.pieces, s.max_deviation);
  } else if (format == "px4") {
    const ExportSummary s = export_px4(plan, out, rate.value_or(50.0));
    std::fprintf(stderr, "wrote %zu file(s) to %s: %zu setpoints at %g Hz (NED)\n", s.files,
                 out.c_str(), s.setpoints, rate.value_or(50.0));
  } else {
    const ExportSummary s = export_mcap(plan, out, rate.value_or(10.0));
    std::fprintf(stderr, "wrote %s: %zu messages at %g Hz (foxglove.SceneUpdate)\n", out.c_str(),
                 s.setpoints, rate.value_or(10.0));
  }
  return 0;
}

/// "I/N" of --shard.
std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    std::size_t a = 0, b = 0;
    const int i = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1 || n < 1 || i < 0 || i >= n)
      throw std::invalid_argument(text);
    return {i, n};
  } catch (const std::exception&) {
    throw UsageError("--shard: expected I/N with 0 <= I < N, not '" + text + "'");
  }
}

/// The records already in a results file made by the campaign `identity` (its first line); a torn
/// last line (a kill mid-write) and repeated (case, planner) pairs are dropped and the file
/// rewritten without them. A file of another campaign, or a record outside this campaign's cases
/// and planners, is a UsageError naming it.
std::vector<CampaignRecord> read_campaign_results(const std::string& path,
                                                  const CampaignIdentity& identity,
                                                  bool rewrite_torn) {
  std::vector<CampaignRecord> records;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return records;
  const std::string text = read_text_file(path);
  const std::size_t first_end = text.find('\n');
  if (text.empty()) return records;
  const auto made = first_end == std::string::npos
                        ? std::nullopt
                        : parse_campaign_identity(std::string_view(text).substr(0, first_end));
  if (!made) throw UsageError("--out: " + path + " does not start with a campaign's identity line");
  if (const std::string d = identity_difference(*made, identity); !d.empty())
    throw UsageError(d + " (" + path + " is another campaign's; choose another --out)");
  std::string kept = text.substr(0, first_end + 1);
  std::size_t start = first_end + 1;
  bool torn = false;
  std::set<std::pair<int, std::string>> seen;
  for (int line_no = 2; start < text.size(); ++line_no) {
    const std::size_t end = text.find('\n', start);
    const std::string line =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    const auto record = end == std::string::npos ? std::nullopt : parse_campaign_line(line);
    if (record && (record->case_index < 0 || record->case_index >= identity.count ||
                   std::find(identity.planners.begin(), identity.planners.end(), record->planner) ==
                       identity.planners.end())) {
      throw UsageError("--out: " + path + " line " + std::to_string(line_no) + ": case " +
                       std::to_string(record->case_index) + " of " + record->planner +
                       " is outside the campaign");
    }
    if (!record || !seen.insert({record->case_index, record->planner}).second) {
      torn = true;
      continue;
    }
    records.push_back(*record);
    kept += line + "\n";
  }
  if (torn && rewrite_torn) write_file_atomic(path, kept);
  return records;
}

bool file_has_content(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0;
}

/// The independent check of a campaign plan: the plan file's text, read back and checked.
CheckReport check_campaign_plan(const Scenario& sc, const std::string& planner,
                                const SimulationConfig& sim, const PlanOutcome& outcome) {
  return check_written_plan(sc, planner, sim, outcome.result, outcome.verdict);
}

struct CampaignArgs {
  std::string preset = "mixed", planners = "itaug", model, decisions, out, shard = "0/1";
  int count = 100, threads = 0;
  std::uint64_t seed = 1;
  bool repair = false, quiet = false;
};

/// The campaign's options from its arguments, validated (UsageError naming the option).
CampaignOptions campaign_options(const CampaignArgs& a) {
  if (const std::string problem = campaign_preset_problem(a.preset); !problem.empty())
    throw UsageError("--preset: " + problem);
  if (a.count < 0 || a.count > 1000000) throw UsageError("--count: must be in [0, 1000000]");
  CampaignOptions o;
  o.preset = a.preset;
  o.count = a.count;
  o.seed = a.seed;
  o.planners = split_list(a.planners);
  o.repair = a.repair;
  o.threads = a.threads;
  std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
  if (o.planners.empty()) throw UsageError("--planners: name at least one planner");
  for (const std::string& p : o.planners) {
    if (!is_planner_name(p))
      throw UsageError("--planners: unknown planner '" + p + "' (itaug, maql, drho)");
    if (p == "maql" && a.model.empty())
      throw UsageError("--model: the maql planner needs a trained model");
  }
  if (!a.decisions.empty() && a.model.empty())
    throw UsageError("--decisions: only the maql planner (with --model) has modes");
  return o;
}

int cmd_campaign(const CampaignArgs& a) {
  cli::Ranks ranks;
  CampaignOptions o = campaign_options(a);
  MaqlModel model;
  CampaignIdentity identity{a.preset, a.seed,      a.count,  o.planners,
                            "",       a.decisions, a.repair, a.shard};
  if (!a.model.empty()) {
    model = read_model_file(a.model);
    identity.model_sha256 = sha256_hex(model_to_json(model));
    apply_decisions(a.decisions, model);
    o.model = &model;
  }
  // Taken once the arguments hold, released (the file removed) on every exit.
  const FileLock lock = ranks.rank() == 0 ? FileLock(a.out + ".lock") : FileLock();
  if (ranks.rank() == 0 && !lock.held()) {
    throw UsageError("--out: another campaign is writing " + a.out + " (" + a.out +
                     ".lock is taken)");
  }
  std::vector<CampaignRecord> records = read_campaign_results(a.out, identity, ranks.rank() == 0);
  if (ranks.rank() == 0 && records.empty() && !file_has_content(a.out))
    write_file_atomic(a.out, campaign_identity_to_json(identity));
  std::set<std::pair<int, std::string>> done;
  for (const CampaignRecord& r : records) done.insert({r.case_index, r.planner});
  const auto tasks = campaign_tasks(o, done);
  cli::Progress progress("campaign", a.quiet || ranks.rank() != 0);
  const std::size_t per_round =
      static_cast<std::size_t>(o.chunk) * static_cast<std::size_t>(ranks.size());
  std::size_t finished = 0;
  for (std::size_t first = 0; first < tasks.size(); first += per_round) {
    // Rank r runs every size-th task of this round; rank 0 writes them back in task order.
    std::vector<std::pair<int, std::string>> mine;
    std::vector<std::size_t> mine_index;
    for (std::size_t t = first + static_cast<std::size_t>(ranks.rank());
         t < std::min(tasks.size(), first + per_round);
         t += static_cast<std::size_t>(ranks.size())) {
      mine.push_back(tasks[t]);
      mine_index.push_back(t);
    }
    std::string lines;
    run_campaign(o, mine, check_campaign_plan, [&](const std::vector<CampaignRecord>& chunk) {
      for (const CampaignRecord& r : chunk) lines += campaign_record_to_json(r);
    });
    const std::vector<std::string> gathered = ranks.gather(lines);
    if (ranks.rank() != 0) continue;
    std::vector<std::pair<std::size_t, std::string>> ordered;
    for (std::size_t r = 0; r < gathered.size(); ++r) {
      std::size_t pos = 0, k = 0;
      while (pos < gathered[r].size()) {
        const std::size_t end = gathered[r].find('\n', pos);
        ordered.emplace_back(first + r + k * gathered.size(),
                             gathered[r].substr(pos, end - pos + 1));
        pos = end + 1;
        ++k;
      }
    }
    std::sort(ordered.begin(), ordered.end());
    std::string block;
    for (const auto& [index, line] : ordered) {
      block += line;
      records.push_back(*parse_campaign_line(line.substr(0, line.size() - 1)));
    }
    append_to_file(a.out, block);
    finished += ordered.size();
    progress.update(static_cast<int>(finished), static_cast<int>(tasks.size()));
  }
  if (ranks.rank() != 0) return 0;
  std::sort(records.begin(), records.end(), [&](const CampaignRecord& x, const CampaignRecord& y) {
    return std::pair(x.case_index, x.planner) < std::pair(y.case_index, y.planner);
  });
  std::printf("%s", campaign_table(records).c_str());
  if (!a.quiet) {
    std::fprintf(stderr, "%s: %zu record(s), %zu new (%zu already there)\n", a.out.c_str(),
                 records.size(), finished, done.size());
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"tau4d: multi-UAV 4D trajectory generation with I-tau-G guidance and tau-MAQL"};
  app.set_version_flag("--version", std::string(tau4d::version()));
  app.require_subcommand(1);

  int count = 0, uavs = 5, obstacles = 3;
  std::uint64_t seed = 1;
  std::string out_dir;
  auto* gen = app.add_subcommand("generate", "write random cases of the paper's kind");
  gen->add_option("--count", count, "number of cases")->required();
  gen->add_option("--seed", seed, "base seed (same seed, same files)")->required();
  gen->add_option("--out", out_dir, "output folder")->required();
  gen->add_option("--uavs", uavs, "UAVs per case")->capture_default_str();
  auto* obstacles_option =
      gen->add_option("--obstacles", obstacles, "obstacles per case (swarm: 0 unless given)")
          ->capture_default_str();
  std::string preset = "paper";
  gen->add_option("--preset", preset,
                  "paper (§4 cases), dense (paper cube, lattice formations for many UAVs), "
                  "crossing (antipodal swaps on a 10 m sphere; --obstacles > 0 puts a sphere at "
                  "the centre), swarm (drone-show formation changes of N UAVs: grid, sphere, "
                  "ring, line, random), tiled (paper cases side by side: the paper's density at "
                  "any N), lattice (a 3-D lattice at the paper's density rotated, shrunk, "
                  "shifted or transposed) or fixedwing (§5-scale cases: 3 UAVs at 150 m/s, km "
                  "scale)")
      ->capture_default_str();
  std::optional<double> gen_spacing;
  std::string gen_transform;
  gen->add_option("--spacing", gen_spacing,
                  "lattice: metres between neighbours (default the paper's density, 14.62)");
  gen->add_option("--transform", gen_transform,
                  "lattice: rotate, shrink, shift or transpose (default drawn per case)");
  gen->footer(
      "Example: tau4d generate --count 100 --seed 1 --out cases\n"
      "         tau4d generate --preset lattice --uavs 1000 --transform rotate --count 1 --seed 1 "
      "--out lattice");

  std::vector<std::string> files;
  auto* val = app.add_subcommand("validate", "check scenario files");
  val->add_option("files", files, "scenario files")->required();
  val->footer("Example: tau4d validate cases/case-000.json");

  std::string scenario, planner = "itaug", out, k_text = "0.3,0.3,0.3", config, model;
  auto* plan = app.add_subcommand("plan", "plan every UAV of a scenario");
  plan->add_option("--scenario", scenario, "scenario file")->required();
  plan->add_option("--planner", planner, "itaug, maql or drho")->capture_default_str();
  plan->add_option("--out", out, "plan file to write")->required();
  plan->add_option("--k", k_text, "itaug coupling coefficients KX,KY,KZ in [0.01, 0.5]")
      ->capture_default_str();
  plan->add_option("--config", config, "run configuration (tau4d.config/1)");
  plan->add_option("--model", model, "trained tau-MAQL model (maql)");
  std::string plan_format = "json";
  plan->add_option("--format", plan_format, "json (tau4d.plan/1) or csv (one row per time and UAV)")
      ->capture_default_str();
  bool plan_repair = false;
  plan->add_flag("--repair", plan_repair,
                 "re-plan the UAVs that break a limit with the optimiser until the plan verifies");
  PlanOptions plan_options;
  plan->add_flag("--assign", plan_options.assign,
                 "interchangeable UAVs (same start and waypoint times) swap goals to minimise the "
                 "total squared distance; the plan file records the assignment");
  plan->add_flag("--smooth", plan_options.smooth,
                 "blend every change of the acceleration law in (take-offs, legs, new k) so that "
                 "the acceleration never steps; always on when the scenario sets j_max");
  plan->add_option("--sample-dt", plan_options.sample_dt,
                   "simulation and output sample step in s, [0.005, 1] (default: the "
                   "configuration's, 0.05)");
  plan->add_option("--decisions", plan_options.decisions,
                   "maql: one-shot (once per leg) or event (also when a conflict is predicted, the "
                   "repulsion sets in or a neighbour's plan moves); default: the model's");
  plan->add_option("--threads", plan_options.threads,
                   "worker threads (0: all cores); the plan does not depend on it")
      ->capture_default_str();
  plan->footer(
      "Example: tau4d plan --scenario cases/case-005.json --planner itaug --k 0.3,0.3,0.3 --out "
      "plan.json");

  std::string train_out, train_config;
  TrainCases train_cases;
  int first = 5, episodes = 200;
  std::uint64_t train_seed = 1;
  bool quiet = false;
  auto* train = app.add_subcommand(
      "train", "train tau-MAQL on the first cases of a folder or a preset, one after another");
  auto* train_folder =
      train->add_option("--cases", train_cases.folder, "folder of scenario files (sorted by name)");
  auto* train_preset = train->add_option(
      "--preset", train_cases.preset,
      "instead of --cases: the first cases of `tau4d campaign --preset P` (paper, dense, crossing, "
      "mixed)");
  train_folder->excludes(train_preset);
  train
      ->add_option("--case-seed", train_cases.seed,
                   "with --preset: the campaign seed of the cases (evaluate on another)")
      ->capture_default_str();
  train->add_option("--out", train_out, "model file to write (the log goes to MODEL.log.json)")
      ->required();
  train->add_option("--first", first, "number of training cases")->capture_default_str();
  train->add_option("--episodes", episodes, "episodes per case")->capture_default_str();
  train->add_option("--seed", train_seed, "seed of the networks and the exploration")
      ->capture_default_str();
  train->add_option("--config", train_config,
                    "run configuration (tau4d.config/1, its maql section)");
  train->add_flag("--quiet", quiet, "no progress output");
  train->footer(
      "Example: tau4d train --cases cases --out model.json --first 5 --episodes 200 --seed 1\n"
      "         tau4d train --preset mixed --first 9 --episodes 60 --out model.json");

  std::string eval_cases, eval_out, eval_model, eval_planners = "maql,drho", eval_k = "0.3,0.3,0.3",
                                                eval_config;
  int skip = 5, threads = 0;
  auto* evaluate = app.add_subcommand(
      "evaluate", "plan every case after --skip with each planner: the paper's Tables 1-2");
  evaluate->add_option("--cases", eval_cases, "folder of scenario files (sorted by name)")
      ->required();
  evaluate->add_option("--out", eval_out, "evaluation file to write (tau4d.eval/1)")->required();
  evaluate->add_option("--model", eval_model, "trained tau-MAQL model (for maql)");
  evaluate->add_option("--skip", skip, "cases to skip (the training cases)")->capture_default_str();
  evaluate->add_option("--planners", eval_planners, "comma-separated: maql, drho, itaug")
      ->capture_default_str();
  evaluate->add_option("--k", eval_k, "coefficients of the itaug reference")->capture_default_str();
  evaluate->add_option("--config", eval_config, "run configuration (tau4d.config/1)");
  evaluate->add_option("--threads", threads,
                       "worker threads (0: all cores); results do not depend on it");
  evaluate->add_flag("--quiet", quiet, "no progress output");
  bool eval_repair = false;
  evaluate->add_flag("--repair", eval_repair,
                     "add a row with the repair layer beside each planner");
  evaluate->footer(
      "Example: tau4d evaluate --cases cases --model model.json --planners maql,drho,itaug --out "
      "eval.json");

  std::string paper_out = "out/paper";
  std::uint64_t paper_seed = 1;
  int paper_count = 100, paper_first = 5, paper_episodes = 200;
  auto* paper = app.add_subcommand(
      "paper", "the main job: generate, train, evaluate against DRHO, print Tables 1-2");
  paper->add_option("--out", paper_out, "output folder")->capture_default_str();
  paper->add_option("--seed", paper_seed, "seed of the cases and the training")
      ->capture_default_str();
  paper->add_option("--count", paper_count, "cases to generate")->capture_default_str();
  paper->add_option("--first", paper_first, "training cases")->capture_default_str();
  paper->add_option("--episodes", paper_episodes, "episodes per training case")
      ->capture_default_str();
  paper->add_option("--threads", threads, "worker threads of the evaluation (0: all cores)");
  paper->add_flag("--quiet", quiet, "no progress output");
  std::string mission = "scenarios/fixedwing-formation.json";
  paper->add_option("--mission", mission, "fixed-wing mission scenario (paper §5)")
      ->capture_default_str();
  paper->footer("Example: tau4d paper --out out/paper");

  std::string track_plan_path, vehicle = "quadrotor", track_out;
  std::uint64_t track_seed = 1;
  double wind = 0.0, noise = 0.0;
  auto* track = app.add_subcommand("track", "fly a plan with a vehicle model and its controller");
  track->add_option("--plan", track_plan_path, "plan file (tau4d.plan/1)")->required();
  track->add_option("--vehicle", vehicle, "quadrotor or fixedwing")->capture_default_str();
  track->add_option("--out", track_out, "track file to write (tau4d.track/1)")->required();
  track->add_option("--seed", track_seed, "seed of the wind and the sensor noise")
      ->capture_default_str();
  track->add_option("--wind", wind, "quadrotor: std of the wind gusts, m/s")->capture_default_str();
  track->add_option("--noise", noise, "quadrotor: std of the position (m) and velocity (m/s) noise")
      ->capture_default_str();
  track->footer("Example: tau4d track --plan plan.json --vehicle quadrotor --out track.json");

  std::string verify_plan_path, verify_scenario;
  double verify_tolerance = 1e-3;
  auto* verify = app.add_subcommand(
      "verify",
      "re-check a plan against its scenario; exit 3 with the failures when it does not hold");
  verify->add_option("--plan", verify_plan_path, "plan file (tau4d.plan/1)")->required();
  verify->add_option("--scenario", verify_scenario,
                     "scenario file (default: the facts the plan carries)");
  verify
      ->add_option("--tolerance", verify_tolerance,
                   "allowed start and waypoint miss, m and m/s (finite, >= 0)")
      ->capture_default_str();
  std::string verify_format = "text";
  verify->add_option("--format", verify_format, "text, or json: the violation list on stdout")
      ->capture_default_str();
  int verify_threads = 0;
  verify->add_option("--threads", verify_threads, "worker threads (0: all cores)")
      ->capture_default_str();
  verify->footer("Example: tau4d verify --plan plan.json --scenario cases/case-005.json");

  std::string export_plan, export_format, export_out, export_scenario;
  double export_tolerance = 0.01;
  std::optional<double> export_rate;
  auto* exporter = app.add_subcommand(
      "export", "write a checked plan for a flight stack: Crazyswarm, PX4 offboard or MCAP");
  exporter->add_option("--plan", export_plan, "plan file (tau4d.plan/1)")->required();
  exporter->add_option("--format", export_format, "crazyswarm, px4 or mcap")->required();
  exporter->add_option("--out", export_out, "folder (crazyswarm, px4) or file (mcap)")->required();
  exporter->add_option("--scenario", export_scenario,
                       "judge the plan against this scenario (as verify does), not its own facts");
  exporter
      ->add_option("--tolerance", export_tolerance,
                   "crazyswarm: largest position deviation of the polynomials from the plan, m")
      ->capture_default_str();
  exporter->add_option("--rate", export_rate,
                       "px4 setpoints (default 50) or mcap frames "
                       "(default 10) per second");
  exporter->footer("Example: tau4d export --plan plan.json --format px4 --out px4/");

  CampaignArgs camp;
  auto* campaign = app.add_subcommand(
      "campaign", "plan many generated cases with each planner, verify every plan, tabulate");
  campaign->add_option("--preset", camp.preset, "paper, dense, crossing or mixed")
      ->capture_default_str();
  campaign->add_option("--count", camp.count, "cases")->capture_default_str();
  campaign->add_option("--seed", camp.seed, "base seed of the cases")->capture_default_str();
  campaign->add_option("--planners", camp.planners, "comma-separated: itaug, maql, drho")
      ->capture_default_str();
  campaign->add_option("--model", camp.model, "trained tau-MAQL model (for maql)");
  campaign->add_option("--decisions", camp.decisions,
                       "maql: one-shot or event (as plan --decisions); default: the model's");
  campaign->add_flag("--repair", camp.repair, "plan with the repair layer");
  campaign->add_option("--threads", camp.threads,
                       "worker threads (0: all cores); results do not depend on it");
  campaign->add_option("--shard", camp.shard, "I/N: run the I-th of N slices of the cases")
      ->capture_default_str();
  campaign
      ->add_option("--out", camp.out, "results file (JSON Lines); finished pairs in it are skipped")
      ->required();
  campaign->add_flag("--quiet", camp.quiet, "no progress output");
  campaign->footer(
      "Example: tau4d campaign --preset mixed --count 200 --planners itaug,drho --repair --out "
      "results.jsonl\n"
      "         mpirun -np 2 tau4d campaign --preset dense --count 100 --out results.jsonl");

  FleetArgs fleet_args;
  const FleetCommands fleet_commands = add_fleet_commands(app, fleet_args);

  std::string report_out;
  std::vector<std::string> report_inputs;
  auto* report = app.add_subcommand(
      "report", "a self-contained HTML page from plan, track, train-log and evaluation files");
  report->add_option("--out", report_out, "HTML file to write")->required();
  report
      ->add_option("inputs", report_inputs, "plan, track, train-log and evaluation files, any mix")
      ->required();
  report->footer(
      "Example: tau4d report --out report.html plan.json track.json model.json.log.json eval.json");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (exporter->parsed())
    return cmd_export({export_plan, export_scenario, export_format, export_out}, export_tolerance,
                      export_rate);
  if (gen->parsed()) {
    if (preset == "swarm" && obstacles_option->count() == 0) obstacles = 0;
    return cmd_generate(count, seed, out_dir, uavs, obstacles, false, preset, gen_spacing,
                        gen_transform);
  }
  if (val->parsed()) return cmd_validate(files);
  if (plan->parsed())
    return cmd_plan(scenario, planner, out, k_text, config, model, plan_format, plan_repair,
                    plan_options);
  if (train->parsed()) {
    if (train_cases.folder.empty() == train_cases.preset.empty())
      throw UsageError("train: give --cases FOLDER or --preset P");
    return cmd_train(train_cases, train_out, first, episodes, train_seed, train_config, quiet);
  }
  if (evaluate->parsed()) {
    return cmd_evaluate(eval_cases, eval_out, eval_model, skip, eval_planners, eval_k, eval_config,
                        threads, quiet, eval_repair);
  }
  if (report->parsed()) return cmd_report(report_out, report_inputs);
  if (fleet_commands.agent->parsed()) return cmd_agent(fleet_args);
  if (fleet_commands.fleet->parsed()) return cmd_fleet(fleet_args);
  if (campaign->parsed()) return cmd_campaign(camp);
  if (verify->parsed())
    return cmd_verify(verify_plan_path, verify_scenario, verify_tolerance, verify_format,
                      verify_threads);
  if (track->parsed())
    return cmd_track(track_plan_path, vehicle, track_out, track_seed, wind, noise);
  if (paper->parsed()) {
    return cmd_paper(paper_out, paper_seed, paper_count, paper_first, paper_episodes, threads,
                     quiet, mission);
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  tau4d::install_temporary_cleanup();
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("error: out of memory (nothing was written)\n", stderr);
    return 1;
  } catch (const tau4d::NonFiniteError& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const InfeasibleError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "internal error: unknown exception\n");
    return 1;
  }
}
