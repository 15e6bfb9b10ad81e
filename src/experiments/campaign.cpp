#include "tau4d/experiments/campaign.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "tau4d/core/parallel.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/planners/planner_names.hpp"
#include "tau4d/planners/repair.hpp"
#include "tau4d/problem/generator.hpp"

namespace tau4d {

bool is_campaign_preset(const std::string& p) {
  return p == "paper" || p == "dense" || p == "crossing" || p == "mixed";
}

std::string campaign_preset_problem(const std::string& preset) {
  if (is_campaign_preset(preset)) return "";
  return "must be paper, dense, crossing or mixed, not '" + preset + "'";
}

CampaignCaseShape campaign_case_shape(const std::string& preset, std::uint64_t seed, int index) {
  if (const std::string problem = campaign_preset_problem(preset); !problem.empty())
    throw std::invalid_argument("campaign preset: " + problem);
  Rng rng(mix_seed(mix_seed(seed, 0xca3fa16ULL), static_cast<std::uint64_t>(index)));
  CampaignCaseShape shape;
  shape.case_class = preset;
  if (preset == "mixed")
    shape.case_class = std::array<const char*, 3>{"paper", "dense", "crossing"}[rng() % 3];
  if (shape.case_class == "paper") {
    shape.uavs = GeneratorConfig{}.uavs;
  } else if (shape.case_class == "dense") {
    shape.uavs = 10 + static_cast<int>(rng() % 31);
  } else {
    shape.uavs = 4 + static_cast<int>(rng() % 29);
    shape.central_obstacle = rng() % 2 == 0;
  }
  return shape;
}

std::pair<Scenario, std::string> campaign_case(const std::string& preset, std::uint64_t seed,
                                               int index) {
  const CampaignCaseShape shape = campaign_case_shape(preset, seed, index);
  std::optional<Scenario> sc;
  if (shape.case_class == "paper") {
    sc = generate_case(GeneratorConfig{}, seed, index);
  } else if (shape.case_class == "dense") {
    sc = generate_case(dense_preset(shape.uavs), seed, index);
  } else {
    CrossingConfig c;
    c.uavs = shape.uavs;
    c.central_obstacle = shape.central_obstacle;
    sc = crossing_case(c, seed, index);
  }
  if (!sc)
    throw std::runtime_error(
        fmt::format("campaign case {}: the generator found no admissible case", index));
  sc->name = fmt::format("{}-{:05d}", shape.case_class, index);
  return {std::move(*sc), shape.case_class};
}

std::vector<std::pair<int, std::string>> campaign_tasks(
    const CampaignOptions& o, const std::set<std::pair<int, std::string>>& done) {
  std::vector<std::pair<int, std::string>> tasks;
  for (int c = o.shard_index; c < o.count; c += std::max(1, o.shard_count)) {
    for (const std::string& p : o.planners) {
      if (!done.count({c, p})) tasks.emplace_back(c, p);
    }
  }
  return tasks;
}

CampaignRecord run_campaign_task(const CampaignOptions& o, int case_index,
                                 const std::string& planner, const IndependentCheck& check) {
  const auto [sc, cls] = campaign_case(o.preset, o.seed, case_index);
  PlannerChoice choice;
  choice.name = planner;
  choice.model = o.model;
  PreparedPlanner prepared = make_planner(choice, SimulationConfig{});
  const auto start = std::chrono::steady_clock::now();
  const PlanOutcome outcome = o.repair
                                  ? plan_with_repair(sc, *prepared.planner, prepared.simulation)
                                  : plan_scenario(sc, *prepared.planner, prepared.simulation);
  CampaignRecord r;
  r.plan_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.case_index = case_index;
  r.case_name = sc.name;
  r.case_class = cls;
  r.planner = planner;
  r.uavs = static_cast<int>(sc.uavs.size());
  r.exit = outcome.verdict.status == PlanStatus::kOk ? 0 : 3;
  r.cost_mean = outcome.result.metrics.cost_mean;
  const CheckReport independent = check(sc, planner, prepared.simulation, outcome);
  r.verified = independent.ok();
  for (const Violation& v : independent.violations) ++r.violations[std::string(to_string(v.kind))];
  return r;
}

namespace {

/// The chunk's tasks, the largest missions first (by the square of the fleet size), so that no
/// core waits long at the chunk's end for one large crossing started last.
std::vector<std::size_t> largest_first(const CampaignOptions& o,
                                       const std::vector<std::pair<int, std::string>>& tasks,
                                       std::size_t first, std::size_t n) {
  std::vector<std::size_t> order(n);
  std::vector<int> uavs(n);
  for (std::size_t t = 0; t < n; ++t) {
    order[t] = t;
    uavs[t] = campaign_case_shape(o.preset, o.seed, tasks[first + t].first).uavs;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return uavs[a] > uavs[b]; });
  return order;
}

}  // namespace

