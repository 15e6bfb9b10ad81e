#pragma once
/// A sampled 4D reference (a plan's samples) evaluated between samples: cubic Hermite on
/// position and velocity, linear on acceleration.
#include <vector>

#include "tau4d/core/types.hpp"

namespace tau4d {

class SampledReference {
 public:
  explicit SampledReference(std::vector<KinematicState> samples);
  /// State at time t, clamped to the sampled span.
  [[nodiscard]] KinematicState at(double t) const;
  [[nodiscard]] double start_time() const { return samples_.front().time; }
  [[nodiscard]] double end_time() const { return samples_.back().time; }
  [[nodiscard]] const std::vector<KinematicState>& samples() const { return samples_; }

 private:
  std::vector<KinematicState> samples_;
};

}  // namespace tau4d
