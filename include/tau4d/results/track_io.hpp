#pragma once
/// The track file `tau4d.track/1` (docs/INTERFACES.md).
#include <string>
#include <string_view>

#include "tau4d/experiments/tracking.hpp"

namespace tau4d {

inline constexpr std::string_view kTrackFormat = "tau4d.track/1";

std::string track_to_json(const PlanData& plan, const TrackOptions& options,
                          const TrackResult& result);

}  // namespace tau4d
