#pragma once
// The fleet's DDS side (Cyclone DDS's C API, private to the fleet module): one participant on a
// loopback-only domain, the state and clock topics of tau4d_msgs and PX4's setpoint topic, and
// the conversions between tau4d's broadcasts and the generated message structs.
#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "fleet.hpp"
#include "px4_msgs.h"
#include "tau4d/sim/broadcast.hpp"
#include "tau4d_msgs.h"

namespace tau4d::fleet {

inline constexpr const char* kStateTopic = "rt/tau4d/state";
inline constexpr const char* kClockTopic = "rt/tau4d/clock";

/// The Cyclone configuration of a fleet on `network`: its interface only, unicast discovery of the
/// peers (127.0.0.1 on lo) with room for `participants` participant indices per host, multicast
/// only for an interface without peers.
std::string network_config(const NetworkOptions& network, int participants);

/// One participant on its own domain (created with the network's configuration); its sockets
/// close on exec and are bound to the interface (SO_BINDTODEVICE). Closes both.
class Bus {
 public:
  Bus(std::uint32_t domain, int participants, const NetworkOptions& network = {});
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// Reliable and volatile, as ROS 2's default; keep-all unless a keep-last `depth` is given
  /// (ROS 2 tools read either with their reliable default QoS).
  dds_entity_t writer(const dds_topic_descriptor_t* type, const char* topic, int depth = 0);
  dds_entity_t reader(const dds_topic_descriptor_t* type, const char* topic, int depth = 0);
  /// How many remote readers a writer reaches / remote writers a reader hears.
  static int readers_matched(dds_entity_t writer);
  static int writers_matched(dds_entity_t reader);
  /// Blocks up to `seconds` for data on `reader` (false on timeout).
  bool wait_for_data(dds_entity_t reader, double seconds);

 private:
  dds_entity_t topic(const dds_topic_descriptor_t* type, const char* name);

  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t waitset_ = 0;
  std::vector<dds_entity_t> attached_;
};

/// Throws std::runtime_error naming `what` when a DDS call returned an error.
dds_return_t checked(dds_return_t rc, const char* what);

/// Seconds as builtin_interfaces/Time: whole seconds (floor) and nanoseconds in [0, 1e9).
builtin_interfaces_msg_dds__Time_ ros_time(double seconds);

tau4d_msgs_msg_dds__UavState_ to_message(const Broadcast& b, std::uint64_t mission);
Broadcast from_message(const tau4d_msgs_msg_dds__UavState_& m);

/// Takes every sample waiting on `reader` and hands each valid one to `use`.
template <typename Message, typename Use>
void take_all(dds_entity_t reader, Use&& use) {
  constexpr int kBatch = 64;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (int s = 0; s < n; ++s) {
      if (infos[s].valid_data) use(*static_cast<const Message*>(samples[s]));
    }
    dds_return_loan(reader, samples, n);
    if (n < kBatch) return;
  }
}

/// Calls `read()` and `check()` until `ready()` holds, blocking on `reader`'s data between tries;
/// false once `timeout` s have passed without it.
template <typename Ready, typename Read, typename Check>
bool wait_until(Bus& bus, dds_entity_t reader, double timeout, Ready&& ready, Read&& read,
                Check&& check) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  for (;;) {
    read();
    if (ready()) return true;
    check();
    if (std::chrono::steady_clock::now() > deadline) return false;
    bus.wait_for_data(reader, 0.05);
  }
}

/// "uav1, uav4": the ids of `uavs` in `scenario`.
std::string ids_of(const Scenario& scenario, const std::vector<std::size_t>& uavs);

}  // namespace tau4d::fleet
