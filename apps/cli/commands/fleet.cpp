// tau4d agent and tau4d fleet: one UAV's decision loop as a process, and the fleet of them on
// Cyclone DDS (docs/INTERFACES.md). Without Cyclone DDS in the build both commands say so.
#include <fmt/format.h>
#include <net/if.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>

#include "../progress.hpp"
#include "commands.hpp"
#include "tau4d/io/plan_io.hpp"
#ifdef TAU4D_WITH_DDS
#include "fleet.hpp"
#endif

namespace tau4d::cli {

namespace {

struct FleetArgs {
  MissionArgs mission;
  std::string out;
  std::string uav;                          // agent: its UAV's id
  std::optional<std::uint32_t> domain;      // unset: ROS_DOMAIN_ID, else (fleet) one of its own
  std::optional<std::uint64_t> mission_id;  // the fleet run's identifier
  double drop = 0.0, delay = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::string> kills;     // fleet: ID@T
  std::vector<std::string> external;  // fleet: UAVs whose agents run elsewhere
  std::string px4;                    // namespace ("{uav}" its id, "{n}" its 1-based index)
  bool arm = false;
  int px4_system = 1;  // agent: the vehicle's MAV_SYS_ID (fleet: {n})
  double speed = 1.0;
  std::string yaw = "fixed";
  double yaw_rate = 45.0;
  std::string interface = "lo";
  std::vector<std::string> peers;
  bool assign = false;  // interchangeable UAVs exchange goals (as plan --assign)
  double timeout = 60.0;
  bool quiet = false;
};

void add_fleet_options(CLI::App* c, FleetArgs& a) {
  add_mission_options(c, a.mission);
  c->add_flag(
      "--assign", a.assign,
      "interchangeable UAVs swap goals first, as plan --assign (every agent assigns alike)");
  c->add_option("--domain", a.domain,
                "DDS domain id, 0-230 (default $ROS_DOMAIN_ID; unset: the fleet picks one, an "
                "agent takes 0)");
  c->add_option("--interface", a.interface,
                "network interface of the DDS traffic; its sockets are bound to it")
      ->capture_default_str();
  c->add_option("--peers", a.peers,
                "addresses for unicast discovery, comma-separated (default 127.0.0.1 on lo; none "
                "elsewhere: multicast)")
      ->delimiter(',');
  c->add_option("--px4", a.px4,
                "also fly a PX4 vehicle in offboard mode on rt/NS/fmu/in/... (\"{uav}\" in NS "
                "becomes the UAV's id, \"{n}\" its 1-based index)");
  c->add_flag("--arm", a.arm, "with --px4: VehicleCommand to offboard mode, then arm");
  c->add_option("--speed", a.speed,
                "with --px4: mission seconds per wall second (1: real time; 0: unpaced)")
      ->capture_default_str();
  c->add_option("--yaw", a.yaw, "with --px4: fixed (nose east) or velocity")->capture_default_str();
  c->add_option("--yaw-rate", a.yaw_rate, "with --px4 --yaw velocity: deg/s at most")
      ->capture_default_str();
  c->add_option("--mission", a.mission_id, "the fleet run's identifier (fleet: default drawn)");
  c->add_option("--drop", a.drop, "fraction of the others' messages dropped at each receiver")
      ->capture_default_str();
  c->add_option("--delay", a.delay, "s: messages are used only once they are this old")
      ->capture_default_str();
  c->add_option("--seed", a.seed, "seed of the drops")->capture_default_str();
  c->add_option("--timeout", a.timeout, "s of wall time without progress before giving up")
      ->capture_default_str();
}

void bind_agent(CLI::App* c, FleetArgs& a) {
  add_fleet_options(c, a);
  c->add_option("--uav", a.uav, "its UAV's id")->required();
  c->add_option("--px4-system", a.px4_system, "with --px4: the vehicle's MAV_SYS_ID")
      ->capture_default_str();
  c->add_flag("--quiet", a.quiet, "no domain line");
}

void bind_fleet(CLI::App* c, FleetArgs& a) {
  add_fleet_options(c, a);
  c->add_option("--out", a.out, "plan file to write (tau4d.plan/1)")->required();
  c->add_option("--kill", a.kills, "ID@T: SIGKILL that UAV's agent at mission time T s");
  c->add_option("--external", a.external,
                "UAV ids whose agents run elsewhere (tau4d agent on other hosts), comma-separated")
      ->delimiter(',');
  c->add_flag("--quiet", a.quiet, "no progress output");
  c->footer(
      "Example: tau4d fleet --scenario cases/case-005.json --planner maql --model model.json "
      "--out fleet.json --kill uav3@5");
}

#ifdef TAU4D_WITH_DDS

/// The mission's settings and planner, as `plan` builds them (the library's PlanRequest).
struct Mission {
  MaqlModel model;
  PreparedRequest prepared;
};

std::unique_ptr<Mission> prepare(const FleetArgs& a) {
  auto m = std::make_unique<Mission>();
  PlanRequest request = mission_request(a.mission, m->model);
  request.options.assign = a.assign;
  raise_first(request.validate(), a.mission.scenario);
  if (!(a.drop >= 0.0 && a.drop < 1.0)) throw UsageError("--drop: must be in [0, 1)");
  if (!(a.delay >= 0.0 && a.delay <= 10.0)) throw UsageError("--delay: must be in [0, 10] s");
  if (!(a.timeout > 0.0 && a.timeout <= 3600.0))
    throw UsageError("--timeout: must be in (0, 3600] s");
  if (a.domain && *a.domain > 230) throw UsageError("--domain: must be at most 230");
  if (!(a.speed >= 0.0 && a.speed <= 1000.0)) throw UsageError("--speed: must be in [0, 1000]");
  if (a.yaw != "fixed" && a.yaw != "velocity")
    throw UsageError("--yaw: must be fixed or velocity, not '" + a.yaw + "'");
  if (!(a.yaw_rate > 0.0 && a.yaw_rate <= 3600.0))
    throw UsageError("--yaw-rate: must be in (0, 3600] deg/s");
  if (a.px4_system < 1 || a.px4_system > 255) throw UsageError("--px4-system: must be in [1, 255]");
  if (a.interface.empty() || a.interface.size() >= IFNAMSIZ ||
      if_nametoindex(a.interface.c_str()) == 0)
    throw UsageError("--interface: '" + a.interface + "' is not a network interface of this host");
  m->prepared = request.prepare();
  return m;
}

/// --domain, else ROS_DOMAIN_ID (as ROS 2 reads it), else none.
std::optional<std::uint32_t> chosen_domain(const FleetArgs& a) {
  if (a.domain) return a.domain;
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return std::nullopt;
  char* end = nullptr;
  const unsigned long d = std::strtoul(env, &end, 10);
  if (*end != '\0' || d > 230)
    throw UsageError(fmt::format("ROS_DOMAIN_ID: '{}' is not 0-230", env));
  return static_cast<std::uint32_t>(d);
}

Px4Options px4_options(const FleetArgs& a) {
  Px4Options p;
  p.ns = a.px4;
  p.arm = a.arm;
  p.system = static_cast<std::uint8_t>(a.px4_system);
  p.speed = a.speed;
  p.yaw.mode = parse_yaw_mode(a.yaw);
  p.yaw.max_rate = a.yaw_rate * std::numbers::pi / 180.0;
  return p;
}

std::size_t uav_index(const Scenario& sc, const std::string& id, const std::string& option) {
  for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
    if (sc.uavs[i].id == id) return i;
  }
  throw UsageError(fmt::format("{}: the scenario has no UAV '{}'", option, id));
}

int cmd_agent(const FleetArgs& a) {
  const std::unique_ptr<Mission> m = prepare(a);
  AgentOptions o;
  o.uav = uav_index(m->prepared.scenario, a.uav, "--uav");
  o.domain = chosen_domain(a).value_or(0);
  o.network = {a.interface, a.peers};
  o.mission = a.mission_id.value_or(0);
  o.faults = {a.drop, a.delay, a.seed};
  o.timeout = a.timeout;
  o.px4 = px4_options(a);
  o.px4.ns = with_uav_tokens(o.px4.ns, a.uav, o.uav);
  if (!a.quiet)
    std::fprintf(stderr, "agent %s: DDS domain %u on %s, mission %llu\n", a.uav.c_str(), o.domain,
                 a.interface.c_str(), static_cast<unsigned long long>(o.mission));
  try {
    run_agent(m->prepared.scenario, m->prepared.planner.simulation, *m->prepared.planner.planner,
              o);
  } catch (const std::runtime_error& e) {
    throw InfeasibleError(fmt::format("agent {}: {}", a.uav, e.what()));
  }
  return 0;
}

/// The fleet's size bound: one process each, and Cyclone's participant indices on one host.
constexpr std::size_t kMaxAgents = 100;

std::vector<AgentKill> parse_kills(const Scenario& sc, const std::vector<std::string>& kills) {
  std::vector<AgentKill> out;
  for (const std::string& k : kills) {
    const auto at = k.rfind('@');
    if (at == std::string::npos) throw UsageError("--kill: expected ID@T, not '" + k + "'");
    AgentKill kill;
    kill.uav = uav_index(sc, k.substr(0, at), "--kill");
    try {
      std::size_t used = 0;
      kill.time = std::stod(k.substr(at + 1), &used);
      if (used != k.size() - at - 1) throw std::invalid_argument(k);
    } catch (const std::exception&) {
      throw UsageError("--kill: '" + k.substr(at + 1) + "' is not a time in s");
    }
    double first = kInfinity, last = -kInfinity;
    for (const UavSpec& u : sc.uavs) {
      first = std::min(first, u.start.time);
      last = std::max(last, u.waypoints.back().time);
    }
    if (!(kill.time >= first && kill.time <= last)) {
      throw UsageError(fmt::format("--kill: t = {} s is outside the mission [{}, {}] s",
                                   k.substr(at + 1), first, last));
    }
    out.push_back(kill);
  }
  return out;
}

std::vector<std::string> agent_command(const FleetArgs& a, std::uint32_t domain,
                                       std::uint64_t mission) {
  std::vector<std::string> c = {std::filesystem::read_symlink("/proc/self/exe").string(),
                                "agent",
                                "--scenario",
                                a.mission.scenario,
                                "--planner",
                                a.mission.planner,
                                "--k",
                                a.mission.k,
                                "--domain",
                                std::to_string(domain),
                                "--mission",
                                std::to_string(mission),
                                "--drop",
                                fmt::format("{}", a.drop),
                                "--delay",
                                fmt::format("{}", a.delay),
                                "--seed",
                                std::to_string(a.seed),
                                "--timeout",
                                fmt::format("{}", a.timeout),
                                "--quiet"};
  if (!a.mission.model.empty()) c.insert(c.end(), {"--model", a.mission.model});
  if (!a.mission.config.empty()) c.insert(c.end(), {"--config", a.mission.config});
  if (a.assign) c.emplace_back("--assign");
  c.insert(c.end(), {"--interface", a.interface});
  if (!a.peers.empty()) c.insert(c.end(), {"--peers", fmt::format("{}", fmt::join(a.peers, ","))});
  if (!a.px4.empty()) {  // "{uav}" and "{n}" become each agent's own
    c.insert(c.end(), {"--px4", a.px4, "--px4-system", "{n}", "--speed", fmt::format("{}", a.speed),
                       "--yaw", a.yaw, "--yaw-rate", fmt::format("{}", a.yaw_rate)});
    if (a.arm) c.emplace_back("--arm");
  }
  return c;
}

void print_usage(const FleetOutcome& f, double mission_seconds) {
  std::vector<double> cpu;
  for (const AgentUsage& u : f.agents) {
    if (!u.killed && !u.external) cpu.push_back(u.cpu_seconds);
  }
  std::sort(cpu.begin(), cpu.end());
  const double median = cpu.empty() ? 0.0 : cpu[cpu.size() / 2];
  const double max = cpu.empty() ? 0.0 : cpu.back();
  std::fprintf(stderr,
               "fleet: %zu agents, %zu rounds in %.2f s; CPU per agent median %.3f s, max %.3f "
               "s (%.2f %% / %.2f %% of one core over the %.1f s mission)\n",
               f.agents.size(), f.rounds, f.wall_seconds, median, max,
               100.0 * median / mission_seconds, 100.0 * max / mission_seconds, mission_seconds);
}

/// The fleet's options: the size bound, the namespace, the domain, mission id and network, the
/// agents' command line, the kills and the agents that run elsewhere.
FleetOptions fleet_options(const FleetArgs& a, const Scenario& sc) {
  if (sc.uavs.empty()) throw UsageError(a.mission.scenario + ": no UAVs to fly");
  if (sc.uavs.size() > kMaxAgents)
    throw UsageError(fmt::format("{}: {} UAVs; a fleet on one host runs at most {} agents",
                                 a.mission.scenario, sc.uavs.size(), kMaxAgents));
  if (sc.uavs.size() > 1 && !a.px4.empty() && a.px4.find("{uav}") == std::string::npos &&
      a.px4.find("{n}") == std::string::npos)
    throw UsageError("--px4: a fleet's namespace needs {uav} or {n}, one vehicle per UAV");
  FleetOptions o;
  o.domain = chosen_domain(a).value_or(static_cast<std::uint32_t>(1 + getpid() % 200));
  o.network = {a.interface, a.peers};
  o.mission = a.mission_id.value_or(
      (static_cast<std::uint64_t>(getpid()) << 32) ^
      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  o.agent_command = agent_command(a, o.domain, o.mission);
  o.kills = parse_kills(sc, a.kills);
  for (const std::string& id : a.external) {
    o.external.push_back(uav_index(sc, id, "--external"));
    if (std::ranges::any_of(o.kills,
                            [&](const AgentKill& k) { return k.uav == o.external.back(); }))
      throw UsageError("--kill: " + id + "'s agent runs elsewhere (--external)");
  }
  o.timeout = a.timeout;
  return o;
}

/// The verdict on what the fleet flew: infeasible when every agent was killed, and a warning
/// for each kill.
PlanVerdict fleet_verdict(const Scenario& sc, const FleetOutcome& f,
                          const std::vector<AgentKill>& kills, bool survivors) {
  PlanVerdict verdict = judge_plan(sc, f.result);
  if (!survivors) verdict.status = PlanStatus::kInfeasible;
  for (const AgentKill& k : kills) {
    verdict.warnings.push_back(fmt::format(
        "{}: its agent was killed at t = {} s; its path after its last broadcast is the "
        "prediction the others flew against (I-tau-G from that state with its last k)",
        sc.uavs[k.uav].id, k.time));
  }
  return verdict;
}

int cmd_fleet(const FleetArgs& a) {
  const std::unique_ptr<Mission> m = prepare(a);
  const Scenario& sc = m->prepared.scenario;
  const PreparedPlanner& planner = m->prepared.planner;
  FleetOptions o = fleet_options(a, sc);
  std::fprintf(stderr, "fleet: DDS domain %u on %s, mission %llu\n", o.domain, a.interface.c_str(),
               static_cast<unsigned long long>(o.mission));
  Progress progress("fleet", a.quiet);
  o.progress = [&](std::size_t round, std::size_t rounds) {
    progress.update(static_cast<int>(round + 1), static_cast<int>(rounds));
  };
  FleetOutcome f;
  try {
    f = run_fleet(sc, planner.simulation, o);
  } catch (const std::runtime_error& e) {
    throw InfeasibleError(fmt::format("fleet: {}", e.what()));
  }
  const bool survivors =
      std::ranges::any_of(f.agents, [](const AgentUsage& u) { return !u.killed; });
  const PlanVerdict verdict = fleet_verdict(sc, f, o.kills, survivors);
  write_plan_json(a.out, sc, planner.planner->name(), planner.simulation, f.result, verdict,
                  m->prepared.assignment);
  const double t0 = f.result.uavs.front().samples.front().time;
  double t1 = t0;
  for (const UavResult& u : f.result.uavs) t1 = std::max(t1, u.samples.back().time);
  print_usage(f, std::max(t1 - t0, 1e-9));
  const CheckReport& check = verdict.check;
  std::fprintf(stderr, "wrote %s: status %s%s%s, cost_mean %.3f, min separation %s\n",
               a.out.c_str(), std::string(to_string(verdict.status)).c_str(),
               check.ok() ? "" : " (", check.ok() ? "" : (violation_summary(check) + ")").c_str(),
               f.result.metrics.cost_mean, metres(check.min_separation).c_str());
  for (const std::string& w : verdict.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!survivors) {
    std::fprintf(stderr, "infeasible: every agent was killed; no UAV flew the mission\n");
    return 3;
  }
  if (check.ok()) return 0;
  print_violations(check);
  return 3;
}

#else

int cmd_agent(const FleetArgs&) {
  throw UsageError("agent: this tau4d was built without Cyclone DDS (cyclonedds-dev)");
}
int cmd_fleet(const FleetArgs&) {
  throw UsageError("fleet: this tau4d was built without Cyclone DDS (cyclonedds-dev)");
}

#endif

}  // namespace

Command add_agent(CLI::App& app) {
  return make_command<FleetArgs>(
      app.add_subcommand(
          "agent", "one UAV's decision loop as its own process on DDS (started by tau4d fleet)"),
      bind_agent, cmd_agent);
}

Command add_fleet(CLI::App& app) {
  return make_command<FleetArgs>(
      app.add_subcommand("fleet",
                         "fly a scenario with one agent process per UAV over DDS on loopback"),
      bind_fleet, cmd_fleet);
}

}  // namespace tau4d::cli
