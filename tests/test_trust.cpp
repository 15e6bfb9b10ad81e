// The trust issue's reproducers: `verify` is an oracle that trusts nothing the plan says about
// itself, `plan` never calls an unsafe plan a success, degenerate and huge inputs are refused
// with exit 2 before anything is allocated, the repair layer fixes what the raw planner breaks,
// and a campaign resumes from its results file and splits over MPI ranks identically.
#include <fcntl.h>
#include <sys/file.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/sim/apf.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::ordered_json;

/// A valid two-UAV scenario (hovering starts, hovering goals), as JSON to edit.
Json two_uavs() {
  auto uav = [](const char* id, double x) {
    return Json{
        {"id", id},
        {"start", {{"time", 0.0}, {"position", {x, 5.0, 5.0}}, {"velocity", {0, 0, 0}}}},
        {"waypoints",
         Json::array({{{"time", 20.0}, {"position", {x, 15.0, 5.0}}, {"velocity", {0, 0, 0}}}})}};
  };
  return {{"format", "tau4d.scenario/1"},
          {"name", "two"},
          {"space", {{"min", {0, 0, 0}}, {"max", {25, 25, 25}}}},
          {"v_max", 6.0},
          {"r_safe", 1.0},
          {"r_avoid", 15.0},
          {"r_comm", 20.0},
          {"uavs", Json::array({uav("a", 5.0), uav("b", 12.0)})}};
}

class Trust : public CliFixture {
 protected:
  /// Plans `scenario` with itaug and returns (exit code, plan document).
  std::pair<int, Json> plan(const Json& scenario, const std::string& extra = "") {
    write("s.json", scenario.dump());
    const RunResult r = run("plan --scenario " + path("s.json").string() + " --planner itaug " +
                            extra + " --out " + path("p.json").string());
    last_err_ = r.err;
    return {r.code, fs::exists(path("p.json")) ? Json::parse(slurp(path("p.json"))) : Json()};
  }
  RunResult verify(const Json& plan, const std::string& extra = "") {
    write("v.json", plan.dump());
    return run("verify --plan " + path("v.json").string() + " " + extra);
  }
  std::string last_err_;
};

TEST_F(Trust, VerifyRejectsEveryHandBrokenPlan) {
  const auto [code, good] = plan(two_uavs());
  ASSERT_EQ(code, 0) << last_err_;
  ASSERT_EQ(good["status"], "ok");
  EXPECT_EQ(verify(good).code, 0);
  EXPECT_EQ(verify(good, "--scenario " + path("s.json").string()).code, 0);

  Json jump = good;  // a 50 m jump between two samples, velocities left as they were
  jump["uavs"][0]["position"][100][0] = jump["uavs"][0]["position"][100][0].get<double>() + 50.0;
  const RunResult j = verify(jump);
  EXPECT_EQ(j.code, 3);
  EXPECT_NE(j.err.find("a: kinematics"), std::string::npos) << j.err;

  Json missing = good;  // one scenario UAV left out
  missing["uavs"].erase(1);
  const RunResult m = verify(missing, "--scenario " + path("s.json").string());
  EXPECT_EQ(m.code, 3);
  EXPECT_NE(m.err.find("b: missing_uav"), std::string::npos) << m.err;

  Json slow = good;  // a speed floor the hovering UAVs cannot keep
  slow["v_min"] = 0.5;
  EXPECT_NE(verify(slow).err.find("v_min"), std::string::npos);

  Json outside = good;  // the whole plan moved 30 m east of the space
  for (auto& u : outside["uavs"]) {
    for (auto& p : u["position"]) p[0] = p[0].get<double>() + 30.0;
  }
  const RunResult o = verify(outside, "--scenario " + path("s.json").string());
  EXPECT_EQ(o.code, 3);
  EXPECT_NE(o.err.find("space"), std::string::npos) << o.err;

  EXPECT_EQ(verify(good, "--tolerance nan").code, 2);
  EXPECT_EQ(verify(good, "--tolerance -1").code, 2);
  Json negative = good;
  negative["r_safe"] = -1.0;
  const RunResult n = verify(negative);
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("r_safe"), std::string::npos) << n.err;
  Json bad_obstacle = good;
  bad_obstacle["obstacles"] = Json::array({{{"center", {20, 20, 20}}, {"radius", -3.0}}});
  const RunResult b = verify(bad_obstacle);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("obstacles[0].radius"), std::string::npos) << b.err;

  Json unordered = good;  // sample times that go back
  unordered["uavs"][0]["t"][10] = 0.0;
  EXPECT_NE(verify(unordered).err.find("samples"), std::string::npos);

  const RunResult json = run("verify --plan " + path("v.json").string() + " --format json");
  EXPECT_EQ(json.code, 3);
  const Json list = Json::parse(json.out);
  ASSERT_FALSE(list.empty());
  EXPECT_EQ(list[0]["kind"], "samples");
  for (const char* key : {"uav", "time", "kind", "limit", "value"})
    EXPECT_TRUE(list[0].contains(key)) << key;
}

