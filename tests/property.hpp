#pragma once
#include <cstdint>

namespace tau4d::test {
/// Number of random cases per property test (--cases, TAU4D_CASES).
long cases();
/// Base seed of the property tests (--seed, TAU4D_SEED).
std::uint64_t seed();
}  // namespace tau4d::test
