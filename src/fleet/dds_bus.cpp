#include "dds_bus.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/socket.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace tau4d::fleet {

std::string network_config(const NetworkOptions& network, int participants) {
  // Room for this fleet alone: a second fleet on the domain finds no free index and says so
  // (fleets sharing a domain's topics interfere: one measured run of two timed out).
  const int room = participants + 1;
  std::vector<std::string> peers = network.peers;
  if (peers.empty() && network.interface == "lo") peers = {"127.0.0.1"};
  std::string peer_list;
  for (const std::string& p : peers) peer_list += fmt::format("<Peer Address=\"{}\"/>", p);
  return fmt::format(
      "<CycloneDDS><Domain Id=\"any\">"
      "<General><Interfaces><NetworkInterface name=\"{}\"/></Interfaces>"
      "<AllowMulticast>{}</AllowMulticast></General>"
      "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>{}</MaxAutoParticipantIndex>"
      "<Peers>{}</Peers></Discovery>"
      "</Domain></CycloneDDS>",
      network.interface, peers.empty() ? "true" : "false", room, peer_list);
}

namespace {

bool is_socket(int fd) {
  int type = 0;
  socklen_t size = sizeof type;
  return getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &size) == 0;
}

/// The process's open sockets (the listing's own descriptor is not one).
std::set<int> open_sockets() {
  std::set<int> fds;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int fd = std::atoi(entry.path().filename().string().c_str());
    if (is_socket(fd)) fds.insert(fd);
  }
  return fds;
}

/// The sockets Cyclone opened for this bus: close-on-exec (agents exec'd by the fleet do not
/// inherit them), and bound to the interface, because Cyclone binds them to INADDR_ANY.
void confine(const std::set<int>& before, const std::string& interface) {
  for (const int fd : open_sockets()) {
    if (before.count(fd) != 0) continue;
    fcntl(fd, F_SETFD, fcntl(fd, F_GETFD) | FD_CLOEXEC);
    if (setsockopt(fd, SOL_SOCKET, SO_BINDTODEVICE, interface.c_str(),
                   static_cast<socklen_t>(interface.size())) != 0) {
      throw std::runtime_error(fmt::format("DDS: cannot bind a socket to interface {}: {}",
                                           interface, std::strerror(errno)));
    }
  }
}

}  // namespace

dds_return_t checked(dds_return_t rc, const char* what) {
  if (rc < 0) throw std::runtime_error(fmt::format("DDS: {}: {}", what, dds_strretcode(rc)));
  return rc;
}

Bus::Bus(std::uint32_t domain, int participants, const NetworkOptions& network) {
  const std::string config = network_config(network, participants);
  const std::set<int> before = open_sockets();
  // Cyclone takes the participant index when the domain is created; none free: a busy domain.
  auto busy = [&](dds_return_t rc) {
    return std::runtime_error(fmt::format(
        "DDS domain {} is busy: no free participant index among its {} on this host (another "
        "fleet on it?); choose another --domain ({})",
        domain, participants + 2, dds_strretcode(rc)));
  };
  domain_ = dds_create_domain(domain, config.c_str());
  if (domain_ < 0) throw busy(domain_);
  participant_ = dds_create_participant(domain, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    dds_delete(domain_);
    throw busy(rc);
  }
  waitset_ = checked(dds_create_waitset(participant_), "create a waitset");
  try {
    confine(before, network.interface);
  } catch (...) {
    dds_delete(participant_);
    dds_delete(domain_);
    throw;
  }
}

Bus::~Bus() {
  dds_delete(participant_);
  dds_delete(domain_);
}

namespace {
/// Reliable. The fleet's topics (depth 0): transient-local, a writer keeping its last 8 samples
/// and a reader keeping all (the lockstep bounds what is outstanding to about two rounds): a
/// reader that syncs with a writer late still gets what it wrote since. A stream (depth > 0):
/// volatile keep-last `depth`, ROS 2's default.
dds_qos_t* fleet_qos(int depth, bool writer) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  // A participant's own writers and readers do not match: the discovery counts are then counts
  // of the others, and a barrier on them cannot pass with a peer still unmatched.
  dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
  if (depth > 0) {
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  } else {
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    if (writer)
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 8);
    else
      dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  }
  return qos;
}
}  // namespace

dds_entity_t Bus::topic(const dds_topic_descriptor_t* type, const char* name) {
  return checked(dds_create_topic(participant_, type, name, nullptr, nullptr), "create a topic");
}

dds_entity_t Bus::writer(const dds_topic_descriptor_t* type, const char* topic_name, int depth) {
  const dds_entity_t t = topic(type, topic_name);
  dds_qos_t* qos = fleet_qos(depth, true);
  const dds_entity_t w = dds_create_writer(participant_, t, qos, nullptr);
  dds_delete_qos(qos);
  return checked(w, "create a writer");
}

