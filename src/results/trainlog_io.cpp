#include "tau4d/results/trainlog_io.hpp"

#include "json_util.hpp"
#include "tau4d/io/config_io.hpp"

namespace tau4d {

using io::Json;

std::string trainlog_to_json(const TrainResult& result, const TrainOptions& options) {
  Json doc;
  doc["format"] = kTrainLogFormat;
  doc["seed"] = options.seed;
  doc["episodes_per_case"] = options.episodes;
  Json cases = Json::array();
  for (const auto& e : result.log) {
    if (e.episode == 0) cases.push_back(e.case_name);
  }
  doc["cases"] = cases;
  Json episodes = Json::array();
  for (const auto& e : result.log) {
    episodes.push_back(
        {{"case", e.case_index}, {"episode", e.episode}, {"cost_mean", e.cost_mean}});
  }
  doc["episodes"] = std::move(episodes);
  doc["last_case_cost_mean"] = result.last_case_mean;
  doc["last_case_cost_std"] = result.last_case_std;
  doc["converged"] = result.converged;
  doc["training_seconds"] = result.seconds;
  doc["config"] = Json::parse(maql_config_to_json(options.maql));
  io::require_measured(doc, "the training log");
  return doc.dump(1) + "\n";
}

}  // namespace tau4d
