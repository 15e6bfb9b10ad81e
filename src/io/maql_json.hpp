#pragma once
// MaqlConfig ↔ JSON, shared by the run configuration and the model file (private to io).
#include "json_util.hpp"
#include "tau4d/learning/maql_model.hpp"

namespace tau4d::io {

Json maql_config_json(const MaqlConfig& config);
/// Applies the keys present in `node` (all optional, unknown keys rejected) to `config`.
void read_maql_config(const Node& node, MaqlConfig& config);

}  // namespace tau4d::io
