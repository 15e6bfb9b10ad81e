#pragma once
/// The train log `tau4d.trainlog/1` (docs/INTERFACES.md).
#include <string>
#include <string_view>

#include "tau4d/experiments/training.hpp"

namespace tau4d {

inline constexpr std::string_view kTrainLogFormat = "tau4d.trainlog/1";

/// JSON text of a train log.
std::string trainlog_to_json(const TrainResult& result, const TrainOptions& options);

}  // namespace tau4d
