#pragma once
/// Status values shared by the modules.
#include <cstdint>
#include <limits>
#include <string_view>

namespace tau4d {

/// "Nothing measured" for a minimum (a lone UAV's separation to others): +∞, written as null.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Why an optimiser (DRHO's box optimiser) stopped.
enum class OptimizerStop : std::uint8_t {
  kNone,            ///< no optimiser ran (planners that do not optimise)
  kGridOnly,        ///< only the grid seed was evaluated (no local iterations allowed)
  kSuccess,         ///< NLopt: success
  kStopValue,       ///< NLopt: stopval reached
  kFtol,            ///< NLopt: ftol reached
  kXtol,            ///< NLopt: xtol reached
  kMaxEvaluations,  ///< NLopt: maxeval reached
  kTimeLimit,       ///< NLopt: maxtime reached
  kRoundoff,        ///< NLopt: roundoff limited (the best point so far is kept)
  kForcedStop,      ///< NLopt: forced stop
  kFailure,         ///< NLopt: any failure (the best point so far is kept)
};

/// The names plan files carry: "none", "grid only", "success", "stopval reached",
/// "ftol reached", "xtol reached", "maxeval reached", "maxtime reached", "roundoff limited",
/// "forced stop", "failure".
constexpr std::string_view to_string(OptimizerStop stop) {
  switch (stop) {
    case OptimizerStop::kNone:
      return "none";
    case OptimizerStop::kGridOnly:
      return "grid only";
    case OptimizerStop::kSuccess:
      return "success";
    case OptimizerStop::kStopValue:
      return "stopval reached";
    case OptimizerStop::kFtol:
      return "ftol reached";
    case OptimizerStop::kXtol:
      return "xtol reached";
    case OptimizerStop::kMaxEvaluations:
      return "maxeval reached";
    case OptimizerStop::kTimeLimit:
      return "maxtime reached";
    case OptimizerStop::kRoundoff:
      return "roundoff limited";
    case OptimizerStop::kForcedStop:
      return "forced stop";
    case OptimizerStop::kFailure:
      return "failure";
  }
  return "failure";
}

}  // namespace tau4d
