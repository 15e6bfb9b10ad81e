#pragma once
/// A campaign (`tau4d campaign`): many generated cases of a class, each planned by each planner
/// (optionally with the repair layer), each plan verified independently, one record per
/// (case, planner). Tasks run in parallel (oneTBB) in fixed chunks; records come out in task
/// order, so the results do not depend on the thread count, the shard split or the rank count.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tau4d/planners/planner.hpp"
#include "tau4d/planners/planner_names.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d {

/// Case classes: paper (the §4 cases), dense (10–40 UAVs in the paper's cube), crossing
/// (antipodal swaps of 4–32 UAVs on a 10 m sphere, half with a central sphere); mixed draws one
/// of the three per case.
[[nodiscard]] bool is_campaign_preset(const std::string& preset);
/// What is wrong with `preset` as a campaign preset ("must be paper, …, not 'x'"), "" when nothing.
[[nodiscard]] std::string campaign_preset_problem(const std::string& preset);

/// What case `index` of a preset will be, drawn before it is generated: its class, fleet size and
/// (crossings) whether a sphere sits at the centre.
struct CampaignCaseShape {
  std::string case_class;
  int uavs = 0;
  bool central_obstacle = false;
};
CampaignCaseShape campaign_case_shape(const std::string& preset, std::uint64_t seed, int index);

/// Case `index` of a preset with base seed `seed`, and its class name (std::invalid_argument for a
/// preset that is not one).
std::pair<Scenario, std::string> campaign_case(const std::string& preset, std::uint64_t seed,
                                               int index);

struct CampaignRecord {
  int case_index = 0;
  std::string case_name, case_class, planner;
  int uavs = 0;
  int exit = 0;           ///< what `tau4d plan` would return: 0 ok, 3 violations or infeasible
  bool verified = false;  ///< the independent check of the written plan found nothing
  std::map<std::string, int> violations;  ///< kind → count, from the independent check
  double cost_mean = 0.0;
  double plan_seconds = 0.0;  ///< wall time of planning (and repair), not of the check
};

/// The independent check of one plan: the CLI writes the plan file's text, reads it back and
/// checks it against the scenario (the campaign itself never looks at the planner's metrics).
using IndependentCheck = std::function<CheckReport(const Scenario&, const std::string& planner,
                                                   const SimulationConfig&, const PlanOutcome&)>;

struct CampaignOptions {
  std::string preset = "mixed";
  int count = 100;
  std::uint64_t seed = 1;
  std::vector<std::string> planners = {std::string(kItaugPlanner)};
  const MaqlModel* model = nullptr;
  bool repair = false;
  int threads = 0;      ///< 0: all cores
  int shard_index = 0;  ///< this process runs the cases with index % shard_count == shard_index
  int shard_count = 1;
  int chunk = 32;  ///< tasks per parallel chunk (records are handed out per chunk)
};

/// The (case, planner) tasks of this shard, in order, leaving out those in `done`.
std::vector<std::pair<int, std::string>> campaign_tasks(
    const CampaignOptions& options, const std::set<std::pair<int, std::string>>& done);

/// Runs one task.
CampaignRecord run_campaign_task(const CampaignOptions& options, int case_index,
                                 const std::string& planner, const IndependentCheck& check);

/// Runs `tasks` in parallel chunks, each chunk's largest missions first; `deliver` gets each
/// chunk's records in task order (called on the calling thread) so they can be written before the
/// next chunk starts.
void run_campaign(const CampaignOptions& options,
                  const std::vector<std::pair<int, std::string>>& tasks,
                  const IndependentCheck& check,
                  const std::function<void(const std::vector<CampaignRecord>&)>& deliver);

/// The summary table per class and planner: solved %, unsafe returned (exit 0 but the check
/// fails), mean cost against drho on the cases both solved, plan time median and p99.
std::string campaign_table(const std::vector<CampaignRecord>& records);

}  // namespace tau4d
