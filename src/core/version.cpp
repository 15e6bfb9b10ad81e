#include "tau4d/core/version.hpp"

namespace tau4d {
std::string_view version() { return TAU4D_VERSION; }
}  // namespace tau4d