TEST_F(Trust, PlanExitsThreeAndSaysWhyWhenALimitBreaks) {
  Json sc = two_uavs();
  sc["a_max"] = 0.01;  // far below what a 10 m move in 20 s needs
  const auto [code, doc] = plan(sc);
  EXPECT_EQ(code, 3);
  EXPECT_EQ(doc["status"], "violations");
  EXPECT_NE(last_err_.find("a_max"), std::string::npos) << last_err_;
  bool listed = false;
  for (const Json& v : doc["violations"]) listed = listed || v["kind"] == "a_max";
  EXPECT_TRUE(listed);
  // The same plan through verify: the same verdict.
  EXPECT_EQ(verify(doc).code, 3);
}

TEST_F(Trust, DegenerateAndHugeInputsAreRefusedBeforePlanning) {
  struct Case {
    const char* name;
    void (*edit)(Json&);
    const char* field;
  };
  const Case cases[] = {
      {"short leg", [](Json& d) { d["uavs"][0]["waypoints"][0]["time"] = 0.05; },
       "uavs[0].waypoints[0].time"},
      {"huge velocity", [](Json& d) { d["uavs"][0]["waypoints"][0]["velocity"][0] = -1e300; },
       "uavs[0].waypoints[0].velocity"},
      {"huge space",
       [](Json& d) {
         d["space"]["min"] = {-1e300, -1e300, -1e300};
       },
       "space.min"},
      {"huge time", [](Json& d) { d["uavs"][0]["waypoints"][0]["time"] = 1e300; },
       "uavs[0].waypoints[0].time"},
      {"shared start",
       [](Json& d) { d["uavs"][1]["start"]["position"] = d["uavs"][0]["start"]["position"]; },
       "uavs[1].start.position"},
      {"start at an obstacle",
       [](Json& d) {
         d["obstacles"] = Json::array({{{"center", {5, 5, 6.5}}, {"radius", 1.0}}});
       },
       "uavs[0].start.position"},
  };
  for (const Case& c : cases) {
    Json sc = two_uavs();
    c.edit(sc);
    const auto [code, doc] = plan(sc);
    EXPECT_EQ(code, 2) << c.name << ": " << last_err_;
    EXPECT_NE(last_err_.find(c.field), std::string::npos) << c.name << ": " << last_err_;
    EXPECT_FALSE(fs::exists(path("p.json"))) << c.name;
  }
  EXPECT_EQ(plan(two_uavs(), "--k 1e-10").first, 2);
  // A mission far beyond the sample budget is refused before anything is allocated.
  Json long_mission = two_uavs();
  for (auto& u : long_mission["uavs"]) u["waypoints"][0]["time"] = 1e6;
  const auto [code, doc] = plan(long_mission);
  EXPECT_EQ(code, 2);
  EXPECT_NE(last_err_.find("samples"), std::string::npos) << last_err_;
  EXPECT_FALSE(fs::exists(path("p.json")));
}

