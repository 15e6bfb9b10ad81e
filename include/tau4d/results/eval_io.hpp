#pragma once
/// The evaluation file `tau4d.eval/1` (docs/INTERFACES.md) and the paper's Tables 1–2 as text.
#include <string>
#include <string_view>

#include "tau4d/experiments/evaluation.hpp"

namespace tau4d {

inline constexpr std::string_view kEvalFormat = "tau4d.eval/1";

std::string evaluation_to_json(const EvaluationResult& result, const EvaluationOptions& options);

/// Tables 1 and 2 in the paper's layout, ours beside the paper's published figures.
std::string paper_tables(const EvaluationResult& result);

}  // namespace tau4d
