// The DDS fleet end to end, on loopback only: `tau4d fleet` starts one agent process per UAV over
// Cyclone DDS; its plan equals the in-process plan, survives dropped messages and a killed agent,
// verifies, and the agents' PX4 setpoints arrive on their topic as the PX4 export has them.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "cli_fixture.hpp"
#include "dds_bus.hpp"
#include "tau4d/io/scenario_io.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::json;
using namespace std::chrono_literals;

/// Every test's fleet on a domain of its own, so that concurrent test processes never meet: the
/// first domain of a pid-based sequence whose lock file this process can take (it holds the lock
/// until it exits).
std::string domain_option(int offset) {
  static std::vector<int> held;
  for (int tries = 0; tries < 200; ++tries) {
    const int d = 1 + (::getpid() * 7 + offset + tries) % 200;
    const std::string lock = "/tmp/tau4d-test-domain-" + std::to_string(d) + ".lock";
    const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0600);
    if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      held.push_back(fd);
      return " --domain " + std::to_string(d);
    }
    if (fd >= 0) ::close(fd);
  }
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
  for (const std::string& bad : std::vector<std::string>{
           " --kill nobody@5", " --kill uav1@soon", " --kill uav1@1e300", " --kill uav1@-5",
           " --drop 1.5", " --delay -1", " --planner maql --model " + path("none.json").string(),
           " --planner nope", " --domain 999", " --external nobody",
           " --kill uav1@5 --external uav1", " --px4 px4", " --px4 px4_{n} --yaw sideways",
           " --speed -1", " --interface way_too_long_a_name"}) {
    const RunResult r = run(base + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("f.json"))) << bad;
  }
  EXPECT_EQ(run("fleet --quiet --scenario " + path("none.json").string() + " --out " +
                path("f.json").string())
                .code,
            2);
}

/// What a PX4 vehicle heard on its offboard topics: the listener's lines, split into numbers.
struct Px4Heard {
  std::vector<std::vector<double>> setpoints, modes, commands;
};

Px4Heard parse_px4_lines(const std::string& text) {
  Px4Heard h;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    std::string kind;
    cells >> kind;
    std::vector<double> v;
    for (std::string cell; cells >> cell;) v.push_back(std::stod(cell));
    if (kind == "S") h.setpoints.push_back(v);
    if (kind == "M") h.modes.push_back(v);
    if (kind == "C") h.commands.push_back(v);
  }
  return h;
}

TEST_F(Fleet, AgentsFlyPx4VehiclesInOffboardAsTheExportHasThem) {
  const std::string sc = eight_uavs();
  const std::string domain = domain_option(3);
  const auto id = std::stoul(domain.substr(10));
  // uav2's vehicle (namespace px4_2, MAV_SYS_ID 2): a process of its own, decoding with types
  // written from px4_msgs' field lists, with the README's CYCLONEDDS_URI for ROS 2 tools.
  const std::string listener = "CYCLONEDDS_URI='" + fleet::network_config({}, 119) + "' " +
                               TAU4D_PX4_LISTENER + " " + std::to_string(id) + " px4_2 3 120 >" +
                               path("heard.txt").string() + " & echo $! >" +
                               path("listener.pid").string();
  ASSERT_EQ(std::system(listener.c_str()), 0);
  const auto started = std::chrono::steady_clock::now();
  while (slurp(path("heard.txt")).find("ready") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const RunResult fleet =
      run("fleet --quiet --px4 px4_{n} --arm --speed 20 --yaw velocity "
          "--scenario " +
          sc + " --planner itaug" + domain + " --out " + path("fleet.json").string());
  ASSERT_EQ(fleet.code, 0) << fleet.err;
  // The listener ends 3 s after the last message it heard.
  const fs::path listener_proc = "/proc/" + std::to_string(std::stol(slurp(path("listener.pid"))));
  while (fs::exists(listener_proc) && std::chrono::steady_clock::now() - started < 120s)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const Px4Heard heard = parse_px4_lines(slurp(path("heard.txt")));
  ASSERT_EQ(run("export --plan " + path("fleet.json").string() +
                " --format px4 --yaw velocity --out " + path("px4").string())
                .code,
            0);
  std::string header;
  std::istringstream csv(slurp(path("px4") / "uav2.csv"));
  std::getline(csv, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(csv, line);) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 1001u);  // 20 s at 50 Hz, the arrival included
  // Heard: the start state while warming up (up to 10), the stream before the arrival (1,000),
  // then the arrival and its hold (11).
  const std::vector<std::vector<double>>& s = heard.setpoints;
  ASSERT_GE(s.size(), 1011u);
  ASSERT_LE(s.size(), 1021u);
  const std::size_t stream = s.size() - 11 - 1000;
  const auto same = [&](const std::vector<double>& got, const std::vector<double>& row,
                        std::size_t at, int columns = 12) {
    for (int c = 0; c < columns; ++c)  // position, velocity, acceleration, jerk (NED)
      EXPECT_NEAR(got[1 + c], row[1 + c], 1e-4 * (1.0 + std::abs(row[1 + c]))) << at << " " << c;
    EXPECT_NEAR(got[13], row[13], 1e-5) << at;  // yaw
    EXPECT_NEAR(got[14], row[14], 1e-4) << at;  // yawspeed
  };
  for (std::size_t k = 0; k < stream; ++k) {  // a hover at the start: no jerk
    same(s[k], rows[0], k, 9);
    for (int c = 10; c < 13; ++c) EXPECT_EQ(s[k][c], 0.0) << k;
  }
  for (std::size_t k = 0; k < 1000; ++k) same(s[stream + k], rows[k], stream + k);
  for (std::size_t k = s.size() - 11; k < s.size(); ++k) same(s[k], rows[1000], k);
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GE(s[k][0], s[k - 1][0]);  // host clock, µs
  // Paced: 20 s of mission at 20 mission seconds per wall second takes at least 1 s.
  EXPECT_GE(s.back()[0] - s[stream][0], 0.95e6);
  // The heartbeat: position, velocity and acceleration control, at least at 2 Hz from before the
  // first setpoint to the last.
  ASSERT_GE(heard.modes.size(), 10u);
  EXPECT_LE(heard.modes.front()[0], s.front()[0]);
  EXPECT_GE(heard.modes.back()[0] + 0.5e6, s.back()[0]);
  for (std::size_t k = 0; k < heard.modes.size(); ++k) {
    const std::vector<double>& m = heard.modes[k];
    EXPECT_EQ(std::vector<double>(m.begin() + 1, m.end()),
              (std::vector<double>{1, 1, 1, 0, 0, 0, 0}));
    if (k > 0) EXPECT_LE(m[0] - heard.modes[k - 1][0], 0.5e6) << k;
  }
  // --arm: offboard mode (176: custom mode 1, PX4's offboard 6), then arm (400, 1), to system 2
  // component 1, from outside, after setpoints were flowing.
  ASSERT_EQ(heard.commands.size(), 2u);
  EXPECT_EQ(std::vector<double>(heard.commands[0].begin() + 1, heard.commands[0].end()),
            (std::vector<double>{176, 1, 6, 2, 1, 1, 1, 0, 1}));
  EXPECT_EQ(std::vector<double>(heard.commands[1].begin() + 1, heard.commands[1].end()),
            (std::vector<double>{400, 1, 0, 2, 1, 1, 1, 0, 1}));
  EXPECT_GT(heard.commands[0][0], s.front()[0]);
  EXPECT_LT(heard.commands[1][0], s[stream][0]);
}

