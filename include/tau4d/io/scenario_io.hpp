#pragma once
/// The scenario file `tau4d.scenario/1` (docs/INTERFACES.md): strict reading (unknown keys, wrong
/// types, non-finite numbers and every semantic problem of validate() are errors naming the JSON
/// path) and canonical writing.
#include <string>
#include <string_view>

#include "tau4d/problem/scenario.hpp"

namespace tau4d {

inline constexpr std::string_view kScenarioFormat = "tau4d.scenario/1";

/// Parses scenario text; `file` names it in errors and gives the default name. Throws InputError.
Scenario parse_scenario(std::string_view text, const std::string& file);
/// Reads and parses a scenario file. Throws InputError.
Scenario read_scenario_file(const std::string& path);
/// Canonical JSON text of a scenario (stable key order, round-trip doubles).
std::string scenario_to_json(const Scenario& scenario);

}  // namespace tau4d
