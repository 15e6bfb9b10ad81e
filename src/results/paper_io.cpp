#include "tau4d/results/paper_io.hpp"

#include <fmt/core.h>

#include "tau4d/planners/planner_names.hpp"
#include "tau4d/results/eval_io.hpp"

namespace tau4d {

namespace {

/// Paper §4.3: every test plan of tau-MAQL and of DRHO flown with the quadrotor.
std::string quadrotor_table(const PaperJob& job) {
  std::string t =
      "\nQuadrotor check (paper §4.3): every test plan flown by the 6-DOF quadrotor with its SE(3) "
      "controller\n";
  t +=
      fmt::format("{:<22}{:>8}{:>16}{:>15}{:>15}{:>15}{:>14}{:>12}\n", "", "plans", "track err max",
                  "arrival err", "arrival time", "min sep", "sep < R_safe", "real time");
  for (const std::size_t p : {std::size_t{0}, std::size_t{1}}) {
    const FleetTrackSummary& q = job.quadrotor[p];
    t += fmt::format("{:<22}{:>8}{:>14.3f} m{:>13.3f} m{:>13.3f} s{:>13.3f} m{:>14}{:>11.0f}x\n",
                     p == 0 ? "tau-MAQL plans" : "I-tau-GDRHO plans", q.plans, q.tracking_error_max,
                     q.arrival_position_error_max, q.arrival_time_error_max, q.min_separation,
                     q.separation_violations, q.real_time_factor);
  }
  t += fmt::format("{:<22}{:>8}{:>16}{:>15}{:>15}\n", "target", "", "<= 0.2 m", "<= 0.1 m",
                   "<= 0.05 s");
  return t;
}

std::string flight_label(const std::string& planner) {
  if (planner == kItaugPlanner) return "itaug k = 0.3";
  if (planner == kDrhoPlanner) return "I-tau-GDRHO";
  return "tau-MAQL (fw model)";
}

/// Paper §5: the fixed-wing formation mission planned and flown.
std::string mission_table(const MissionCheck& check) {
  std::string t =
      "\nFixed-wing formation mission (paper §5): 3 UAVs, take-offs 30 s apart, rally side by "
      "side 500 m apart\n"
      "at 170 m/s, Δ then ∇ formation, lateral separation, return; flown by the 3-DOF aircraft "
      "model\n";
  t += fmt::format("{:<22}{:>16}{:>18}{:>16}{:>15}{:>14}\n", "", "waypoint time",
                   "waypoint passage", "track err max", "min sep", "airspeed");
  for (const MissionFlight& f : check.flights) {
    t += fmt::format("{:<22}{:>14.3f} s{:>16.2f} m{:>14.2f} m{:>13.1f} m{:>7.0f}-{:.0f} m/s\n",
                     flight_label(f.planner), f.flown.metrics.arrival_time_error,
                     f.waypoint_passage_max, f.flown.metrics.tracking_error_max,
                     f.flown.metrics.min_separation, f.flown.fixedwing_airspeed_min,
                     f.flown.fixedwing_airspeed_max);
  }
  t += fmt::format("{:<22}{:>16}{:>18}{:>16}{:>15}\n", "target (paper: 3.2 s)", "<= 0.5 s",
                   "<= 20 m", "", ">= 100 m");
  return t;
}

}  // namespace

std::string paper_job_tables(const PaperJob& job, const std::string& mission_path) {
  std::string tables = paper_tables(job.evaluation);
  tables += quadrotor_table(job);
  tables += job.mission ? mission_table(*job.mission)
                        : "\n(fixed-wing mission skipped: " + mission_path + " not found)\n";
  return tables;
}

}  // namespace tau4d
