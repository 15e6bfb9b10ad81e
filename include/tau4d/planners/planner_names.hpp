#pragma once
/// The registry's names of the planners (planners/registry.hpp builds them): the only place a
/// planner's name is spelled.
#include <array>
#include <string_view>

namespace tau4d {

inline constexpr std::string_view kItaugPlanner = "itaug";  ///< I-tau-G at fixed k
inline constexpr std::string_view kMaqlPlanner = "maql";    ///< the learned policy (tau-MAQL)
inline constexpr std::string_view kDrhoPlanner = "drho";    ///< the I-tau-GDRHO optimiser

/// Every planner, in the order the program lists them.
inline constexpr std::array<std::string_view, 3> kPlannerNames{kItaugPlanner, kMaqlPlanner,
                                                               kDrhoPlanner};

}  // namespace tau4d
