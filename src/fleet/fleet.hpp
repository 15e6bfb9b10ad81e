#pragma once
/// The DDS fleet (docs/DESIGN.md, "The DDS fleet"): every UAV's decision loop in its own process,
/// exchanging broadcasts over Cyclone DDS on loopback, in lockstep with a clock that `run_fleet`
/// keeps. The information model is the in-process simulation's (docs/ALGORITHMS.md §5.9), so
/// without faults the fleet flies the plan of `simulate`.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tau4d/sim/simulation.hpp"

namespace tau4d {

/// Faults injected at an agent's receiver: seeded, so a run repeats exactly.
struct ReceiveFaults {
  double drop = 0.0;       ///< the fraction of the others' messages discarded on receipt
  double delay = 0.0;      ///< s: a message is used only once it is this old
  std::uint64_t seed = 1;  ///< the drops' engine: (seed, receiver, sender, round)
};

struct AgentOptions {
  std::size_t uav = 0;        ///< index in the scenario
  std::uint32_t domain = 1;   ///< DDS domain of the fleet
  std::uint64_t mission = 0;  ///< the fleet run's identifier (messages of others are ignored)
  ReceiveFaults faults;
  std::string px4_namespace;  ///< non-empty: also publish rt/NS/fmu/in/trajectory_setpoint
  double px4_rate = 50.0;     ///< Hz of mission time
  double timeout = 60.0;      ///< s of wall time without progress before giving up
};

struct AgentSummary {
  std::size_t rounds = 0;
  std::size_t setpoints = 0;  ///< PX4 setpoints published
};

/// Runs UAV `options.uav`'s decision loop to the end of the mission: it publishes its broadcast
/// every round, waits for the fleet's clock, reads the others' broadcasts and flies on. Throws
/// std::runtime_error on a DDS failure or a timeout.
AgentSummary run_agent(const Scenario& scenario, const SimulationConfig& config,
                       DecisionPolicy& policy, const AgentOptions& options);

/// An agent killed by the fleet: UAV `uav` gets SIGKILL after its last broadcast before `time`.
struct AgentKill {
  std::size_t uav = 0;
  double time = 0.0;
};

struct FleetOptions {
  /// The agent's command line, to which "--uav ID" is appended per UAV (argv[0] a path).
  std::vector<std::string> agent_command;
  std::uint32_t domain = 1;
  std::uint64_t mission = 0;
  std::vector<AgentKill> kills;
  double timeout = 60.0;  ///< s of wall time without progress before giving up
  /// Called after every round with (round, rounds).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct AgentUsage {
  std::string uav;
  double cpu_seconds = 0.0;  ///< user + system time of its process
  bool killed = false;
};

struct FleetOutcome {
  SimulationResult result;  ///< what every agent flew, as the fleet recorded it
  std::vector<AgentUsage> agents;
  double wall_seconds = 0.0;
  std::size_t rounds = 0;
};

/// Starts one agent process per UAV, keeps the lockstep clock, kills the agents of
/// `options.kills` on time, records every broadcast into the plan and stops every agent it
/// started. Throws std::runtime_error (naming the agent) when an agent fails or times out.
FleetOutcome run_fleet(const Scenario& scenario, const SimulationConfig& config,
                       const FleetOptions& options);

}  // namespace tau4d
