#pragma once
/// The campaign results file: one JSON object per line (JSON Lines), one line per (case, planner).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tau4d/experiments/campaign.hpp"

namespace tau4d {

/// {"case", "name", "class", "planner", "uavs", "exit", "verified", "violations", "cost_mean",
/// "plan_seconds"} on one line, with the newline. Throws NonFiniteError for a non-finite number.
std::string campaign_record_to_json(const CampaignRecord& record);

/// The record of one results line; no value for a torn or foreign line (a kill mid-write).
std::optional<CampaignRecord> parse_campaign_line(std::string_view line);

/// What made a results file: its first line, so that a resume continues only the same campaign.
struct CampaignIdentity {
  std::string preset;
  std::uint64_t seed = 0;
  int count = 0;
  std::vector<std::string> planners;
  std::string model_sha256;  ///< SHA-256 of the model's content (hex), empty without a model
  std::string decisions;
  bool repair = false;
  std::string shard;  ///< "I/N"
};

/// {"campaign": {"preset", "seed", "count", "planners", "model_sha256", "decisions", "repair",
/// "shard"}} on one line, with the newline.
std::string campaign_identity_to_json(const CampaignIdentity& identity);

/// The identity of a results file's first line; no value when the line is not one.
std::optional<CampaignIdentity> parse_campaign_identity(std::string_view line);

/// Empty when both name the same campaign; else the first difference, as "--seed: the results
/// file was made with 1, not 2".
std::string identity_difference(const CampaignIdentity& file, const CampaignIdentity& run);

/// The records of a results file's text made by the campaign `identity` (its first line).
struct CampaignResults {
  std::vector<CampaignRecord> records;  ///< in file order, each (case, planner) once
  std::string kept;                     ///< the text without torn or repeated lines
  bool torn = false;                    ///< a line was dropped (a kill mid-write, a repeat)
};

/// Reads `text` (the file `path`; empty: a new campaign). A torn last line and repeated (case,
/// planner) pairs are dropped. A file of another campaign, or a record outside this campaign's
/// cases and planners, is an InputError naming the file (and the line).
CampaignResults parse_campaign_results(const std::string& path, const std::string& text,
                                       const CampaignIdentity& identity);

}  // namespace tau4d