TEST_F(Trust, OversizedModelIsRejectedBeforeAllocation) {
  Json model = {{"format", "tau4d.model/1"},
                {"seed", 1},
                {"state_dim", 13},
                {"action_dim", 3},
                {"config",
                 {{"hidden", Json::array({4096, 4096, 4096, 4096, 4096, 4096, 4096, 4096})},
                  {"shared_network", true}}},
                {"networks", Json::array({{{"updates", 0}, {"layers", Json::array()}}})}};
  write("m.json", model.dump());
  write("s.json", two_uavs().dump());
  const RunResult r =
      run("plan --scenario " + path("s.json").string() + " --planner maql --model " +
          path("m.json").string() + " --out " + path("p.json").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("exceed the limit"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("p.json")));
}

TEST_F(Trust, ReportEscapesEveryLessThanInEmbeddedJson) {
  Json sc = two_uavs();
  sc["name"] = "<!--<script>";
  ASSERT_EQ(plan(sc).first, 0) << last_err_;
  const RunResult r =
      run("report --out " + path("r.html").string() + " " + path("p.json").string());
  if (r.code == 2 && r.err.find("web bundle") != std::string::npos)
    GTEST_SKIP() << "report bundle not built";
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = slurp(path("r.html"));
  EXPECT_EQ(html.find("<!--<script>"), std::string::npos);
  EXPECT_NE(html.find("\\u003c!--\\u003cscript>"), std::string::npos);
}

TEST_F(Trust, RepairFixesWhatTheRawPlannerBreaks) {
  ASSERT_EQ(run("generate --preset crossing --uavs 4 --obstacles 1 --count 1 --seed 3 --out " +
                path("c").string())
                .code,
            0);
  const std::string sc = (path("c") / "crossing-000.json").string();
  const RunResult raw =
      run("plan --scenario " + sc + " --planner itaug --out " + path("raw.json").string());
  EXPECT_EQ(raw.code, 3) << raw.err;
  const RunResult fixed = run("plan --scenario " + sc + " --planner itaug --repair --out " +
                              path("fixed.json").string());
  ASSERT_EQ(fixed.code, 0) << fixed.err;
  const Json plan = Json::parse(slurp(path("fixed.json")));
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(run("verify --plan " + path("fixed.json").string() + " --scenario " + sc).code, 0);
  // The plan says what repair tried: the priority stage first, whose plan it holds, no rounds.
  ASSERT_TRUE(plan.contains("repair"));
  EXPECT_EQ(plan["repair"]["rounds"], 0);
  EXPECT_EQ(plan["repair"]["returned"], 0);
  const Json& priority = plan["repair"]["priority"];
  EXPECT_TRUE(priority["returned"].get<bool>());
  EXPECT_GE(priority["passes"].get<int>(), 1);
  EXPECT_TRUE(priority["unsafe"].empty());
  for (const Json& v : priority["via_points"]) {
    EXPECT_GT(v["time"].get<double>(), 0.0);
    EXPECT_EQ(v["position"].size(), 3U);
  }
  EXPECT_FALSE(Json::parse(slurp(path("raw.json"))).contains("repair"));
}

/// Per violated kind, the worst |value − limit| of a plan file's violations.
std::map<std::string, double> worst_breaches(const Json& plan) {
  std::map<std::string, double> worst;
  for (const Json& v : plan["violations"]) {
    double& w = worst[v["kind"].get<std::string>()];
    w = std::max(w, std::abs(v["value"].get<double>() - v["limit"].get<double>()));
  }
  return worst;
}

