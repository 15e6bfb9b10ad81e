// One UAV's decision loop as its own process (docs/DESIGN.md, "The DDS fleet").
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "dds_bus.hpp"
#include "fleet.hpp"
#include "px4_offboard.hpp"
#include "tau4d/core/random.hpp"
#include "tau4d/io/export_io.hpp"
#include "tau4d/sim/fleet_mission.hpp"

namespace tau4d {

namespace {

using Clock = std::chrono::steady_clock;

/// What this agent has received from the others, and which of it survives the faults.
class Inbox {
 public:
  Inbox(std::size_t uavs, std::size_t own, const ReceiveFaults& faults, double sample_dt)
      : own_(own), faults_(faults), heard_(uavs) {
    keep_ = static_cast<std::size_t>(std::ceil(faults.delay / sample_dt)) + 32;
  }

  void add(const Broadcast& b) {
    if (b.uav >= heard_.size() || b.uav == own_ || b.round == 0) return;  // round 0: "ready"
    std::deque<Broadcast>& h = heard_[b.uav];
    // In round order; an older round that comes late is kept, a repeat is not.
    const auto at =
        std::lower_bound(h.begin(), h.end(), b.round,
                         [](const Broadcast& x, std::uint32_t r) { return x.round < r; });
    if (at != h.end() && at->round == b.round) return;
    h.insert(at, b);
    if (h.size() > keep_) h.pop_front();
  }

  /// Whether `uav`'s broadcast of `round` itself has come: a newer one may overtake it (a late
  /// reader's historical samples come after live ones), and flying the round on the one before
  /// would make the plan differ from the in-process one.
  [[nodiscard]] bool has(std::size_t uav, std::uint32_t round) const {
    const std::deque<Broadcast>& h = heard_[uav];
    const auto at = std::lower_bound(
        h.begin(), h.end(), round, [](const Broadcast& x, std::uint32_t r) { return x.round < r; });
    return at != h.end() && at->round == round;
  }

  /// Per UAV, the newest broadcast of round ≤ `round` that is not dropped and old enough at t.
  [[nodiscard]] std::vector<std::optional<Broadcast>> usable(std::uint32_t round, double t) const {
    std::vector<std::optional<Broadcast>> out(heard_.size());
    for (std::size_t j = 0; j < heard_.size(); ++j) {
      for (auto b = heard_[j].rbegin(); b != heard_[j].rend(); ++b) {
        if (b->round > round || b->state.time > t - faults_.delay + 1e-9 || dropped(j, b->round))
          continue;
        out[j] = *b;
        break;
      }
    }
    return out;
  }

 private:
  [[nodiscard]] bool dropped(std::size_t from, std::uint32_t round) const {
    if (faults_.drop <= 0.0) return false;
    Rng rng(
        mix_seed(mix_seed(faults_.seed, own_), (static_cast<std::uint64_t>(from) << 32) | round));
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < faults_.drop;
  }

  std::size_t own_;
  ReceiveFaults faults_;
  std::vector<std::deque<Broadcast>> heard_;
  std::size_t keep_ = 32;
};

/// One agent's side of the fleet (docs/INTERFACES.md): its bus and topics, its mission, the
/// broadcasts it heard and the fleet's latest clock.
class AgentLoop {
 public:
  AgentLoop(const Scenario& sc, const SimulationConfig& config, DecisionPolicy& policy,
            const AgentOptions& o)
      : sc_(sc),
        o_(o),
        n_(sc.uavs.size()),
        bus_(o.domain, static_cast<int>(n_) + 1, o.network),
        state_writer_(bus_.writer(&tau4d_msgs_msg_dds__UavState__desc, fleet::kStateTopic)),
        state_reader_(bus_.reader(&tau4d_msgs_msg_dds__UavState__desc, fleet::kStateTopic)),
        clock_reader_(bus_.reader(&tau4d_msgs_msg_dds__Clock__desc, fleet::kClockTopic)),
        mission_(sc, config, policy, o.uav),
        inbox_(n_, o.uav, o.faults, config.sample_dt),
        flown_(sc.uavs[o.uav].start),
        before_(sc.uavs[o.uav].start) {
    if (!o.px4.ns.empty()) {
      px4_ = std::make_unique<fleet::Px4Offboard>(bus_, o.px4, sc.uavs[o.uav].start,
                                                  sc.uavs[o.uav].waypoints.back().position);
    }
  }

