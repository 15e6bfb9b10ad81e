#pragma once
/// The campaign results file: one JSON object per line (JSON Lines), one line per (case, planner).
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "tau4d/experiments/campaign.hpp"

namespace tau4d {

/// {"case", "name", "class", "planner", "uavs", "exit", "verified", "violations", "cost_mean",
/// "plan_seconds"} on one line, with the newline. Throws NonFiniteError for a non-finite number.
std::string campaign_record_to_json(const CampaignRecord& record);

/// The record of one results line; no value for a torn or foreign line (a kill mid-write).
std::optional<CampaignRecord> parse_campaign_line(std::string_view line);

}  // namespace tau4d
