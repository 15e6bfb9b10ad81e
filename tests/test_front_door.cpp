// The front door: one PlanRequest behind `tau4d plan`, Python's plan and the fleet, and one
// check_plan_file behind `tau4d verify`, `tau4d export` and Python's verify.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_fixture.hpp"
#include "small_model.hpp"
#include "tau4d/core/version.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/errors.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/scenario_io.hpp"
#include "tau4d/planners/plan_request.hpp"
#include "tau4d/problem/assignment.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/presets.hpp"

namespace tau4d {
namespace {

Scenario paper_case(int index) { return *generate_case(GeneratorConfig{}, 3, index); }

bool has_problem(const std::vector<RequestProblem>& problems, const std::string& path) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const RequestProblem& p) { return p.path == path; });
}

TEST(PlanRequest, ValidateNamesEveryProblemByItsPath) {
  PlanRequest ok;
  ok.scenario = paper_case(0);
  EXPECT_TRUE(ok.validate().empty());

  PlanRequest r = ok;
  r.scenario.r_safe = -2.0;
  r.planner = "nope";
  r.options.sample_dt = 2.0;
  r.options.threads = -1;
  const auto problems = r.validate();
  EXPECT_TRUE(has_problem(problems, "scenario.r_safe"));
  EXPECT_TRUE(has_problem(problems, "planner"));
  EXPECT_TRUE(has_problem(problems, "sample_dt"));
  EXPECT_TRUE(has_problem(problems, "threads"));

  PlanRequest maql = ok;
  maql.planner = std::string(kMaqlPlanner);
  EXPECT_TRUE(has_problem(maql.validate(), "model"));
  maql.model = &test::small_model();
  EXPECT_TRUE(maql.validate().empty());
  maql.options.decisions = "sometimes";
  EXPECT_TRUE(has_problem(maql.validate(), "decisions"));

  PlanRequest modes = ok;
  modes.options.decisions = "event";
  EXPECT_TRUE(has_problem(modes.validate(), "decisions"));  // itaug has no modes
  PlanRequest k = ok;
  k.k = Vec3(0.3, 0.9, 0.3);
  EXPECT_TRUE(has_problem(k.validate(), "k"));
  PlanRequest huge = ok;
  huge.options.sample_dt = 0.005;
  for (UavSpec& u : huge.scenario.uavs) u.waypoints.back().time = 9e6;
  EXPECT_TRUE(has_problem(huge.validate(), "scenario"));
}

TEST(PlanRequest, RefusedRequestsPlanNothingAndPrepareThrows) {
  PlanRequest r;
  r.scenario = paper_case(1);
  r.planner = "nope";
  const RequestOutcome out = r.plan();
  EXPECT_FALSE(out.planned());
  EXPECT_TRUE(out.result.uavs.empty());
  EXPECT_THROW((void)r.prepare(), std::invalid_argument);
}

TEST(PlanRequest, PlansAsThePlannerAndTheSimulationDoDirectly) {
  for (const std::string_view name : kPlannerNames) {
    PlanRequest r;
    r.scenario = paper_case(2);
    r.planner = std::string(name);
    r.model = &test::small_model();
    const RequestOutcome out = r.plan();
    ASSERT_TRUE(out.planned()) << name;
    PlannerChoice choice;
    choice.name = std::string(name);
    choice.model = &test::small_model();
    const PreparedPlanner direct = make_planner(choice, SimulationConfig{});
    const PlanOutcome expected = plan_scenario(r.scenario, *direct.planner, direct.simulation);
    EXPECT_EQ(out.planner_name, name);
    EXPECT_EQ(out.verdict.status, expected.verdict.status) << name;
    ASSERT_EQ(out.result.uavs.size(), expected.result.uavs.size());
    for (std::size_t i = 0; i < out.result.uavs.size(); ++i) {
      const auto& a = out.result.uavs[i].samples;
      const auto& b = expected.result.uavs[i].samples;
      ASSERT_EQ(a.size(), b.size()) << name;
      for (std::size_t s = 0; s < a.size(); ++s) {
        ASSERT_EQ(a[s].position, b[s].position) << name << " uav " << i << " sample " << s;
        ASSERT_EQ(a[s].velocity, b[s].velocity) << name << " uav " << i << " sample " << s;
      }
    }
  }
}