TEST_F(Trust, RepairThatCannotSolveReturnsNothingWorseThanItsInput) {
  // Three UAVs in a tube 1.6 m wide that two of them must fly the length of, in opposite
  // directions: no flight keeps R_safe, so neither the rounds nor the priority stage solve it.
  // The plan returned may keep breaches, but none worse, and none of a kind the input kept.
  auto spec = [](const std::string& id, const std::string& from, const std::string& to) {
    return R"({"id":")" + id + R"(","start":{"time":0,"position":[)" + from +
           R"(,0.8,0.8],"velocity":[0,0,0]},"waypoints":[{"time":20,"position":[)" + to +
           R"(,0.8,0.8],"velocity":[0,0,0]}]})";
  };
  write("tube.json", R"({"format":"tau4d.scenario/1","name":"tube","space":{"min":[0,0,0],)"
                     R"("max":[20,1.6,1.6]},"v_max":6,"r_safe":1,"r_avoid":15,"r_comm":20,)"
                     R"("obstacles":[],"uavs":[)" +
                         spec("a", "1", "19") + "," + spec("b", "19", "1") + "," +
                         spec("c", "10", "12") + "]}");
  const std::string sc = path("tube.json").string();
  ASSERT_EQ(
      run("plan --scenario " + sc + " --planner itaug --out " + path("raw.json").string()).code, 3);
  const RunResult repaired = run("plan --scenario " + sc + " --planner itaug --repair --out " +
                                 path("repaired.json").string());
  ASSERT_EQ(repaired.code, 3) << repaired.err;
  const Json raw = Json::parse(slurp(path("raw.json")));
  const Json plan = Json::parse(slurp(path("repaired.json")));
  EXPECT_EQ(plan["status"], "infeasible");
  const std::map<std::string, double> before = worst_breaches(raw), after = worst_breaches(plan);
  for (const auto& [kind, breach] : after) {
    ASSERT_TRUE(before.count(kind)) << kind << " is new";
    EXPECT_LE(breach, before.at(kind) * (1.0 + 1e-9)) << kind;
  }
  EXPECT_LT(plan["violations"].size(), raw["violations"].size());
  // The priority stage first, which names the UAVs it could not place, then the four rounds,
  // which say per UAV from when and in how many rounds it re-decided.
  ASSERT_TRUE(plan["repair"].contains("priority"));
  EXPECT_FALSE(plan["repair"]["priority"]["unsafe"].empty());
  EXPECT_EQ(plan["repair"]["rounds"], 4);
  ASSERT_FALSE(plan["repair"]["uavs"].empty());
  for (const Json& u : plan["repair"]["uavs"]) {
    EXPECT_GE(u["rounds"].get<int>(), 1);
    EXPECT_GE(u["from"].get<double>(), 0.0);
  }
}

TEST_F(Trust, CampaignResumesAndSplitsOverShardsAndRanksIdentically) {
  const std::string args =
      "campaign --preset mixed --count 6 --seed 5 --planners itaug --repair --quiet --threads 2";
  const std::string one = path("one.jsonl").string();
  const RunResult first = run(args + " --out " + one);
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.out.find("unsafe"), std::string::npos);
  const std::string text = slurp(one);
  auto strip_times = [](const std::string& jsonl) {
    std::vector<Json> rows;
    std::istringstream in(jsonl);
    for (std::string line; std::getline(in, line);) {
      Json j = Json::parse(line);
      if (j.contains("campaign")) continue;  // each file's identity line
      j.erase("plan_seconds");
      rows.push_back(j);
    }
    std::sort(rows.begin(), rows.end(),
              [](const Json& a, const Json& b) { return a["case"] < b["case"]; });
    return rows;
  };
  const auto reference = strip_times(text);
  ASSERT_EQ(reference.size(), 6u);
  for (const Json& r : reference)
    EXPECT_TRUE(!(r["exit"] == 0) || r["verified"] == true) << r.dump();
  // A second run finds every pair done; a torn last line is dropped and redone.
  EXPECT_EQ(run(args + " --out " + one).code, 0);
  EXPECT_EQ(slurp(one), text);
  write("torn.jsonl", text.substr(0, text.size() - 20));
  ASSERT_EQ(run(args + " --out " + path("torn.jsonl").string()).code, 0);
  EXPECT_EQ(strip_times(slurp(path("torn.jsonl"))), reference);
  // Two shards together hold the same records.
  ASSERT_EQ(run(args + " --shard 0/2 --out " + path("s0.jsonl").string()).code, 0);
  ASSERT_EQ(run(args + " --shard 1/2 --out " + path("s1.jsonl").string()).code, 0);
  EXPECT_EQ(strip_times(slurp(path("s0.jsonl")) + slurp(path("s1.jsonl"))), reference);
  // Two MPI ranks: rank 0 writes the merged results.
#ifndef TAU4D_TEST_MPI
  GTEST_SKIP() << "tau4d built without MPI (the sanitizer build: OpenMPI's own allocations trip "
                  "LeakSanitizer)";
