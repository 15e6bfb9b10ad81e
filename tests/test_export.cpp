// Tests of `tau4d export`: the quintic pieces (end conditions, continuity, deviation), the
// Crazyswarm polynomials evaluated against the plan, the PX4 stream in NED against the plan's
// samples, the MCAP file read back by @mcap/core, and a plan that fails its checks exported never.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_fixture.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/io/export_io.hpp"
#include "tau4d/io/plan_io.hpp"
#include "tau4d/io/yaw_policy.hpp"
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
    EXPECT_EQ(header, "timestamp_us,x,y,z,vx,vy,vz,ax,ay,az,jerk_x,jerk_y,jerk_z,yaw,yawspeed");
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
      // Jerk of the plan's linear acceleration, NED: at a sample instant, that of the interval
      // before or after it (the derivative of a piecewise-linear acceleration there is one-sided).
      const auto jerk_of = [&](std::size_t i) {
        i = std::min(i, u.samples.size() - 2);
        return (u.samples[i + 1].acceleration - u.samples[i].acceleration) /
               (u.samples[i + 1].time - u.samples[i].time);
      };
      const Vec3 ned(rows[k][10], rows[k][11], rows[k][12]);
      const double after = (ned - enu_to_ned(jerk_of(k))).norm();
      const double before = k == 0 ? after : (ned - enu_to_ned(jerk_of(k - 1))).norm();
      EXPECT_LE(std::min(before, after), 1e-6 * (1.0 + ned.norm())) << u.id << " row " << k;
      EXPECT_NEAR(rows[k][13], M_PI / 2.0, 1e-12);  // nose east
      EXPECT_TRUE(std::isnan(rows[k][14]));         // yawspeed: not controlled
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

TEST_F(Export, Px4YawFollowsTheVelocityWithinItsRate) {
  ASSERT_EQ(run("export --plan " + path("plan.json").string() +
                " --format px4 --yaw velocity --yaw-rate 30 --out " + path("px4").string())
                .code,
            0);
  const double max_rate = 30.0 * M_PI / 180.0;
  for (const PlannedUav& u : plan_.uavs) {
    std::string header;
    const auto rows = read_csv(slurp(path("px4") / (u.id + ".csv")), &header);
    ASSERT_EQ(rows.size(), 1001u);
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const double dt = (rows[k][0] - rows[k - 1][0]) * 1e-6;
      const double turn = wrapped(rows[k][13] - rows[k - 1][13]);
      EXPECT_NEAR(rows[k][14], turn / dt, 1e-6) << u.id << " row " << k;  // NED yawspeed
      EXPECT_LE(std::abs(rows[k][13]), M_PI + 1e-12);
      if (std::hypot(rows[k][4], rows[k][5]) < 0.5) {  // slow: the yaw holds
        EXPECT_EQ(turn, 0.0) << u.id << " row " << k;
        continue;
      }
      // Toward the heading of the NED velocity, atan2(east, north): reached within one step's
      // turn, else turning toward it at the full rate.
      const double error = wrapped(std::atan2(rows[k][5], rows[k][4]) - rows[k - 1][13]);
      if (std::abs(error) <= max_rate * dt)
        EXPECT_NEAR(turn, error, 1e-9) << u.id << " row " << k;
      else
        EXPECT_NEAR(turn, std::copysign(max_rate * dt, error), 1e-9) << u.id << " row " << k;
    }
  }
}

TEST_F(Export, CrazyswarmKeepsWithinThirtyOnePiecesAndSumsToTheSpan) {
  // The default budget is the Crazyflie's 31 pieces; a tolerance that would need more than a
  // budget rises, and says so.
  const RunResult r =
      run("export --plan " + path("plan.json").string() +
          " --format crazyswarm --tolerance 0.0002 --yaw velocity --out " + path("cf").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const RunResult six =
      run("export --plan " + path("plan.json").string() +
          " --format crazyswarm --tolerance 0.0002 --max-pieces 6 --out " + path("cf6").string());
  ASSERT_EQ(six.code, 0) << six.err;
  EXPECT_NE(six.err.find("the tolerance rose from 0.0002 m to"), std::string::npos) << six.err;
  for (const PlannedUav& u : plan_.uavs) {
    std::string header;
    EXPECT_LE(read_csv(slurp(path("cf6") / (u.id + ".csv")), &header).size(), 6u) << u.id;
  }
  for (const PlannedUav& u : plan_.uavs) {
    std::string header;
    const auto rows = read_csv(slurp(path("cf") / (u.id + ".csv")), &header);
    EXPECT_LE(rows.size(), 31u) << u.id;
    double sum = 0.0, pairwise[2] = {0.0, 0.0};
    for (std::size_t i = 0; i < rows.size(); ++i) {
      sum += rows[i][0];
      pairwise[i % 2] += rows[i][0];
      if (i + 1 < rows.size())  // inner boundaries on the 2^-12 s grid
        EXPECT_EQ(rows[i][0] * 4096.0, std::round(rows[i][0] * 4096.0)) << u.id;
    }
    const double span = u.samples.back().time - u.samples.front().time;
    EXPECT_EQ(sum, span) << u.id;                        // in order, exactly
    EXPECT_EQ(pairwise[0] + pairwise[1], span) << u.id;  // in another order too
    double yaw_end = rows[0][25];
    for (const auto& row : rows) {  // the yaw polynomial is continuous across pieces
      EXPECT_NEAR(row[25], yaw_end, 1e-9) << u.id;
      yaw_end = 0.0;
      for (int n = 7; n >= 0; --n) yaw_end = yaw_end * row[0] + row[25 + n];
    }
  }
  // A budget the safety margin cannot buy is refused, and nothing is written.
  const RunResult tight = run("export --plan " + path("plan.json").string() +
                              " --format crazyswarm --max-pieces 1 --out " + path("cf1").string());
  EXPECT_EQ(tight.code, 3) << tight.err;
  EXPECT_NE(tight.err.find("above --max-pieces 1"), std::string::npos) << tight.err;
  EXPECT_FALSE(fs::exists(path("cf1")));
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
