#pragma once
/// Smooth onsets and ends (docs/ALGORITHMS.md §1.8). Where the acceleration law changes (a
/// take-off, a new leg, a new k), the command does not step to the new law: for an onset window
/// after the change the UAV is integrated in closed loop and its command, the law plus the
/// repulsion, moves from the vehicle's acceleration a0 towards it no faster than the onset's jerk
/// J (j_max where the scenario sets it, else onset_jerk): within J·(t − t_s) of the acceleration
/// at the start t_s of each sample step (§1.9). The window lasts L = catch_up·|Δa|/J (within
/// [min_time, max_fraction·t_go]), |Δa| the step the law asked for: time to catch up with a law
/// that moves meanwhile. The law stays in closed loop (§1.5) throughout, so the arrival stays exact
/// in time, position and velocity, and the state feedback keeps acting while the command catches
/// up (a blend that held a0 for a while flew it open loop: a UAV pushed hard by the repulsion kept
/// that push after a new decision and ran away).
///
/// The terminal phase of a leg (the last max(terminal_time, terminal_fraction·leg) s) is flown on
/// the terminal polynomial (guidance/terminal_polynomial.hpp), which starts at the vehicle's
/// acceleration and needs no onset; the plan a UAV broadcasts there has k ≤ terminal_k.
#include <algorithm>

#include "tau4d/core/types.hpp"

namespace tau4d {

struct SmoothingConfig {
  bool enabled = false;        ///< smooth onsets; always on when the scenario sets j_max
  double onset_jerk = 5.0;     ///< m/s³, the onset's jerk when no j_max is set
  double jerk_share = 0.5;     ///< DRHO keeps the law's own jerk within (1 − share)·j_max
  double catch_up = 1.25;      ///< the onset window over the time |Δa|/J a static law would take
  double min_time = 0.1;       ///< s, the shortest onset window
  double max_fraction = 0.25;  ///< the longest window, as a fraction of the time to go
  double terminal_time = 1.0;  ///< s, the shortest terminal phase
  double terminal_fraction = 0.05;  ///< the terminal phase as a fraction of the leg, if longer
  double terminal_k = 0.25;         ///< the largest k of the terminal phase's broadcast plan
};

/// The length (s) of the terminal phase of a leg of `leg` s.
inline double terminal_phase(double leg, const SmoothingConfig& config) {
  return std::max(config.terminal_time, config.terminal_fraction * leg);
}

class OnsetWindow {
 public:
  OnsetWindow() = default;  ///< no window: the law as it is
  /// The window after a change of law at t with `t_go` to go, from the vehicle's acceleration
  /// `from` to the new law's `to`, for an onset jerk of `jerk` m/s³; none when they agree.
  OnsetWindow(double t, double t_go, const Vec3& from, const Vec3& to, double jerk,
              const SmoothingConfig& config);

  /// Whether the command is still catching up with the law at t.
  [[nodiscard]] bool active(double t) const { return length_ > 0.0 && t < start_ + length_; }
  [[nodiscard]] double length() const { return length_; }  ///< s, 0 when there is no window

 private:
  double start_ = 0.0, length_ = 0.0;
};

struct Scenario;
struct SimulationConfig;
/// Whether a run smooths its onsets: when asked for, and always when the scenario sets j_max (a
/// law whose acceleration steps cannot keep a jerk limit).
bool smooth_onsets(const Scenario& scenario, const SimulationConfig& config);
/// The onset's jerk, m/s³: j_max where the scenario sets it, else onset_jerk.
double onset_jerk(const Scenario& scenario, const SimulationConfig& config);

}  // namespace tau4d
