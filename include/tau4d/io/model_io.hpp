#pragma once
/// The tau-MAQL model file `tau4d.model/1`.
#include <string>
#include <string_view>

#include "tau4d/learning/maql_model.hpp"

namespace tau4d {

inline constexpr std::string_view kModelFormat = "tau4d.model/1";

/// JSON text of a model: format, seed, the full configuration and every network's parameters.
std::string model_to_json(const MaqlModel& model);
/// Parses a model, checking format, configuration and every dimension. Throws InputError.
MaqlModel parse_model(std::string_view text, const std::string& file);
MaqlModel read_model_file(const std::string& path);

}  // namespace tau4d
