#include "tau4d/learning/wfnnq_agent.hpp"

#include <algorithm>
#include <cmath>

namespace tau4d {

namespace {
constexpr int kPerWire = 6;  // u (3), f, p (π), q (π̄)

/// P of docs/ALGORITHMS.md §4.3: clip to [π_min, 1], then normalise.
void to_policy(std::vector<double>& p, double pi_min) {
  double sum = 0.0;
  for (double& x : p) sum += (x = std::clamp(x, pi_min, 1.0));
  for (double& x : p) x /= sum;
}
}  // namespace

std::vector<int> wfnnq_layer_sizes(const WfnnqConfig& config) {
  std::vector<int> sizes{config.state_dim};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(config.wires * kPerWire);
  return sizes;
}

double wfnnq_parameters(const WfnnqConfig& config) {
  const std::vector<int> sizes = wfnnq_layer_sizes(config);
  double parameters = 0.0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) parameters += (sizes[l] + 1.0) * sizes[l + 1];
  return parameters;
}

WfnnqAgent::WfnnqAgent(const WfnnqConfig& config, Rng& init_rng) : config_(config) {
  const int n = config.wires;
  network_ = Mlp(MlpShape{config.state_dim, config.hidden, n * kPerWire}, init_rng);
  Eigen::MatrixXd& w = network_.weights().back();
  Eigen::VectorXd& b = network_.biases().back();
  for (int m = 0; m < n; ++m) {
    const int base = m * kPerWire;
    for (int j = 0; j < 3; ++j) {
      // Spread the wire actions over the box: a stratified draw in [−0.8, 0.8] per axis.
      const double cell = (m + uniform01(init_rng)) / n;
      const double target = -0.8 + 1.6 * cell;
      b(base + j) = std::atanh(target);
      w.row(base + j) *= 0.1;
    }
    w.row(base + 3) *= 0.1;  // f starts near 0
    b(base + 3) = 0.0;
    for (int j = 4; j < 6; ++j) {  // uniform π and π̄
      w.row(base + j).setZero();
      b(base + j) = 1.0 / n;
    }
  }
  // Shuffle the per-axis strata so that wires do not all lie on the diagonal.
  for (int j = 1; j < 3; ++j) {
    for (int m = n - 1; m > 0; --m) {
      const auto other =
          static_cast<int>(uniform_index(init_rng, static_cast<std::uint64_t>(m + 1)));
      std::swap(b(m * kPerWire + j), b(other * kPerWire + j));
    }
  }
  *this = WfnnqAgent(config, std::move(network_), 0);
}

WfnnqAgent::WfnnqAgent(const WfnnqConfig& config, Mlp network, long updates)
    : config_(config),
      network_(std::move(network)),
      updates_(updates),
      replay_rng_(mix_seed(static_cast<std::uint64_t>(network_.parameter_count()), 99)) {
  optimiser_ = Adam(network_, Adam::Params{config.learning_rate});
  workspace_ = network_.make_workspace();
  gradient_ = network_.make_gradient();
  d_output_ = Eigen::VectorXd::Zero(config.wires * kPerWire);
}

void WfnnqAgent::decode(const Eigen::VectorXd& out, WireSet& wires) const {
  const auto n = static_cast<std::size_t>(config_.wires);
  wires.u.resize(n);
  wires.f.resize(n);
  wires.pi.resize(n);
  wires.pi_average.resize(n);
  for (std::size_t m = 0; m < n; ++m) {
    const auto base = static_cast<Eigen::Index>(m * kPerWire);
    wires.u[m] = Vec3(std::tanh(out(base)), std::tanh(out(base + 1)), std::tanh(out(base + 2)));
    wires.f[m] = out(base + 3);
    wires.pi[m] = out(base + 4);
    wires.pi_average[m] = out(base + 5);
  }
  to_policy(wires.pi, config_.pi_min);
  to_policy(wires.pi_average, config_.pi_min);
}

void WfnnqAgent::evaluate(const Eigen::VectorXd& s, WireSet& out) { evaluate(s, workspace_, out); }

void WfnnqAgent::evaluate(const Eigen::VectorXd& s, Mlp::Workspace& workspace, WireSet& out) const {
  decode(network_.forward(s, workspace), out);
}

std::size_t WfnnqAgent::greedy_wire(const WireSet& wires) {
  std::size_t best = 0;
  for (std::size_t m = 1; m < wires.pi.size(); ++m) {
    if (wires.pi[m] > wires.pi[best] ||
        (wires.pi[m] == wires.pi[best] && wires.f[m] > wires.f[best]))
      best = m;
  }
  return best;
}

std::size_t WfnnqAgent::test_wire(const WireSet& wires) const {
  if (!config_.greedy_by_value) return greedy_wire(wires);
  return static_cast<std::size_t>(std::max_element(wires.f.begin(), wires.f.end()) -
                                  wires.f.begin());
}

void WfnnqAgent::learn(const Eigen::VectorXd& s, const Vec3& action, double reward,
                       const Eigen::VectorXd* next) {
  learn_one(s, action, reward, next, true);
  if (config_.replay_capacity <= 0) return;
  Transition t{s, next != nullptr ? *next : Eigen::VectorXd(), action, reward, next == nullptr};
  if (replay_.size() < static_cast<std::size_t>(config_.replay_capacity)) {
    replay_.push_back(std::move(t));
  } else {
    replay_[replay_next_] = std::move(t);
    replay_next_ = (replay_next_ + 1) % replay_.size();
  }
  for (int b = 0; b < config_.replay_batch && replay_.size() > 1; ++b) {
    const Transition& r = replay_[uniform_index(replay_rng_, replay_.size())];
    learn_one(r.state, r.action, r.reward, r.terminal ? nullptr : &r.next, false);
  }
}

void WfnnqAgent::learn_one(const Eigen::VectorXd& s, const Vec3& action, double reward,
                           const Eigen::VectorXd* next, bool policy_step) {
  double bootstrap = 0.0;
  if (next != nullptr) {
    evaluate(*next, next_wires_);
    bootstrap = *std::max_element(next_wires_.f.begin(), next_wires_.f.end());  // max_u Q = f_max
  }
  const Eigen::VectorXd& out = network_.forward(s, workspace_);  // workspace now holds s
  decode(out, wires_);
  const double q = wire_q(wires_.u, wires_.f, action, config_.fit);
  const double target = q + config_.q_rate * (reward + config_.discount * bootstrap - q);  // Eq. 10
  wire_update(wires_.u, wires_.f, action, target, config_.fit, config_.wire_update);       // Eq. 12
  if (policy_step) {
    ++updates_;
    wolf_phc_update(wires_.pi, wires_.pi_average, wires_.f, updates_, config_.wolf);  // Eqs. 14–16
  }

  // Train toward [u', f', π', π̄'] (MSE; u through its tanh).
  const double wp = config_.policy_loss_weight;
  for (std::size_t m = 0; m < wires_.u.size(); ++m) {
    const auto base = static_cast<Eigen::Index>(m * kPerWire);
    for (int j = 0; j < 3; ++j) {
      const double y = std::tanh(out(base + j));
      d_output_(base + j) = (y - wires_.u[m][j]) * (1.0 - y * y);
    }
    d_output_(base + 3) = out(base + 3) - wires_.f[m];
    d_output_(base + 4) = wp * (out(base + 4) - wires_.pi[m]);
    d_output_(base + 5) = wp * (out(base + 5) - wires_.pi_average[m]);
  }
  gradient_.set_zero();
  network_.backward(d_output_, workspace_, gradient_);
  optimiser_.step(network_, gradient_);
}

}  // namespace tau4d
