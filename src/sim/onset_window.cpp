#include "tau4d/sim/onset_window.hpp"

#include <algorithm>

#include "tau4d/sim/simulation.hpp"

namespace tau4d {

OnsetWindow::OnsetWindow(double t, double t_go, const Vec3& from, const Vec3& to, double jerk,
                         const SmoothingConfig& config)
    : start_(t) {
  const double step = (to - from).norm();
  if (!(step > 1e-12) || !(t_go > 0.0) || !(jerk > 0.0)) return;
  const double longest = config.max_fraction * t_go;
  length_ = std::min(std::max(config.catch_up * step / jerk, config.min_time), longest);
}

bool smooth_onsets(const Scenario& scenario, const SimulationConfig& config) {
  return config.smoothing.enabled || scenario.j_max.has_value();
}

double onset_jerk(const Scenario& scenario, const SimulationConfig& config) {
  return scenario.j_max ? *scenario.j_max : config.smoothing.onset_jerk;
}

}  // namespace tau4d
