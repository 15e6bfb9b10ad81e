#pragma once
// PX4 offboard control from an agent (px4_msgs of PX4 v1.15 over uXRCE-DDS): the
// OffboardControlMode heartbeat at 10 Hz of wall time from before the first setpoint to after the
// last, TrajectorySetpoints along the flown track paced to wall time, and with `arm` the
// VehicleCommands that switch the vehicle to offboard and arm it.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "dds_bus.hpp"
#include "fleet.hpp"
#include "tau4d/io/export_io.hpp"

namespace tau4d::fleet {

/// PX4's topic `name` under the namespace: rt/NS/fmu/in/name.
std::string px4_topic(const std::string& ns, const std::string& name);

class Px4Offboard {
 public:
  Px4Offboard(Bus& bus, const Px4Options& options, const KinematicState& start,
              const Vec3& goal_position);
  ~Px4Offboard();
  Px4Offboard(const Px4Offboard&) = delete;
  Px4Offboard& operator=(const Px4Offboard&) = delete;

  /// The heartbeat starts; the start state goes out as a setpoint at 10 Hz for a second (PX4
  /// switches to offboard only with setpoints coming), then, with `arm`, the commands.
  void warm_up();
  /// The setpoints at t0 + n/rate in [a.time, b.time), each published at its wall time.
  std::size_t fly(const KinematicState& a, const KinematicState& b, double t0);
  /// The arrival's setpoint (on the step from `before`), then the final state held for a
  /// second; then the heartbeat stops.
  std::size_t arrive(const KinematicState& before, const KinematicState& arrival);

 private:
  void publish(const Px4Setpoint& s);
  void command(std::uint32_t command, float param1, float param2);
  void pace(double t);
  void heartbeat();

  Px4Options o_;
  dds_entity_t setpoints_, modes_, commands_;
  KinematicState start_;
  YawTrack yaw_;
  std::chrono::steady_clock::time_point anchor_;
  double anchor_time_ = 0.0;
  bool anchored_ = false;
  std::atomic<bool> beating_{false};
  std::thread beat_;
};

}  // namespace tau4d::fleet
