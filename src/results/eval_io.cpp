#include "tau4d/results/eval_io.hpp"

#include <fmt/core.h>

#include "json_util.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/planners/planner_names.hpp"

namespace tau4d {

using io::Json;

namespace {

const PlannerSummary* find(const EvaluationResult& r, std::string_view name) {
  for (const auto& s : r.planners) {
    if (s.name == name) return &s;
  }
  return nullptr;
}
}  // namespace

std::string evaluation_to_json(const EvaluationResult& r, const EvaluationOptions& o) {
  Json doc;
  doc["format"] = kEvalFormat;
  doc["cases"] = r.case_names.size();
  Json planners = Json::object();
  for (const PlannerSummary& s : r.planners) {
    Json by_group = Json::object(), counts = Json::object();
    for (const auto& [g, t] : s.decision_time_by_group_size_s) by_group[std::to_string(g)] = t;
    for (const auto& [g, c] : s.decisions_by_group_size) counts[std::to_string(g)] = c;
    Json entry = {{"cost_mean", s.cost_mean},
                  {"decision_time_mean_s", s.decision_time_mean_s},
                  {"decision_time_by_group_size_s", by_group},
                  {"decisions_by_group_size", counts},
                  {"cases_conflict_uav_only", s.cases_conflict_uav_only},
                  {"cases_conflict_obstacle_only", s.cases_conflict_obstacle_only},
                  {"cases_conflict_both", s.cases_conflict_both},
                  {"cases_speed_limit_exceeded", s.cases_speed_limit_exceeded},
                  {"cases_verified", s.cases_verified},
                  {"arrival_position_error_max", s.arrival_position_error_max},
                  {"arrival_velocity_error_max", s.arrival_velocity_error_max},
                  {"min_separation", io::distance_or_null(s.min_separation)},
                  {"min_obstacle_clearance", io::distance_or_null(s.min_obstacle_clearance)},
                  {"decisions", s.decisions},
                  {"fallbacks", s.fallbacks},
                  {"infeasible_decisions", s.infeasible_decisions}};
    if (s.name == kItaugPlanner) entry["k"] = io::to_json(o.itaug_k);
    planners[s.name] = std::move(entry);
  }
  doc["planners"] = std::move(planners);
  if (r.cost_ratio > 0)
    doc["cost_ratio"] = r.cost_ratio;
  else
    doc["cost_ratio"] = nullptr;
  Json per_case = Json::array();
  for (std::size_t c = 0; c < r.case_names.size(); ++c) {
    Json entry = {{"name", r.case_names[c]}};
    for (std::size_t p = 0; p < r.planners.size(); ++p) {
      const PlanMetrics& m = r.per_case[c][p].metrics;
      entry[r.planners[p].name] = {
          {"cost_mean", m.cost_mean},
          {"uav_conflicts", m.uav_conflicts},
          {"obstacle_conflicts", m.obstacle_conflicts},
          {"speed_limit_exceeded", m.speed_limit_exceeded},
          {"min_separation", io::distance_or_null(m.min_separation)},
          {"min_obstacle_clearance", io::distance_or_null(m.min_obstacle_clearance)},
          {"arrival_position_error_max", m.arrival_position_error_max}};
    }
    per_case.push_back(std::move(entry));
  }
  doc["per_case"] = std::move(per_case);
  doc["evaluation_seconds"] = r.seconds;
  doc["provenance"] = Json::parse(provenance_to_json(
      run_config_to_json(o.simulation, o.model ? &o.model->config : nullptr, &o.drho)));
  io::require_measured(doc, "the evaluation");
  return doc.dump(1) + "\n";
}

namespace {

/// One row of Table 1's decision times, by group size 1 to 5 ("—" where none was timed).
std::string row_times(const PlannerSummary* s) {
  std::string line;
  for (int g = 1; g <= 5; ++g) {
    const auto it = s ? s->decision_time_by_group_size_s.find(g)
                      : decltype(s->decision_time_by_group_size_s.end()){};
    line += (s && it != s->decision_time_by_group_size_s.end())
                ? fmt::format(" {:>10.3g}", it->second)
                : fmt::format(" {:>10}", "—");
  }
  return line;
}

/// Table 1: mean decision time by group size and the cost ratio, beside the paper's.
std::string table1(const EvaluationResult& r, const PlannerSummary* maql,
                   const PlannerSummary* drho, const PlannerSummary* itaug) {
  std::string out =
      "Table 1. Mean decision time t̄ (s) by the number of communication-established UAVs, and\n"
      "mean cost ratio C̄_r = R̄_MAQL / R̄_DRHO (Eq. 13 cost per UAV)\n";
  out += fmt::format("{:<22}{:>11}{:>11}{:>11}{:>11}{:>11}{:>9}{:>12}\n", "", "1", "2", "3", "4",
                     "5", "C̄_r", "cost/UAV");
  if (maql)
    out += fmt::format("{:<22}{}{:>9.3f}{:>12.3f}\n", "tau-MAQL (tau4d)", row_times(maql),
                       r.cost_ratio > 0 ? r.cost_ratio : 0.0, maql->cost_mean);
  if (drho)
    out += fmt::format("{:<22}{}{:>9}{:>12.3f}\n", "I-tau-GDRHO (tau4d)", row_times(drho), "1",
                       drho->cost_mean);
  if (itaug)
    out += fmt::format("{:<22}{}{:>9}{:>12.3f}\n", "itaug fixed k (tau4d)", row_times(itaug), "",
                       itaug->cost_mean);
  out += fmt::format("{:<22}{:>11}{:>11}{:>11}{:>11}{:>11}{:>9}\n", "tau-MAQL (paper)", "0.0729",
                     "0.0715", "0.0713", "0.0677", "0.0780", "1.646");
  out += fmt::format("{:<22}{:>11}{:>11}{:>11}{:>11}{:>11}{:>9}\n", "I-tau-GDRHO (paper)", "0.247",
                     "0.319", "0.403", "0.407", "0.695", "1");
  return out;
}

/// Table 2: the cases whose trajectories conflict, beside the paper's.
std::string table2(std::size_t cases, const PlannerSummary* maql, const PlannerSummary* drho,
                   const PlannerSummary* itaug) {
  std::string out = fmt::format(
      "\nTable 2. Test cases (of {}) whose trajectories conflict with UAVs only (N_cu), "
      "obstacles\n",
      cases);
  out += "only (N_co) or both (N_cb); paper: of 95\n";
  out += fmt::format("{:<22}{:>6}{:>6}{:>6}{:>16}{:>18}\n", "", "N_cu", "N_co", "N_cb",
                     "over v_max", "max arrival err");
  const auto row = [&](const char* label, const PlannerSummary* s) {
    if (!s) return;
    out +=
        fmt::format("{:<22}{:>6}{:>6}{:>6}{:>16}{:>16.2g} m\n", label, s->cases_conflict_uav_only,
                    s->cases_conflict_obstacle_only, s->cases_conflict_both,
                    s->cases_speed_limit_exceeded, s->arrival_position_error_max);
  };
  row("tau-MAQL (tau4d)", maql);
  row("I-tau-GDRHO (tau4d)", drho);
  row("itaug fixed k (tau4d)", itaug);
  out += fmt::format("{:<22}{:>6}{:>6}{:>6}\n", "tau-MAQL (paper)", 2, 1, 1);
  out += fmt::format("{:<22}{:>6}{:>6}{:>6}\n", "I-tau-GDRHO (paper)", 0, 0, 0);
  return out;
}

}  // namespace

std::string paper_tables(const EvaluationResult& r) {
  const std::size_t cases = r.case_names.size();
  const PlannerSummary* maql = find(r, kMaqlPlanner);
  const PlannerSummary* drho = find(r, kDrhoPlanner);
  const PlannerSummary* itaug = find(r, kItaugPlanner);
  std::string out = table1(r, maql, drho, itaug) + table2(cases, maql, drho, itaug);
  out += fmt::format(
      "\nPlans that pass every check of verify (status ok), of {}; +repair: with the repair "
      "layer\n",
      cases);
  out += fmt::format("{:<22}{:>10}{:>12}\n", "", "verified", "cost/UAV");
  for (const PlannerSummary& s : r.planners) {
    out += fmt::format("{:<22}{:>10}{:>12.3f}\n", s.name, s.cases_verified, s.cost_mean);
  }
  if (maql && drho && maql->decision_time_mean_s > 0) {
    out += fmt::format(
        "\nDecision time: tau-MAQL {:.3g} s, I-tau-GDRHO {:.3g} s per UAV decision ({:.0f}x "
        "faster).\n",
        maql->decision_time_mean_s, drho->decision_time_mean_s,
        drho->decision_time_mean_s / maql->decision_time_mean_s);
  }
  return out;
}

}  // namespace tau4d
