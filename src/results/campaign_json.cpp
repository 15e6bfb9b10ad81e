#include "json_util.hpp"
#include "tau4d/results/campaign_io.hpp"

namespace tau4d {

using io::Json;

std::string campaign_record_to_json(const CampaignRecord& r) {
  Json violations = Json::object();
  for (const auto& [kind, count] : r.violations) violations[kind] = count;
  const Json j = {{"case", r.case_index},     {"name", r.case_name},
                  {"class", r.case_class},    {"planner", r.planner},
                  {"uavs", r.uavs},           {"exit", r.exit},
                  {"verified", r.verified},   {"violations", violations},
                  {"cost_mean", r.cost_mean}, {"plan_seconds", r.plan_seconds}};
  io::require_finite(j, "a campaign record");
  return j.dump() + "\n";
}

std::optional<CampaignRecord> parse_campaign_line(std::string_view line) {
  const Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    CampaignRecord r;
    r.case_index = j.at("case").get<int>();
    r.case_name = j.at("name").get<std::string>();
    r.case_class = j.at("class").get<std::string>();
    r.planner = j.at("planner").get<std::string>();
    r.uavs = j.at("uavs").get<int>();
    r.exit = j.at("exit").get<int>();
    r.verified = j.at("verified").get<bool>();
    for (const auto& [kind, count] : j.at("violations").items())
      r.violations[kind] = count.get<int>();
    r.cost_mean = j.at("cost_mean").get<double>();
    r.plan_seconds = j.at("plan_seconds").get<double>();
    return r;
  } catch (const Json::exception&) {
    return std::nullopt;
  }
}

}  // namespace tau4d
