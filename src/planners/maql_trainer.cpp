#include "tau4d/planners/maql_trainer.hpp"

#include <algorithm>
#include <cmath>

#include "tau4d/guidance/itaug_axis.hpp"

namespace tau4d {

MaqlExploration::MaqlExploration(const MaqlConfig& c, Rng& rng, double progress) : rng_(rng) {
  const double p = std::clamp(progress, 0.0, 1.0);
  explore_ = c.explore_start * std::pow(c.explore_end / c.explore_start, p);
  noise_ = c.noise_start * std::pow(c.noise_end / c.noise_start, p);
}

std::pair<std::size_t, Vec3> MaqlExploration::choose(const WireSet& wires) {
  const double n = static_cast<double>(wires.pi.size());
  const double draw = uniform01(rng_);
  double acc = 0.0;
  std::size_t m = wires.pi.size() - 1;
  for (std::size_t w = 0; w < wires.pi.size(); ++w) {
    acc += (1.0 - explore_) * wires.pi[w] + explore_ / n;
    if (draw < acc) {
      m = w;
      break;
    }
  }
  Vec3 u = wires.u[m];
  for (int a = 0; a < 3; ++a) u[a] = std::clamp(u[a] + noise_ * normal01(rng_), -1.0, 1.0);
  return {m, u};
}

double MaqlTrainer::potential(const SimulationView& view, std::size_t i) const {
  if (!model_.config.distance_shaping) return 0.0;
  const UavView& u = view.uavs[i];
  return view.config->cost.length * (u.goal.position - u.state.position).norm() /
         model_.config.reward_scale;
}

void MaqlTrainer::close(const SimulationView& view, std::size_t i, const Eigen::VectorXd& s) {
  if (pending_.size() < view.uavs.size()) pending_.resize(view.uavs.size());
  Pending& p = pending_[i];
  if (!p.open || !p.rewarded) return;
  // r' = r + γΦ(s') − Φ(s) with Φ = −(distance to go): the potentials enter with that sign.
  const double shaped =
      p.reward - model_.config.learner.discount * potential(view, i) + p.potential;
  model_.agents[p.network].learn(p.state, p.action, shaped, &s);
}

void MaqlTrainer::open(const SimulationView& view, std::size_t i, Eigen::VectorXd s, const Vec3& k,
                       std::size_t network) {
  // The executed action: the per-axis feasibility cap of the current state applies.
  const UavView& uv = view.uavs[i];
  const double t_go = uv.goal.time - view.time;
  Vec3 executed;
  for (int a = 0; a < 3; ++a) {
    const double rho = uv.goal.position[a] - uv.state.position[a] - uv.goal.velocity[a] * t_go;
    const double dv = uv.goal.velocity[a] - uv.state.velocity[a];
    const AxisLaw law = classify_axis(rho, dv, t_go, k[a], view.config->guard);
    executed[a] = model_.config.u_of(law.k);
  }
  Pending& p = pending_[i];
  p.open = true;
  p.rewarded = false;
  p.state = std::move(s);
  p.action = executed;
  p.potential = potential(view, i);
  p.network = network;
}

void MaqlTrainer::observe(std::size_t uav, double step_cost, bool leg_done) {
  if (uav >= pending_.size()) return;
  Pending& p = pending_[uav];
  if (!p.open) return;
  p.reward = -step_cost / model_.config.reward_scale;
  p.rewarded = true;
  if (leg_done) {
    model_.agents[p.network].learn(p.state, p.action, p.reward + p.potential,
                                   nullptr);  // Φ(end) = 0
    p.open = false;
  }
}

}  // namespace tau4d