TEST_F(Fleet, FollowsRos2ConventionsForDomainsTimeAndReadiness) {
  const std::string sc = eight_uavs();
  const std::string out = " --out " + path("f.json").string();
  // ROS 2's default domain 0 can be chosen, and ROS_DOMAIN_ID is honoured; both are printed.
  const RunResult zero =
      run("fleet --quiet --scenario " + sc + " --planner itaug --domain 0" + out);
  ASSERT_EQ(zero.code, 0) << zero.err;
  EXPECT_NE(zero.err.find("fleet: DDS domain 0 on lo"), std::string::npos) << zero.err;
  const auto id = static_cast<std::uint32_t>(std::stoul(domain_option(8).substr(10)));
  fleet::Bus bus(id, 10);  // a ROS 2-like reader of the states on that domain
  const dds_entity_t reader =
      bus.reader(&tau4d_msgs_msg_dds__UavState__desc, fleet::kStateTopic, 10000);
  const RunResult env = run_in("ROS_DOMAIN_ID=" + std::to_string(id) + " ",
                               "fleet --quiet --scenario " + sc + " --planner itaug" + out);
  ASSERT_EQ(env.code, 0) << env.err;
  EXPECT_NE(env.err.find("fleet: DDS domain " + std::to_string(id) + " on lo"), std::string::npos)
      << env.err;
  // Every sample's stamp is its mission time as builtin_interfaces/Time; "ready" (round 0)
  // carries the UAV's real start state.
  const Scenario scenario = read_scenario_file(sc);
  std::size_t ready = 0, states = 0;
  fleet::take_all<tau4d_msgs_msg_dds__UavState_>(reader, [&](const auto& m) {
    ++states;
    EXPECT_EQ(m.stamp.sec * 1000000000LL + m.stamp.nanosec, std::llround(m.time * 1e9));
    if (m.round != 0) return;
    ++ready;
    const Vec3& start = scenario.uavs[m.uav].start.position;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(m.position[c], start[c]) << m.uav;
  });
  EXPECT_GT(states, 8u * 400u);
  EXPECT_GE(ready, 8u);
}

