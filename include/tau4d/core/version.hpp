#pragma once
#include <string_view>

namespace tau4d {
/// The library version, e.g. "0.1.0".
std::string_view version();
}  // namespace tau4d