TEST(PlanRequest, AssignsGoalsForEveryCaller) {
  const PresetRequest swarm{"swarm", 24, 0, std::nullopt, ""};
  PlanRequest r;
  r.scenario = *preset_case(swarm, 5, 0);
  r.options.assign = true;
  const PreparedRequest prepared = r.prepare();
  const std::vector<std::size_t> goals_of = assign_goals(r.scenario);
  ASSERT_EQ(prepared.assignment.size(), goals_of.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < goals_of.size(); ++i) {
    EXPECT_EQ(prepared.assignment[i].first, r.scenario.uavs[i].id);
    EXPECT_EQ(prepared.assignment[i].second, static_cast<std::int64_t>(goals_of[i]));
    EXPECT_EQ(prepared.scenario.uavs[i].waypoints.front().position,
              r.scenario.uavs[goals_of[i]].waypoints.front().position);
    moved += goals_of[i] != i ? 1 : 0;
  }
  EXPECT_EQ(prepared.reassigned, moved);
  EXPECT_GT(moved, 0U);  // the case exchanges goals at all
}

TEST(PlanRequest, TheDecisionModeIsTheRequestsNotTheModels) {
  PlanRequest r;
  r.scenario = paper_case(0);
  r.planner = std::string(kMaqlPlanner);
  r.model = &test::small_model();
  r.options.decisions = "event";
  const PreparedRequest prepared = r.prepare();
  EXPECT_EQ(prepared.planner.planner->mode(), "event");
  EXPECT_EQ(prepared.model->config.decisions, MaqlDecisions::kEvent);
}

/// A plan whose embedded scenario is invalid: its r_safe made negative.
std::string plan_with_invalid_scenario() {
  PlanRequest r;
  r.scenario = paper_case(0);
  const RequestOutcome out = r.plan();
  nlohmann::json plan = nlohmann::json::parse(
      plan_to_json(out.scenario, {out.planner_name}, out.simulation, out.result, out.verdict));
  plan["r_safe"] = -1.0;
  return plan.dump();
}

TEST(CheckPlanFile, RefusesAPlanWhoseScenarioIsInvalidNamingTheField) {
  const PlanData plan = parse_plan(plan_with_invalid_scenario(), "p.json");
  try {
    (void)check_plan_file(plan, "p.json");
    FAIL() << "an invalid embedded scenario was judged";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "p.json");
    EXPECT_EQ(e.path(), "r_safe");
  }
}

TEST_F(Cli, VerifyAndExportJudgeAnInvalidEmbeddedScenarioAsTheLibraryDoes) {
  write("bad.plan.json", plan_with_invalid_scenario());
  const RunResult verify = run("verify --plan " + path("bad.plan.json").string());
  EXPECT_EQ(verify.code, 2) << verify.err;
  EXPECT_NE(verify.err.find("bad.plan.json: r_safe:"), std::string::npos) << verify.err;
  const RunResult exported = run("export --plan " + path("bad.plan.json").string() +
                                 " --format px4 --out " + path("px4").string());
  EXPECT_EQ(exported.code, 2) << exported.err;
  EXPECT_NE(exported.err.find("bad.plan.json: r_safe:"), std::string::npos) << exported.err;
  EXPECT_FALSE(fs::exists(path("px4")));
}

TEST_F(Cli, PlanNamesTheOptionOrTheScenarioFieldOfAProblem) {
  write("case.json", scenario_to_json(paper_case(0)));
  const std::string scenario = " --scenario " + path("case.json").string();
  const std::string out = " --out " + path("p.json").string();
  const RunResult dt = run("plan" + scenario + out + " --sample-dt 3");
  EXPECT_EQ(dt.code, 2);
  EXPECT_NE(dt.err.find("--sample-dt: must be in [0.005, 1] s"), std::string::npos) << dt.err;
  const RunResult modes = run("plan" + scenario + out + " --decisions event");
  EXPECT_EQ(modes.code, 2);
  EXPECT_NE(modes.err.find("--decisions:"), std::string::npos) << modes.err;
  const RunResult planner = run("plan" + scenario + out + " --planner nope");
  EXPECT_EQ(planner.code, 2);
  EXPECT_NE(planner.err.find("--planner: unknown planner 'nope' (itaug, maql or drho)"),
            std::string::npos)
      << planner.err;
  if (!fs::exists(fs::path(TAU4D_BIN).parent_path() / "default-model.json")) {  // none built in
    const RunResult model = run("plan" + scenario + out + " --planner maql");
    EXPECT_EQ(model.code, 2);
    EXPECT_NE(model.err.find("--model:"), std::string::npos) << model.err;
  }
  EXPECT_FALSE(fs::exists(path("p.json")));
}

