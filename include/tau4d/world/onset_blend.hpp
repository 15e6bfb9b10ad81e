#pragma once
/// Smooth onsets and ends (docs/ALGORITHMS.md §1.8). Where the acceleration law changes (a
/// take-off, a new leg, a new k), the command does not step to the new law. It blends from the
/// vehicle's acceleration a0 to the law over L seconds,
///
///   a_cmd(t) = (1 − w)·a0 + w·a_law(t),   w = 3u² − 2u³,   u = (t − t0)/L,
///
/// with the law evaluated in closed loop (§1.5), so that the arrival stays exact in time,
/// position and velocity. The blend's own jerk w'·|a_law − a0| peaks at 1.5·|Δa|/L; L =
/// 2|Δa|/budget (within [min_time, max_fraction·t_go]) keeps it at 3/4 of the jerk budget, the rest
/// being left to the law's own change while it is blended in.
///
/// The law's own jerk grows without bound at the waypoint when k > 1/3 (it goes like σ^{1/k − 3}),
/// so in the terminal phase of a leg (the last max(terminal_time, terminal_fraction·leg) s) every
/// axis flies k ≤ terminal_k (0.25: its jerk falls to 0 at the waypoint), entered by a blend like
/// any other change of k.
#include <algorithm>

#include "tau4d/core/types.hpp"

namespace tau4d {

struct SmoothingConfig {
  bool enabled = false;        ///< smooth onsets; always on when the scenario sets j_max
  double onset_jerk = 5.0;     ///< m/s³, the blend's jerk budget when no j_max is set
  double jerk_share = 0.5;     ///< the share of j_max given to the blend (the law keeps the rest)
  double min_time = 0.1;       ///< s, the shortest blend
  double max_fraction = 0.25;  ///< the longest blend, as a fraction of the time to go
  double terminal_time = 1.0;  ///< s, the shortest terminal phase
  double terminal_fraction = 0.05;  ///< the terminal phase as a fraction of the leg, if longer
  double terminal_k = 0.25;         ///< the largest k of the terminal phase (≤ 1/3)
};

/// The length (s) of the terminal phase of a leg of `leg` s.
inline double terminal_phase(double leg, const SmoothingConfig& config) {
  return std::max(config.terminal_time, config.terminal_fraction * leg);
}

class OnsetBlend {
 public:
  OnsetBlend() = default;  ///< no blend: the law as it is
  /// The blend from `from` to `to` (the new law's acceleration at t) starting at t with `t_go`
  /// to go, within `jerk_budget` (m/s³) where the length bounds allow it; none when they agree.
  OnsetBlend(double t, double t_go, const Vec3& from, const Vec3& to, double jerk_budget,
             const SmoothingConfig& config);

  /// Whether the blend still shapes the command at t.
  [[nodiscard]] bool active(double t) const { return length_ > 0.0 && t < start_ + length_; }
  /// The command at t for the law's acceleration `law` (`law` itself outside the blend).
  [[nodiscard]] Vec3 apply(double t, const Vec3& law) const;
  [[nodiscard]] double length() const { return length_; }  ///< s, 0 when there is no blend

 private:
  double start_ = 0.0, length_ = 0.0;
  Vec3 from_ = Vec3::Zero();
};

struct Scenario;
struct SimulationConfig;
/// Whether a run blends its onsets: when asked for, and always when the scenario sets j_max (a
/// law whose acceleration steps cannot keep a jerk limit).
bool smooth_onsets(const Scenario& scenario, const SimulationConfig& config);
/// The blend's jerk budget, m/s³: jerk_share·j_max, or onset_jerk when no j_max is set.
double onset_jerk_budget(const Scenario& scenario, const SimulationConfig& config);

}  // namespace tau4d
