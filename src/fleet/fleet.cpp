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

std::string with_uav_tokens(std::string text, const std::string& id, std::size_t index) {
  for (const auto& [token, value] :
       {std::pair<std::string, std::string>{"{uav}", id}, {"{n}", std::to_string(index + 1)}})
    for (auto at = text.find(token); at != std::string::npos; at = text.find(token))
      text.replace(at, token.size(), value);
  return text;
}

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
  AgentProcesses(const std::vector<std::string>& command, const Scenario& sc,
                 const std::vector<std::size_t>& external) {
    usage_.resize(sc.uavs.size());
    pids_.assign(sc.uavs.size(), 0);
    for (std::size_t i = 0; i < sc.uavs.size(); ++i) {
      usage_[i].uav = sc.uavs[i].id;
      usage_[i].external = std::find(external.begin(), external.end(), i) != external.end();
      if (usage_[i].external) continue;  // its agent runs elsewhere
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--uav", sc.uavs[i].id});
      for (std::string& a : args)  // the UAV's own PX4 namespace and system id
        a = with_uav_tokens(a, sc.uavs[i].id, i);
      pids_[i] = spawn(args);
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

/// The fleet's side of a mission (docs/INTERFACES.md): its bus, the agents' processes, the newest
/// broadcast of each and the clock it publishes round by round.
class FleetLoop {
 public:
  FleetLoop(const Scenario& sc, const SimulationConfig& config, const FleetOptions& o)
      : sc_(sc),
        o_(o),
        n_(sc.uavs.size()),
        bus_(o.domain, static_cast<int>(n_) + 1, o.network),
        state_reader_(bus_.reader(&tau4d_msgs_msg_dds__UavState__desc, fleet::kStateTopic)),
        clock_writer_(bus_.writer(&tau4d_msgs_msg_dds__Clock__desc, fleet::kClockTopic)),
        agents_(o.agent_command, sc, o.external),
        recorder_(sc, config),
        newest_(n_),
        ready_(n_, 0),
        killed_(o.kills.size(), 0) {}

  /// Every agent discovered and ready, then the start clock of round 0.
  void start() {
    const auto started = [&] {
      return fleet::Bus::readers_matched(clock_writer_) >= static_cast<int>(n_) &&
             fleet::Bus::writers_matched(state_reader_) >= static_cast<int>(n_) &&
             std::count(ready_.begin(), ready_.end(), 1) == static_cast<std::ptrdiff_t>(n_);
    };
    if (!wait(started)) throw std::runtime_error("timed out waiting for the agents to start");
    publish_clock(0, recorder_.time(0));
  }

  /// Every round: the live agents' broadcasts, the kills due, the clock, the record.
  FleetOutcome fly(Clock::time_point began) {
    while (!recorder_.done()) {
      const auto round = static_cast<std::uint32_t>(recorder_.round());
      if (!wait([&] { return unheard(round).empty(); })) {
        throw std::runtime_error(fmt::format(
            "timed out waiting for the agents' broadcasts of round {} (t = {} s) from {}", round,
            recorder_.time(round), fleet::ids_of(sc_, unheard(round))));
      }
      if (round + 1 != recorder_.rounds()) apply_kills(round);
      publish_clock(round, recorder_.time(round));
      recorder_.record(newest_);
      if (o_.progress) o_.progress(round, recorder_.rounds());
    }
    agents_.wait_all(o_.timeout);
    FleetOutcome out;
    out.result = recorder_.result();
    out.agents = agents_.usage();
    out.rounds = recorder_.rounds();
    out.wall_seconds = std::chrono::duration<double>(Clock::now() - began).count();
    return out;
  }

 private:
  void read() {
    fleet::take_all<tau4d_msgs_msg_dds__UavState_>(state_reader_, [&](const auto& m) {
      if (m.mission != o_.mission || m.uav >= n_) return;
      if (m.round == 0) ready_[m.uav] = 1;  // discovered everyone, waiting for the start
      if (m.round > 0 && (!newest_[m.uav] || m.round > newest_[m.uav]->round))
        newest_[m.uav] = fleet::from_message(m);
    });
  }

  template <class Done>
  bool wait(Done done) {
    return fleet::wait_until(
        bus_, state_reader_, o_.timeout, done, [&] { read(); }, [&] { agents_.check_running(); });
  }

  void publish_clock(std::uint32_t round, double time) {
    tau4d_msgs_msg_dds__Clock_ tick{};
    tick.mission = o_.mission;
    tick.round = round;
    tick.time = time;
    tick.stamp = fleet::ros_time(time);
    tick.gone._buffer = gone_.data();
    tick.gone._length = tick.gone._maximum = static_cast<std::uint32_t>(gone_.size());
    fleet::checked(dds_write(clock_writer_, &tick), "publish the clock");
  }

  /// A kill at T: the agent dies after its last broadcast before T, while it waits for this clock.
  void apply_kills(std::uint32_t round) {
    for (std::size_t k = 0; k < o_.kills.size(); ++k) {
      if (killed_[k] || recorder_.time(round + 1) < o_.kills[k].time - 1e-9) continue;
      agents_.kill(o_.kills[k].uav);
      gone_.push_back(static_cast<std::uint32_t>(o_.kills[k].uav));
      killed_[k] = 1;
    }
  }

  /// The live agents whose broadcast of `round` has not come.
  [[nodiscard]] std::vector<std::size_t> unheard(std::uint32_t round) const {
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < n_; ++j) {
      if (std::find(gone_.begin(), gone_.end(), j) == gone_.end() &&
          (!newest_[j] || newest_[j]->round < round))
        out.push_back(j);
    }
    return out;
  }

  const Scenario& sc_;
  const FleetOptions& o_;
  std::size_t n_;
  fleet::Bus bus_;
  dds_entity_t state_reader_, clock_writer_;
  AgentProcesses agents_;
  MissionRecorder recorder_;
  std::vector<std::optional<Broadcast>> newest_;
  std::vector<char> ready_;
  std::vector<std::uint32_t> gone_;
  std::vector<char> killed_;
};

}  // namespace

FleetOutcome run_fleet(const Scenario& sc, const SimulationConfig& config, const FleetOptions& o) {
  const auto began = Clock::now();
  FleetLoop fleet(sc, config, o);
  fleet.start();
  return fleet.fly(began);
}

}  // namespace tau4d
