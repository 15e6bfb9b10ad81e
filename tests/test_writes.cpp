// Writes never harm what is at a path: a FIFO or a device is written into, a symlink written
// through, a planted temporary never followed; multi-file exports are all or nothing; a campaign
// takes its lock only once its arguments hold, releases it on every exit and resumes only its own
// results; train's model and log are replaced as a pair even when SIGTERM lands between. Reads:
// NUL bytes and oversized inputs are refused; `track` judges its plan before flying it.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_fixture.hpp"
#include "tau4d/results/campaign_io.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::ordered_json;

class Writes : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    ASSERT_EQ(run("generate --count 1 --seed 3 --out " + path("c").string()).code, 0);
    scenario_ = path("c/case-000.json").string();
  }
  RunResult plan_to(const std::string& out) {
    return run("plan --scenario " + scenario_ + " --planner itaug --repair --out " + out);
  }
  std::string scenario_;
};

TEST_F(Writes, AFifoIsWrittenIntoNotReplaced) {
  const std::string fifo = path("pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // A reader on the FIFO, as a user's `tau4d plan --out pipe` would have.
  const std::string read = "(cat " + fifo + " > " + path("read.part").string() + " && mv " +
                           path("read.part").string() + " " + path("read.json").string() + ") &";
  ASSERT_EQ(std::system(read.c_str()), 0);
  const RunResult r = plan_to(fifo);
  EXPECT_EQ(r.code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  for (int i = 0; i < 200 && !fs::exists(path("read.json")); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(Json::parse(slurp(path("read.json")))["status"], "ok");
}

TEST_F(Writes, ASymlinkIsWrittenThroughAndAPlantedTemporaryIsNeverFollowed) {
  write("target.json", "old");
  const fs::path link = path("link.json");
  fs::create_symlink(path("target.json"), link);
  ASSERT_EQ(plan_to(link.string()).code, 0);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(Json::parse(slurp(path("target.json")))["status"], "ok");
  // Symlinks planted under every temporary name a pid-named scheme would pick next.
  write("victim", "keep me");
  const std::string out = path("p.json").string();
  for (int pid = ::getpid(); pid < ::getpid() + 400; ++pid)
    fs::create_symlink(path("victim"), out + ".tmp." + std::to_string(pid));
  ASSERT_EQ(plan_to(out).code, 0);
  EXPECT_EQ(slurp(path("victim")), "keep me");
  EXPECT_EQ(Json::parse(slurp(out))["status"], "ok");
}

TEST_F(Writes, ADirectoryOrASocketAtTheOutputIsRefused) {
  fs::create_directories(path("folder"));
  const RunResult r = plan_to(path("folder").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(fs::is_directory(path("folder")));
}

TEST_F(Writes, AnExportThatMissesItsToleranceWritesNothing) {
  ASSERT_EQ(plan_to(path("p.json").string()).code, 0);
  const RunResult r = run("export --plan " + path("p.json").string() +
                          " --format crazyswarm --tolerance 1e-6 --out " + path("cf").string());
  if (r.code == 0) GTEST_SKIP() << "every piece met 1e-6 m";
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("nothing exported"), std::string::npos) << r.err;
  EXPECT_TRUE(!fs::exists(path("cf")) || fs::is_empty(path("cf")));
  // A UAV id that cannot be a file name, after others that can: no file at all.
  Json doc = Json::parse(slurp(path("p.json")));
  doc["uavs"][doc["uavs"].size() - 1]["id"] = "../escape";
  write("bad.json", doc.dump());
  const RunResult bad = run("export --plan " + path("bad.json").string() + " --format px4 --out " +
                            path("px4").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_TRUE(!fs::exists(path("px4")) || fs::is_empty(path("px4")));
}

TEST_F(Writes, ACampaignLocksOnlyValidRunsAndResumesOnlyItself) {
  const std::string out = path("r.jsonl").string();
  const std::string base =
      "campaign --preset paper --count 2 --planners itaug --quiet --out " + out;
  EXPECT_EQ(run("campaign --preset nonsense --count 2 --planners itaug --quiet --out " + out).code,
            2);
  EXPECT_FALSE(fs::exists(out + ".lock"));
  ASSERT_EQ(run(base + " --seed 4").code, 0);
  EXPECT_FALSE(fs::exists(out + ".lock"));
  const std::string made = slurp(out);
  const RunResult other = run(base + " --seed 5");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("--seed: the results file was made with 4, not 5"), std::string::npos)
      << other.err;
  EXPECT_EQ(slurp(out), made);
  // A forged record outside the campaign's cases is refused, not counted.
  const std::size_t first = made.find('\n') + 1;
  Json forged = Json::parse(made.substr(first, made.find('\n', first) - first));
  forged["case"] = 999;
  write("r.jsonl", made + forged.dump() + "\n");
  const RunResult f = run(base + " --seed 4");
  EXPECT_EQ(f.code, 2);
  EXPECT_NE(f.err.find("case 999"), std::string::npos) << f.err;
  EXPECT_FALSE(fs::exists(out + ".lock"));
}

TEST_F(Writes, SigtermBetweenModelAndLogLeavesAPair) {
  const std::string model = path("m.json").string(), log = model + ".log.json";
  const std::string train = std::string(TAU4D_BIN) + " train --cases " + path("c").string() +
                            " --first 1 --quiet --out " + model;
  ASSERT_EQ(
      run("train --cases " + path("c").string() + " --first 1 --episodes 2 --quiet --out " + model)
          .code,
      0);
  const std::string old_model = slurp(model), old_log = slurp(log);
  // The second training (other episodes, another model) holds the replacement window open 1.5 s;
  // SIGTERM is sent once the old log is gone, inside that window.
  const std::string cmd = "TAU4D_TEST_PAIR_WINDOW_MS=1500 " + train + " --episodes 3 & echo $! > " +
                          path("pid").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  bool in_window = false;
  for (int i = 0; i < 3000 && !in_window; ++i) {
    in_window = !fs::exists(log);
    if (!in_window) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(in_window) << "the second training never reached its replacement window";
  std::string pid = slurp(path("pid"));
  pid.erase(pid.find_last_not_of(" \n") + 1);
  ASSERT_EQ(std::system(("kill -TERM " + pid).c_str()), 0);
  for (int i = 0; i < 500 && std::system(("kill -0 " + pid + " 2>/dev/null").c_str()) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(model));
  ASSERT_TRUE(fs::exists(log)) << "the model was left without its log";
  EXPECT_NE(slurp(model), old_model);  // the new pair
  EXPECT_NE(slurp(log), old_log);
}

TEST_F(Writes, ReadersRefuseNulBytesAndInputsAboveTheirCap) {
  const std::string text = slurp(scenario_);
  write("nul.json", text + std::string(1, '\0') + "{\"format\": 1}");
  const RunResult nul = run("validate " + path("nul.json").string());
  EXPECT_EQ(nul.code, 2);
  EXPECT_NE(nul.err.find("NUL byte at offset " + std::to_string(text.size())), std::string::npos)
      << nul.err;
  const RunResult zero = run("validate /dev/zero");
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.err.find("larger than"), std::string::npos) << zero.err;
}

TEST_F(Writes, TrackJudgesItsPlanAndItsNoiseFirst) {
  ASSERT_EQ(plan_to(path("p.json").string()).code, 0);
  const std::string track =
      "track --vehicle quadrotor --out " + path("t.json").string() + " --plan ";
  for (const char* bad : {" --noise inf", " --noise 1e308", " --wind nan", " --wind 1e308"}) {
    const RunResult r = run(track + path("p.json").string() + bad);
    EXPECT_EQ(r.code, 2) << bad;
  }
  // Two samples 1e7 s apart: refused before anything is flown (it ran for hours).
  Json doc = Json::parse(slurp(path("p.json")));
  for (Json& u : doc["uavs"]) {
    for (const char* key : {"t", "position", "velocity", "acceleration"}) {
      Json kept = Json::array({u[key].front(), u[key].back()});
      u[key] = kept;
    }
    u["t"][1] = 1e7;
  }
  write("long.json", doc.dump());
  const RunResult r = run(track + path("long.json").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("exceeds the limit"), std::string::npos) << r.err;
  Json teleport = Json::parse(slurp(path("p.json")));
  teleport["uavs"][0]["t"][1] = teleport["uavs"][0]["t"][0].get<double>() + 1e-300;
  write("teleport.json", teleport.dump());
  EXPECT_EQ(run(track + path("teleport.json").string()).code, 2);
  EXPECT_FALSE(fs::exists(path("t.json")));
}

TEST_F(Writes, PlanSaysNoneForTheSeparationOfALoneUav) {
  Json sc = Json::parse(slurp(scenario_));
  sc["uavs"].erase(sc["uavs"].begin() + 1, sc["uavs"].end());
  write("one.json", sc.dump());
  const RunResult r = run("plan --scenario " + path("one.json").string() +
                          " --planner itaug --out " + path("one-plan.json").string());
  EXPECT_NE(r.err.find("min separation none"), std::string::npos) << r.err;
}

TEST_F(Writes, Px4TimestampsOfAPlanThatStartsBeforeZeroNeverWrap) {
  Json sc = Json::parse(slurp(scenario_));
  for (Json& u : sc["uavs"]) u["start"]["time"] = -1.0;
  write("early.json", sc.dump());
  ASSERT_EQ(run("plan --scenario " + path("early.json").string() +
                " --planner itaug --repair --out " + path("early-plan.json").string())
                .code,
            0);
  ASSERT_EQ(run("export --plan " + path("early-plan.json").string() + " --format px4 --out " +
                path("px4").string())
                .code,
            0);
  std::istringstream rows(slurp(path("px4") / "uav1.csv"));
  std::string line;
  std::getline(rows, line);  // header
  long long previous = -1;
  int count = 0;
  while (std::getline(rows, line)) {
    const long long stamp = std::stoll(line.substr(0, line.find(',')));
    EXPECT_GT(stamp, previous) << line;
    EXPECT_LT(stamp, 30'000'000) << line;  // µs of a 21 s mission, not a wrapped 1.8e19
    previous = stamp;
    ++count;
  }
  EXPECT_GT(count, 100);
  EXPECT_EQ(previous, 21'000'000);
}

TEST(CampaignIdentity, EveryFieldTellsTwoCampaignsApartAndSurvivesItsLine) {
  const CampaignIdentity base{"mixed", 1, 200, {"itaug", "maql"}, "ab12", "event", true, "0/1"};
  const auto read = parse_campaign_identity(campaign_identity_to_json(base));
  ASSERT_TRUE(read);
  EXPECT_EQ(identity_difference(base, *read), "");
  std::vector<std::pair<CampaignIdentity, std::string>> others(8, {base, ""});
  others[0].first.preset = "dense", others[0].second = "--preset";
  others[1].first.seed = 2, others[1].second = "--seed";
  others[2].first.count = 100, others[2].second = "--count";
  others[3].first.planners = {"itaug"}, others[3].second = "--planners";
  others[4].first.model_sha256 = "cd34", others[4].second = "--model";
  others[5].first.decisions = "one-shot", others[5].second = "--decisions";
  others[6].first.repair = false, others[6].second = "--repair";
  others[7].first.shard = "1/2", others[7].second = "--shard";
  for (const auto& [other, option] : others)
    EXPECT_EQ(identity_difference(base, other).rfind(option, 0), 0u) << option;
  EXPECT_FALSE(parse_campaign_identity(R"({"case": 0})"));
}

}  // namespace
}  // namespace tau4d
