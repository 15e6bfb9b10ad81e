// End-to-end tests of the tau4d program: exit codes, messages, atomic outputs, reproducible
// generation and the closed-form match of `plan --planner itaug` for a lone UAV.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_fixture.hpp"
#include "property.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace tau4d {
namespace {

TEST_F(Cli, GenerateIsReproducibleAndValidates) {
  ASSERT_EQ(run("generate --count 20 --seed 7 --out " + path("a").string()).code, 0);
  ASSERT_EQ(run("generate --count 20 --seed 7 --out " + path("b").string()).code, 0);
  ASSERT_EQ(run("generate --count 3 --seed 8 --out " + path("c").string()).code, 0);
  for (int c = 0; c < 20; ++c) {
    char name[32];
    std::snprintf(name, sizeof name, "case-%03d.json", c);
    ASSERT_TRUE(fs::exists(path("a") / name));
    EXPECT_EQ(slurp(path("a") / name), slurp(path("b") / name)) << name;
    const RunResult v = run("validate " + (path("a") / name).string());
    EXPECT_EQ(v.code, 0) << v.err;
    EXPECT_EQ(v.out, "ok " + (path("a") / name).string() + "\n");
  }
  EXPECT_NE(slurp(path("a") / "case-000.json"), slurp(path("c") / "case-000.json"));
  for (const auto& entry : fs::directory_iterator(path("a"))) {
    EXPECT_EQ(entry.path().extension(), ".json") << "stray file " << entry.path();
  }
}

TEST_F(Cli, BadInputGetsExitTwoNamingTheFieldAndWritesNothing) {
  ASSERT_EQ(run("generate --count 1 --seed 3 --out " + path("g").string()).code, 0);
  const Json good = Json::parse(slurp(path("g") / "case-000.json"));
  struct Bad {
    std::string name, text, expect;
  };
  std::vector<Bad> cases;
  auto edited = [&](auto&& f) {
    Json d = good;
    f(d);
    return d.dump(1);
  };
  cases.push_back(
      {"missing-field", edited([](Json& d) { d["uavs"][0].erase("start"); }), "uavs[0].start"});
  cases.push_back({"wrong-type", edited([](Json& d) { d["v_max"] = "fast"; }), "v_max"});
  cases.push_back(
      {"radius", edited([](Json& d) { d["obstacles"][0]["radius"] = -1; }), "obstacles[0].radius"});
  cases.push_back({"range", edited([](Json& d) { d["r_comm"] = 0; }), "r_comm"});
  cases.push_back({"avoid", edited([](Json& d) { d["r_avoid"] = 0.5; }), "r_avoid"});
  cases.push_back({"times", edited([](Json& d) { d["uavs"][2]["waypoints"][0]["time"] = -1; }),
                   "uavs[2].waypoints[0].time: must be at least 0.1 s after start.time (0)"});
  cases.push_back(
      {"dup", edited([](Json& d) { d["uavs"][1]["id"] = d["uavs"][0]["id"]; }), "uavs[1].id"});
  cases.push_back({"none", edited([](Json& d) { d["uavs"] = Json::array(); }), "uavs"});
  cases.push_back({"outside", edited([](Json& d) { d["uavs"][0]["start"]["position"][0] = 99; }),
                   "uavs[0].start.position"});
  cases.push_back({"inside-obstacle", edited([](Json& d) {
                     d["uavs"][0]["waypoints"][0]["position"] = d["obstacles"][1]["center"];
                   }),
                   "uavs[0].waypoints[0].position"});
  cases.push_back({"unknown-key", edited([](Json& d) { d["obstacle"] = Json::array(); }),
                   "obstacle: unknown key"});
  cases.push_back({"nonfinite",
                   std::string(good.dump())
                       .replace(good.dump().find("\"r_safe\":1.0"), 12, "\"r_safe\":-1e999"),
                   "r_safe"});
  cases.push_back({"broken", good.dump().substr(0, 200), "invalid JSON"});
  cases.push_back({"empty", "", "empty"});
  cases.push_back({"deep", std::string(200000, '['), "nested deeper"});
  for (const Bad& b : cases) {
    write(b.name + ".json", b.text);
    const std::string file = path(b.name + ".json").string();
    const RunResult v = run("validate " + file);
    EXPECT_EQ(v.code, 2) << b.name << ": " << v.err;
    EXPECT_NE(v.err.find(file + ": "), std::string::npos) << b.name << ": " << v.err;
    EXPECT_NE(v.err.find(b.expect), std::string::npos) << b.name << ": " << v.err;
    const std::string out = path(b.name + ".plan.json").string();
    const RunResult p = run("plan --scenario " + file + " --planner itaug --out " + out);
    EXPECT_EQ(p.code, 2) << b.name << ": " << p.err;
    EXPECT_FALSE(fs::exists(out)) << b.name;
  }
  const RunResult missing = run("validate " + path("nope.json").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.json"), std::string::npos);
  const RunResult plan_missing =
      run("plan --scenario " + path("nope.json").string() + " --out " + path("p.json").string());
  EXPECT_EQ(plan_missing.code, 2);
  EXPECT_FALSE(fs::exists(path("p.json")));
}

TEST_F(Cli, UsageErrorsAndHelp) {
  ASSERT_EQ(run("generate --count 1 --seed 3 --out " + path("g").string()).code, 0);
  const std::string sc = (path("g") / "case-000.json").string();
  EXPECT_EQ(run("plan --scenario " + sc + " --k 0.7 --out " + path("p.json").string()).code, 2);
  EXPECT_EQ(run("plan --scenario " + sc + " --k a,b,c --out " + path("p.json").string()).code, 2);
  EXPECT_EQ(run("plan --scenario " + sc + " --planner best --out " + path("p.json").string()).code,
            2);
  EXPECT_FALSE(fs::exists(path("p.json")));
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("plan --help").code, 0);
  const RunResult version = run("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_FALSE(version.out.empty());
  write("cfg.json", R"({"sample_dt": -1})");
  const RunResult bad_cfg = run("plan --scenario " + sc + " --config " + path("cfg.json").string() +
                                " --out " + path("p.json").string());
  EXPECT_EQ(bad_cfg.code, 2);
  EXPECT_NE(bad_cfg.err.find("sample_dt"), std::string::npos);
  EXPECT_EQ(run("generate --count 2 --seed 1 --out /proc/tau4d-cannot-write").code, 2);
}

TEST_F(Cli, LoneUavPlanMatchesTheClosedForm) {
  Rng rng(mix_seed(test::seed(), 31));
  for (int trial = 0; trial < 10; ++trial) {
    KinematicState start;
    start.time = uniform(rng, -20.0, 20.0);
    Waypoint goal;
    goal.time = start.time + uniform(rng, 5.0, 40.0);
    for (int a = 0; a < 3; ++a) {
      start.position[a] = uniform(rng, 2, 23);
      start.velocity[a] = uniform(rng, -1, 1);
      goal.position[a] = uniform(rng, 2, 23);
      goal.velocity[a] = uniform(rng, -1, 1);
    }
    const Vec3 k(uniform(rng, 0.1, 0.45), uniform(rng, 0.1, 0.45), uniform(rng, 0.1, 0.45));
    // A space well beyond the endpoints: the closed form may overshoot them, and `plan` checks it.
    Json doc = {
        {"format", "tau4d.scenario/1"},
        {"space", {{"min", {-100, -100, -100}}, {"max", {125, 125, 125}}}},
        {"v_max", 100.0},
        {"r_safe", 1.0},
        {"r_avoid", 15.0},
        {"r_comm", 20.0},
        {"uavs",
         Json::array(
             {{{"id", "solo"},
               {"start",
                {{"time", start.time},
                 {"position", {start.position.x(), start.position.y(), start.position.z()}},
                 {"velocity", {start.velocity.x(), start.velocity.y(), start.velocity.z()}}}},
               {"waypoints",
                Json::array(
                    {{{"time", goal.time},
                      {"position", {goal.position.x(), goal.position.y(), goal.position.z()}},
                      {"velocity",
                       {goal.velocity.x(), goal.velocity.y(), goal.velocity.z()}}}})}}})}};
    write("solo.json", doc.dump());
    char kk[96];
    std::snprintf(kk, sizeof kk, "%.17g,%.17g,%.17g", k.x(), k.y(), k.z());
    const RunResult r =
        run("plan --scenario " + path("solo.json").string() + " --planner itaug --k " + kk +
            " --out " + path("solo.plan.json").string());
    ASSERT_EQ(r.code, 0) << r.err;
    const Json plan = Json::parse(slurp(path("solo.plan.json")));
    EXPECT_EQ(plan["format"], "tau4d.plan/1");
    EXPECT_EQ(plan["planner"], "itaug");
    const ItaugTrajectory reference(start, goal, k);
    const Json& u = plan["uavs"][0];
    ASSERT_GT(u["t"].size(), 10u);
    for (std::size_t m = 0; m < u["t"].size(); ++m) {
      const double t = u["t"][m];
      const Vec3 p(u["position"][m][0], u["position"][m][1], u["position"][m][2]);
      ASSERT_LE((p - reference.position(t)).norm(), 1e-6) << "trial " << trial << " sample " << m;
    }
    EXPECT_EQ(u["t"].front().get<double>(), start.time);
    EXPECT_EQ(u["t"].back().get<double>(), goal.time);
    EXPECT_LE(u["metrics"]["arrival_position_error"].get<double>(), 1e-9);
    EXPECT_LE(u["metrics"]["arrival_velocity_error"].get<double>(), 1e-9);
    const auto& last = u["position"].back();
    EXPECT_LE((Vec3(last[0], last[1], last[2]) - goal.position).norm(), 1e-9);
    EXPECT_EQ(plan["metrics"]["uav_conflicts"], 0);
  }
}

TEST_F(Cli, TrainAndPlanWithTheLearnedPolicy) {
  ASSERT_EQ(run("generate --count 4 --seed 2 --out " + path("c").string()).code, 0);
  const std::string model = path("model.json").string(), again = path("again.json").string();
  const RunResult t = run("train --cases " + path("c").string() + " --out " + model +
                          " --first 2 --episodes 10 --seed 3");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.err.find("train"), std::string::npos);  // progress on standard error
  ASSERT_EQ(run("train --cases " + path("c").string() + " --out " + again +
                " --first 2 --episodes 10 --seed 3 --quiet")
                .code,
            0);
  EXPECT_EQ(slurp(model), slurp(again));
  const Json log = Json::parse(slurp(model + ".log.json"));
  EXPECT_EQ(log["format"], "tau4d.trainlog/1");
  EXPECT_EQ(log["episodes"].size(), 20u);
  EXPECT_TRUE(log["converged"].is_boolean());
  EXPECT_EQ(log["episodes"][13]["case"], 1);
  const std::string sc = (path("c") / "case-003.json").string(), out = path("plan.json").string();
  const RunResult p =
      run("plan --scenario " + sc + " --planner maql --model " + model + " --out " + out);
  ASSERT_EQ(p.code, 0) << p.err;
  const Json plan = Json::parse(slurp(out));
  EXPECT_EQ(plan["planner"], "maql");
  EXPECT_EQ(plan["decisions"], "one-shot");  // the model's mode
  EXPECT_LE(plan["metrics"]["arrival_position_error_max"].get<double>(), 1e-6);
  EXPECT_GT(plan["metrics"]["decision_time_mean_s"].get<double>(), 0.0);
  const RunResult events = run("plan --scenario " + sc + " --planner maql --model " + model +
                               " --decisions event --out " + out);
  ASSERT_EQ(events.code, 0) << events.err;
  EXPECT_EQ(Json::parse(slurp(out))["decisions"], "event");
  EXPECT_LE(Json::parse(slurp(out))["metrics"]["arrival_position_error_max"].get<double>(), 1e-6);
  fs::remove(out);
  for (const std::string& wrong : {" --planner maql --model " + model + " --decisions twice",
                                   std::string(" --planner itaug --decisions event")}) {
    const RunResult r = run("plan --scenario " + sc + wrong + " --out " + out);
    EXPECT_EQ(r.code, 2) << wrong;
    EXPECT_NE(r.err.find("--decisions"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
  if (!fs::exists(fs::path(TAU4D_BIN).parent_path() / "default-model.json"))  // no model at all
    EXPECT_EQ(run("plan --scenario " + sc + " --planner maql --out " + out).code, 2);
  write("bad-model.json", slurp(model).substr(0, 1000));
  const RunResult bad = run("plan --scenario " + sc + " --planner maql --model " +
                            path("bad-model.json").string() + " --out " + out);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad-model.json"), std::string::npos);
  EXPECT_EQ(run("plan --scenario " + sc + " --planner maql --model " + sc + " --out " + out).code,
            2);  // not a model
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("train --cases " + path("c").string() + " --out " + model + " --first 9").code, 2);
}

TEST_F(Cli, TrainOnAPresetTakesTheCampaignsCases) {
  // Campaign's paper cases of seed 2 are `generate --seed 2`'s: the same training, the same model.
  ASSERT_EQ(run("generate --count 2 --seed 2 --out " + path("c").string()).code, 0);
  const std::string folder = path("folder.json").string(), preset = path("preset.json").string();
  ASSERT_EQ(run("train --cases " + path("c").string() + " --out " + folder +
                " --first 2 --episodes 4 --quiet")
                .code,
            0);
  ASSERT_EQ(
      run("train --preset paper --case-seed 2 --out " + preset + " --first 2 --episodes 4 --quiet")
          .code,
      0);
  EXPECT_EQ(slurp(folder), slurp(preset));
  for (const std::string& wrong :
       {std::string(" --preset big"), " --preset paper --cases " + path("c").string(),
        std::string("")}) {
    const RunResult r = run("train --out " + path("x.json").string() + " --first 1" + wrong);
    EXPECT_EQ(r.code, 2) << wrong;
    EXPECT_TRUE(r.err.find("--preset") != std::string::npos) << wrong << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(path("x.json")));
  // The mix's training configuration the README names: its inputs and shield reach the model.
  const std::string mixed = path("mixed.json").string();
  ASSERT_EQ(
      run("train --preset mixed --case-seed 7 --out " + mixed +
          " --first 1 --episodes 2 --quiet --config " TAU4D_SOURCE_DIR "/configs/train-mixed.json")
          .code,
      0);
  const Json model = Json::parse(slurp(mixed));
  EXPECT_EQ(model["state_dim"], 14);
  EXPECT_EQ(model["config"]["traffic_input"], true);
  EXPECT_EQ(model["config"]["shield_in_training"], true);
  EXPECT_EQ(model["config"]["small_group"], 5);
  EXPECT_EQ(model["networks"].size(), 10u);  // a second set for the groups of up to 5 UAVs
}

TEST_F(Cli, EvaluateWritesTheTablesAndPaperRunsTheWholePipeline) {
  ASSERT_EQ(run("generate --count 7 --seed 5 --out " + path("c").string()).code, 0);
  ASSERT_EQ(run("train --cases " + path("c").string() + " --out " + path("m.json").string() +
                " --first 2 --episodes 10 --quiet")
                .code,
            0);
  const std::string out = path("eval.json").string();
  const RunResult e =
      run("evaluate --cases " + path("c").string() + " --model " + path("m.json").string() +
          " --skip 2 --planners maql,drho,itaug --threads 2 --out " + out);
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.out.find("Table 1"), std::string::npos);
  EXPECT_NE(e.out.find("Table 2"), std::string::npos);
  const Json eval = Json::parse(slurp(out));
  EXPECT_EQ(eval["format"], "tau4d.eval/1");
  EXPECT_EQ(eval["cases"], 5);
  EXPECT_EQ(eval["per_case"].size(), 5u);
  for (const char* p : {"maql", "drho", "itaug"}) {
    ASSERT_TRUE(eval["planners"].contains(p)) << p;
    EXPECT_TRUE(eval["planners"][p].contains("decision_time_by_group_size_s"));
    EXPECT_TRUE(eval["planners"][p]["cases_conflict_both"].is_number_integer());
  }
  EXPECT_NEAR(eval["cost_ratio"].get<double>(),
              eval["planners"]["maql"]["cost_mean"].get<double>() /
                  eval["planners"]["drho"]["cost_mean"].get<double>(),
              1e-12);
  EXPECT_EQ(run("evaluate --cases " + path("c").string() + " --planners maql --out " +
                path("x.json").string())
                .code,
            2);
  EXPECT_EQ(run("evaluate --cases " + path("c").string() + " --planners best --out " +
                path("x.json").string())
                .code,
            2);
  EXPECT_FALSE(fs::exists(path("x.json")));

  const RunResult paper =
      run("paper --out " + path("paper").string() + " --count 8 --first 2 --episodes 5 --quiet");
  ASSERT_EQ(paper.code, 0) << paper.err;
  for (const char* f :
       {"model.json", "model.json.log.json", "eval.json", "tables.txt", "cases/case-007.json"}) {
    EXPECT_TRUE(fs::exists(path("paper") / f)) << f;
  }
  EXPECT_EQ(Json::parse(slurp(path("paper") / "eval.json"))["cases"], 6);
  EXPECT_NE(paper.out.find("I-tau-GDRHO (paper)"), std::string::npos);
  EXPECT_NE(paper.out.find("Quadrotor check"), std::string::npos);
}

TEST_F(Cli, TrackFliesAPlanWithEitherVehicle) {
  ASSERT_EQ(run("generate --count 1 --seed 6 --out " + path("c").string()).code, 0);
  const std::string plan = path("plan.json").string(), track = path("track.json").string();
  ASSERT_EQ(run("plan --scenario " + (path("c") / "case-000.json").string() +
                " --planner itaug --out " + plan)
                .code,
            0);
  const RunResult t = run("track --plan " + plan + " --vehicle quadrotor --out " + track +
                          " --wind 0.5 --noise 0.005");
  ASSERT_EQ(t.code, 0) << t.err;
  const Json j = Json::parse(slurp(track));
  EXPECT_EQ(j["format"], "tau4d.track/1");
  EXPECT_EQ(j["uavs"].size(), 5u);
  for (const char* key : {"tracking_error_max", "arrival_position_error", "arrival_time_error",
                          "min_separation", "min_obstacle_clearance"}) {
    EXPECT_TRUE(j["metrics"].contains(key)) << key;
    EXPECT_TRUE(j["uavs"][0]["metrics"].contains(key)) << key;
  }
  EXPECT_LT(j["metrics"]["tracking_error_max"].get<double>(), 0.2);
  EXPECT_EQ(j["uavs"][2]["t"].size(), j["uavs"][2]["planned_position"].size());
  const std::string mission_plan = path("mission.json").string();
  ASSERT_EQ(run("plan --scenario " TAU4D_SOURCE_DIR
                "/scenarios/fixedwing-formation.json --planner drho --out " +
                mission_plan)
                .code,
            0);
  const RunResult f = run("track --plan " + mission_plan + " --vehicle fixedwing --out " + track);
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_LT(Json::parse(slurp(track))["metrics"]["arrival_time_error"].get<double>(), 0.5);
  EXPECT_EQ(
      run("track --plan " + mission_plan + " --vehicle boat --out " + path("x.json").string()).code,
      2);
  write("notaplan.json",
        "{\"format\": \"tau4d.plan/1\", \"uavs\": [{\"id\": \"a\", \"t\": [0, 1], \"position\": "
        "[[0,0,0]], \"velocity\": [[0,0,0],[0,0,0]]}]}");
  const RunResult bad = run("track --plan " + path("notaplan.json").string() +
                            " --vehicle quadrotor --out " + path("x.json").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("uavs[0].position"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("x.json")));
}

TEST_F(Cli, VerifyAcceptsPlannerPlansAndRejectsABrokenOne) {
  ASSERT_EQ(run("generate --count 1 --seed 8 --out " + path("c").string()).code, 0);
  const std::string sc = (path("c") / "case-000.json").string(), plan = path("plan.json").string();
  for (const char* planner : {"itaug", "drho"}) {
    ASSERT_EQ(run("plan --scenario " + sc + " --planner " + planner + " --out " + plan).code, 0);
    const RunResult own = run("verify --plan " + plan);
    EXPECT_EQ(own.code, 0) << planner << ": " << own.err;
    EXPECT_EQ(run("verify --plan " + plan + " --scenario " + sc).code, 0) << planner;
  }
  // Move uav2 into uav1 for the whole flight: a separation failure and a missed waypoint.
  Json doc = Json::parse(slurp(plan));
  doc["uavs"][1]["position"] = doc["uavs"][0]["position"];
  write("broken.json", doc.dump());
  const RunResult broken =
      run("verify --plan " + path("broken.json").string() + " --scenario " + sc);
  EXPECT_EQ(broken.code, 3);
  EXPECT_NE(broken.err.find("uav1 and uav2: separation"), std::string::npos) << broken.err;
  EXPECT_NE(broken.err.find("uav2: arrival: waypoints[0].position"), std::string::npos)
      << broken.err;
  // A plan in the format but written elsewhere, without tau4d's extra fields.
  Json foreign = Json::parse(slurp(plan));
  for (auto& u : foreign["uavs"]) {
    u.erase("waypoints");
    u.erase("decisions");
    u.erase("metrics");
  }
  for (const char* k : {"r_safe", "v_max", "obstacles", "metrics", "config"}) foreign.erase(k);
  write("foreign.json", foreign.dump());
  EXPECT_EQ(run("verify --plan " + path("foreign.json").string() + " --scenario " + sc).code, 0);
  EXPECT_EQ(run("verify --plan " + path("foreign.json").string()).code,
            2);  // no limits to check against
  EXPECT_EQ(run("verify --plan " + path("nothing.json").string()).code, 2);
}

TEST_F(Cli, PlansExportAsCsv) {
  ASSERT_EQ(run("generate --count 1 --seed 8 --out " + path("c").string()).code, 0);
  const std::string sc = (path("c") / "case-000.json").string();
  ASSERT_EQ(
      run("plan --scenario " + sc + " --out " + path("p.csv").string() + " --format csv").code, 0);
  ASSERT_EQ(run("plan --scenario " + sc + " --out " + path("p.json").string()).code, 0);
  const std::string csv = slurp(path("p.csv"));
  std::stringstream ss(csv);
  std::string header, row;
  std::getline(ss, header);
  EXPECT_EQ(header, "t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,ax_mps2,ay_mps2,az_mps2");
  const Json plan = Json::parse(slurp(path("p.json")));
  std::size_t rows = 0;
  while (std::getline(ss, row)) ++rows;
  EXPECT_EQ(rows, 5 * plan["uavs"][0]["t"].size());
  // The first row is uav1 at t = 0 and its x round-trips exactly.
  std::stringstream first(csv.substr(csv.find('\n') + 1));
  std::string t, id, x;
  std::getline(first, t, ',');
  std::getline(first, id, ',');
  std::getline(first, x, ',');
  EXPECT_EQ(id, "uav1");
  EXPECT_EQ(std::stod(x), plan["uavs"][0]["position"][0][0].get<double>());
  EXPECT_EQ(
      run("plan --scenario " + sc + " --out " + path("p.xml").string() + " --format xml").code, 2);
}

TEST_F(Cli, SmoothPlanStartsAtRestAndVerifiesWithAJerkLimit) {
  ASSERT_EQ(run("generate --count 6 --seed 9 --out " + path("c").string()).code, 0);
  const std::string sc = (path("c") / "case-005.json").string();
  const RunResult plan =
      run("plan --scenario " + sc + " --planner itaug --k 0.4,0.4,0.4 --smooth --out " +
          path("p.json").string());
  ASSERT_EQ(plan.code, 0) << plan.err;
  const nlohmann::json p = nlohmann::json::parse(slurp(path("p.json")));
  EXPECT_EQ(p["config"]["smoothing"]["enabled"], true);
  for (const auto& u : p["uavs"]) {
    const auto& a0 = u["acceleration"][0];
    EXPECT_EQ(a0, nlohmann::json::array({0, 0, 0})) << u["id"];
  }
  // The same scenario with a jerk limit: the plan (smooth because of it) verifies against it.
  nlohmann::json limited = nlohmann::json::parse(slurp(sc));
  limited["j_max"] = 15.0;
  write("limited.json", limited.dump());
  const RunResult again = run("plan --scenario " + path("limited.json").string() +
                              " --planner itaug --k 0.4,0.4,0.4 --out " + path("q.json").string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(run("verify --plan " + path("q.json").string() + " --scenario " +
                path("limited.json").string())
                .code,
            0);
  // The raw law's plan steps its acceleration: verify refuses it against the same limit.
  const RunResult raw = run("plan --scenario " + sc + " --planner itaug --k 0.4,0.4,0.4 --out " +
                            path("raw.json").string());
  ASSERT_EQ(raw.code, 0) << raw.err;
  const RunResult refused = run("verify --plan " + path("raw.json").string() + " --scenario " +
                                path("limited.json").string());
  EXPECT_EQ(refused.code, 3);
  EXPECT_NE(refused.err.find("j_max"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace tau4d
