// Tests of `tau4d export`: the quintic pieces (end conditions, continuity, deviation), the
// Crazyswarm polynomials evaluated against the plan, the PX4 stream in NED against the plan's
// samples, the MCAP file read back by @mcap/core, and a plan that fails its checks exported never.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_fixture.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/plan/hermite_segment.hpp"
#include "tau4d/plan/polynomial_pieces.hpp"

namespace tau4d {
namespace {

std::vector<std::vector<double>> read_csv(const std::string& text, std::string* header) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, *header);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(PolynomialPieces, TheQuinticMeetsBothEnds) {
  Rng rng(3);
  for (int round = 0; round < 200; ++round) {
    const double T = uniform(rng, 0.01, 30.0);
    double e[6];
    for (double& x : e) x = uniform(rng, -10.0, 10.0);
    PolynomialPiece piece;
    piece.duration = T;
    for (auto& axis : piece.coefficients)
      axis = quintic_through(e[0], e[1], e[2], e[3], e[4], e[5], T);
    const double scale = 1e-9 * (1.0 + std::abs(e[3]) + T * T * 10.0);
    EXPECT_NEAR(piece.position(0.0).x(), e[0], 1e-12);
    EXPECT_NEAR(piece.velocity(0.0).x(), e[1], 1e-12);
    EXPECT_NEAR(piece.acceleration(0.0).x(), e[2], 1e-12);
    EXPECT_NEAR(piece.position(T).x(), e[3], scale);
    EXPECT_NEAR(piece.velocity(T).x(), e[4], scale / T * 10.0);
    EXPECT_NEAR(piece.acceleration(T).x(), e[5], scale / (T * T) * 100.0);
  }
}

/// A plan of a paper case by the program itself.
class Export : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    ASSERT_EQ(run("generate --count 1 --seed 9 --out " + path("c").string()).code, 0);
    scenario_ = (path("c") / "case-000.json").string();
    ASSERT_EQ(
        run("plan --scenario " + scenario_ + " --planner drho --out " + path("plan.json").string())
            .code,
        0);
    plan_ = read_plan_file(path("plan.json").string());
  }
  /// The MCAP file of `plan.json` at `rate` read back by report/web/test/mcap-read.mjs (JSON), or
  /// "" when node or the web part's packages are missing.
  std::string read_mcap(const std::string& rate) {
    const fs::path out = path("plan-" + rate + ".mcap");
    const RunResult r = run("export --plan " + path("plan.json").string() +
                            " --format mcap --rate " + rate + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.err;
    const fs::path web = fs::path(TAU4D_SOURCE_DIR) / "report/web";
    for (const char* package : {"@mcap/core", "@foxglove/schemas", "fzstd"})
      if (!fs::exists(web / "node_modules" / package)) return "";
    if (std::system("node --version >/dev/null 2>&1") != 0) return "";
    const fs::path json = path("read-" + rate + ".json");
    const std::string cmd =
        "node " + (web / "test/mcap-read.mjs").string() + " " + out.string() + " >" + json.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return slurp(json);
  }
  std::string scenario_;
  PlanData plan_;
};

TEST_F(Export, CrazyswarmPolynomialsStayWithinACentimetreOfThePlanAndJoinSmoothly) {
  const RunResult r = run("export --plan " + path("plan.json").string() +
                          " --format crazyswarm --out " + path("cf").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const PlannedUav& u : plan_.uavs) {
    std::string header;
    const auto rows = read_csv(slurp(path("cf") / (u.id + ".csv")), &header);
    EXPECT_EQ(header.rfind("Duration,x^0,", 0), 0u);
    ASSERT_FALSE(rows.empty());
    EXPECT_LT(rows.size(), u.samples.size() / 4);  // far fewer pieces than samples
    std::vector<PolynomialPiece> pieces;
    double t0 = u.samples.front().time;
    for (const auto& row : rows) {
      ASSERT_EQ(row.size(), 33u);
      PolynomialPiece p;
      p.t0 = t0;
      p.duration = row[0];
      for (int a = 0; a < 3; ++a)
        for (int n = 0; n < 8; ++n) p.coefficients[a][n] = row[1 + 8 * a + n];
      for (int n = 0; n < 8; ++n) EXPECT_EQ(row[25 + n], 0.0);  // yaw
      pieces.push_back(p);
      t0 += p.duration;
    }
    EXPECT_NEAR(t0, u.samples.back().time, 1e-9);
    for (std::size_t k = 1; k < pieces.size(); ++k) {  // continuous up to acceleration
      const double t = pieces[k].t0;
      EXPECT_LT((pieces[k - 1].position(t) - pieces[k].position(t)).norm(), 1e-9);
      EXPECT_LT((pieces[k - 1].velocity(t) - pieces[k].velocity(t)).norm(), 1e-8);
      EXPECT_LT((pieces[k - 1].acceleration(t) - pieces[k].acceleration(t)).norm(), 1e-7);
    }
    std::size_t piece = 0;
    for (std::size_t k = 0; k + 1 < u.samples.size(); ++k) {  // against the plan, densely
      const KinematicState &a = u.samples[k], &b = u.samples[k + 1];
      const HermiteSegment seg = HermiteSegment::between(a, b);
      for (int q = 0; q < 16; ++q) {
        const double t = a.time + (b.time - a.time) * (q + 0.5) / 16.0;
        while (piece + 1 < pieces.size() && t > pieces[piece].t0 + pieces[piece].duration) ++piece;
        ASSERT_LE((pieces[piece].position(t) - seg.position(t)).norm(), 0.0101) << u.id << " " << t;
      }
    }
  }
}

