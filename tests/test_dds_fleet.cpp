// The DDS fleet end to end, on loopback only: `tau4d fleet` starts one agent process per UAV over
// Cyclone DDS; its plan equals the in-process plan, survives dropped messages and a killed agent,
// verifies, and the agents' PX4 setpoints arrive on their topic as the PX4 export has them.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixture.hpp"
#include "dds_bus.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::json;

/// Every test's fleet on a domain of its own, so that concurrent test processes never meet.
std::string domain_option(int offset) {
  return " --domain " + std::to_string(1 + (::getpid() * 7 + offset) % 200);
}

class Fleet : public CliFixture {
 protected:
  /// An 8-UAV case of the paper's kind (ring formations: UAVs pass close and repel each other).
  std::string eight_uavs() {
    EXPECT_EQ(run("generate --count 1 --seed 7 --uavs 8 --out " + path("c").string()).code, 0);
    return (path("c") / "case-000.json").string();
  }
  double max_position_difference(const Json& a, const Json& b) {
    double worst = 0.0;
    EXPECT_EQ(a["uavs"].size(), b["uavs"].size());
    for (std::size_t i = 0; i < a["uavs"].size(); ++i) {
      const Json &pa = a["uavs"][i]["position"], &pb = b["uavs"][i]["position"];
      EXPECT_EQ(pa.size(), pb.size());
      for (std::size_t s = 0; s < pa.size() && s < pb.size(); ++s)
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(pa[s][c].get<double>() - pb[s][c].get<double>()));
    }
    return worst;
  }
  Json read(const std::string& name) { return Json::parse(slurp(path(name))); }
};

TEST_F(Fleet, EightAgentsFlyTheInProcessPlan) {
  const std::string sc = eight_uavs();
  ASSERT_EQ(run("train --cases " + path("c").string() + " --first 1 --episodes 5 --quiet --out " +
                path("model.json").string())
                .code,
            0);
  const std::vector<std::string> planners = {"itaug --k 0.25,0.3,0.35",
                                             "maql --model " + path("model.json").string()};
  for (const std::string& planner : planners) {
    SCOPED_TRACE(planner);
    const RunResult fleet = run("fleet --quiet --scenario " + sc + " --planner " + planner +
                                domain_option(0) + " --out " + path("fleet.json").string());
    ASSERT_EQ(fleet.code, 0) << fleet.err;
    EXPECT_NE(fleet.err.find("fleet: 8 agents"), std::string::npos) << fleet.err;
    ASSERT_EQ(run("plan --scenario " + sc + " --planner " + planner + " --out " +
                  path("plan.json").string())
                  .code,
              0);
    const Json f = read("fleet.json"), p = read("plan.json");
    EXPECT_LE(max_position_difference(f, p), 1e-6);
    EXPECT_EQ(f["metrics"]["cost_mean"], p["metrics"]["cost_mean"]);
    EXPECT_EQ(f["metrics"]["decisions"], p["metrics"]["decisions"]);
    EXPECT_GE(p["metrics"]["decisions"].get<int>(), 8);  // maql: one per leg; itaug: every 1 s
    EXPECT_EQ(run("verify --plan " + path("fleet.json").string() + " --scenario " + sc).code, 0);
  }
}

TEST_F(Fleet, AssignsGoalsAsPlanDoes) {
  ASSERT_EQ(
      run("generate --preset swarm --uavs 8 --count 1 --seed 3 --out " + path("s").string()).code,
      0);
  const std::string sc =
      (path("s") / std::filesystem::directory_iterator(path("s"))->path().filename()).string();
  const RunResult fleet = run("fleet --quiet --assign --scenario " + sc + domain_option(5) +
                              " --out " + path("fleet.json").string());
  const RunResult plan =
      run("plan --assign --scenario " + sc + " --out " + path("plan.json").string());
  ASSERT_EQ(fleet.code, plan.code) << fleet.err << plan.err;
  const Json f = read("fleet.json"), p = read("plan.json");
  ASSERT_TRUE(f.contains("assignment"));
  EXPECT_EQ(f["assignment"], p["assignment"]);
  EXPECT_LE(max_position_difference(f, p), 1e-6);
  EXPECT_EQ(run("verify --plan " + path("fleet.json").string() + " --scenario " + sc).code,
            plan.code);
}

TEST_F(Fleet, DroppedMessagesAndAKilledAgentLeaveAConflictFreePlanThatVerifies) {
  const std::string sc = eight_uavs();
  for (const std::string faults : {" --drop 0.2 --seed 3", " --kill uav3@5", " --delay 0.3"}) {
    SCOPED_TRACE(faults);
    const RunResult fleet = run("fleet --quiet --scenario " + sc + " --planner itaug" + faults +
                                domain_option(1) + " --out " + path("fleet.json").string());
    ASSERT_EQ(fleet.code, 0) << fleet.err;
    EXPECT_EQ(run("verify --plan " + path("fleet.json").string() + " --scenario " + sc).code, 0);
    const Json f = read("fleet.json");
    EXPECT_EQ(f["metrics"]["uav_conflicts"], 0);
    for (const Json& u : f["uavs"]) {  // every UAV, the survivors and the prediction, on time
      EXPECT_LE(u["metrics"]["arrival_position_error"].get<double>(), 1e-6) << u["id"];
    }
    if (faults.find("kill") != std::string::npos) {
      ASSERT_FALSE(f["warnings"].empty());
      EXPECT_NE(f["warnings"][0].get<std::string>().find("uav3: its agent was killed"),
                std::string::npos);
    }
  }
}

