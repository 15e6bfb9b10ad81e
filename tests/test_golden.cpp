// Regression against a committed golden evaluation (tests/golden/README.md): every deterministic
// figure of `tau4d evaluate` on six paper cases must stay as committed.
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::ordered_json;

void expect_close(const Json& a, const Json& b, const std::string& what) {
  const double x = a.get<double>(), y = b.get<double>();
  EXPECT_NEAR(x, y, 1e-9 * std::max(1.0, std::abs(y))) << what;
}

TEST_F(Cli, GoldenEvaluationOfSeedThreeIsUnchanged) {
  ASSERT_EQ(run("generate --count 6 --seed 3 --out " + path("cases").string()).code, 0);
  const RunResult r =
      run("evaluate --cases " + path("cases").string() +
          " --skip 0 --planners itaug,drho --threads 2 --quiet --out " + path("e.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json fresh = Json::parse(slurp(path("e.json")));
  const Json golden =
      Json::parse(slurp(fs::path(TAU4D_SOURCE_DIR) / "tests/golden/eval-seed3.json"));
  ASSERT_EQ(fresh["cases"], golden["cases"]);
  for (const char* p : {"itaug", "drho"}) {
    const Json& f = fresh["planners"][p];
    const Json& g = golden["planners"][p];
    expect_close(f["cost_mean"], g["cost_mean"], std::string(p) + " cost_mean");
    for (const char* count :
         {"cases_conflict_uav_only", "cases_conflict_obstacle_only", "cases_conflict_both",
          "cases_speed_limit_exceeded", "cases_verified", "decisions", "fallbacks"}) {
      EXPECT_EQ(f[count], g[count]) << p << " " << count;
    }
    expect_close(f["min_separation"], g["min_separation"], std::string(p) + " min_separation");
  }
  ASSERT_EQ(fresh["per_case"].size(), golden["per_case"].size());
  for (std::size_t c = 0; c < golden["per_case"].size(); ++c) {
    for (const char* p : {"itaug", "drho"}) {
      expect_close(fresh["per_case"][c][p]["cost_mean"], golden["per_case"][c][p]["cost_mean"],
                   golden["per_case"][c]["name"].get<std::string>() + " " + p);
    }
  }
}

}  // namespace
}  // namespace tau4d
