// A PX4 vehicle's side of the offboard link, as far as the test needs it: subscribes to
// rt/NS/fmu/in/{trajectory_setpoint, offboard_control_mode, vehicle_command} with the px4_msgs
// types of px4_msgs_v1_15.idl (ROS 2's default QoS: reliable, volatile) and prints every sample
// as one line (S: setpoint, M: control mode, C: command), until `quiet` s pass without one after
// the first, or `timeout` s in all. Usage: tau4d_px4_listener DOMAIN NS QUIET TIMEOUT; the Cyclone
// configuration comes from CYCLONEDDS_URI.
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "px4_msgs_v1_15.h"

namespace {

dds_entity_t reader(dds_entity_t participant, const dds_topic_descriptor_t* type,
                    const std::string& topic) {
  const dds_entity_t t = dds_create_topic(participant, type, topic.c_str(), nullptr, nullptr);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t r = dds_create_reader(participant, t, qos, nullptr);
  dds_delete_qos(qos);
  if (r < 0) std::exit(2);
  return r;
}

template <typename Message, typename Print>
int take(dds_entity_t r, Print print) {
  void* samples[64] = {};
  dds_sample_info_t infos[64];
  const int n = dds_take(r, samples, infos, 64, 64);
  for (int i = 0; i < n; ++i)
    if (infos[i].valid_data) print(*static_cast<const Message*>(samples[i]));
  if (n > 0) dds_return_loan(r, samples, n);
  return n > 0 ? n : 0;
}

void print_setpoint(const px4_msgs_msg_dds__TrajectorySetpoint_& m) {
  std::printf("S %llu", static_cast<unsigned long long>(m.timestamp));
  for (const float* v : {m.position, m.velocity, m.acceleration, m.jerk})
    for (int i = 0; i < 3; ++i) std::printf(" %.9g", v[i]);
  std::printf(" %.9g %.9g\n", m.yaw, m.yawspeed);
}

void print_mode(const px4_msgs_msg_dds__OffboardControlMode_& m) {
  std::printf("M %llu %d %d %d %d %d %d %d\n", static_cast<unsigned long long>(m.timestamp),
              m.position, m.velocity, m.acceleration, m.attitude, m.body_rate, m.thrust_and_torque,
              m.direct_actuator);
}

void print_command(const px4_msgs_msg_dds__VehicleCommand_& m) {
  std::printf("C %llu %u %.9g %.9g %u %u %u %u %u %d\n",
              static_cast<unsigned long long>(m.timestamp), m.command, m.param1, m.param2,
              m.target_system, m.target_component, m.source_system, m.source_component,
              m.confirmation, m.from_external);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) return 2;
  const auto domain = static_cast<dds_domainid_t>(std::atoi(argv[1]));
  const std::string prefix = std::string("rt/") + argv[2] + "/fmu/in/";
  const double quiet = std::atof(argv[3]), timeout = std::atof(argv[4]);
  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) return 2;
  const dds_entity_t setpoints = reader(participant, &px4_msgs_msg_dds__TrajectorySetpoint__desc,
                                        prefix + "trajectory_setpoint");
  const dds_entity_t modes = reader(participant, &px4_msgs_msg_dds__OffboardControlMode__desc,
                                    prefix + "offboard_control_mode");
  const dds_entity_t commands =
      reader(participant, &px4_msgs_msg_dds__VehicleCommand__desc, prefix + "vehicle_command");
  std::printf("ready\n");
  std::fflush(stdout);
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  bool heard = false;
  for (;;) {
    const int n = take<px4_msgs_msg_dds__TrajectorySetpoint_>(setpoints, print_setpoint) +
                  take<px4_msgs_msg_dds__OffboardControlMode_>(modes, print_mode) +
                  take<px4_msgs_msg_dds__VehicleCommand_>(commands, print_command);
    const auto now = Clock::now();
    if (n > 0) {
      heard = true;
      last = now;
    }
    if (heard && std::chrono::duration<double>(now - last).count() > quiet) break;
    if (std::chrono::duration<double>(now - start).count() > timeout) break;
    if (n == 0) dds_sleepfor(DDS_MSECS(5));
  }
  std::fflush(stdout);
  dds_delete(participant);
  return 0;
}