#endif
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not installed";
  const std::string mpi =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "OMPI_MCA_rmaps_base_oversubscribe=1 "
      "mpirun -np 2 ";
  const std::string two = path("two.jsonl").string();
  const std::string cmd = mpi + std::string(TAU4D_BIN) + " " + args + " --out " + two +
                          " >/dev/null 2>" + path("mpi.err").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(path("mpi.err"));
  EXPECT_EQ(strip_times(slurp(two)), reference);
}

TEST_F(Trust, EvaluateAddsRepairedRowsBesideTheRawOnes) {
  ASSERT_EQ(run("generate --preset crossing --uavs 4 --obstacles 1 --count 2 --seed 3 --out " +
                path("c").string())
                .code,
            0);
  const RunResult r =
      run("evaluate --cases " + path("c").string() +
          " --skip 0 --planners itaug --repair --quiet --out " + path("e.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json e = Json::parse(slurp(path("e.json")));
  ASSERT_TRUE(e["planners"].contains("itaug"));
  ASSERT_TRUE(e["planners"].contains("itaug+repair"));
  EXPECT_EQ(e["planners"]["itaug"]["cases_verified"], 0);  // the raw planner breaks v_max in both
  EXPECT_EQ(e["planners"]["itaug+repair"]["cases_verified"], 2);
  EXPECT_NE(r.out.find("itaug+repair"), std::string::npos) << r.out;
}

TEST_F(Trust, ACampaignRefusesAResultsFileAnotherCampaignIsWriting) {
  const std::string out = path("busy.jsonl").string();
  const int fd = ::open((out + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const RunResult r =
      run("campaign --preset paper --count 1 --planners itaug --quiet --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("another campaign"), std::string::npos) << r.err;
  ::close(fd);
  EXPECT_EQ(run("campaign --preset paper --count 1 --planners itaug --quiet --out " + out).code, 0);
  const RunResult modes =
      run("campaign --preset paper --count 1 --planners itaug --decisions "
          "event --quiet --out " +
          path("modes.jsonl").string());
  EXPECT_EQ(modes.code, 2);  // only maql has decision modes
  EXPECT_NE(modes.err.find("--decisions"), std::string::npos) << modes.err;
}

TEST(Repair, NoWorseThanJudgesEveryViolatedQuantity) {
  CheckReport input;
  input.violations = {{ViolationKind::kSeparation, "uav1", "uav2", "distance", 1.0, 1.0, 0.4},
                      {ViolationKind::kVMax, "uav1", "", "speed", 2.0, 3.0, 3.5}};
  CheckReport better = input;
  better.violations[0].value = 0.8;  // closer to the limit
  better.violations.pop_back();      // and one kind fewer
  EXPECT_TRUE(no_worse_than(better, input));
  EXPECT_TRUE(no_worse_than(CheckReport{}, input));
  CheckReport worse = input;
  worse.violations[1].value = 3.6;  // faster than the input's worst
  EXPECT_FALSE(no_worse_than(worse, input));
  CheckReport other = better;
  other.violations.push_back({ViolationKind::kAMax, "uav3", "", "acceleration", 3.0, 8.0, 8.1});
  EXPECT_FALSE(no_worse_than(other, input));  // a quantity the input kept
}

TEST(Geofence, FacesPushInwardWithinTheirRangeOnly) {
  ApfParams apf;
  const Box box{Vec3::Zero(), Vec3::Constant(10.0)};
  EXPECT_EQ(wall_repulsion(Vec3::Constant(0.5), box, apf), Vec3::Zero());  // off by default
  apf.wall_range = 2.0;
  EXPECT_EQ(wall_repulsion(Vec3::Constant(5.0), box, apf), Vec3::Zero());
  const Vec3 near_min = wall_repulsion(Vec3(0.5, 5.0, 9.5), box, apf);
  EXPECT_GT(near_min.x(), 0.0);
  EXPECT_EQ(near_min.y(), 0.0);
  EXPECT_LT(near_min.z(), 0.0);
  EXPECT_NEAR(near_min.x(), -near_min.z(), 1e-12);  // the same distance to opposite faces
  EXPECT_GT(wall_repulsion(Vec3(0.2, 5, 5), box, apf).x(), near_min.x());  // stronger closer
}

}  // namespace
}  // namespace tau4d
