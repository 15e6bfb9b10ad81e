#include "tau4d/io/yaw_policy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tau4d {

YawMode parse_yaw_mode(const std::string& name) {
  if (name == "fixed") return YawMode::kFixed;
  if (name == "velocity") return YawMode::kVelocity;
  throw std::invalid_argument("must be fixed or velocity, not '" + name + "'");
}

double wrapped(double angle) {
  const double two_pi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

namespace {
double heading(const Vec3& v) { return std::atan2(v.y(), v.x()); }
double horizontal(const Vec3& v) { return std::hypot(v.x(), v.y()); }
}  // namespace

YawTrack::YawTrack(const YawOptions& options, const Vec3& start_velocity,
                   const Vec3& start_position, const Vec3& goal_position)
    : options_(options), yaw_(options.fixed) {
  if (options.mode != YawMode::kVelocity) return;
  const Vec3 to_goal = goal_position - start_position;
  if (horizontal(start_velocity) >= options.min_speed)
    yaw_ = heading(start_velocity);
  else if (horizontal(to_goal) > 1e-6)
    yaw_ = heading(to_goal);
  else
    yaw_ = 0.0;
}

YawTrack::Sample YawTrack::at(double t, const Vec3& velocity) {
  if (!started_) {
    started_ = true;
    time_ = t;
    return {yaw_, 0.0};
  }
  const double dt = t - time_;
  time_ = t;
  if (options_.mode != YawMode::kVelocity || !(dt > 0.0) ||
      horizontal(velocity) < options_.min_speed)
    return {yaw_, 0.0};
  const double turn = wrapped(heading(velocity) - yaw_);
  const double step = std::clamp(turn, -options_.max_rate * dt, options_.max_rate * dt);
  yaw_ += step;
  return {yaw_, step / dt};
}

}  // namespace tau4d
