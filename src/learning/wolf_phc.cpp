#include "tau4d/learning/wolf_phc.hpp"

#include <algorithm>

namespace tau4d {

bool wolf_phc_update(std::span<double> pi, std::span<double> pi_average, std::span<const double> q,
                     long n, const WolfPhcParams& params) {
  const std::size_t actions = pi.size();
  const double count = std::min(static_cast<double>(std::max(n, 1L)), params.average_cap);
  for (std::size_t a = 0; a < actions; ++a) pi_average[a] += (pi[a] - pi_average[a]) / count;
  double value = 0.0, average_value = 0.0;
  for (std::size_t a = 0; a < actions; ++a) {
    value += pi[a] * q[a];
    average_value += pi_average[a] * q[a];
  }
  const bool winning = value > average_value;
  const double delta_win = params.delta0 / (1.0 + static_cast<double>(n) / params.delta_decay);
  const double delta = winning ? delta_win : params.lose_ratio * delta_win;
  if (actions < 2) return winning;
  const std::size_t greedy =
      static_cast<std::size_t>(std::max_element(q.begin(), q.end()) - q.begin());
  double moved = 0.0;
  for (std::size_t a = 0; a < actions; ++a) {
    if (a == greedy) continue;
    const double step = std::min(pi[a], delta / static_cast<double>(actions - 1));
    pi[a] -= step;
    moved += step;
  }
  pi[greedy] += moved;
  return winning;
}

}  // namespace tau4d
