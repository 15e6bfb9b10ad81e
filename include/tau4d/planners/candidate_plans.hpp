#pragma once
/// The shield's candidate plans of one decision: one start state and one waypoint, plans that
/// differ only in their k per axis, sampled at evenly spaced times. An axis planned with one k is
/// planned once and sampled once (on first use, at any time) for every candidate that has that
/// k on that axis, and the shield's obstacle and neighbour checks share the samples.
#include <array>
#include <cmath>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/guidance/itaug_trajectory.hpp"

namespace tau4d {

class CandidatePlans {
 public:
  /// Starts a decision: candidates from `start` to `goal`, sampled at `intervals` + 1 times from
  /// the start to the waypoint time. Keeps the storage of the previous decision's.
  void reset(const KinematicState& start, const Waypoint& goal, const DegeneracyGuard& guard,
             int intervals);
  /// Per axis, an entry of this decision's coefficients (from entry()).
  using Entries = std::array<std::size_t, 3>;
  /// The entry of `axis` with coefficient k: a new one (planned when first selected) unless a
  /// candidate of this decision asked for that k before. Entries last until reset.
  [[nodiscard]] std::size_t entry(int axis, double k);
  /// A new entry of `axis` with coefficient k (planned when first selected), whether or not
  /// another has that k: for candidates known to differ, without looking.
  [[nodiscard]] std::size_t add(int axis, double k);
  /// Makes the candidate with these entries the current one.
  void select(const Entries& entries);
  /// Makes the candidate with coefficients `k` the current one.
  void select(const CouplingCoefficients& k);
  /// The current candidate's plan: ItaugTrajectory(start, goal, k, guard) (made on first use).
  [[nodiscard]] const ItaugTrajectory& plan();
  [[nodiscard]] int intervals() const { return intervals_; }
  /// The g-th time, s (g = 0 … intervals).
  [[nodiscard]] double time(int g) const { return times_[static_cast<std::size_t>(g)]; }
  /// The current candidate's position at time(g), as plan().position(time(g)).
  [[nodiscard]] Vec3 position(int g) {
    return {sample(*current_[0], g), sample(*current_[1], g), sample(*current_[2], g)};
  }

 private:
  struct Axis {
    double k = 0.0;                ///< as requested
    bool planned = false;          ///< law and position made for this decision
    ItaugAxis law;                 ///< planned with it
    std::vector<double> position;  ///< its samples at time(g), NaN until computed
  };
  /// Axis `axis`'s sample g, computed on first use (inline: it is the checks' innermost step).
  [[nodiscard]] double sample(Axis& axis, int g) const {
    double& position = axis.position[static_cast<std::size_t>(g)];
    if (std::isnan(position)) position = axis.law.position(taus_[static_cast<std::size_t>(g)]);
    return position;
  }

  KinematicState start_;
  Waypoint goal_;
  DegeneracyGuard guard_;
  int intervals_ = 1;
  std::vector<double> times_;              ///< time(g)
  std::vector<double> taus_;               ///< time(g) − the start time, as the plan takes it
  std::array<std::vector<Axis>, 3> axes_;  ///< per axis, the ks planned so far
  std::array<std::size_t, 3> used_{};      ///< entries of axes_ in use this decision
  std::array<Axis*, 3> current_{};  ///< the current candidate's entry per axis (set by select)
  ItaugTrajectory plan_;
  bool plan_made_ = false;
};

}  // namespace tau4d
