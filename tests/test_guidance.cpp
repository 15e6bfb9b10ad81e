// Property tests of the I-tau-G closed form (docs/ALGORITHMS.md §1.6): boundary values,
// derivatives, time consistency, extrema, the feedback law and the edge cases k → 0.5, ρ → 0, a =
// −1, a → −2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "property.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/guidance/feedback_law.hpp"
#include "tau4d/guidance/itaug_axis.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/guidance/terminal_polynomial.hpp"

namespace tau4d {
namespace {

struct AxisCase {
  double x0, v0, xT, vT, T, k;
};

AxisCase random_case(Rng& rng) {
  AxisCase c;
  c.T = uniform(rng, 5.0, 30.0);
  c.k = uniform(rng, 0.05, 0.49);
  c.x0 = uniform(rng, -20.0, 20.0);
  c.xT = uniform(rng, -20.0, 20.0);
  c.v0 = uniform(rng, -3.0, 3.0);
  c.vT = uniform(rng, -3.0, 3.0);
  return c;
}

std::string describe(const AxisCase& c, long i) {
  return "case " + std::to_string(i) + " seed " + std::to_string(test::seed()) +
         ": x0=" + std::to_string(c.x0) + " v0=" + std::to_string(c.v0) +
         " xT=" + std::to_string(c.xT) + " vT=" + std::to_string(c.vT) +
         " T=" + std::to_string(c.T) + " k=" + std::to_string(c.k);
}

double rel_err(double got, double want, double scale) {
  return std::abs(got - want) / std::max(1.0, scale);
}

TEST(ItaugAxis, BoundaryValuesOnRandomCases) {
  Rng rng(mix_seed(test::seed(), 1));
  long itaug = 0, hermite = 0, capped = 0;
  for (long i = 0; i < test::cases(); ++i) {
    const AxisCase c = random_case(rng);
    const ItaugAxis axis(c.x0, c.v0, c.xT, c.vT, c.T, c.k);
    (axis.mode() == AxisMode::kHermite ? hermite : itaug)++;
    capped += axis.k_was_capped();
    const AxisSample s0 = axis.evaluate(0.0), s1 = axis.evaluate(c.T);
    const double scale = std::abs(c.x0) + std::abs(c.xT) + c.T * (std::abs(c.v0) + std::abs(c.vT));
    ASSERT_LE(rel_err(s0.position, c.x0, scale), 1e-9) << describe(c, i);
    ASSERT_LE(rel_err(s0.velocity, c.v0, scale / c.T), 1e-9) << describe(c, i);
    ASSERT_LE(rel_err(s1.position, c.xT, scale), 1e-9) << describe(c, i);
    ASSERT_LE(rel_err(s1.velocity, c.vT, scale / c.T), 1e-9) << describe(c, i);
    if (axis.mode() == AxisMode::kItaug) {
      ASSERT_GE(axis.a(), -2.0) << describe(c, i);
      ASSERT_LE(axis.k(), c.k) << describe(c, i);
      ASSERT_GT(axis.k(), 0.0) << describe(c, i);
      ASSERT_NEAR(s1.acceleration, 0.0, 1e-9) << describe(c, i);  // k < 0.5
    }
  }
  EXPECT_GT(itaug, test::cases() / 2);  // the suite really exercises the closed form
  EXPECT_GT(capped, 0);
  EXPECT_GT(hermite, 0);
}

TEST(ItaugAxis, DerivativesMatchFiniteDifferences) {
  Rng rng(mix_seed(test::seed(), 2));
  for (long i = 0; i < test::cases(); ++i) {
    const AxisCase c = random_case(rng);
    const ItaugAxis axis(c.x0, c.v0, c.xT, c.vT, c.T, c.k);
    const double tau = uniform(rng, 0.05, 0.95) * c.T;
    const double h = 1e-5 * c.T;
    const AxisSample s = axis.evaluate(tau), sp = axis.evaluate(tau + h),
                     sm = axis.evaluate(tau - h);
    const double v_fd = (sp.position - sm.position) / (2 * h);
    const double a_fd = (sp.velocity - sm.velocity) / (2 * h);
    const double j_fd = (sp.acceleration - sm.acceleration) / (2 * h);
    const double vscale = std::abs(s.velocity) + std::abs(c.v0) + std::abs(c.vT) + 1.0;
    const double ascale = std::abs(s.acceleration) + vscale / c.T;
    const double jscale = std::abs(axis.jerk(tau)) + ascale / c.T;
    ASSERT_LE(std::abs(v_fd - s.velocity) / vscale, 1e-6) << describe(c, i) << " tau=" << tau;
    ASSERT_LE(std::abs(a_fd - s.acceleration) / ascale, 1e-5) << describe(c, i) << " tau=" << tau;
    ASSERT_LE(std::abs(j_fd - axis.jerk(tau)) / jscale, 1e-4) << describe(c, i) << " tau=" << tau;
    ASSERT_NEAR(axis.velocity(tau), s.velocity, 1e-12 * vscale);
  }
}

TEST(ItaugAxis, ReplanningFromTheTrajectoryIsTimeConsistent) {
  Rng rng(mix_seed(test::seed(), 3));
  long checked = 0;
  for (long i = 0; i < test::cases(); ++i) {
    const AxisCase c = random_case(rng);
    const ItaugAxis axis(c.x0, c.v0, c.xT, c.vT, c.T, c.k);
    if (axis.mode() != AxisMode::kItaug) continue;
    const double t1 = uniform(rng, 0.0, 0.9) * c.T;
    const AxisSample s1 = axis.evaluate(t1);
    const ItaugAxis again(s1.position, s1.velocity, c.xT, c.vT, c.T - t1, axis.k());
    // Recomputing the gap from positions cancels catastrophically once e is tiny (§1.3 item 7):
    // check where the replanned gap is well conditioned.
    if (std::abs(axis.rho()) > 0 && std::abs(again.rho()) < 1e-4 * std::abs(axis.rho())) continue;
    if (again.mode() != AxisMode::kItaug) continue;  // the replan's own degeneracy guard fired
    ++checked;
    const double scale = std::abs(c.x0) + std::abs(c.xT) + c.T * (std::abs(c.v0) + std::abs(c.vT));
    for (const double f : {0.1, 0.37, 0.5, 0.81, 1.0}) {
      const double tau = f * (c.T - t1);
      const AxisSample a = axis.evaluate(t1 + tau), b = again.evaluate(tau);
      ASSERT_LE(std::abs(a.position - b.position) / std::max(1.0, scale), 1e-9) << describe(c, i);
      ASSERT_LE(std::abs(a.velocity - b.velocity) / std::max(1.0, scale / c.T), 1e-9)
          << describe(c, i);
    }
  }
  EXPECT_GT(checked, test::cases() / 2);
}

TEST(ItaugAxis, ExtremaMatchADenseGrid) {
  Rng rng(mix_seed(test::seed(), 4));
  const long n = std::max(100L, test::cases() / 20);
  for (long i = 0; i < n; ++i) {
    const AxisCase c = random_case(rng);
    const ItaugAxis axis(c.x0, c.v0, c.xT, c.vT, c.T, c.k);
    double vmax = 0.0, amax = 0.0;
    constexpr int kGrid = 4001;
    for (int g = 0; g < kGrid; ++g) {
      const AxisSample s = axis.evaluate(c.T * g / (kGrid - 1));
      vmax = std::max(vmax, std::abs(s.velocity));
      amax = std::max(amax, std::abs(s.acceleration));
    }
    // Exact extrema: never below the grid, and above it only by what the grid misses.
    ASSERT_GE(axis.max_abs_velocity(), vmax * (1 - 1e-12)) << describe(c, i);
    ASSERT_LE(axis.max_abs_velocity(), vmax * (1 + 1e-5) + 1e-12) << describe(c, i);
    ASSERT_GE(axis.max_abs_acceleration(), amax * (1 - 1e-12)) << describe(c, i);
    ASSERT_LE(axis.max_abs_acceleration(), amax * (1 + 1e-3) + 1e-12) << describe(c, i);
  }
}

TEST(ItaugTrajectory, SpeedMaximumMatchesADenseGrid) {
  Rng rng(mix_seed(test::seed(), 5));
  const long n = std::max(100L, test::cases() / 50);
  for (long i = 0; i < n; ++i) {
    KinematicState start;
    start.time = uniform(rng, -5.0, 5.0);
    Waypoint goal;
    goal.time = start.time + uniform(rng, 5.0, 30.0);
    for (int a = 0; a < 3; ++a) {
      start.position[a] = uniform(rng, 0, 25);
      start.velocity[a] = uniform(rng, -2, 2);
      goal.position[a] = uniform(rng, 0, 25);
      goal.velocity[a] = uniform(rng, -1, 1);
    }
    const Vec3 k(uniform(rng, 0.05, 0.45), uniform(rng, 0.05, 0.45), uniform(rng, 0.05, 0.45));
    const ItaugTrajectory traj(start, goal, k);
    double grid = 0.0;
    for (int g = 0; g <= 20000; ++g) {
      grid =
          std::max(grid, traj.velocity(start.time + (goal.time - start.time) * g / 20000.0).norm());
    }
    const double exact = traj.speed_max();
    ASSERT_GE(exact, grid * (1 - 1e-6)) << "case " << i;
    ASSERT_LE(exact, grid * (1 + 1e-6)) << "case " << i;
    ASSERT_GE(traj.speed_bound(), exact * (1 - 1e-12));
    EXPECT_EQ(traj.speed_within(exact * 1.001), true);
    EXPECT_EQ(traj.speed_within(exact * 0.999), false);
    // The acceleration's fast check answers as its search does.
    const double a_max = traj.acceleration_max();
    ASSERT_GE(traj.acceleration_bound(), a_max * (1 - 1e-12));
    EXPECT_EQ(traj.acceleration_within(a_max * 1.001), true);
    EXPECT_EQ(traj.acceleration_within(a_max * 0.999), false);
  }
}

TEST(FeedbackLaw, EqualsTheClosedFormAcceleration) {
  Rng rng(mix_seed(test::seed(), 6));
  long checked = 0;
  for (long i = 0; i < test::cases(); ++i) {
    const AxisCase c = random_case(rng);
    const ItaugAxis axis(c.x0, c.v0, c.xT, c.vT, c.T, c.k);
    if (axis.mode() != AxisMode::kItaug) continue;
    const double tau = uniform(rng, 0.0, 0.9) * c.T;
    const AxisSample s = axis.evaluate(tau);
    const ItaugAxis again(s.position, s.velocity, c.xT, c.vT, c.T - tau, axis.k());
    if (again.mode() != AxisMode::kItaug) continue;
    ++checked;
    const double cmd =
        feedback_acceleration(s.position, s.velocity, c.xT, c.vT, c.T - tau, axis.k());
    ASSERT_NEAR(cmd, s.acceleration, 1e-8 * (1.0 + std::abs(s.acceleration))) << describe(c, i);
  }
  EXPECT_GT(checked, test::cases() / 2);
}

TEST(ItaugAxis, EdgeCaseKNearOneHalf) {
  for (const double k : {0.5 - 1e-9, 0.5}) {
    const ItaugAxis axis(0.0, 0.0, 10.0, 0.0, 20.0, k);
    ASSERT_EQ(axis.mode(), AxisMode::kItaug);
    EXPECT_NEAR(axis.position(20.0), 10.0, 1e-12);
    EXPECT_NEAR(axis.velocity(20.0), 0.0, 1e-12);
    EXPECT_TRUE(std::isfinite(axis.acceleration(20.0)));
  }
  // k = 0.5: the terminal acceleration is finite but not zero (§1.3 item 1); dv = 0 gives
  // σ = 1 − s², e = ρσ², ë(T) = −ρ·8/T².
  const ItaugAxis half(0.0, 0.0, 10.0, 0.0, 20.0, 0.5);
  EXPECT_NEAR(half.acceleration(20.0), -10.0 * 8.0 / 400.0, 1e-12);
  // For k < 0.5 the terminal acceleration vanishes, slowly as k → 0.5 (§1.6 item 4).
  const ItaugAxis slow(0.0, 0.0, 10.0, 0.0, 20.0, 0.49);
  EXPECT_GT(std::abs(slow.acceleration(20.0 * (1 - 1e-6))),
            0.5 * std::abs(slow.acceleration(20.0 * (1 - 1e-2))));
}

TEST(ItaugAxis, EdgeCaseRhoToZero) {
  // ρ = 0 and Δẋ0 = 0: the trivial trajectory x = x_T + v_T(t − T).
  const ItaugAxis trivial(5.0 - 1.0 * 20.0, 1.0, 5.0, 1.0, 20.0, 0.3);
  EXPECT_EQ(trivial.mode(), AxisMode::kTrivial);
  EXPECT_DOUBLE_EQ(trivial.position(10.0), 5.0 - 10.0);
  EXPECT_DOUBLE_EQ(trivial.velocity(3.0), 1.0);
  // ρ = 0 with a velocity gap: no I-tau-G trajectory exists; the Hermite fallback still arrives.
  const ItaugAxis none(0.0, 0.0, 20.0, 1.0, 20.0, 0.3);
  EXPECT_EQ(none.mode(), AxisMode::kHermite);
  EXPECT_NEAR(none.position(20.0), 20.0, 1e-12);
  EXPECT_NEAR(none.velocity(20.0), 1.0, 1e-12);
  EXPECT_NEAR(none.velocity(0.0), 0.0, 1e-12);
  // ρ → 0 with an opening gap: a grows without bound; beyond the excursion guard it falls back.
  for (const double rho : {1.0, 0.1, 0.01, 1e-6}) {
    const ItaugAxis axis(0.0, 0.0, rho + 20.0, 1.0, 20.0, 0.4);
    EXPECT_NEAR(axis.position(20.0), rho + 20.0, 1e-9);
    EXPECT_NEAR(axis.velocity(20.0), 1.0, 1e-9);
    if (rho <= 0.1) {
      EXPECT_EQ(axis.mode(), AxisMode::kHermite);
    }
    EXPECT_LT(axis.max_abs_velocity(), 10.0);
  }
}

TEST(ItaugAxis, EdgeCaseAEqualsMinusOne) {
  // a = k·Δẋ0·T/ρ = −1: the seed's Eq. 5 divides by zero; σ = 1 − s stays finite.
  const double k = 0.3, T = 20.0, dv = 1.0;
  const double rho = -k * dv * T;  // a = −1
  const double v0 = -dv, xT = 0.0, vT = 0.0, x0 = xT - vT * T - rho;
  const ItaugAxis axis(x0, v0, xT, vT, T, k);
  ASSERT_EQ(axis.mode(), AxisMode::kItaug);
  EXPECT_NEAR(axis.a(), -1.0, 1e-15);
  for (const double s : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    EXPECT_NEAR(axis.position(s * T), xT - rho * std::pow(1.0 - s, 1.0 / k), 1e-12);
  }
  std::array<double, 4> times{};
  EXPECT_EQ(axis.velocity_candidate_times(times), 2);  // monotone velocity: ends only
}

TEST(ItaugAxis, EdgeCaseANearMinusTwoAndCap) {
  const double T = 20.0, k = 0.3;
  // Closing gap with a just above −2: valid without capping.
  const double dv = 1.0, rho = -k * dv * T / (2.0 - 1e-4);
  const ItaugAxis near(-rho, -dv, 0.0, 0.0, T, k);
  ASSERT_EQ(near.mode(), AxisMode::kItaug);
  EXPECT_FALSE(near.k_was_capped());
  EXPECT_NEAR(near.position(T), 0.0, 1e-12);
  // a = −3 at the requested k: capped to k_feas.
  const double rho3 = -k * dv * T / 3.0;
  const ItaugAxis capped(-rho3, -dv, 0.0, 0.0, T, k);
  ASSERT_EQ(capped.mode(), AxisMode::kItaug);
  EXPECT_TRUE(capped.k_was_capped());
  EXPECT_NEAR(capped.k(), (1 - 1e-6) * feasible_k_cap(rho3, dv, T), 1e-15);
  EXPECT_GE(capped.a(), -2.0);
  for (int g = 0; g <= 100; ++g) EXPECT_TRUE(std::isfinite(capped.position(T * g / 100.0)));
  EXPECT_NEAR(capped.position(T), 0.0, 1e-12);
  EXPECT_NEAR(capped.velocity(T), 0.0, 1e-12);
  // A gap closing far too fast (a < a_min) falls back to the cubic.
  const ItaugAxis fast(-rho3 / 10.0, -dv, 0.0, 0.0, T, k);
  EXPECT_EQ(fast.mode(), AxisMode::kHermite);
}

TEST(ItaugTrajectory, ThreeAxesArriveTogether) {
  KinematicState start;
  start.time = 3.0;
  start.position = {1, 2, 3};
  start.velocity = {0.5, -0.2, 0};
  const Waypoint goal{23.0, {14, 15, 16}, {1, 0, 0}};
  const ItaugTrajectory traj(start, goal, Vec3(0.3, 0.25, 0.4));
  const KinematicState end = traj.evaluate(23.0);
  EXPECT_LE((end.position - goal.position).norm(), 1e-12);
  EXPECT_LE((end.velocity - goal.velocity).norm(), 1e-12);
  EXPECT_LE((traj.evaluate(3.0).position - start.position).norm(), 1e-12);
  EXPECT_EQ(traj.fallback_axes(), 0);
}

}  // namespace
}  // namespace tau4d

