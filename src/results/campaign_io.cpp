#include "tau4d/results/campaign_io.hpp"

#include <algorithm>
#include <set>

#include "json_util.hpp"
#include "tau4d/io/config_io.hpp"
#include "tau4d/io/errors.hpp"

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

std::string campaign_identity_to_json(const CampaignIdentity& c) {
  const Json j = {
      {"campaign",
       {{"preset", c.preset},
        {"seed", c.seed},
        {"count", c.count},
        {"planners", c.planners},
        {"model_sha256", c.model_sha256},
        {"decisions", c.decisions},
        {"repair", c.repair},
        {"shard", c.shard}}},
      {"provenance",
       Json::parse(provenance_to_json(run_config_to_json(SimulationConfig{}, nullptr, nullptr)))}};
  return j.dump() + "\n";
}

std::optional<CampaignIdentity> parse_campaign_identity(std::string_view line) {
  const Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("campaign")) return std::nullopt;
  try {
    const Json& c = j.at("campaign");
    CampaignIdentity id;
    id.preset = c.at("preset").get<std::string>();
    id.seed = c.at("seed").get<std::uint64_t>();
    id.count = c.at("count").get<int>();
    id.planners = c.at("planners").get<std::vector<std::string>>();
    id.model_sha256 = c.at("model_sha256").get<std::string>();
    id.decisions = c.at("decisions").get<std::string>();
    id.repair = c.at("repair").get<bool>();
    id.shard = c.at("shard").get<std::string>();
    return id;
  } catch (const Json::exception&) {
    return std::nullopt;
  }
}

namespace {
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}
std::string shown(const std::string& value) { return value.empty() ? "none" : value; }
}  // namespace

std::string identity_difference(const CampaignIdentity& file, const CampaignIdentity& run) {
  auto differ = [](const char* option, const std::string& made, const std::string& now) {
    return std::string(option) + ": the results file was made with " + shown(made) + ", not " +
           shown(now);
  };
  if (file.preset != run.preset) return differ("--preset", file.preset, run.preset);
  if (file.seed != run.seed)
    return differ("--seed", std::to_string(file.seed), std::to_string(run.seed));
  if (file.count != run.count)
    return differ("--count", std::to_string(file.count), std::to_string(run.count));
  if (file.planners != run.planners)
    return differ("--planners", joined(file.planners), joined(run.planners));
  if (file.model_sha256 != run.model_sha256)
    return differ("--model (SHA-256 of its content)", file.model_sha256, run.model_sha256);
  if (file.decisions != run.decisions) return differ("--decisions", file.decisions, run.decisions);
  if (file.repair != run.repair)
    return differ("--repair", file.repair ? "on" : "off", run.repair ? "on" : "off");
  if (file.shard != run.shard) return differ("--shard", file.shard, run.shard);
  return {};
}

namespace {

bool in_campaign(const CampaignRecord& r, const CampaignIdentity& identity) {
  return r.case_index >= 0 && r.case_index < identity.count &&
         std::find(identity.planners.begin(), identity.planners.end(), r.planner) !=
             identity.planners.end();
}

/// The identity of a results file's text, checked against the campaign's (InputError).
std::size_t check_identity(const std::string& path, const std::string& text,
                           const CampaignIdentity& identity) {
  const std::size_t first_end = text.find('\n');
  const auto made = first_end == std::string::npos
                        ? std::nullopt
                        : parse_campaign_identity(std::string_view(text).substr(0, first_end));
  if (!made) throw InputError(path, "", "does not start with a campaign's identity line");
  if (const std::string d = identity_difference(*made, identity); !d.empty())
    throw InputError(path, "", d + " (this file is another campaign's; choose another --out)");
  return first_end;
}

}  // namespace

CampaignResults parse_campaign_results(const std::string& path, const std::string& text,
                                       const CampaignIdentity& identity) {
  CampaignResults out;
  if (text.empty()) return out;
  const std::size_t first_end = check_identity(path, text, identity);
  out.kept = text.substr(0, first_end + 1);
  std::size_t start = first_end + 1;
  std::set<std::pair<int, std::string>> seen;
  for (int line_no = 2; start < text.size(); ++line_no) {
    const std::size_t end = text.find('\n', start);
    const std::string line =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    const auto record = end == std::string::npos ? std::nullopt : parse_campaign_line(line);
    if (record && !in_campaign(*record, identity)) {
      throw InputError(path, "line " + std::to_string(line_no),
                       "case " + std::to_string(record->case_index) + " of " + record->planner +
                           " is outside the campaign");
    }
    if (!record || !seen.insert({record->case_index, record->planner}).second) {
      out.torn = true;
      continue;
    }
    out.records.push_back(*record);
    out.kept += line + "\n";
  }
  return out;
}

}  // namespace tau4d
