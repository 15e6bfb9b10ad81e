// The oracle judges the motion, not what the plan states about it: the reproducers of hand-edited
// plans that fooled `verify` (a teleport inside a denormal step, jerk hidden by left-out or zeroed
// accelerations, a Hermite interpolant faster than a_max), and a seeded fuzz of a dense and a
// crossing plan against an independent check written from docs/INTERFACES.md.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_fixture.hpp"
#include "property.hpp"
#include "tau4d/plan/hermite_segment.hpp"
#include "tau4d/plan/plan_check.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/problem/generator.hpp"
#include "tau4d/problem/presets.hpp"
#include "tau4d/sim/simulation_plan.hpp"

namespace tau4d {
namespace {

using Json = nlohmann::ordered_json;

/// A valid one- or two-UAV scenario (hovering starts and goals) as JSON to edit.
Json hover_scenario(int uavs, double arrival = 20.0, double distance = 10.0) {
  Json list = Json::array();
  for (int i = 0; i < uavs; ++i) {
    const double x = 5.0 + 7.0 * i;
    list.push_back(
        {{"id", std::string("uav") + std::to_string(i)},
         {"start", {{"time", 0.0}, {"position", {x, 5.0, 5.0}}, {"velocity", {0, 0, 0}}}},
         {"waypoints", Json::array({{{"time", arrival},
                                     {"position", {x, 5.0 + distance, 5.0}},
                                     {"velocity", {0, 0, 0}}}})}});
  }
  return {{"format", "tau4d.scenario/1"},
          {"name", "hover"},
          {"space", {{"min", {0, 0, 0}}, {"max", {25, 25, 25}}}},
          {"v_max", 6.0},
          {"r_safe", 1.0},
          {"r_avoid", 15.0},
          {"r_comm", 20.0},
          {"uavs", list}};
}

class Oracle : public CliFixture {
 protected:
  Json planned(const Json& scenario, int expected_exit = 0) {
    write("s.json", scenario.dump());
    const RunResult r = run("plan --scenario " + path("s.json").string() +
                            " --planner itaug --out " + path("p.json").string());
    EXPECT_EQ(r.code, expected_exit) << r.err;
    return Json::parse(slurp(path("p.json")));
  }
  RunResult verify(const Json& plan) {
    write("v.json", plan.dump());
    return run("verify --plan " + path("v.json").string());
  }
  RunResult export_plan(const Json& plan, const std::string& format) {
    write("v.json", plan.dump());
    return run("export --plan " + path("v.json").string() + " --format " + format + " --out " +
               path("out-" + format).string());
  }
  static bool names(const RunResult& r, const std::string& what) {
    return r.err.find(what) != std::string::npos;
  }
};

/// A plan's UAV replaced by explicit samples (t, position, velocity), accelerations left out.
void set_samples(Json& uav, const std::vector<double>& t, const std::vector<Vec3>& p,
                 const std::vector<Vec3>& v) {
  uav["t"] = t;
  uav["position"] = Json::array();
  uav["velocity"] = Json::array();
  for (std::size_t k = 0; k < t.size(); ++k) {
    uav["position"].push_back({p[k].x(), p[k].y(), p[k].z()});
    uav["velocity"].push_back({v[k].x(), v[k].y(), v[k].z()});
  }
  uav.erase("acceleration");
}

TEST_F(Oracle, ATeleportInsideADenormalStepFails) {
  Json plan = planned(hover_scenario(2));
  ASSERT_EQ(verify(plan).code, 0);
  const Vec3 start(5, 5, 5), goal(5, 15, 5), zero = Vec3::Zero();
  // uav0 jumps 6 m inside a 1e-308 s step, then flies on to its goal.
  set_samples(plan["uavs"][0], {0.0, 1e-300, 1e-300 + 1e-308, 20.0},
              {start, start, start + Vec3(0, 6, 0), goal}, {zero, zero, zero, zero});
  const RunResult r = verify(plan);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(names(r, "uav0: samples")) << r.err;
  EXPECT_EQ(export_plan(plan, "px4").code, 3);
  EXPECT_EQ(export_plan(plan, "mcap").code, 3);
  EXPECT_FALSE(fs::exists(path("out-px4")));
  EXPECT_FALSE(fs::exists(path("out-mcap")));
  // The same teleport in a step above the minimum: the step's mean speed gives it away.
  set_samples(plan["uavs"][0], {0.0, 1.0, 1.0 + 1e-6, 20.0},
              {start, start, start + Vec3(0, 6, 0), goal}, {zero, zero, zero, zero});
  const RunResult mean = verify(plan);
  EXPECT_EQ(mean.code, 3);
  EXPECT_TRUE(names(mean, "mean speed of a sample step")) << mean.err;
}

TEST_F(Oracle, ATeleportFromANegativeStartFails) {
  Json sc = hover_scenario(1);
  sc["uavs"][0]["start"]["time"] = -1.0;
  Json plan = planned(sc);
  const Vec3 start(5, 5, 5), goal(5, 15, 5), zero = Vec3::Zero();
  set_samples(plan["uavs"][0], {-1.0, 1e-300, 1e-300 + 1e-308, 20.0},
              {start, start, start + Vec3(0, 8, 0), goal}, {zero, zero, zero, zero});
  plan["uavs"][0]["start"]["time"] = -1.0;
  const RunResult r = verify(plan);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(names(r, "samples")) << r.err;
}

TEST_F(Oracle, JerkIsJudgedFromTheVelocitiesWhateverTheAccelerationsSay) {
  Json plan = planned(hover_scenario(2));
  // itaug's 10 m move in 20 s needs more jerk than 1e-3 m/s³.
  plan["j_max"] = 1e-3;
  Json left_out = plan, zeroed = plan;
  for (Json& u : left_out["uavs"]) u.erase("acceleration");
  for (Json& u : zeroed["uavs"]) {
    for (Json& a : u["acceleration"]) a = {0.0, 0.0, 0.0};
  }
  for (const Json* p : {&left_out, &zeroed}) {
    const RunResult r = verify(*p);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_TRUE(names(r, "jerk from sampled velocities")) << r.err;
  }
  // One velocity component flipped at one sample: the kinematics allow it, the jerk does not.
  Json flipped = planned(hover_scenario(2));
  flipped["j_max"] = 20.0;
  ASSERT_EQ(verify(flipped).code, 0);
  Json& v = flipped["uavs"][1]["velocity"][200];
  v[1] = -v[1].get<double>();
  for (Json& a : flipped["uavs"][1]["acceleration"]) a = {0.0, 0.0, 0.0};
  const RunResult r = verify(flipped);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(names(r, "uav1: j_max")) << r.err;
}

TEST_F(Oracle, AMaxHoldsOnEveryMotionThroughTheSamples) {
  Json plan = planned(hover_scenario(1, 1.0, 2.9));
  plan["a_max"] = 4.0;
  // Two samples at rest 2.9 m apart in 1 s, accelerations stated as 3 m/s²: the mean acceleration
  // is 0 and the kinematics allow 3 m/s² of slack; the cubic Hermite peaks at 6·2.9 = 17.4 m/s²,
  // and no motion at all covers the step below 4·2.9 = 11.6 m/s² (bang-bang).
  const Vec3 start(5, 5, 5), goal = start + Vec3(0, 2.9, 0), zero = Vec3::Zero();
  set_samples(plan["uavs"][0], {0.0, 1.0}, {start, goal}, {zero, zero});
  plan["uavs"][0]["acceleration"] = Json::array({{0.0, 3.0, 0.0}, {0.0, -3.0, 0.0}});
  plan["uavs"][0]["waypoints"][0]["position"] = {goal.x(), goal.y(), goal.z()};
  const RunResult r = verify(plan);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(names(r, "acceleration the position step needs 11.6")) << r.err;
}

// ---- The fuzz: seeded mutations against an independent check ---------------------------------

/// The cubic Hermite interpolant at fraction s of a step (docs/INTERFACES.md, the motion model),
/// written from the basis functions, not from the checker's Bézier form.
std::pair<Vec3, Vec3> hermite(const KinematicState& a, const KinematicState& b, double s) {
  const double h = b.time - a.time, s2 = s * s, s3 = s2 * s;
  const Vec3 p = (2 * s3 - 3 * s2 + 1) * a.position + (s3 - 2 * s2 + s) * h * a.velocity +
                 (-2 * s3 + 3 * s2) * b.position + (s3 - s2) * h * b.velocity;
  const Vec3 v = ((6 * s2 - 6 * s) * a.position + (6 * s2 - 6 * s) * -b.position) / h +
                 (3 * s2 - 4 * s + 1) * a.velocity + (3 * s2 - 2 * s) * b.velocity;
  return {p, v};
}

/// A track's interpolated position at increasing times (a cursor over its steps).
class TrackCursor {
 public:
  explicit TrackCursor(const PlannedUav& u) : s_(u.samples) {}
  Vec3 at(double t) {
    while (k_ + 2 < s_.size() && s_[k_ + 1].time <= t) ++k_;
    const KinematicState& a = s_[k_];
    const KinematicState& b = s_[k_ + 1];
    return hermite(a, b, std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0)).first;
  }

