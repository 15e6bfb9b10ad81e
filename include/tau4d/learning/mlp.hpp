#pragma once
/// A small fully connected network on Eigen with a model/data split (Crocoddyl style): `Mlp` holds
/// the parameters and is shared; `Mlp::Workspace` holds one caller's activations, so a forward pass
/// allocates nothing after the workspace is made. Hidden layers use tanh, the output is linear.
#include <Eigen/Core>
#include <vector>

#include "tau4d/core/random.hpp"

namespace tau4d {

struct MlpShape {
  int inputs = 13;
  std::vector<int> hidden = {64, 64};
  int outputs = 54;
};

class Mlp {
 public:
  /// Per-call scratch: activations of every layer and the back-propagated errors.
  struct Workspace {
    std::vector<Eigen::VectorXd> activation;  // [0] = input, back() = output
    std::vector<Eigen::VectorXd> delta;
  };
  /// Gradient of a loss with respect to every parameter (same layout as the model).
  struct Gradient {
    std::vector<Eigen::MatrixXd> weight;
    std::vector<Eigen::VectorXd> bias;
    void set_zero();
  };

  Mlp() = default;
  /// Xavier-uniform weights, zero biases, from `rng`.
  Mlp(const MlpShape& shape, Rng& rng);

  [[nodiscard]] Workspace make_workspace() const;
  [[nodiscard]] Gradient make_gradient() const;

  /// Output for input x (x.size() == inputs); the result lives in `ws`.
  const Eigen::VectorXd& forward(const Eigen::VectorXd& x, Workspace& ws) const;
  /// Adds ∂L/∂θ to `grad`, given ∂L/∂output, for the input of the last forward() on `ws`.
  void backward(const Eigen::VectorXd& d_output, Workspace& ws, Gradient& grad) const;

  [[nodiscard]] const MlpShape& shape() const { return shape_; }
  [[nodiscard]] int layers() const { return static_cast<int>(weight_.size()); }
  std::vector<Eigen::MatrixXd>& weights() { return weight_; }
  std::vector<Eigen::VectorXd>& biases() { return bias_; }
  [[nodiscard]] const std::vector<Eigen::MatrixXd>& weights() const { return weight_; }
  [[nodiscard]] const std::vector<Eigen::VectorXd>& biases() const { return bias_; }
  /// Total number of parameters.
  [[nodiscard]] std::size_t parameter_count() const;

 private:
  MlpShape shape_;
  std::vector<Eigen::MatrixXd> weight_;  // weight_[l] maps layer l to layer l+1
  std::vector<Eigen::VectorXd> bias_;
};

/// Adam (Kingma & Ba) over an Mlp's parameters.
class Adam {
 public:
  struct Params {
    double learning_rate = 1e-3;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
  };
  Adam() = default;
  Adam(const Mlp& model, const Params& params);
  /// θ ← θ − lr·m̂/(√v̂ + ε) for the gradient `grad`.
  void step(Mlp& model, const Mlp::Gradient& grad);
  [[nodiscard]] long steps() const { return t_; }

 private:
  Params params_;
  Mlp::Gradient m_, v_;
  long t_ = 0;
};

}  // namespace tau4d
