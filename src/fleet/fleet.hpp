#pragma once
/// The DDS fleet (docs/DESIGN.md, "The DDS fleet"): every UAV's decision loop in its own process,
/// exchanging broadcasts over Cyclone DDS on loopback, in lockstep with a clock that `run_fleet`
/// keeps. The information model is the in-process simulation's (docs/ALGORITHMS.md §5.9), so
/// without faults the fleet flies the plan of `simulate`.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tau4d/io/yaw_policy.hpp"
#include "tau4d/sim/simulation.hpp"

namespace tau4d {

/// Faults injected at an agent's receiver: seeded, so a run repeats exactly.
struct ReceiveFaults {
  double drop = 0.0;       ///< the fraction of the others' messages discarded on receipt
  double delay = 0.0;      ///< s: a message is used only once it is this old
  std::uint64_t seed = 1;  ///< the drops' engine: (seed, receiver, sender, round)
};

struct Px4Options {
  std::string ns;           ///< the vehicle's namespace: topics rt/NS/fmu/in/...; empty: off
  bool arm = false;         ///< send VehicleCommand: offboard mode, then arm
  std::uint8_t system = 1;  ///< MAV_SYS_ID of the vehicle (VehicleCommand target_system)
  double rate = 50.0;       ///< setpoints per second of mission time
  double speed = 1.0;       ///< mission seconds per wall second; 0: as fast as the fleet runs
  YawOptions yaw;
};

/// Where the fleet's DDS traffic goes: one network interface (its sockets bound to that device
/// and close-on-exec) and the peers' addresses for unicast discovery. Loopback by default; an
/// interface without peers discovers by multicast.
struct NetworkOptions {
  std::string interface = "lo";
  std::vector<std::string> peers;  ///< empty on lo: 127.0.0.1
};

/// `text` with "{uav}" replaced by the UAV's id and "{n}" by its 1-based index (PX4 namespaces).
std::string with_uav_tokens(std::string text, const std::string& id, std::size_t index);

struct AgentOptions {
  std::size_t uav = 0;       ///< index in the scenario
  std::uint32_t domain = 1;  ///< DDS domain of the fleet
  NetworkOptions network;
  std::uint64_t mission = 0;  ///< the fleet run's identifier (messages of others are ignored)
  ReceiveFaults faults;
  Px4Options px4;         ///< a namespace: also fly a PX4 vehicle in offboard mode
  double timeout = 60.0;  ///< s of wall time without progress before giving up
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
  NetworkOptions network;
  std::uint64_t mission = 0;
  std::vector<AgentKill> kills;
  /// UAVs whose agents run elsewhere (other hosts): not started, awaited on the network.
  std::vector<std::size_t> external;
  double timeout = 60.0;  ///< s of wall time without progress before giving up
  /// Called after every round with (round, rounds).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct AgentUsage {
  std::string uav;
  double cpu_seconds = 0.0;  ///< user + system time of its process
  bool killed = false;
  bool external = false;  ///< started elsewhere: no CPU time known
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