/// Two network namespaces joined by a veth pair, removed again whatever happens: "hosts" A
/// (10.201.S.1) and B (10.201.S.2) with nothing else on their wire.
class TwoHosts {
 public:
  TwoHosts() {
    const std::string tag = std::to_string(::getpid());
    a_ = "tau4d-" + tag + "-a";
    b_ = "tau4d-" + tag + "-b";
    subnet_ = "10.201." + std::to_string(::getpid() % 250) + ".";
    va_ = "t4a" + tag.substr(0, 10);
    vb_ = "t4b" + tag.substr(0, 10);
    ok_ = sh("ip netns add " + a_) && sh("ip netns add " + b_) &&
          sh("ip link add " + va_ + " netns " + a_ + " type veth peer name " + vb_ + " netns " +
             b_) &&
          sh("ip -n " + a_ + " addr add " + address_a() + "/24 dev " + va_) &&
          sh("ip -n " + b_ + " addr add " + address_b() + "/24 dev " + vb_) &&
          sh("ip -n " + a_ + " link set " + va_ + " up") &&
          sh("ip -n " + b_ + " link set " + vb_ + " up") && sh("ip -n " + a_ + " link set lo up") &&
          sh("ip -n " + b_ + " link set lo up");
  }
  ~TwoHosts() {
    sh("ip netns del " + a_);
    sh("ip netns del " + b_);
  }
  TwoHosts(const TwoHosts&) = delete;
  TwoHosts& operator=(const TwoHosts&) = delete;

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] std::string address_a() const { return subnet_ + "1"; }
  [[nodiscard]] std::string address_b() const { return subnet_ + "2"; }
  /// A command prefix that runs in host A or B, on its veth, with both peers.
  [[nodiscard]] std::string on_a() const { return "ip netns exec " + a_ + " "; }
  [[nodiscard]] std::string on_b() const { return "ip netns exec " + b_ + " "; }
  [[nodiscard]] std::string network_a() const { return " --interface " + va_ + peers(); }
  [[nodiscard]] std::string network_b() const { return " --interface " + vb_ + peers(); }

 private:
  static bool sh(const std::string& command) {
    return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
  }
  [[nodiscard]] std::string peers() const { return " --peers " + address_a() + "," + address_b(); }
  std::string a_, b_, subnet_, va_, vb_;
  bool ok_ = false;
};

/// The plan's UAVs without the decisions' wall times (which differ from run to run).
Json flown(Json plan) {
  for (Json& u : plan["uavs"])
    for (Json& d : u["decisions"]) d.erase("decision_time_s");
  return plan["uavs"];
}

TEST_F(Fleet, AgentsOnTwoHostsFlyTheOneHostPlanBitForBit) {
  if (::geteuid() != 0 || std::system("ip netns list >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "needs root and iproute2's ip netns (network namespaces joined by veth)";
  const TwoHosts hosts;
  if (!hosts.ok())  // e.g. in a chroot without /run/netns
    GTEST_SKIP() << "ip netns is here but could not create two namespaces joined by a veth pair";
  const std::string sc = eight_uavs();
  for (const std::string faults : {"", " --drop 0.2 --seed 5"}) {
    SCOPED_TRACE(faults.empty() ? "no faults" : faults);
    const std::string base = " --scenario " + sc + " --planner itaug --timeout 60" + faults;
    // Host B runs uav5 … uav8's agents; host A the fleet and the other four.
    const std::string domain = domain_option(5), mission = " --mission 4242";
    for (int u = 5; u <= 8; ++u) {
      const std::string agent = hosts.on_b() + TAU4D_BIN + " agent --quiet --uav uav" +
                                std::to_string(u) + base + domain + mission + hosts.network_b() +
                                " >/dev/null 2>&1 &";
      ASSERT_EQ(std::system(agent.c_str()), 0);
    }
    const RunResult two = run_in(hosts.on_a(), "fleet --quiet --external uav5,uav6,uav7,uav8" +
                                                   base + domain + mission + hosts.network_a() +
                                                   " --out " + path("two.json").string());
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_NE(two.err.find("fleet: 8 agents"), std::string::npos) << two.err;
    const RunResult one =
        run("fleet --quiet" + base + domain_option(6) + " --out " + path("one.json").string());
    ASSERT_EQ(one.code, 0) << one.err;
    EXPECT_EQ(flown(read("two.json")), flown(read("one.json")));
    EXPECT_EQ(run("verify --plan " + path("two.json").string() + " --scenario " + sc).code, 0);
  }
}

TEST(Bus, ItsSocketsAreBoundToTheInterfaceAndCloseOnExec) {
  std::set<int> before;
  for (const auto& e : fs::directory_iterator("/proc/self/fd"))
    before.insert(std::stoi(e.path().filename().string()));
  const fleet::Bus bus(static_cast<std::uint32_t>(std::stoul(domain_option(9).substr(10))), 4);
  int sockets = 0;
  for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
    const int fd = std::stoi(e.path().filename().string());
    int type = 0;
    socklen_t size = sizeof type;
    if (before.count(fd) != 0 || getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &size) != 0) continue;
    ++sockets;
    EXPECT_NE(fcntl(fd, F_GETFD) & FD_CLOEXEC, 0) << fd;
    char device[32] = {};
    socklen_t length = sizeof device;
    ASSERT_EQ(getsockopt(fd, SOL_SOCKET, SO_BINDTODEVICE, device, &length), 0);
    EXPECT_STREQ(device, "lo") << fd;
  }
  EXPECT_GE(sockets, 2);  // discovery and data, at least
}

}  // namespace
}  // namespace tau4d