TEST_F(Fleet, AFleetWithNoSurvivorsIsInfeasible) {
  const std::string sc = eight_uavs();
  std::string kills;
  for (int i = 1; i <= 8; ++i) kills += " --kill uav" + std::to_string(i) + "@2";
  const RunResult r = run("fleet --quiet --scenario " + sc + " --planner itaug" + kills +
                          domain_option(4) + " --out " + path("f.json").string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("every agent was killed"), std::string::npos) << r.err;
  EXPECT_EQ(read("f.json")["status"], "infeasible");
}

TEST_F(Fleet, ASecondFleetOnABusyDomainSaysSo) {
  const std::string sc = eight_uavs();
  const std::string domain = domain_option(5);
  // The first fleet runs for a few seconds; the second starts inside that time on its domain.
  const std::string first = std::string(TAU4D_BIN) + " fleet --quiet --scenario " + sc +
                            " --planner itaug" + domain + " --out " + path("a.json").string() +
                            " >/dev/null 2>" + path("a.err").string() + "; echo $? > " +
                            path("a.rc").string();
  ASSERT_EQ(std::system(("(" + first + ") &").c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const RunResult second = run("fleet --quiet --scenario " + sc + " --planner itaug" + domain +
                               " --out " + path("b.json").string());
  for (int i = 0; i < 1000 && !fs::exists(path("a.rc")); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string both = second.err + slurp(path("a.err"));
  EXPECT_NE(both.find("is busy"), std::string::npos) << both;  // one of them names the cause
  EXPECT_TRUE(second.code != 0 || slurp(path("a.rc")) != "0\n") << both;
}

TEST_F(Fleet, RunsRepeatWithTheSameDropSeed) {
  const std::string sc = eight_uavs();
  for (const std::string name : {"a.json", "b.json"}) {
    ASSERT_EQ(run("fleet --quiet --scenario " + sc + " --planner itaug --drop 0.3 --seed 5" +
                  domain_option(2) + " --out " + path(name).string())
                  .code,
              0);
  }
  EXPECT_EQ(max_position_difference(read("a.json"), read("b.json")), 0.0);
}

TEST_F(Fleet, BadRequestsAreUsageErrors) {
  const std::string sc = eight_uavs();
  const std::string base = "fleet --quiet --scenario " + sc + " --out " + path("f.json").string();
  for (const std::string bad :
       {" --kill nobody@5", " --kill uav1@soon", " --kill uav1@1e300", " --kill uav1@-5",
        " --drop 1.5", " --delay -1", " --planner maql", " --planner nope", " --domain 999"}) {
    const RunResult r = run(base + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("f.json"))) << bad;
  }
  EXPECT_EQ(run("fleet --quiet --scenario " + path("none.json").string() + " --out " +
                path("f.json").string())
                .code,
            2);
}

TEST_F(Fleet, AgentsPublishTheirPx4SetpointsAsTheExportHasThem) {
  const std::string sc = eight_uavs();
  const std::string domain = domain_option(3);
  // A subscriber of uav2's setpoint topic on the fleet's domain, in this process.
  const auto id = static_cast<std::uint32_t>(std::stoul(domain.substr(10)));
  fleet::Bus bus(id, 10);
  const dds_entity_t reader =
      bus.reader(&px4_msgs_msg_dds__TrajectorySetpoint__desc, "rt/uav2/fmu/in/trajectory_setpoint",
                 1000);  // volatile keep-last, as a ROS 2 subscriber
  std::atomic<bool> finished{false};
  RunResult fleet{};
  std::thread runner([&] {
    fleet = run("fleet --quiet --px4 --scenario " + sc + " --planner itaug" + domain + " --out " +
                path("fleet.json").string());
    finished = true;
  });
  std::map<std::uint64_t, px4_msgs_msg_dds__TrajectorySetpoint_> got;
  const auto take = [&] {
    fleet::take_all<px4_msgs_msg_dds__TrajectorySetpoint_>(
        reader, [&](const auto& m) { got[m.timestamp] = m; });
  };
  while (!finished) {
    bus.wait_for_data(reader, 0.05);
    take();
  }
  runner.join();
  take();
  ASSERT_EQ(fleet.code, 0) << fleet.err;
  ASSERT_EQ(run("export --plan " + path("fleet.json").string() + " --format px4 --out " +
                path("px4").string())
                .code,
            0);
  // The exported stream of uav2: timestamp_us,x,y,z,vx,vy,vz,ax,ay,az,yaw (NED).
  std::istringstream csv(slurp(path("px4") / "uav2.csv"));
  std::string line;
  std::getline(csv, line);
  std::size_t rows = 0, matched = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) v.push_back(std::stod(cell));
    const auto it = got.find(static_cast<std::uint64_t>(v[0]));
    if (it == got.end()) continue;
    ++matched;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(it->second.position[c], v[1 + c], 1e-4 * (1.0 + std::abs(v[1 + c])));
      EXPECT_NEAR(it->second.velocity[c], v[4 + c], 1e-4 * (1.0 + std::abs(v[4 + c])));
      EXPECT_TRUE(std::isnan(it->second.jerk[c]));
    }
    EXPECT_NEAR(it->second.yaw, v[10], 1e-6);
  }
  EXPECT_EQ(rows, 1001u);         // 20 s at 50 Hz, both ends included
  EXPECT_GE(matched, rows - 10);  // the subscriber may join a few setpoints late
  EXPECT_LE(got.size(), rows);
}

}  // namespace
}  // namespace tau4d
