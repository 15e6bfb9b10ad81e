#pragma once
// What the tau4d program's commands share: its error kinds (mapped to exit codes in main) and the
// helpers that read options and print verdicts.
#include <stdexcept>
#include <string>
#include <string_view>

#include "tau4d/core/types.hpp"
#include "tau4d/learning/maql_model.hpp"
#include "tau4d/planners/registry.hpp"
#include "tau4d/world/plan_check.hpp"
#include "tau4d/world/scenario.hpp"
#include "tau4d/world/simulation.hpp"

namespace tau4d::cli {

/// A usage problem (exit 2) that is not about a file.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Valid input, but no plan or case meets the request (exit 3).
struct InfeasibleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "KX,KY,KZ" or one value for all axes, each in [0.01, 0.5]. Throws UsageError.
CouplingCoefficients parse_k(const std::string& text);

/// The planner of `--planner NAME` with `--k` (itaug) or `--model` (maql, read into `model`,
/// which must outlive the choice). Throws UsageError, InputError for a bad model file.
PlannerChoice choose_planner(const std::string& name, const std::string& k_text,
                             const std::string& model_path, MaqlModel& model);

/// The resource bound of one plan, checked before anything is allocated (exit 2).
void check_mission_size(const Scenario& sc, const SimulationConfig& sim, const std::string& path);

/// "2.529 m" with `digits` decimals, or "none" when nothing was measured (+inf: one UAV, no
/// obstacle), never a 0 that reads as a collision.
std::string metres(double value, int digits = 3);

/// The SHA-256 of `bytes` as 64 lower-case hex digits (OpenSSL's libcrypto).
std::string sha256_hex(std::string_view bytes);

/// One violation as a line: "uav3: v_max: speed 6.52 > limit 6 at t = 3.250 s".
std::string describe(const Violation& v);

/// Prints the first `max_lines` violations on stderr.
void print_violations(const CheckReport& report, std::size_t max_lines = 20);

}  // namespace tau4d::cli