TEST_F(Export, Px4SetpointsAreThePlanInNedAtTheSampleTimes) {
  const RunResult r = run("export --plan " + path("plan.json").string() +
                          " --format px4 --rate 20 --out " + path("px4").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const PlannedUav& u : plan_.uavs) {
    std::string header;
    const auto rows = read_csv(slurp(path("px4") / (u.id + ".csv")), &header);
    EXPECT_EQ(header, "timestamp_us,x,y,z,vx,vy,vz,ax,ay,az,yaw");
    ASSERT_EQ(rows.size(), u.samples.size());  // 20 Hz = every 0.05 s sample
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const KinematicState& s = u.samples[k];
      EXPECT_EQ(rows[k][0], std::round(s.time * 1e6));
      EXPECT_NEAR(rows[k][1], s.position.y(), 1e-9);   // north = ENU y
      EXPECT_NEAR(rows[k][2], s.position.x(), 1e-9);   // east = ENU x
      EXPECT_NEAR(rows[k][3], -s.position.z(), 1e-9);  // down
      EXPECT_NEAR(rows[k][4], s.velocity.y(), 1e-9);
      EXPECT_NEAR(rows[k][6], -s.velocity.z(), 1e-9);
      EXPECT_NEAR(rows[k][7], s.acceleration.y(), 1e-9);
      EXPECT_NEAR(rows[k][9], -s.acceleration.z(), 1e-9);
      EXPECT_NEAR(rows[k][10], M_PI / 2.0, 1e-12);  // nose east
    }
  }
  ASSERT_EQ(run("export --plan " + path("plan.json").string() + " --format px4 --out " +
                path("px4-50").string())
                .code,
            0);
  std::string header;
  const auto rows = read_csv(slurp(path("px4-50") / (plan_.uavs[0].id + ".csv")), &header);
  EXPECT_EQ(rows.size(), 1001u);  // 20 s at the default 50 Hz
  EXPECT_EQ(rows[1][0] - rows[0][0], 20000.0);
}

TEST_F(Export, McapReadsBackWithTheMcapLibrary) {
  const std::string json = read_mcap("10");
  if (json.empty())
    GTEST_SKIP() << "node and report/web's node_modules (npm ci) are needed to read MCAP back";
  EXPECT_NE(json.find("\"schemas\":[\"foxglove.SceneUpdate\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"/tau4d/uavs\":{\"messages\":201,\"first\":0,\"last\":20"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"/tau4d/obstacles\":{\"messages\":1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"first_ids\":[\"uav1\",\"uav2\",\"uav3\",\"uav4\",\"uav5\"]"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"footer\":true"), std::string::npos);
  // Foxglove's own SceneUpdate schema, and a summary the indexed reader seeks with.
  EXPECT_NE(json.find("\"schema_is_foxglove\":true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"statistics\":{\"messages\":202,\"schemas\":1,\"channels\":2,"
                      "\"chunks\":1,\"start\":0,\"end\":20,\"per_topic\":{\"/tau4d/uavs\":201,"
                      "\"/tau4d/obstacles\":1}},\"chunk_indexes\":1,\"compression\":[\"zstd\"],"
                      "\"read\":202,\"second_half\":101,\"second_half_first\":10}"),
            std::string::npos)
      << json;
}

TEST_F(Export, AnMcapOfManyChunksSeeksToTheSecondHalf) {
  const std::string json = read_mcap("100");  // 2,001 scenes: several 1 MiB chunks
  if (json.empty())
    GTEST_SKIP() << "node and report/web's node_modules (npm ci) are needed to read MCAP back";
  const auto field = [&](const std::string& key) {  // in what the indexed reader found
    const auto at = json.find("\"" + key + "\":", json.find("\"indexed\":"));
    EXPECT_NE(at, std::string::npos) << key << " in " << json;
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 3));
  };
  EXPECT_GT(field("chunks"), 1.0);
  EXPECT_EQ(field("chunks"), field("chunk_indexes"));
  EXPECT_EQ(field("messages"), 2002.0);
  EXPECT_EQ(field("read"), 2002.0);
  EXPECT_EQ(field("second_half"), 1001.0);  // t = 10 s .. 20 s of the uavs' topic
  EXPECT_EQ(field("second_half_first"), 10.0);
}

TEST_F(Export, APlanThatFailsItsChecksIsNeverExported) {
  std::string text = slurp(path("plan.json"));
  const auto at = text.find("\"v_max\":");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "\"v_max\":1.2,\"v_max_was\":");  // above the goal speeds, below the plan's
  write("broken.json", text);
  const RunResult r = run("export --plan " + path("broken.json").string() + " --format px4 --out " +
                          path("none").string());
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("nothing exported"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("none")));
  EXPECT_EQ(run("export --plan " + path("plan.json").string() + " --format kml --out x").code, 2);
  EXPECT_EQ(
      run("export --plan " + path("plan.json").string() + " --format px4 --rate 0 --out x").code,
      2);
  EXPECT_EQ(run("export --plan " + path("plan.json").string() +
                " --format crazyswarm --tolerance 0 --out x")
                .code,
            2);
}

}  // namespace
}  // namespace tau4d
