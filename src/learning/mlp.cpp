#include "tau4d/learning/mlp.hpp"

#include <cmath>

namespace tau4d {

void Mlp::Gradient::set_zero() {
  for (auto& w : weight) w.setZero();
  for (auto& b : bias) b.setZero();
}

Mlp::Mlp(const MlpShape& shape, Rng& rng) : shape_(shape) {
  std::vector<int> sizes{shape.inputs};
  sizes.insert(sizes.end(), shape.hidden.begin(), shape.hidden.end());
  sizes.push_back(shape.outputs);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double limit = std::sqrt(6.0 / (sizes[l] + sizes[l + 1]));
    Eigen::MatrixXd w(sizes[l + 1], sizes[l]);
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = uniform(rng, -limit, limit);
    }
    weight_.push_back(std::move(w));
    bias_.push_back(Eigen::VectorXd::Zero(sizes[l + 1]));
  }
}

Mlp::Workspace Mlp::make_workspace() const {
  Workspace ws;
  ws.activation.push_back(Eigen::VectorXd::Zero(shape_.inputs));
  for (const auto& w : weight_) {
    ws.activation.push_back(Eigen::VectorXd::Zero(w.rows()));
    ws.delta.push_back(Eigen::VectorXd::Zero(w.rows()));
  }
  return ws;
}

Mlp::Gradient Mlp::make_gradient() const {
  Gradient g;
  for (std::size_t l = 0; l < weight_.size(); ++l) {
    g.weight.push_back(Eigen::MatrixXd::Zero(weight_[l].rows(), weight_[l].cols()));
    g.bias.push_back(Eigen::VectorXd::Zero(bias_[l].size()));
  }
  return g;
}

const Eigen::VectorXd& Mlp::forward(const Eigen::VectorXd& x, Workspace& ws) const {
  ws.activation[0] = x;
  const std::size_t last = weight_.size() - 1;
  for (std::size_t l = 0; l <= last; ++l) {
    ws.activation[l + 1].noalias() = weight_[l] * ws.activation[l];
    ws.activation[l + 1] += bias_[l];
    if (l != last) ws.activation[l + 1] = ws.activation[l + 1].array().tanh();
  }
  return ws.activation.back();
}

void Mlp::backward(const Eigen::VectorXd& d_output, Workspace& ws, Gradient& grad) const {
  const std::size_t last = weight_.size() - 1;
  ws.delta[last] = d_output;
  for (std::size_t l = last + 1; l-- > 0;) {
    grad.weight[l].noalias() += ws.delta[l] * ws.activation[l].transpose();
    grad.bias[l] += ws.delta[l];
    if (l == 0) break;
    // Through tanh: d/dz tanh(z) = 1 − tanh².
    ws.delta[l - 1].noalias() = weight_[l].transpose() * ws.delta[l];
    ws.delta[l - 1].array() *= 1.0 - ws.activation[l].array().square();
  }
}

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (std::size_t l = 0; l < weight_.size(); ++l)
    n += static_cast<std::size_t>(weight_[l].size() + bias_[l].size());
  return n;
}

Adam::Adam(const Mlp& model, const Params& params)
    : params_(params), m_(model.make_gradient()), v_(model.make_gradient()) {}

void Adam::step(Mlp& model, const Mlp::Gradient& grad) {
  ++t_;
  const double b1 = params_.beta1, b2 = params_.beta2;
  const double c1 = 1.0 - std::pow(b1, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(b2, static_cast<double>(t_));
  const double lr = params_.learning_rate * std::sqrt(c2) / c1;
  for (std::size_t l = 0; l < grad.weight.size(); ++l) {
    m_.weight[l] = b1 * m_.weight[l] + (1 - b1) * grad.weight[l];
    v_.weight[l] = b2 * v_.weight[l] + (1 - b2) * grad.weight[l].cwiseAbs2();
    model.weights()[l].array() -=
        lr * m_.weight[l].array() / (v_.weight[l].array().sqrt() + params_.epsilon);
    m_.bias[l] = b1 * m_.bias[l] + (1 - b1) * grad.bias[l];
    v_.bias[l] = b2 * v_.bias[l] + (1 - b2) * grad.bias[l].cwiseAbs2();
    model.biases()[l].array() -=
        lr * m_.bias[l].array() / (v_.bias[l].array().sqrt() + params_.epsilon);
  }
}

}  // namespace tau4d
