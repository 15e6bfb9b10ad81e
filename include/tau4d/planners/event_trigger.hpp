#pragma once
/// The event trigger of the learned policy (docs/ALGORITHMS.md §5.10): between its decisions a UAV
/// asks for a new one only when something it planned against has changed — a conflict predicted
/// between its plan and a neighbour's broadcast plan, its repulsion becoming active, or a
/// neighbour's plan moved beyond a threshold. Checked every `check_interval`, never in the last
/// `quiet_time` of a leg (the terminal phase flies what was decided).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tau4d/guidance/itaug_trajectory.hpp"
#include "tau4d/learning/maql_model.hpp"
#include "tau4d/planners/candidate_plans.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

/// Which of the predicted neighbours a check is against.
enum class ForecastScope {
  kEveryNeighbour,
  kGivenWayTo,  ///< those the UAV gives way to (with give-way by index: the lower indices)
};

/// How far a plan keeps clear of the predicted neighbours.
enum class Clearance {
  kNone,           ///< it comes too close to one it gives way to
  kGivenWayTo,     ///< clear of those it gives way to, not of every neighbour
  kEveryNeighbour  ///< clear of them all
};

/// Broadcast plans of one instant sampled at the times a forecast asks for, kept for the other
/// UAVs that ask for the same plan at the same times: at an instant the UAVs that check or decide
/// share neighbours and, mostly, waypoint times. What another instant asked for is dropped.
class BroadcastSamples {
 public:
  /// UAV j's `plan` at `times` at the instant `now`: sampled here, or as an earlier request of
  /// this instant for the same plan and times sampled it (the same values).
  std::span<const Vec3> of(std::size_t uav, const ItaugTrajectory& plan,
                           std::span<const double> times, double now);

 private:
  struct Entry {
    ItaugTrajectory plan;
    std::vector<double> times;
    std::vector<Vec3> points;
  };
  struct Slot {  ///< one UAV's entries of the instant stamped
    std::uint64_t stamp = 0;
    std::size_t used = 0;
    std::vector<Entry> entries;
  };
  std::vector<Slot> slots_;
  double now_ = -1.0;
  std::uint64_t stamp_ = 0;
};

/// The neighbours' broadcast plans sampled at `samples` + 1 times from now to UAV i's waypoint
/// time: what one UAV predicts of the UAVs within R_c.
class NeighbourForecast {
 public:
  /// With `give_way_by_index` UAV i gives way only to the neighbours of a lower index, else to
  /// every neighbour. With `shared` the plans' samples come from (and go to) it. A neighbour
  /// whose leg starts now is left out: it decides at this instant, its plan is not known yet.
  void predict(const SimulationView& view, std::size_t uav, int samples,
               bool give_way_by_index = false, BroadcastSamples* shared = nullptr);
  /// The closest approach of `plan` to the predicted neighbours at those times, m (+∞ without
  /// neighbours); the first found below `enough` once one is (it is then no closer).
  [[nodiscard]] double separation(const ItaugTrajectory& plan, double enough = 0.0,
                                  ForecastScope scope = ForecastScope::kEveryNeighbour) const;
  /// Whether `plan` stays at least `distance` from every predicted neighbour (stops at the first
  /// time it does not).
  [[nodiscard]] bool keeps(const ItaugTrajectory& plan, double distance,
                           ForecastScope scope = ForecastScope::kEveryNeighbour) const;
  /// The same for the plan `samples` sample, taking its positions from them when they were taken
  /// at this forecast's times (the shield's obstacle check then shares them).
  [[nodiscard]] bool keeps(CandidatePlans& samples, double distance,
                           ForecastScope scope = ForecastScope::kEveryNeighbour) const;
  /// The widest scope whose neighbours the sampled plan keeps `distance` from, in one pass.
  [[nodiscard]] Clearance clearance(CandidatePlans& samples, double distance) const;
  [[nodiscard]] bool empty() const { return neighbours_ == 0; }
  [[nodiscard]] bool gives_way_to_every_neighbour() const { return given_way_ == neighbours_; }
  /// Whether a neighbour left out (its leg starts now) is one UAV i gives way to.
  [[nodiscard]] bool gives_way_to_a_deciding_neighbour() const { return deciding_given_way_; }
  /// 1 + the UAVs within R_c, those left out included: SimulationView::group_size at the instant.
  [[nodiscard]] int group_size() const { return group_size_; }

