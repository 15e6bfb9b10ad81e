#include "tau4d/learning/maql_model.hpp"

#include <algorithm>

#include "tau4d/core/random.hpp"

namespace tau4d {

MaqlModel MaqlModel::create(const MaqlConfig& config, std::uint64_t seed) {
  MaqlModel model;
  model.config = config;
  model.config.learner.state_dim = model.state_dim();
  model.seed = seed;
  const int count = std::max(1, config.network_count());
  for (int i = 0; i < count; ++i) {
    Rng rng(mix_seed(seed, 1000 + static_cast<std::uint64_t>(i)));
    model.agents.emplace_back(model.config.learner, rng);
  }
  return model;
}

double MaqlConfig::parameter_count() const {
  WfnnqConfig one = learner;
  one.state_dim = state_dim();
  return wfnnq_parameters(one) * network_count();
}

void InputRange::widen(const Eigen::VectorXd& state) {
  if (empty()) {
    lo = hi = state;
    return;
  }
  lo = lo.cwiseMin(state);
  hi = hi.cwiseMax(state);
}

std::string_view to_string(MaqlDecisions decisions) {
  return decisions == MaqlDecisions::kEvent ? "event" : "one-shot";
}

std::optional<MaqlDecisions> decisions_from_string(std::string_view text) {
  if (text == "one-shot") return MaqlDecisions::kOneShot;
  if (text == "event") return MaqlDecisions::kEvent;
  return std::nullopt;
}

std::string_view maql_input_name(const MaqlConfig& config, int input) {
  static constexpr std::string_view kNames[] = {"chi_x", "chi_y",  "chi_z",  "dv_x",
                                                "dv_y",  "dv_z",   "vT_x",   "vT_y",
                                                "vT_z",  "frep_x", "frep_y", "frep_z"};
  if (input >= 0 && input < 12) return kNames[input];
  if (input == 12 && config.time_to_go_input) return "tgo";
  return input == config.state_dim() - 1 && config.traffic_input ? "traffic" : "?";
}

}  // namespace tau4d