TEST(ConfigTable, DocsConfigIsTheTablesReference) {
  const std::string expected = config_reference();
  const std::string docs = slurp(fs::path(TAU4D_SOURCE_DIR) / "docs" / "CONFIG.md");
  if (docs != expected) {
    const fs::path fresh = fs::temp_directory_path() / "tau4d-CONFIG.md";
    std::ofstream(fresh, std::ios::binary) << expected;
    FAIL() << "docs/CONFIG.md differs from the configuration tables; the fresh one is " << fresh;
  }
}

TEST(ConfigTable, ARunConfigurationReadsBackToItself) {
  RunConfig run;
  run.simulation.sample_dt = 0.1;
  run.simulation.hold_time = 0.2;
  run.simulation.smoothing.enabled = true;
  run.simulation.apf.governor_band = 0.4;
  run.simulation.apf.wall_range = 3.0;
  run.simulation.cost.proximity = 7.0;
  run.maql.k_max = 0.4;
  run.maql.learner.hidden = {16, 8};
  run.maql.decisions = MaqlDecisions::kEvent;
  run.drho.horizon_samples = 12;
  run.drho.constraints = false;
  const std::string text = run_config_to_json(run);
  RunConfig read;
  apply_config_text(text, "c.json", read);
  EXPECT_EQ(run_config_to_json(read), text);
  EXPECT_EQ(read.drho.horizon_samples, 12);
  EXPECT_EQ(read.simulation.apf.wall_range, 3.0);
}

TEST(ConfigTable, EveryRangeIsEnforcedWithThePath) {
  RunConfig run;
  EXPECT_THROW(apply_config_text(R"({"drho": {"horizon_samples": 1}})", "c.json", run), InputError);
  EXPECT_THROW(apply_config_text(R"({"apf": {"governor_band": 0}})", "c.json", run), InputError);
  EXPECT_THROW(apply_config_text(R"({"drho": {"nope": 1}})", "c.json", run), InputError);
  EXPECT_THROW(apply_config_text(R"({"smoothing": 3})", "c.json", run), InputError);
  try {
    apply_config_text(R"({"drho": {"k_min": 0.7}})", "c.json", run);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "drho.k_min");
  }
  apply_config_text(R"({"smoothing": true, "drho": {"max_neighbours": 3}})", "c.json", run);
  EXPECT_TRUE(run.simulation.smoothing.enabled);
  EXPECT_EQ(run.drho.max_neighbours, 3);
}

TEST_F(Cli, MaqlWithoutAModelFliesTheBuiltInDefaultWithEventDecisions) {
  const fs::path model = fs::path(TAU4D_BIN).parent_path() / "default-model.json";
  if (!fs::exists(model)) GTEST_SKIP() << "built with -DTAU4D_DEFAULT_MODEL=OFF: no default model";
  ASSERT_EQ(run("generate --count 1 --seed 3 --out " + path("c").string()).code, 0);
  const std::string sc = (path("c") / "case-000.json").string();
  const RunResult r =
      run("plan --scenario " + sc + " --planner maql --out " + path("p.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("maql: the built-in default model"), std::string::npos) << r.err;
  EXPECT_NE(slurp(path("p.json")).find("\"decisions\":\"event\""), std::string::npos);
  // The same as naming the model and the mode.
  ASSERT_EQ(run("plan --scenario " + sc + " --planner maql --decisions event --model " +
                model.string() + " --out " + path("q.json").string())
                .code,
            0);
  const auto uavs = [&](const std::string& name) {  // without the decisions' wall times
    nlohmann::json u = nlohmann::json::parse(slurp(path(name)))["uavs"];
    for (auto& one : u)
      for (auto& d : one["decisions"]) d.erase("decision_time_s");
    return u;
  };
  EXPECT_EQ(uavs("p.json"), uavs("q.json"));
  // --decisions still chooses.
  const RunResult one =
      run("plan --scenario " + sc + " --planner maql --decisions one-shot --out " +
          path("o.json").string());
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(slurp(path("o.json")).find("\"decisions\":\"one-shot\""), std::string::npos);
}

TEST_F(Cli, ACampaignWithoutAModelFliesTheBuiltInDefaultAsPlanDoes) {
  const fs::path model = fs::path(TAU4D_BIN).parent_path() / "default-model.json";
  if (!fs::exists(model)) GTEST_SKIP() << "built with -DTAU4D_DEFAULT_MODEL=OFF: no default model";
  const std::string common = " --preset paper --count 2 --seed 4 --planners maql --threads 1";
  const RunResult r = run("campaign" + common + " --out " + path("a.jsonl").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("maql: the built-in default model"), std::string::npos) << r.err;
  ASSERT_EQ(run("campaign" + common + " --model " + model.string() +
                " --decisions event --quiet --out " + path("b.jsonl").string())
                .code,
            0);
  const auto costs = [&](const std::string& name) {
    std::vector<double> out;
    std::istringstream in(slurp(path(name)));
    for (std::string line; std::getline(in, line);) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.contains("cost_mean")) out.push_back(j["cost_mean"].get<double>());
    }
    return out;
  };
  EXPECT_EQ(costs("a.jsonl").size(), 2U);
  EXPECT_EQ(costs("a.jsonl"), costs("b.jsonl"));
}

