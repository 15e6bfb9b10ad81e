#pragma once
/// The tau-MAQL shield (docs/ALGORITHMS.md §5.9): of the candidates a decision could fly, the
/// first whose plan keeps v_max, a_max, v_min and the sensed obstacles' clearance, and in event
/// mode the first also clear of the neighbours' broadcast plans. The policy's wire comes first,
/// then the other wires by π, then a 3×3×3 grid of the action box.
#include <cstddef>
#include <functional>
#include <vector>

#include "tau4d/learning/maql_model.hpp"
#include "tau4d/learning/wfnnq_agent.hpp"
#include "tau4d/planners/candidate_plans.hpp"
#include "tau4d/planners/event_trigger.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

class MaqlShield {
 public:
  /// `config` (the model's) must outlive the shield.
  explicit MaqlShield(const MaqlConfig& config) : config_(config) {}

  /// The wire UAV `uav` flies of `wires`, where the policy chose `first`. `forecast` gives the
  /// neighbours' forecast in event mode (null in one-shot mode), asked for only when the
  /// limits are met somewhere; `current` is the action flown at a re-decision (null otherwise).
  /// A grid point replaces wire `first` in `wires` and `first` is returned.
  std::size_t shielded_wire(const SimulationView& view, std::size_t uav, WireSet& wires,
                            std::size_t first,
                            const std::function<const NeighbourForecast*()>& forecast,
                            const Vec3* current);

 private:
  /// A plan the shield may fly: an action and its wire (kGridPoint for a point of the grid).
  struct Candidate {
    Vec3 u;
    std::size_t wire;
    CandidatePlans::Entries entries{};  ///< its k per axis in the decision's candidate plans
  };
  static constexpr std::size_t kGridPoint = static_cast<std::size_t>(-1);
  struct SortKey {
    double distance, tie;
    std::size_t position;
  };

  /// The entries of action u's k per axis in the decision's candidate plans.
  [[nodiscard]] CandidatePlans::Entries entries_of(const Vec3& u);
  /// Whether the sampled plan keeps v_max, a_max, v_min and the sensed obstacles' clearance.
  [[nodiscard]] bool within_limits(const SimulationView& view, std::size_t uav,
                                   CandidatePlans& samples);
  [[nodiscard]] bool clear_of_obstacles(const SimulationView& view, std::size_t uav,
                                        CandidatePlans& samples);
  /// Whether UAV i is already nearer a sensed obstacle than the shield's clearance.
  [[nodiscard]] bool inside_obstacle_margin(const SimulationView& view, std::size_t uav) const;
  [[nodiscard]] static bool above_v_min(const Scenario& scenario, const ItaugTrajectory& plan);
  const std::vector<Candidate>& candidates(const WireSet& wires, const Candidate& policy,
                                           const Vec3* current);
  void nearest_first(std::vector<Candidate>& candidates, std::size_t from, const Vec3& anchor,
                     std::size_t tie_from, const Vec3& tie_anchor);
  /// The obstacles UAV i senses now (within R_avoid): the shield keeps its clearance of those.
  void sense_obstacles(const SimulationView& view, std::size_t uav);

  const MaqlConfig& config_;
  std::vector<Sphere> sensed_;         ///< the deciding UAV's sensed obstacles
  std::vector<Candidate> candidates_;  ///< in order
  std::vector<std::size_t> order_;     ///< wires by π
  std::vector<SortKey> keys_;          ///< nearest_first's
  std::vector<Candidate> sorted_;      ///< nearest_first's output
  CandidatePlans path_;                ///< the candidates' plans, sampled
  int obstacle_hint_ = 0;  ///< the segment where this decision's last candidate met a sphere
};

}  // namespace tau4d
