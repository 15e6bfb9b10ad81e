#pragma once
/// The yaw a vehicle flies along a plan (tau4d plans positions only): fixed, or facing the
/// horizontal velocity with a bounded yaw rate. ENU: yaw 0 is east, counter-clockwise positive.
/// The PX4 stream (live and CSV) and the Crazyswarm pieces take it from here.
#include <string>

#include "tau4d/core/types.hpp"

namespace tau4d {

enum class YawMode { kFixed, kVelocity };

struct YawOptions {
  YawMode mode = YawMode::kFixed;
  double fixed = 0.0;          ///< rad ENU, the fixed mode's yaw (0: nose east)
  double max_rate = 0.785398;  ///< rad/s, the velocity mode's bound (45°/s, PX4's MPC_YAWRAUTO_MAX)
  double min_speed = 0.5;      ///< m/s: below this horizontal speed the yaw holds
};

/// "fixed" or "velocity"; throws std::invalid_argument otherwise.
YawMode parse_yaw_mode(const std::string& name);

/// One vehicle's yaw over time-ordered instants. The velocity mode starts facing the start
/// velocity, or the goal where the start is a hover, and turns toward the heading of the velocity
/// at most max_rate·Δt per step. Yaw is unwrapped (continuous); `wrapped` maps it into (−π, π].
class YawTrack {
 public:
  YawTrack(const YawOptions& options, const Vec3& start_velocity, const Vec3& start_position,
           const Vec3& goal_position);
  struct Sample {
    double yaw = 0.0;   ///< rad ENU, unwrapped
    double rate = 0.0;  ///< rad/s over the step that reached it (0 at the first instant)
  };
  /// The yaw at t (≥ the previous call's t) for the velocity flown then.
  Sample at(double t, const Vec3& velocity);
  [[nodiscard]] bool controlled_rate() const { return options_.mode == YawMode::kVelocity; }

 private:
  YawOptions options_;
  double yaw_ = 0.0, time_ = 0.0;
  bool started_ = false;
};

/// An angle in (−π, π].
double wrapped(double angle);

}  // namespace tau4d