TEST_F(Cli, APlansProvenanceConfigPlansItAgain) {
  write("case.json", scenario_to_json(paper_case(1)));
  write("c.json",
        R"({"sample_dt": 0.1, "smoothing": {"enabled": true, "terminal_k": 0.2},
            "apf": {"zeta": 2}, "drho": {"horizon_samples": 12, "max_evaluations": 60}})");
  for (const std::string planner : {"itaug", "drho"}) {
    const std::string base =
        "plan --scenario " + path("case.json").string() + " --planner " + planner + " --out ";
    ASSERT_NE(run(base + path("a.json").string() + " --config " + path("c.json").string()).code, 2);
    const nlohmann::json a = nlohmann::json::parse(slurp(path("a.json")));
    ASSERT_TRUE(a.contains("provenance"));
    for (const char* key : {"version", "git_revision", "host", "cores", "config"})
      EXPECT_TRUE(a["provenance"].contains(key)) << key;
    write("again.json", a["provenance"]["config"].dump());
    ASSERT_NE(run(base + path("b.json").string() + " --config " + path("again.json").string()).code,
              2);
    const nlohmann::json b = nlohmann::json::parse(slurp(path("b.json")));
    EXPECT_EQ(a["provenance"]["config"], b["provenance"]["config"]) << planner;
    ASSERT_EQ(a["uavs"].size(), b["uavs"].size());
    for (std::size_t i = 0; i < a["uavs"].size(); ++i) {
      EXPECT_EQ(a["uavs"][i]["position"], b["uavs"][i]["position"]) << planner << " uav " << i;
      EXPECT_EQ(a["uavs"][i]["velocity"], b["uavs"][i]["velocity"]) << planner << " uav " << i;
    }
    EXPECT_EQ(a["config"]["sample_dt"], 0.1);
    if (planner == "drho") EXPECT_EQ(a["provenance"]["config"]["drho"]["horizon_samples"], 12);
  }
}

TEST_F(Cli, EveryResultFileSaysWhatMadeIt) {
  fs::create_directories(path("cases"));
  write("cases/case.json", scenario_to_json(paper_case(2)));
  const std::string the_case = path("cases/case.json").string();
  ASSERT_EQ(run("plan --scenario " + the_case + " --out " + path("p.json").string()).code, 0);
  ASSERT_EQ(
      run("track --plan " + path("p.json").string() + " --out " + path("t.json").string()).code, 0);
  ASSERT_EQ(run("evaluate --cases " + path("cases").string() + " --skip 0 --planners itaug --out " +
                path("e.json").string() + " --quiet")
                .code,
            0);
  ASSERT_EQ(
      run("campaign --preset paper --count 1 --out " + path("r.jsonl").string() + " --quiet").code,
      0);
  const std::string campaign = slurp(path("r.jsonl"));
  const std::vector<nlohmann::json> files = {
      nlohmann::json::parse(slurp(path("p.json"))), nlohmann::json::parse(slurp(path("t.json"))),
      nlohmann::json::parse(slurp(path("e.json"))),
      nlohmann::json::parse(campaign.substr(0, campaign.find('\n')))};
  for (const nlohmann::json& f : files) {
    ASSERT_TRUE(f.contains("provenance")) << f.dump().substr(0, 200);
    const nlohmann::json& p = f["provenance"];
    EXPECT_EQ(p["version"], std::string(version()));
    EXPECT_EQ(p["git_revision"], std::string(git_revision()));
    EXPECT_TRUE(p["host"].is_string());
    EXPECT_GE(p["cores"].get<int>(), 1);
    EXPECT_TRUE(p["config"].is_object());
  }
  EXPECT_EQ(files[0]["provenance"]["config"]["format"], "tau4d.config/1");
}

}  // namespace
}  // namespace tau4d