 private:
  std::size_t lower_bounds(std::size_t g, double moved, double threshold, std::size_t count) const;
  /// separation() with the plan's position at the g-th time given by `position_at(g)`.
  template <typename PositionAt>
  [[nodiscard]] double closest(PositionAt position_at, double enough, std::size_t count) const;
  /// The clearance with the plan's position at the g-th time given by `position_at(g)`: clear of
  /// the first `must` neighbours or kNone, and of the first `count` or kGivenWayTo.
  template <typename PositionAt>
  [[nodiscard]] Clearance clearance_of(PositionAt position_at, double distance, std::size_t must,
                                       std::size_t count) const;
  [[nodiscard]] Clearance clearance(CandidatePlans& samples, double distance, std::size_t must,
                                    std::size_t count) const;
  /// `plan`'s position at the g-th time of this forecast, as a function of g.
  [[nodiscard]] auto at_times(const ItaugTrajectory& plan) const {
    return [this, &plan](int g) { return plan.position(times_[static_cast<std::size_t>(g)]); };
  }
  /// The same for a plan of the forecasting UAV (its broadcast one, as the event check and the
  /// traffic input ask for): all times at once, from the shared samples where the others' forecasts
  /// of this instant sampled it at the same times, and into them for the next.
  [[nodiscard]] auto own_at_times(const ItaugTrajectory& plan) const {
    const std::span<const Vec3> at = shared_->of(uav_, plan, times_, now_);
    return [at](int g) { return at[static_cast<std::size_t>(g)]; };
  }
  [[nodiscard]] std::size_t count(ForecastScope scope) const {
    return scope == ForecastScope::kEveryNeighbour ? neighbours_ : given_way_;
  }

  std::vector<std::size_t> ids_;
  BroadcastSamples* shared_ = nullptr;  ///< predict's, when given
  std::size_t uav_ = 0;                 ///< the forecasting UAV
  double now_ = 0.0;
  std::vector<double> times_;
  std::vector<Vec3> points_;  ///< time-major: points_[g · neighbours + j]
  std::vector<double> steps_;  ///< ‖points_[g · neighbours + j] − the same at g − 1‖ (0 at g = 0)
  mutable std::vector<double> bound_;     ///< clearance_of's scratch, one per neighbour
  mutable std::vector<std::size_t> due_;  ///< lower_bounds' list of neighbours to measure
  /// The sample (from 1) and neighbour at which clearance_of last found a plan too close.
  mutable std::size_t hint_sample_ = 0, hint_neighbour_ = 0;
  std::size_t neighbours_ = 0;
  std::size_t given_way_ = 0;  ///< the first this many of ids_ (ascending) are given way to
  bool deciding_given_way_ = false;
  int group_size_ = 1;
};

class EventTrigger {
 public:
  explicit EventTrigger(const EventTriggerConfig& config = {}) : config_(config) {}
  [[nodiscard]] const EventTriggerConfig& config() const { return config_; }
  /// Whether UAV i should decide again now (polled at every sample).
  bool due(const SimulationView& view, std::size_t uav);
  /// Records what UAV i planned against when it decided (its neighbours' plans, its repulsion).
  void decided(const SimulationView& view, std::size_t uav);
  /// Decisions asked for by events so far.
  [[nodiscard]] int events() const { return events_; }
  /// The broadcast plans' samples of the current instant, shared by its checks and decisions.
  [[nodiscard]] BroadcastSamples& shared_samples() { return shared_; }
  /// The forecast `due` made for UAV i at the view's time, if it made one there (else null): the
  /// decision it asks for plans against the same neighbours' plans.
  [[nodiscard]] const NeighbourForecast* forecast_for(const SimulationView& view,
                                                      std::size_t uav) const;

 private:
  struct Memory {
    bool known = false;
    bool snapshot_due = false;  ///< take the neighbours' plans at the next sample
    double last_check = 0.0;
    bool repulsed = false;
    std::vector<std::size_t> neighbours;
    std::vector<ItaugTrajectory> neighbour_plans;
    NeighbourForecast forecast;  ///< the latest check's, made at forecast_time
    double forecast_time = -1.0;
  };
  Memory& memory_of(std::size_t uav);
  void snapshot(const SimulationView& view, std::size_t uav, Memory& m) const;
  [[nodiscard]] bool plans_moved(const SimulationView& view, const Memory& m, double until) const;

  EventTriggerConfig config_;
  std::vector<Memory> memory_;
  BroadcastSamples shared_;
  int events_ = 0;
};

}  // namespace tau4d