  /// Discovery on both sides, then "ready" (a round-0 message, repeated until the fleet's start
  /// clock of round 0 comes): a broadcast is never sent before its readers know its writer.
  void join() {
    const auto discovered = [&] {
      return fleet::Bus::readers_matched(state_writer_) >= static_cast<int>(n_) &&
             fleet::Bus::writers_matched(state_reader_) >= static_cast<int>(n_) - 1 &&
             fleet::Bus::writers_matched(clock_reader_) >= 1;
    };
    require(wait(state_reader_, o_.timeout, discovered), "to discover the fleet");
    if (px4_) px4_->warm_up();
    Broadcast ready;  // round 0, at the start state
    ready.uav = static_cast<std::uint32_t>(o_.uav);
    ready.state = sc_.uavs[o_.uav].start;
    const tau4d_msgs_msg_dds__UavState_ ready_message = fleet::to_message(ready, o_.mission);
    const auto deadline = Clock::now() + std::chrono::duration<double>(o_.timeout);
    while (!tick_) {
      fleet::checked(dds_write(state_writer_, &ready_message), "publish ready");
      wait(clock_reader_, 0.1, [&] { return tick_.has_value(); });
      require(Clock::now() <= deadline, "for the fleet's start");
    }
  }

  /// Every round: broadcast, (PX4) set points up to the broadcast state, the fleet's clock, the
  /// others' broadcasts of the round, then the mission's next step on what was heard.
  AgentSummary fly() {
    AgentSummary summary;
    const double t_ref = mission_.time(0);
    while (!mission_.done()) {
      const Broadcast own = mission_.broadcast();
      const tau4d_msgs_msg_dds__UavState_ message = fleet::to_message(own, o_.mission);
      fleet::checked(dds_write(state_writer_, &message), "publish the state");
      if (px4_ && own.state.time > flown_.time + 1e-9) {
        summary.setpoints += px4_->fly(flown_, own.state, t_ref);
        before_ = flown_;
        flown_ = own.state;
      }
      const auto round = static_cast<std::uint32_t>(mission_.round());
      require(wait(clock_reader_, o_.timeout, [&] { return tick_ && tick_->round >= round; }),
              "for the fleet's clock");
      if (!wait(state_reader_, o_.timeout, [&] { return unheard(round).empty(); })) {
        throw std::runtime_error(
            fmt::format("timed out waiting for the others' broadcasts of round {} from {}", round,
                        fleet::ids_of(sc_, unheard(round))));
      }
      mission_.next(inbox_.usable(round, mission_.time(round)));
      ++summary.rounds;
    }
    if (px4_) {  // on to the arrival, inclusive
      const KinematicState& arrival = mission_.result().samples.back();
      if (arrival.time > flown_.time + 1e-9) {
        summary.setpoints += px4_->fly(flown_, arrival, t_ref);
        before_ = flown_;
      }
      summary.setpoints += px4_->arrive(before_, arrival);
    }
    return summary;
  }

 private:
  void read() {
    fleet::take_all<tau4d_msgs_msg_dds__UavState_>(state_reader_, [&](const auto& m) {
      if (m.mission == o_.mission) inbox_.add(fleet::from_message(m));
    });
    fleet::take_all<tau4d_msgs_msg_dds__Clock_>(clock_reader_, [&](const auto& m) {
      if (m.mission != o_.mission || (tick_ && m.round <= tick_->round)) return;
      tick_ = m;
      gone_.assign(m.gone._buffer, m.gone._buffer + m.gone._length);
      tick_->gone = {};  // the buffer belongs to the loan
    });
  }

  template <class Done>
  bool wait(dds_entity_t reader, double timeout, Done done) {
    return fleet::wait_until(
        bus_, reader, timeout, done, [&] { read(); }, [] {});
  }

  static void require(bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string("timed out waiting ") + what);
  }

  /// The live UAVs whose broadcast of `round` has not come.
  [[nodiscard]] std::vector<std::size_t> unheard(std::uint32_t round) const {
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < n_; ++j) {
      if (j != o_.uav && std::find(gone_.begin(), gone_.end(), j) == gone_.end() &&
          !inbox_.has(j, round))
        out.push_back(j);
    }
    return out;
  }

  const Scenario& sc_;
  const AgentOptions& o_;
  std::size_t n_;
  fleet::Bus bus_;
  dds_entity_t state_writer_, state_reader_, clock_reader_;
  std::unique_ptr<fleet::Px4Offboard> px4_;
  AgentMission mission_;
  Inbox inbox_;
  std::optional<tau4d_msgs_msg_dds__Clock_> tick_;
  std::vector<std::uint32_t> gone_;
  KinematicState flown_;   // the state up to which set points went out
  KinematicState before_;  // the state before it
};

}  // namespace

AgentSummary run_agent(const Scenario& sc, const SimulationConfig& config, DecisionPolicy& policy,
                       const AgentOptions& o) {
  if (o.uav >= sc.uavs.size()) throw std::runtime_error("no such UAV");
  AgentLoop agent(sc, config, policy, o);
  agent.join();
  return agent.fly();
}

}  // namespace tau4d
