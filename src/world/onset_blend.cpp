#include "tau4d/world/onset_blend.hpp"

#include <algorithm>

#include "tau4d/world/simulation.hpp"

namespace tau4d {

OnsetBlend::OnsetBlend(double t, double t_go, const Vec3& from, const Vec3& to, double jerk_budget,
                       const SmoothingConfig& config)
    : start_(t), from_(from) {
  const double step = (to - from).norm();
  if (!(step > 1e-12) || !(t_go > 0.0)) return;
  const double longest = config.max_fraction * t_go;
  // w' peaks at 1.5/L: L = 2|Δa|/budget spends 3/4 of the budget on the blend itself and leaves
  // the rest to the law's own change while it is blended in.
  length_ = std::min(std::max(2.0 * step / jerk_budget, config.min_time), longest);
}

Vec3 OnsetBlend::apply(double t, const Vec3& law) const {
  if (!active(t)) return law;
  const double u = std::clamp((t - start_) / length_, 0.0, 1.0);
  const double w = u * u * (3.0 - 2.0 * u);
  return (1.0 - w) * from_ + w * law;
}

bool smooth_onsets(const Scenario& scenario, const SimulationConfig& config) {
  return config.smoothing.enabled || scenario.j_max.has_value();
}

double onset_jerk_budget(const Scenario& scenario, const SimulationConfig& config) {
  return scenario.j_max ? config.smoothing.jerk_share * *scenario.j_max
                        : config.smoothing.onset_jerk;
}

}  // namespace tau4d