 private:
  const std::vector<KinematicState>& s_;
  std::size_t k_ = 0;
};

/// Whether a mutated UAV visibly breaks the scenario: sample order, speed on a fine grid of the
/// interpolant, the mean speed of each step, the jerk bound from the velocities, separation from
/// the other UAVs on a fine time grid. Only real breaches count (margins above the checker's).
bool independent_rejects(const PlannedUav& u, const std::vector<PlannedUav>& others,
                         const Scenario& sc) {
  const auto& s = u.samples;
  if (s.size() < 2) return true;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double h = s[k + 1].time - s[k].time;
    if (!std::isfinite(s[k].time) || !std::isfinite(s[k + 1].time) || !(h > 0.0)) return true;
    if (!s[k].position.allFinite() || !s[k].velocity.allFinite()) return true;
    if ((s[k + 1].position - s[k].position).norm() / h > sc.v_max * (1 + 1e-6)) return true;
    for (int g = 0; g <= 16; ++g) {
      if (hermite(s[k], s[k + 1], g / 16.0).second.norm() > sc.v_max * (1 + 1e-5)) return true;
    }
    if (sc.j_max && k + 2 < s.size()) {
      const double h2 = s[k + 2].time - s[k + 1].time;
      const Vec3 a1 = (s[k + 1].velocity - s[k].velocity) / h;
      const Vec3 a2 = (s[k + 2].velocity - s[k + 1].velocity) / h2;
      if ((a2 - a1).norm() / (h + h2) > std::sqrt(3.0) * *sc.j_max * (1 + 1e-6)) return true;
    }
  }
  const double t0 = s.front().time, t1 = s.back().time;
  for (const PlannedUav& o : others) {
    const double lo = std::max(t0, o.samples.front().time),
                 hi = std::min(t1, o.samples.back().time);
    TrackCursor mine(u), theirs(o);
    for (int g = 0; g <= 4000 && hi > lo; ++g) {
      const double t = lo + (hi - lo) * g / 4000.0;
      if ((mine.at(t) - theirs.at(t)).norm() < sc.r_safe * (1 - 1e-6)) return true;
    }
  }
  return false;
}

