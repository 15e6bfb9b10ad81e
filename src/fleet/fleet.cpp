// The fleet: one agent process per UAV, the lockstep clock, the kills, and the record of what was
// flown (docs/DESIGN.md, "The DDS fleet").
#include "fleet.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "dds_bus.hpp"
#include "tau4d/sim/fleet_mission.hpp"

namespace tau4d {

namespace {

using Clock = std::chrono::steady_clock;

double cpu_seconds(const rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

/// The agent processes: started with the fleet, SIGKILLed with it (PR_SET_PDEATHSIG) and by
/// the destructor if they are still running, so none outlives the fleet.
class AgentProcesses {
 public:
  AgentProcesses(const std::vector<std::string>& command, const Scenario& sc) {
    usage_.resize(sc.uavs.size());
    for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
      usage_[i].uav = sc.uavs[i].id;
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--uav", sc.uavs[i].id});
      pids_.push_back(spawn(args));
    }
  }
  ~AgentProcesses() {
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      if (pids_[i] > 0) kill(i);
    }
  }
  AgentProcesses(const AgentProcesses&) = delete;
  AgentProcesses& operator=(const AgentProcesses&) = delete;

  /// SIGKILL for agent i, and its exit collected.
  void kill(std::size_t i) {
    ::kill(pids_[i], SIGKILL);
    reap(i, 0);
    usage_[i].killed = true;
  }

  /// Throws when an agent that should be running has exited.
  void check_running() {
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      if (pids_[i] <= 0) continue;
      const int status = reap(i, WNOHANG);
      if (status >= 0) {
        throw std::runtime_error(
            fmt::format("agent {} stopped early ({})", usage_[i].uav, describe(status)));
      }
    }
  }

  /// Waits up to `timeout` s for every agent to end by itself; throws for one that failed.
  void wait_all(double timeout) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      while (pids_[i] > 0) {
        const int status = reap(i, WNOHANG);
        if (status >= 0) {
          if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
            throw std::runtime_error(
                fmt::format("agent {} failed ({})", usage_[i].uav, describe(status)));
          break;
        }
        if (Clock::now() > deadline)
          throw std::runtime_error(fmt::format("agent {} did not finish", usage_[i].uav));
        usleep(2000);
      }
    }
  }

  [[nodiscard]] const std::vector<AgentUsage>& usage() const { return usage_; }

 private:
  static pid_t spawn(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start an agent process (fork)");
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(127);
      execv(argv[0], argv.data());
      _exit(127);
    }
    return pid;
  }

  /// The exit status of agent i once it has ended (its CPU time recorded), else −1.
  int reap(std::size_t i, int options) {
    int status = 0;
    rusage r{};
    const pid_t got = wait4(pids_[i], &status, options, &r);
    if (got != pids_[i]) return -1;
    usage_[i].cpu_seconds = cpu_seconds(r);
    pids_[i] = 0;
    return status;
  }

  static std::string describe(int status) {
    if (WIFEXITED(status)) return fmt::format("exit code {}", WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return fmt::format("signal {}", WTERMSIG(status));
    return "unknown status";
  }

  std::vector<pid_t> pids_;
  std::vector<AgentUsage> usage_;
};

}  // namespace

FleetOutcome run_fleet(const Scenario& sc, const SimulationConfig& config, const FleetOptions& o) {
  const auto start = Clock::now();
  const std::size_t n = sc.uavs.size();
  fleet::Bus bus(o.domain, static_cast<int>(n) + 1);
  const dds_entity_t state_reader =
      bus.reader(&tau4d_msgs_msg_dds__UavState__desc, fleet::kStateTopic);
  const dds_entity_t clock_writer =
      bus.writer(&tau4d_msgs_msg_dds__Clock__desc, fleet::kClockTopic);
  AgentProcesses agents(o.agent_command, sc);
  MissionRecorder recorder(sc, config);
  std::vector<std::optional<Broadcast>> newest(n);
  std::vector<char> ready(n, 0);
  const auto read = [&] {
    fleet::take_all<tau4d_msgs_msg_dds__UavState_>(state_reader, [&](const auto& m) {
      if (m.mission != o.mission || m.uav >= n) return;
      if (m.round == 0) ready[m.uav] = 1;  // discovered everyone, waiting for the start
      if (m.round > 0 && (!newest[m.uav] || m.round > newest[m.uav]->round))
        newest[m.uav] = fleet::from_message(m);
    });
  };
  std::vector<std::uint32_t> gone;
  const auto publish_clock = [&](std::uint32_t round, double time) {
    tau4d_msgs_msg_dds__Clock_ tick{};
    tick.mission = o.mission;
    tick.round = round;
    tick.time = time;
    tick.gone._buffer = gone.data();
    tick.gone._length = tick.gone._maximum = static_cast<std::uint32_t>(gone.size());
    fleet::checked(dds_write(clock_writer, &tick), "publish the clock");
  };
  const auto check_agents = [&] { agents.check_running(); };
  const auto started = [&] {
    return fleet::Bus::readers_matched(clock_writer) >= static_cast<int>(n) &&
           fleet::Bus::writers_matched(state_reader) >= static_cast<int>(n) &&
           std::count(ready.begin(), ready.end(), 1) == static_cast<std::ptrdiff_t>(n);
  };
  if (!fleet::wait_until(bus, state_reader, o.timeout, started, read, check_agents))
    throw std::runtime_error("timed out waiting for the agents to start");
  publish_clock(0, recorder.time(0));  // the start
  std::vector<char> killed(o.kills.size(), 0);
  while (!recorder.done()) {
    const auto round = static_cast<std::uint32_t>(recorder.round());
    const auto unheard = [&] {
      std::vector<std::size_t> out;
      for (std::size_t j = 0; j < n; ++j) {
        if (std::find(gone.begin(), gone.end(), j) == gone.end() &&
            (!newest[j] || newest[j]->round < round))
          out.push_back(j);
      }
      return out;
    };
    if (!fleet::wait_until(
            bus, state_reader, o.timeout, [&] { return unheard().empty(); }, read, check_agents)) {
      throw std::runtime_error(
          fmt::format("timed out waiting for the agents' broadcasts of round {} (t = {} s) from {}",
                      round, recorder.time(round), fleet::ids_of(sc, unheard())));
    }
    // A kill at T: the agent dies after its last broadcast before T, while it waits for this clock.
    const bool last = round + 1 == recorder.rounds();
    for (std::size_t k = 0; k < o.kills.size() && !last; ++k) {
      if (killed[k] || recorder.time(round + 1) < o.kills[k].time - 1e-9) continue;
      agents.kill(o.kills[k].uav);
      gone.push_back(static_cast<std::uint32_t>(o.kills[k].uav));
      killed[k] = 1;
    }
    publish_clock(round, recorder.time(round));
    recorder.record(newest);
    if (o.progress) o.progress(round, recorder.rounds());
  }
  agents.wait_all(o.timeout);
  FleetOutcome out;
  out.result = recorder.result();
  out.agents = agents.usage();
  out.rounds = recorder.rounds();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace tau4d