void run_campaign(const CampaignOptions& o, const std::vector<std::pair<int, std::string>>& tasks,
                  const IndependentCheck& check,
                  const std::function<void(const std::vector<CampaignRecord>&)>& deliver) {
  std::optional<ThreadLimit> limit;
  if (o.threads > 0) limit.emplace(o.threads);
  const std::size_t chunk = static_cast<std::size_t>(std::max(1, o.chunk));
  for (std::size_t first = 0; first < tasks.size(); first += chunk) {
    const std::size_t n = std::min(chunk, tasks.size() - first);
    std::vector<CampaignRecord> records(n);
    const std::vector<std::size_t> order = largest_first(o, tasks, first, n);
    parallel_for_each_dynamic(n, [&](std::size_t k) {
      const std::size_t t = order[k];
      records[t] = run_campaign_task(o, tasks[first + t].first, tasks[first + t].second, check);
    });
    deliver(records);
  }
}

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * static_cast<double>(v.size())) - 1.0;  // nearest-rank quantile
  return v[static_cast<std::size_t>(std::clamp(rank, 0.0, static_cast<double>(v.size() - 1)))];
}

}  // namespace

std::string campaign_table(const std::vector<CampaignRecord>& records) {
  std::map<std::pair<int, std::string>, const CampaignRecord*> drho;
  std::set<std::string> classes, planners;
  for (const CampaignRecord& r : records) {
    classes.insert(r.case_class);
    planners.insert(r.planner);
    if (r.planner == kDrhoPlanner) drho[{r.case_index, r.case_class}] = &r;
  }
  std::string out =
      fmt::format("{:<10}{:<8}{:>7}{:>9}{:>9}{:>14}{:>13}{:>13}\n", "class", "planner", "cases",
                  "solved", "unsafe", "cost/drho", "time med", "time p99");
  for (const std::string& cls : classes) {
    for (const std::string& p : planners) {
      int cases = 0, solved = 0, unsafe = 0;
      double own = 0.0, ref = 0.0;
      int paired = 0;
      std::vector<double> times;
      for (const CampaignRecord& r : records) {
        if (r.case_class != cls || r.planner != p) continue;
        ++cases;
        times.push_back(r.plan_seconds);
        if (r.exit == 0) ++solved;
        if (r.exit == 0 && !r.verified) ++unsafe;
        const auto it = drho.find({r.case_index, r.case_class});
        if (r.exit == 0 && it != drho.end() && it->second->exit == 0) {
          own += r.cost_mean;
          ref += it->second->cost_mean;
          ++paired;
        }
      }
      if (cases == 0) continue;
      const std::string ratio = paired > 0 && ref > 0 ? fmt::format("{:.3f}", own / ref) : "-";
      out += fmt::format("{:<10}{:<8}{:>7}{:>8.1f}%{:>9}{:>14}{:>11.4f} s{:>11.4f} s\n", cls, p,
                         cases, 100.0 * solved / cases, unsafe, ratio, quantile(times, 0.5),
                         quantile(times, 0.99));
    }
  }
  return out;
}

}  // namespace tau4d
