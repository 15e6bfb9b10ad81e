#include "tau4d/core/random.hpp"

#include <cmath>
#include <numbers>

namespace tau4d {

std::uint64_t mix_seed(std::uint64_t base, std::uint64_t stream) {
  std::uint64_t z = base + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

double normal01(Rng& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t uniform_index(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t r = rng();
  while (r >= limit) r = rng();
  return r % n;
}

Vec3 uniform_vec3(Rng& rng, double lo, double hi) {
  Vec3 v;
  for (int a = 2; a >= 0; --a) v[a] = uniform(rng, lo, hi);
  return v;
}

Vec3 normal_vec3(Rng& rng) {
  Vec3 v;
  for (int a = 2; a >= 0; --a) v[a] = normal01(rng);
  return v;
}

}  // namespace tau4d