/// One seeded mutation of one UAV's samples: a component shifted by a random scale, zeroed or
/// flipped; the accelerations left out or zeroed; a sample time pulled towards its neighbour.
void mutate(PlannedUav& u, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  const std::size_t k = 1 + pick(u.samples.size() - 2);
  KinematicState& s = u.samples[k];
  const int axis = static_cast<int>(pick(3));
  const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-4.0, 2.5)(rng));
  const double sign = pick(2) == 0 ? -1.0 : 1.0;
  switch (pick(8)) {
    case 0:
      s.position[axis] += sign * scale;
      break;
    case 1:
      s.velocity[axis] += sign * scale;
      break;
    case 2:
      s.velocity[axis] = -s.velocity[axis];
      break;
    case 3:
      s.velocity[axis] = 0.0;
      break;
    case 4:
      u.has_acceleration = false;
      s.velocity[axis] += sign * scale;
      break;
    case 5:
      for (KinematicState& x : u.samples) x.acceleration.setZero();
      s.velocity[axis] *= 1 + sign * std::min(scale, 1.0);
      break;
    case 6: {  // the step before k shrunk to a fraction of itself, the position moved with it
      const double frac = std::pow(10.0, -std::uniform_real_distribution<double>(1.0, 300.0)(rng));
      s.time = u.samples[k - 1].time + frac * (s.time - u.samples[k - 1].time);
      s.position[axis] += sign * scale;
      break;
    }
    default:
      s.acceleration[axis] += sign * scale * 100.0;
      break;
  }
}