namespace tau4d {
namespace {

struct TerminalCase {
  KinematicState start;
  Waypoint goal;
};

TerminalCase random_terminal_case(Rng& rng) {
  TerminalCase c;
  c.start.time = uniform(rng, 0.0, 20.0);
  c.start.position = uniform_vec3(rng, -5.0, 5.0);
  c.start.velocity = uniform_vec3(rng, -4.0, 4.0);
  c.start.acceleration = uniform_vec3(rng, -8.0, 8.0);
  c.goal.time = c.start.time + uniform(rng, 0.05, 3.0);
  c.goal.position = uniform_vec3(rng, -5.0, 5.0);
  c.goal.velocity = uniform_vec3(rng, -2.0, 2.0);
  return c;
}

TEST(TerminalPolynomial, StartsAtTheVehiclesStateAndLandsWithZeroAccelerationAndJerk) {
  Rng rng(mix_seed(test::seed(), 40));
  for (long i = 0; i < test::cases(); ++i) {
    const TerminalCase c = random_terminal_case(rng);
    const TerminalPolynomial poly(c.start, c.goal);
    const double T = c.goal.time - c.start.time;
    const KinematicState s0 = poly.evaluate(c.start.time), s1 = poly.evaluate(c.goal.time);
    const double scale = 1.0 / (T * T * T);  // the coefficients grow like 1/T³
    ASSERT_LE((s0.position - c.start.position).norm(), 1e-12) << i;
    ASSERT_LE((s0.velocity - c.start.velocity).norm(), 1e-12) << i;
    ASSERT_LE((s0.acceleration - c.start.acceleration).norm(), 1e-12) << i;
    ASSERT_LE((s1.position - c.goal.position).norm(), 1e-9 * std::max(1.0, scale)) << i;
    ASSERT_LE((s1.velocity - c.goal.velocity).norm(), 1e-9 * std::max(1.0, scale)) << i;
    ASSERT_LE(s1.acceleration.norm(), 1e-9 * std::max(1.0, scale)) << i;
    ASSERT_LE(poly.jerk(c.goal.time).norm(), 1e-9 * std::max(1.0, scale / T)) << i;
  }
}

TEST(TerminalPolynomial, JerkMatchesTheAccelerationsSlopeAndStaysWithinItsBound) {
  Rng rng(mix_seed(test::seed(), 41));
  for (long i = 0; i < test::cases(); ++i) {
    const TerminalCase c = random_terminal_case(rng);
    const TerminalPolynomial poly(c.start, c.goal);
    const double T = poly.duration(), h = 1e-6 * T;
    const double bound = poly.jerk_bound();
    double grid_max = 0.0;
    for (int g = 1; g < 200; ++g) {
      const double t = c.start.time + T * g / 200.0;
      const Vec3 slope =
          (poly.evaluate(t + h).acceleration - poly.evaluate(t - h).acceleration) / (2.0 * h);
      ASSERT_LE((slope - poly.jerk(t)).norm(), 1e-5 * std::max(1.0, poly.jerk(t).norm())) << i;
      grid_max = std::max(grid_max, poly.jerk(t).norm());
    }
    ASSERT_GE(bound, grid_max * (1.0 - 1e-12)) << i;
    ASSERT_LE(bound, std::sqrt(3.0) * grid_max * 1.05 + 1e-9) << i;  // a bound, not a guess
  }
}

TEST(TerminalPolynomial, RemadeFromItsOwnStateItIsTheSameCurve) {
  Rng rng(mix_seed(test::seed(), 42));
  for (long i = 0; i < test::cases(); ++i) {
    const TerminalCase c = random_terminal_case(rng);
    const TerminalPolynomial poly(c.start, c.goal);
    const double t_mid = c.start.time + uniform(rng, 0.1, 0.9) * poly.duration();
    const TerminalPolynomial again(poly.evaluate(t_mid), c.goal);
    for (int g = 0; g <= 10; ++g) {
      const double t = t_mid + (c.goal.time - t_mid) * g / 10.0;
      const double scale = std::max(1.0, poly.jerk_bound());
      ASSERT_LE((again.evaluate(t).position - poly.evaluate(t).position).norm(), 1e-9 * scale) << i;
      ASSERT_LE((again.evaluate(t).acceleration - poly.evaluate(t).acceleration).norm(),
                1e-9 * scale)
          << i;
    }
  }
}

}  // namespace
}  // namespace tau4d
