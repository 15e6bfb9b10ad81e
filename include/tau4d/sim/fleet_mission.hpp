#pragma once
/// A mission flown by separate processes (docs/ALGORITHMS.md §5.9). Every process runs the
/// simulation's stages on the same global time grid, for its own UAV only; the other UAVs are
/// mirrors whose states come from their broadcasts, one per grid point. An `AgentMission` flies
/// one UAV; a `MissionRecorder` flies none and accounts every UAV from the broadcasts, which gives
/// the plan the fleet flew. Fed every broadcast of every round, the agents fly exactly the plan of
/// `simulate` (tested).
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tau4d/sim/broadcast.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

struct SimulationState;
struct GridPoint;

/// What agents and the recorder share: the grid, the state and the mirrors.
class MirroredMission {
 public:
  virtual ~MirroredMission();
  MirroredMission(const MirroredMission&) = delete;
  MirroredMission& operator=(const MirroredMission&) = delete;

  /// The grid point whose broadcasts are awaited next (1 … rounds() − 1).
  [[nodiscard]] std::size_t round() const { return point_; }
  [[nodiscard]] std::size_t rounds() const;
  [[nodiscard]] double time(std::size_t round) const;
  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }

 protected:
  MirroredMission(Scenario scenario, const SimulationConfig& config,
                  std::optional<std::size_t> own);
  /// The other UAVs at grid point round(): from their broadcast of this round when there is one,
  /// else predicted from their newest (from the mirror itself when never heard). `newest` is
  /// indexed by UAV. With `record`, the decisions they report are recorded too.
  void mirror(std::span<const std::optional<Broadcast>> newest, bool record);
  /// The stages from the Eq. 13 accounting of the step that ended at round() to the advance
  /// that reaches the next grid point (without decisions and advance when `fly` is false).
  void run_point(DecisionPolicy& policy, bool fly);

  Scenario scenario_;
  SimulationConfig config_;
  std::vector<GridPoint> grid_;
  std::unique_ptr<SimulationState> state_;
  std::optional<std::size_t> own_;
  std::size_t point_ = 0;
  bool done_ = false;
};

/// One UAV's decision loop and flight, fed the others' broadcasts round by round.
class AgentMission : public MirroredMission {
 public:
  /// UAV `uav` of `scenario` (valid, non-empty) under `config`, deciding with `policy` (which must
  /// outlive this object); flies up to the first round's grid point.
  AgentMission(Scenario scenario, const SimulationConfig& config, DecisionPolicy& policy,
               std::size_t uav);
  /// Its broadcast of round(): the state at that grid point, its k and plan, and the decision
  /// made at the previous grid point.
  [[nodiscard]] Broadcast broadcast() const;
  /// The others at round() (see mirror()); then it flies on to the next grid point.
  void next(std::span<const std::optional<Broadcast>> newest);
  [[nodiscard]] const UavResult& result() const;

 private:
  DecisionPolicy& policy_;
};

/// The fleet's record: every UAV accounted from the broadcasts, as `simulate` accounts them.
class MissionRecorder : public MirroredMission {
 public:
  MissionRecorder(Scenario scenario, const SimulationConfig& config);
  ~MissionRecorder() override;
  /// Every UAV at round() (see mirror()); their decisions are recorded.
  void record(std::span<const std::optional<Broadcast>> newest);
  /// The plan, once done().
  [[nodiscard]] const SimulationResult& result() const;

 private:
  std::unique_ptr<DecisionPolicy> observer_;
};

}  // namespace tau4d