dds_entity_t Bus::reader(const dds_topic_descriptor_t* type, const char* topic_name, int depth) {
  const dds_entity_t t = topic(type, topic_name);
  dds_qos_t* qos = fleet_qos(depth, false);
  const dds_entity_t r = dds_create_reader(participant_, t, qos, nullptr);
  dds_delete_qos(qos);
  checked(r, "create a reader");
  const dds_entity_t cond = checked(dds_create_readcondition(r, DDS_ANY_STATE), "a condition");
  checked(dds_waitset_attach(waitset_, cond, r), "attach a reader");
  return r;
}

int Bus::readers_matched(dds_entity_t writer) {
  dds_publication_matched_status_t s;
  checked(dds_get_publication_matched_status(writer, &s), "matched readers");
  return static_cast<int>(s.current_count);
}

int Bus::writers_matched(dds_entity_t reader) {
  dds_subscription_matched_status_t s;
  checked(dds_get_subscription_matched_status(reader, &s), "matched writers");
  return static_cast<int>(s.current_count);
}

bool Bus::wait_for_data(dds_entity_t reader, double seconds) {
  dds_attach_t triggered[8];
  const dds_return_t n =
      dds_waitset_wait(waitset_, triggered, 8, static_cast<dds_duration_t>(seconds * 1e9));
  checked(n, "wait");
  for (dds_return_t a = 0; a < n; ++a) {
    if (triggered[a] == reader) return true;
  }
  return false;
}

std::string ids_of(const Scenario& sc, const std::vector<std::size_t>& uavs) {
  std::string ids;
  for (const std::size_t j : uavs) ids += (ids.empty() ? "" : ", ") + sc.uavs[j].id;
  return ids;
}

namespace {
void put(double (&out)[3], const Vec3& v) {
  for (int a = 0; a < 3; ++a) out[a] = v[a];
}
Vec3 get(const double (&in)[3]) { return {in[0], in[1], in[2]}; }
}  // namespace

builtin_interfaces_msg_dds__Time_ ros_time(double seconds) {
  const auto ns = static_cast<long long>(std::llround(seconds * 1e9));
  long long sec = ns / 1000000000LL, rest = ns % 1000000000LL;
  if (rest < 0) {
    rest += 1000000000LL;
    --sec;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rest)};
}

tau4d_msgs_msg_dds__UavState_ to_message(const Broadcast& b, std::uint64_t mission) {
  tau4d_msgs_msg_dds__UavState_ m{};
  m.stamp = ros_time(b.state.time);
  m.mission = mission;
  m.uav = b.uav;
  m.round = b.round;
  m.time = b.state.time;
  put(m.position, b.state.position);
  put(m.velocity, b.state.velocity);
  put(m.acceleration, b.state.acceleration);
  put(m.k, b.k);
  m.plan_start_time = b.plan.start.time;
  put(m.plan_start_position, b.plan.start.position);
  put(m.plan_start_velocity, b.plan.start.velocity);
  m.plan_goal_time = b.plan.goal.time;
  put(m.plan_goal_position, b.plan.goal.position);
  put(m.plan_goal_velocity, b.plan.goal.velocity);
  put(m.plan_k, b.plan.k);
  m.decided = b.decision.has_value();
  if (b.decision) {
    const DecisionRecord& d = *b.decision;
    m.decision_time = d.time;
    put(m.decision_k, d.k);
    m.group_size = d.group_size;
    m.decision_seconds = d.decision_time_s;
    m.fallback_axes = d.fallback_axes;
    m.evaluations = d.evaluations;
    m.constraint_violation = d.constraint_violation;
    m.feasible = d.feasible;
    m.stop = static_cast<std::uint8_t>(d.stop);
  }
  return m;
}

Broadcast from_message(const tau4d_msgs_msg_dds__UavState_& m) {
  Broadcast b;
  b.uav = m.uav;
  b.round = m.round;
  b.state = {m.time, get(m.position), get(m.velocity), get(m.acceleration)};
  b.k = get(m.k);
  b.plan.start = {m.plan_start_time, get(m.plan_start_position), get(m.plan_start_velocity),
                  Vec3::Zero()};
  b.plan.goal = {m.plan_goal_time, get(m.plan_goal_position), get(m.plan_goal_velocity)};
  b.plan.k = get(m.plan_k);
  if (m.decided) {
    DecisionRecord d;
    d.time = m.decision_time;
    d.k = get(m.decision_k);
    d.group_size = m.group_size;
    d.decision_time_s = m.decision_seconds;
    d.fallback_axes = m.fallback_axes;
    d.evaluations = m.evaluations;
    d.constraint_violation = m.constraint_violation;
    d.feasible = m.feasible;
    d.stop = static_cast<OptimizerStop>(m.stop);
    b.decision = d;
  }
  return b;
}

}  // namespace tau4d::fleet
