#include "px4_offboard.hpp"

#include <cmath>

namespace tau4d::fleet {

namespace {

/// µs of the publishing host's system clock, as a ROS 2 node's now(): PX4's uXRCE-DDS client
/// maps it onto PX4's own clock (time since boot) with its timesync.
std::uint64_t now_us() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

void put(float (&out)[3], const Vec3& v) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

constexpr std::uint32_t kComponentArmDisarm = 400;  // MAV_CMD_COMPONENT_ARM_DISARM
constexpr std::uint32_t kDoSetMode = 176;           // MAV_CMD_DO_SET_MODE
constexpr float kCustomMode = 1.0F, kPx4Offboard = 6.0F;

}  // namespace

std::string px4_topic(const std::string& ns, const std::string& name) {
  return "rt/" + ns + "/fmu/in/" + name;
}

Px4Offboard::Px4Offboard(Bus& bus, const Px4Options& options, const KinematicState& start,
                         const Vec3& goal_position)
    : o_(options),
      // Streams: keep-last 10, volatile, as ROS 2's default QoS and PX4's bridge read them.
      setpoints_(bus.writer(&px4_msgs_msg_dds__TrajectorySetpoint__desc,
                            px4_topic(options.ns, "trajectory_setpoint").c_str(), 10)),
      modes_(bus.writer(&px4_msgs_msg_dds__OffboardControlMode__desc,
                        px4_topic(options.ns, "offboard_control_mode").c_str(), 10)),
      commands_(bus.writer(&px4_msgs_msg_dds__VehicleCommand__desc,
                           px4_topic(options.ns, "vehicle_command").c_str(), 10)),
      start_(start),
      yaw_(options.yaw, start.velocity, start.position, goal_position) {}

Px4Offboard::~Px4Offboard() {
  beating_ = false;
  if (beat_.joinable()) beat_.join();
}

void Px4Offboard::heartbeat() {
  px4_msgs_msg_dds__OffboardControlMode_ m{};
  m.timestamp = now_us();
  m.position = m.velocity = m.acceleration = true;  // the setpoints carry all three
  checked(dds_write(modes_, &m), "publish the offboard control mode");
}

void Px4Offboard::publish(const Px4Setpoint& s) {
  px4_msgs_msg_dds__TrajectorySetpoint_ m{};
  m.timestamp = now_us();
  put(m.position, s.position);
  put(m.velocity, s.velocity);
  put(m.acceleration, s.acceleration);
  put(m.jerk, s.jerk);
  m.yaw = static_cast<float>(s.yaw);
  m.yawspeed = static_cast<float>(s.yawspeed);
  checked(dds_write(setpoints_, &m), "publish a setpoint");
}

void Px4Offboard::command(std::uint32_t command, float param1, float param2) {
  px4_msgs_msg_dds__VehicleCommand_ m{};
  m.timestamp = now_us();
  m.param1 = param1;
  m.param2 = param2;
  m.command = command;
  m.target_system = o_.system;
  m.target_component = 1;
  m.source_system = 1;
  m.source_component = 1;
  m.from_external = true;
  checked(dds_write(commands_, &m), "publish a vehicle command");
}

void Px4Offboard::warm_up() {
  heartbeat();  // before the first setpoint
  beating_ = true;
  beat_ = std::thread([this] {
    while (beating_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      heartbeat();
    }
  });
  YawTrack hold = yaw_;
  for (int n = 0; n < 10; ++n) {
    publish(px4_setpoint(start_, start_, start_.time, px4_origin(start_.time), hold));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (o_.arm) {
    command(kDoSetMode, kCustomMode, kPx4Offboard);
    command(kComponentArmDisarm, 1.0F, 0.0F);
  }
}

/// Waits until mission time t's wall time: the first setpoint of the stream sets the anchor.
void Px4Offboard::pace(double t) {
  if (!anchored_) {
    anchored_ = true;
    anchor_ = std::chrono::steady_clock::now();
    anchor_time_ = t;
  }
  if (o_.speed <= 0.0) return;
  std::this_thread::sleep_until(anchor_ +
                                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>((t - anchor_time_) / o_.speed)));
}

std::size_t Px4Offboard::fly(const KinematicState& a, const KinematicState& b, double t0) {
  std::size_t count = 0;
  const auto first = static_cast<long>(std::ceil((a.time - t0) * o_.rate - 1e-9));
  for (long n = first;; ++n) {
    const double t = t0 + static_cast<double>(n) / o_.rate;
    if (t >= b.time - 1e-9) break;
    pace(t);
    publish(px4_setpoint(a, b, t, px4_origin(t0), yaw_));
    ++count;
  }
  return count;
}

std::size_t Px4Offboard::arrive(const KinematicState& before, const KinematicState& arrival) {
  pace(arrival.time);
  const Px4Setpoint last =
      px4_setpoint(before, arrival, arrival.time, px4_origin(anchor_time_), yaw_);
  for (int n = 0; n < 11; ++n) {  // the arrival, then the hold
    publish(last);
    if (n < 10) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  beating_ = false;
  if (beat_.joinable()) beat_.join();
  return 1;
}

}  // namespace tau4d::fleet
