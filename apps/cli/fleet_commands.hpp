#pragma once
// `tau4d agent` and `tau4d fleet`: one UAV's decision loop as a process, and the fleet of them on
// Cyclone DDS (docs/INTERFACES.md). Without Cyclone DDS in the build both commands say so.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace tau4d::cli {

struct FleetArgs {
  std::string scenario, planner = "itaug", k = "0.3", model, config, out;
  std::string uav;            // agent: its UAV's id
  std::uint32_t domain = 0;   // 0: the fleet picks one of its own
  std::uint64_t mission = 0;  // agent: the fleet run's identifier
  double drop = 0.0, delay = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::string> kills;  // fleet: ID@T
  std::string px4;                 // agent: namespace ("{uav}" becomes its id)
  bool px4_all = false;            // fleet: every agent publishes PX4 setpoints
  double timeout = 60.0;
  bool quiet = false;
};

struct FleetCommands {
  CLI::App* agent = nullptr;
  CLI::App* fleet = nullptr;
};

FleetCommands add_fleet_commands(CLI::App& app, FleetArgs& args);
int cmd_agent(const FleetArgs& args);
int cmd_fleet(const FleetArgs& args);

}  // namespace tau4d::cli
