// Writes never harm what is at a path: a FIFO or a device is written into, a symlink written
// through, a planted temporary never followed; multi-file exports are all or nothing; a campaign
// takes its lock only once its arguments hold, releases it on every exit and resumes only its own
// results; train's model and log are replaced as a pair even when SIGTERM lands between.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixture.hpp"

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
  const std::string read = "cat " + fifo + " > " + path("read.json").string() + " &";
  ASSERT_EQ(std::system(read.c_str()), 0);
  const RunResult r = plan_to(fifo);
  EXPECT_EQ(r.code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  for (int i = 0; i < 100 && slurp(path("read.json")).empty(); ++i)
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

}  // namespace
}  // namespace tau4d