struct FuzzCount {
  int mutants = 0, verify_rejects = 0, independent_rejects = 0, wrong_accepts = 0;
  double check_s = 0, independent_s = 0;
};

FuzzCount fuzz(const Scenario& sc, const PlanData& base, int mutants, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  FuzzCount n;
  for (int m = 0; m < mutants; ++m) {
    PlanData plan = base;
    const std::size_t victim =
        std::uniform_int_distribution<std::size_t>(0, plan.uavs.size() - 1)(rng);
    mutate(plan.uavs[victim], rng);
    std::vector<PlannedUav> others;
    for (std::size_t i = 0; i < plan.uavs.size(); ++i) {
      if (i != victim) others.push_back(plan.uavs[i]);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const bool verify_ok = check_plan(plan, sc).ok();
    const auto t1 = std::chrono::steady_clock::now();
    const bool independent_bad = independent_rejects(plan.uavs[victim], others, sc);
    const auto t2 = std::chrono::steady_clock::now();
    n.check_s += std::chrono::duration<double>(t1 - t0).count();
    n.independent_s += std::chrono::duration<double>(t2 - t1).count();
    ++n.mutants;
    n.verify_rejects += verify_ok ? 0 : 1;
    n.independent_rejects += independent_bad ? 1 : 0;
    if (verify_ok && independent_bad) ++n.wrong_accepts;
  }
  return n;
}

PlanData verified_plan(const Scenario& sc) {
  PlannerChoice choice;
  PreparedPlanner p = make_planner(choice, SimulationConfig{});
  const PlanOutcome o = plan_with_repair(sc, *p.planner, p.simulation);
  EXPECT_TRUE(o.verdict.check.ok()) << violation_summary(o.verdict.check);
  return plan_data(sc, o.result, "itaug");
}

TEST(OracleFuzz, NoMutantThatVerifyAcceptsBreaksTheIndependentCheck) {
  const std::optional<Scenario> dense = preset_case({"dense", 10, -1}, test::seed(), 0);
  ASSERT_TRUE(dense);
  CrossingConfig crossing;
  crossing.uavs = 8;
  const Scenario cross = crossing_case(crossing, test::seed(), 0);
  int total = 0;
  for (const Scenario* sc : {&*dense, &cross}) {
    const PlanData base = verified_plan(*sc);
    ASSERT_TRUE(check_plan(base, *sc).ok());
    // 1,000 mutants per plan where the suite runs its full case count (the Release build of the
    // test command: 2,000 in all); 250 in the sanitizer build's smaller run, which checks memory.
    const int mutants = test::cases() >= 10000 ? 1000 : 250;
    const FuzzCount n = fuzz(*sc, base, mutants, test::seed() + static_cast<std::uint64_t>(total));
    total += n.mutants;
    std::printf("%s: %d mutants, verify rejects %d, independent %d, %.2f s / %.2f s\n",
                sc->name.c_str(), n.mutants, n.verify_rejects, n.independent_rejects, n.check_s,
                n.independent_s);
    EXPECT_EQ(n.wrong_accepts, 0) << sc->name << ": " << n.wrong_accepts << " of " << n.mutants;
    // The fuzz bites: the independent check finds breaches and verify rejects them.
    EXPECT_GT(n.independent_rejects, n.mutants / 10) << sc->name;
    EXPECT_GE(n.verify_rejects, n.independent_rejects) << sc->name;
  }
  if (test::cases() >= 10000) EXPECT_GE(total, 2000);
}

// ---- The separation's broad phase against every pair ---------------------------------------

/// A fleet of `n` UAVs on straight-ish tracks (a common sample grid) in a cube of `size` m: dense
/// fleets have near pairs, sparse ones none within the checker's cutoff (its farther search).
std::pair<Scenario, PlanData> random_fleet(std::mt19937_64& rng, int n, double size,
                                           bool lattice = false, int sprinters = 0) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scenario sc;
  sc.name = "fleet";
  sc.space = {Vec3::Constant(-size), Vec3::Constant(2 * size)};
  sc.v_max = 100.0;
  sc.r_safe = 1.0;
  PlanData plan;
  const int steps = 20;
  const double h = 0.5;
  for (int u = 0; u < n; ++u) {
    // A lattice formation puts whole layers side by side (what a sweep along one axis cannot
    // separate); a sprinter crosses the cube within the mission (a box far larger than the rest).
    const int side = static_cast<int>(std::ceil(std::cbrt(n)));
    const Vec3 p0 = lattice ? Vec3(u % side, (u / side) % side, u / (side * side)) * size / side
                            : Vec3(size * unit(rng), size * unit(rng), size * unit(rng));
    const double speed = u < sprinters ? 0.2 * size : 2.0;
    const Vec3 v = speed * Vec3(2 * unit(rng) - 1, 2 * unit(rng) - 1, 2 * unit(rng) - 1);
    const Vec3 wobble(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    PlannedUav pu;
    pu.id = "u" + std::to_string(u);
    for (int k = 0; k <= steps; ++k) {
      const double t = k * h;
      pu.samples.push_back(
          {t, p0 + t * v + std::sin(t) * wobble, v + std::cos(t) * wobble, Vec3::Zero()});
    }
    const KinematicState& last = pu.samples.back();
    sc.uavs.push_back({pu.id, pu.samples.front(), {{last.time, last.position, last.velocity}}});
    plan.uavs.push_back(std::move(pu));
  }
  return {sc, plan};
}

/// The minimum distance of every pair, each step measured on its own (no bounds, no pruning).
double all_pairs_minimum(const PlanData& plan, double tol, int& violating) {
  double nearest = kInfinity;
  violating = 0;
  for (std::size_t i = 0; i < plan.uavs.size(); ++i) {
    for (std::size_t j = i + 1; j < plan.uavs.size(); ++j) {
      double pair = kInfinity;
      const auto& a = plan.uavs[i].samples;
      const auto& b = plan.uavs[j].samples;
      for (std::size_t k = 0; k + 1 < a.size(); ++k) {
        const auto rel =
            HermiteSegment::between(a[k], a[k + 1]).minus(HermiteSegment::between(b[k], b[k + 1]));
        pair = std::min(pair, min_norm(rel, Vec3::Zero(), tol).value);
      }
      nearest = std::min(nearest, pair);
      violating += pair < 1.0 ? 1 : 0;
    }
  }
  return nearest;
}

TEST(OracleBroadPhase, MinimaAndVerdictsEqualEveryPairsOnDenseSparseLatticeAndMixedFleets) {
  std::mt19937_64 rng(test::seed() + 91);
  for (int fleet = 0; fleet < 16; ++fleet) {
    const int n = 2 + static_cast<int>(rng() % (fleet < 8 ? 119 : 299));
    // Dense: about one UAV per 300 m³ (near pairs); sparse: the cube grows with n so that
    // neighbours keep tens of metres apart (nothing within the cutoff). Every fourth fleet is a
    // lattice, and every third has a few sprinters.
    const double size = fleet % 2 == 0 ? std::cbrt(300.0 * n) : 150.0 * std::cbrt(n);
    const bool lattice = fleet % 4 == 1 || fleet % 4 == 2;
    const int sprinters = fleet % 3 == 0 ? 1 + static_cast<int>(rng() % 3) : 0;
    const auto [sc, plan] = random_fleet(rng, n, size, lattice, sprinters);
    const CheckReport r = check_plan(plan, sc);
    int violating = 0;
    const double reference = all_pairs_minimum(plan, CheckOptions{}.geometry_tolerance, violating);
    EXPECT_NEAR(r.min_separation, reference, 2 * CheckOptions{}.geometry_tolerance)
        << n << " UAVs in " << size << " m, lattice " << lattice << ", sprinters " << sprinters;
    EXPECT_EQ(r.count(ViolationKind::kSeparation), violating)
        << n << " UAVs in " << size << " m, lattice " << lattice << ", sprinters " << sprinters;
  }
}

}  // namespace
}  // namespace tau4d
