#pragma once
// The commands of the tau4d program, one file each under commands/: each adds its subcommand
// with its options and returns its action.
#include <CLI/CLI.hpp>
#include <vector>

#include "../cli_common.hpp"
#include "tau4d/plan/plan_data.hpp"

namespace tau4d::cli {

Command add_generate(CLI::App& app);
Command add_validate(CLI::App& app);
Command add_plan(CLI::App& app);
Command add_train(CLI::App& app);
Command add_evaluate(CLI::App& app);
Command add_paper(CLI::App& app);
Command add_track(CLI::App& app);
Command add_verify(CLI::App& app);
Command add_export(CLI::App& app);
Command add_campaign(CLI::App& app);
Command add_agent(CLI::App& app);
Command add_fleet(CLI::App& app);
Command add_report(CLI::App& app);

// Steps that more than one command takes.
/// `report`: the page of `inputs` into `out` (UsageError if the web bundle is not built).
void write_report(const std::string& out, const std::vector<std::string>& inputs, bool quiet);

/// `verify`'s judgement of a plan read from `plan_path`: check_plan_file against the scenario
/// file, or the facts the plan carries when `scenario_path` is empty.
CheckReport checked_plan(const PlanData& plan, const std::string& plan_path,
                         const std::string& scenario_path, double tolerance = 1e-3);

/// Every command, in the order `tau4d --help` lists them.
std::vector<Command> add_commands(CLI::App& app);

}  // namespace tau4d::cli
