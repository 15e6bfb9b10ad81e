#pragma once
// What the tau4d program's commands share: its error kinds (mapped to exit codes in main), the
// mission options of plan, agent and fleet, and the helpers that read options and print verdicts.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tau4d/core/types.hpp"
#include "tau4d/learning/maql_model.hpp"
#include "tau4d/plan/plan_check.hpp"
#include "tau4d/planners/plan_request.hpp"
#include "tau4d/problem/scenario.hpp"

namespace tau4d::cli {

/// A usage problem (exit 2) that is not about a file.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Valid input, but no plan or case meets the request (exit 3).
struct InfeasibleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One command of the program: its subcommand (with the options it bound) and its action.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The command of subcommand `sub`: `bind(sub, args)` adds its options on an Args it owns, and
/// `action(args)` runs once they are parsed.
template <class Args, class Bind, class Action>
Command make_command(CLI::App* sub, Bind bind, Action action) {
  auto args = std::make_shared<Args>();
  bind(sub, *args);
  return {sub, [args, action] { return action(static_cast<const Args&>(*args)); }};
}

/// The options of a mission, as plan, agent and fleet take them.
struct MissionArgs {
  std::string scenario, planner{kItaugPlanner}, k = "0.3,0.3,0.3", model, config;
};

/// --planner, --k, --model, --config (and --scenario, required) on `c`.
void add_mission_options(CLI::App* c, MissionArgs& a);

/// The request of a mission's files and options: the scenario read, the run configuration and
/// the model (into `model`, which must outlive the request) applied. Reads only; validate() next.
/// maql without --model takes the built-in default model with event decisions.
PlanRequest mission_request(const MissionArgs& a, MaqlModel& model);

/// The built-in default model beside the program (build/default-model.json, or
/// share/tau4d/default-model.json of an installed one); empty when this tau4d has none.
std::string default_model_path();

/// Throws the first problem of a request: InputError naming the scenario file and field for the
/// scenario's, UsageError naming the option ("--sample-dt: ...") for the others.
void raise_first(const std::vector<RequestProblem>& problems, const std::string& scenario_path);

/// "KX,KY,KZ" or one value for all axes, each in [0.01, 0.5]. Throws UsageError.
CouplingCoefficients parse_k(const std::string& text);

/// "a,b,c" as its non-empty items.
std::vector<std::string> split_list(const std::string& text);

/// The scenario files of a folder, sorted by name (UsageError naming `option` if it is none).
std::vector<std::string> scenario_files(const std::string& dir, const std::string& option);

/// The scenarios of `files` from index `from` on.
std::vector<Scenario> read_cases(const std::vector<std::string>& files, std::size_t from);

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
