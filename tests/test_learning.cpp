// Tests of the learning module: network gradients and Eq. 11 against finite differences,
// max_u Q = max f, the wire update, WoLF-PHC on games with known answers, and a WFNNQ bandit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "property.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/learning/mlp.hpp"
#include "tau4d/learning/wfnnq_agent.hpp"
#include "tau4d/learning/wire_fitting.hpp"
#include "tau4d/learning/wolf_phc.hpp"

namespace tau4d {
namespace {

TEST(Mlp, GradientMatchesFiniteDifferences) {
  Rng rng(mix_seed(test::seed(), 41));
  const Mlp net0(MlpShape{5, {7, 6}, 4}, rng);
  Eigen::VectorXd x(5), target(4);
  for (int i = 0; i < 5; ++i) x(i) = uniform(rng, -1, 1);
  for (int i = 0; i < 4; ++i) target(i) = uniform(rng, -1, 1);
  auto loss = [&](const Mlp& net) {
    auto ws = net.make_workspace();
    return 0.5 * (net.forward(x, ws) - target).squaredNorm();
  };
  Mlp net = net0;
  auto ws = net.make_workspace();
  auto grad = net.make_gradient();
  const Eigen::VectorXd out = net.forward(x, ws);
  net.backward(out - target, ws, grad);
  const double h = 1e-6;
  for (int l = 0; l < net.layers(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    for (Eigen::Index i = 0; i < net.weights()[L].rows(); ++i) {
      for (Eigen::Index j = 0; j < net.weights()[L].cols(); ++j) {
        Mlp plus = net0, minus = net0;
        plus.weights()[L](i, j) += h;
        minus.weights()[L](i, j) -= h;
        const double fd = (loss(plus) - loss(minus)) / (2 * h);
        ASSERT_NEAR(grad.weight[L](i, j), fd, 1e-7 * (1 + std::abs(fd)));
      }
      Mlp plus = net0, minus = net0;
      plus.biases()[L](i) += h;
      minus.biases()[L](i) -= h;
      ASSERT_NEAR(grad.bias[L](i), (loss(plus) - loss(minus)) / (2 * h), 1e-7);
    }
  }
}

TEST(Mlp, AdamReducesASimpleRegressionLoss) {
  Rng rng(3);
  Mlp net(MlpShape{2, {16}, 1}, rng);
  Adam adam(net, Adam::Params{1e-2});
  auto ws = net.make_workspace();
  auto grad = net.make_gradient();
  auto loss = [&]() {
    double sum = 0;
    for (int i = 0; i < 50; ++i) {
      Eigen::VectorXd x(2);
      x << -1 + 2.0 * i / 49, 0.5;
      const double y = std::sin(2 * x(0));
      sum += 0.5 * std::pow(net.forward(x, ws)(0) - y, 2);
    }
    return sum;
  };
  const double before = loss();
  for (int it = 0; it < 3000; ++it) {
    Eigen::VectorXd x(2);
    x << uniform(rng, -1, 1), 0.5;
    const double y = std::sin(2 * x(0));
    grad.set_zero();
    Eigen::VectorXd d(1);
    d(0) = net.forward(x, ws)(0) - y;
    net.backward(d, ws, grad);
    adam.step(net, grad);
  }
  EXPECT_LT(loss(), 0.02 * before);
}

struct WireCase {
  std::vector<Vec3> u;
  std::vector<double> f;
  Vec3 action;
  WireFitParams params;
};

WireCase random_wires(Rng& rng) {
  WireCase c;
  const int n = 2 + static_cast<int>(uniform_index(rng, 11));
  for (int m = 0; m < n; ++m) {
    c.u.emplace_back(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    c.f.push_back(uniform(rng, -2, 1));
  }
  c.action = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  const std::array<double, 4> cs{1e-3, 1e-2, 0.1, 1.0};
  c.params.smoothing = cs[uniform_index(rng, 4)];
  c.params.epsilon = uniform01(rng) < 0.5 ? 1e-4 : 1e-2;
  return c;
}

TEST(WireFitting, PartialDerivativesMatchFiniteDifferences) {
  Rng rng(mix_seed(test::seed(), 42));
  const long n = std::max(200L, test::cases() / 50);
  for (long i = 0; i < n; ++i) {
    WireCase c = random_wires(rng);
    std::vector<double> df(c.u.size());
    std::vector<Vec3> du(c.u.size());
    const double q = wire_q_gradient(c.u, c.f, c.action, c.params, df, du);
    ASSERT_NEAR(q, wire_q(c.u, c.f, c.action, c.params), 1e-12);
    // Finite differences hold f_max fixed, as Eq. 11 does: perturb a non-maximal wire's f.
    const auto imax =
        static_cast<std::size_t>(std::max_element(c.f.begin(), c.f.end()) - c.f.begin());
    const double h = 1e-6;
    for (std::size_t m = 0; m < c.u.size(); ++m) {
      for (int j = 0; j < 3; ++j) {
        WireCase p = c, q2 = c;
        p.u[m][j] += h;
        q2.u[m][j] -= h;
        const double fd =
            (wire_q(p.u, p.f, c.action, c.params) - wire_q(q2.u, q2.f, c.action, c.params)) /
            (2 * h);
        ASSERT_NEAR(du[m][j], fd, 1e-5 * (1 + std::abs(fd))) << "case " << i;
      }
      if (m == imax) continue;
      WireCase p = c, q2 = c;
      p.f[m] += h;
      q2.f[m] -= h;
      if (p.f[m] >= c.f[imax]) continue;
      const double fd =
          (wire_q(p.u, p.f, c.action, c.params) - wire_q(q2.u, q2.f, c.action, c.params)) / (2 * h);
      ASSERT_NEAR(df[m], fd, 1e-5 * (1 + std::abs(fd))) << "case " << i;
    }
  }
}

TEST(WireFitting, MaximumOverActionsIsTheBestWire) {
  Rng rng(mix_seed(test::seed(), 43));
  for (int i = 0; i < 500; ++i) {
    WireCase c = random_wires(rng);
    c.params.epsilon = 1e-6;
    c.params.smoothing = 0.01;
    const double fmax = *std::max_element(c.f.begin(), c.f.end());
    const auto m = static_cast<std::size_t>(std::max_element(c.f.begin(), c.f.end()) - c.f.begin());
    EXPECT_NEAR(wire_q(c.u, c.f, c.u[m], c.params), fmax, 1e-3 * (1 + std::abs(fmax)));
    for (int k = 0; k < 20; ++k) {
      const Vec3 u(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
      EXPECT_LE(wire_q(c.u, c.f, u, c.params), fmax + 1e-12);  // a convex combination
    }
  }
  // The spec's check: f_max = −1, c = 0.01, ε = 1e−6 gives Q(u*) ≈ −1.0000286 for its wires;
  // here: Q(u*) is within a few 1e−5 of f_max.
  std::vector<Vec3> u = {{0, 0, 0}, {0.5, 0.5, 0.5}, {-0.5, 0.2, 0.9}};
  std::vector<double> f = {-1.0, -1.5, -3.0};
  EXPECT_NEAR(wire_q(u, f, u[0], WireFitParams{0.01, 1e-6}), -1.0, 1e-4);
}

TEST(WireFitting, UpdateReachesTheTarget) {
  Rng rng(mix_seed(test::seed(), 44));
  for (int i = 0; i < 300; ++i) {
    WireCase c = random_wires(rng);
    const double q = wire_q(c.u, c.f, c.action, c.params);
    const double target = q + uniform(rng, -0.5, 0.5);
    const double residual =
        wire_update(c.u, c.f, c.action, target, c.params, WireUpdateParams{1.0, 50, 1e-6});
    EXPECT_LT(residual, 1e-3) << "case " << i;
    for (const Vec3& w : c.u) EXPECT_LE(w.cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST(WolfPhc, StepKeepsAProbabilityVector) {
  Rng rng(45);
  for (int i = 0; i < 1000; ++i) {
    const std::size_t n = 2 + uniform_index(rng, 8);
    std::vector<double> pi(n), avg(n), q(n);
    double s1 = 0, s2 = 0;
    for (std::size_t a = 0; a < n; ++a) {
      s1 += pi[a] = uniform01(rng);
      s2 += avg[a] = uniform01(rng);
      q[a] = uniform(rng, -1, 1);
    }
    for (std::size_t a = 0; a < n; ++a) pi[a] /= s1, avg[a] /= s2;
    WolfPhcParams p;
    p.delta0 = uniform(rng, 0.0, 1.0);
    wolf_phc_update(pi, avg, q, 1 + static_cast<long>(uniform_index(rng, 100)), p);
    double sum = 0;
    for (const double x : pi) {
      EXPECT_GE(x, 0.0);
      sum += x;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

/// Self-play of a two-player zero-sum matrix game with stateless Q-learners and WoLF-PHC (or
/// plain PHC, lose_ratio = 1). Returns the players' final policies and the largest distance of
/// player 1's policy from `nash` over the last fifth of the run.
struct GameRun {
  std::vector<double> p1, p2;
  double late_max_distance = 0.0;
};
GameRun self_play(const std::vector<std::vector<double>>& payoff1, std::vector<double> p1,
                  std::vector<double> p2, const std::vector<double>& nash, double lose_ratio,
                  long steps, double delta0 = 1e-4) {
  Rng rng(46);
  const std::size_t n = p1.size();
  std::vector<double> avg1 = p1, avg2 = p2, q1(n, 0.0), q2(n, 0.0);
  WolfPhcParams params;
  params.delta0 =
      delta0;  // 1e-4: δ_win = 1/(1e4 + t), as in docs/ALGORITHMS.md §4.1's sanity check
  params.delta_decay = 1e4;
  params.lose_ratio = lose_ratio;
  params.average_cap = 1e12;  // the original algorithm's per-state count
  GameRun run;
  auto draw = [&](const std::vector<double>& p) {  // with 5 % uniform exploration (§4.1 step 1)
    double r = uniform01(rng), acc = 0;
    for (std::size_t a = 0; a < n; ++a) {
      if (r < (acc += 0.95 * p[a] + 0.05 / static_cast<double>(n))) return a;
    }
    return n - 1;
  };
  for (long t = 1; t <= steps; ++t) {
    const std::size_t a = draw(p1), b = draw(p2);
    const double r1 = payoff1[a][b];
    const double alpha = 1.0 / (10.0 + static_cast<double>(t) / 1e4);
    q1[a] += alpha * (r1 - q1[a]);
    q2[b] += alpha * (-r1 - q2[b]);
    wolf_phc_update(p1, avg1, q1, t, params);
    wolf_phc_update(p2, avg2, q2, t, params);
    if (t > steps * 4 / 5) {
      double d = 0;
      for (std::size_t k = 0; k < n; ++k) d = std::max(d, std::abs(p1[k] - nash[k]));
      run.late_max_distance = std::max(run.late_max_distance, d);
    }
  }
  run.p1 = p1;
  run.p2 = p2;
  return run;
}

TEST(WolfPhc, MatchingPenniesConvergesToTheMixedEquilibrium) {
  const std::vector<std::vector<double>> pennies = {{1, -1}, {-1, 1}};
  const GameRun wolf = self_play(pennies, {0.9, 0.1}, {0.2, 0.8}, {0.5, 0.5}, 2.0, 1000000);
  EXPECT_NEAR(wolf.p1[0], 0.5, 0.1);
  EXPECT_NEAR(wolf.p2[0], 0.5, 0.1);
  EXPECT_LT(wolf.late_max_distance, 0.05);
  const GameRun phc = self_play(pennies, {0.9, 0.1}, {0.2, 0.8}, {0.5, 0.5}, 1.0, 1000000);
  // Plain PHC keeps cycling: late in the run it still strays far from (½, ½).
  EXPECT_GT(phc.late_max_distance, 2.0 * wolf.late_max_distance);
  EXPECT_GT(phc.late_max_distance, 0.1);
}

TEST(WolfPhc, RockPaperScissorsConvergesToTheUniformEquilibrium) {
  const std::vector<std::vector<double>> rps = {{0, -1, 1}, {1, 0, -1}, {-1, 1, 0}};
  const std::vector<double> third(3, 1.0 / 3.0);
  const GameRun wolf = self_play(rps, {0.6, 0.3, 0.1}, {0.1, 0.2, 0.7}, third, 2.0, 1000000);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(wolf.p1[static_cast<std::size_t>(a)], 1.0 / 3.0, 0.1);
    EXPECT_NEAR(wolf.p2[static_cast<std::size_t>(a)], 1.0 / 3.0, 0.1);
  }
  const GameRun phc = self_play(rps, {0.6, 0.3, 0.1}, {0.1, 0.2, 0.7}, third, 1.0, 1000000);
  EXPECT_GT(phc.late_max_distance, 2.0 * wolf.late_max_distance);
  EXPECT_LT(wolf.late_max_distance, 0.05);
}

TEST(Wfnnq, LearnsTheBestActionOfAContinuousBandit) {
  WfnnqConfig cfg;
  cfg.state_dim = 2;
  cfg.hidden = {16, 16};
  Rng rng(47);
  WfnnqAgent agent(cfg, rng);
  Eigen::VectorXd s(2);
  s << 0.3, -0.2;
  const Vec3 best(0.6, -0.4, 0.8);
  WireSet w;
  for (int it = 0; it < 4000; ++it) {
    agent.evaluate(s, w);
    const std::size_t m =
        uniform01(rng) < 0.2 ? uniform_index(rng, w.u.size()) : WfnnqAgent::greedy_wire(w);
    Vec3 u = w.u[m];
    for (int a = 0; a < 3; ++a) u[a] = std::clamp(u[a] + 0.1 * normal01(rng), -1.0, 1.0);
    agent.learn(s, u, -(u - best).squaredNorm(), nullptr);
  }
  agent.evaluate(s, w);
  const std::size_t g = WfnnqAgent::greedy_wire(w);
  EXPECT_LT((w.u[g] - best).norm(), 0.2) << w.u[g].transpose();
  EXPECT_GT(w.pi[g], 0.5);
}

}  // namespace
}  // namespace tau4d
