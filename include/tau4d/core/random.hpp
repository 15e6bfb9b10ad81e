#pragma once
/// Deterministic random numbers. Every random choice in tau4d draws from an engine passed in by the
/// caller and seeded from the scenario or the command line; the distributions below are written out
/// so that the same seed gives the same numbers with any standard library.
#include <cstdint>
#include <random>

#include "tau4d/core/types.hpp"

namespace tau4d {

using Rng = std::mt19937_64;

/// SplitMix64 mixing of a base seed and a stream index: independent seeds for case c, UAV i, ...
std::uint64_t mix_seed(std::uint64_t base, std::uint64_t stream);

/// Uniform double in [0, 1) from 53 random bits.
double uniform01(Rng& rng);
/// Uniform double in [lo, hi).
double uniform(Rng& rng, double lo, double hi);
/// Standard normal deviate (Box–Muller; one value per call, deterministic).
double normal01(Rng& rng);
/// Uniform integer in [0, n), n > 0, without modulo bias.
std::uint64_t uniform_index(Rng& rng, std::uint64_t n);

// Several draws for one value are taken in a fixed order, never as the arguments of one call (whose
// order of evaluation C++ leaves to the compiler). The order is the one g++ used for the first
// releases, last component first, so that seeded case sets stay what they were.

/// A point with each coordinate uniform in [lo, hi) (z drawn first, then y, then x).
Vec3 uniform_vec3(Rng& rng, double lo, double hi);
/// Three standard normal deviates (z drawn first, then y, then x).
Vec3 normal_vec3(Rng& rng);

}  // namespace tau4d
