#pragma once
#include <cstdint>
#include <string>

#include "tau4d/core/random.hpp"

namespace tau4d::test {
/// Number of random cases per property test (--cases, TAU4D_CASES).
long cases();
/// Base seed of the property tests (--seed, TAU4D_SEED).
std::uint64_t seed();

/// `text` after 1 to `max_edits` random edits, each a byte replaced, up to 8 bytes erased or a
/// byte inserted, from JSON's own characters: the readers' mutation tests.
inline std::string mutated_json(std::string text, Rng& rng, std::size_t max_edits) {
  const std::string alphabet = "{}[]\",:0123456789.eE-+ truefalsnul\\x";
  const auto edits = 1 + uniform_index(rng, max_edits);
  for (std::size_t e = 0; e < edits; ++e) {
    const std::size_t pos = uniform_index(rng, text.size());
    switch (uniform_index(rng, 3)) {
      case 0:
        text[pos] = alphabet[uniform_index(rng, alphabet.size())];
        break;
      case 1:
        text.erase(pos, 1 + uniform_index(rng, 8));
        break;
      default:
        text.insert(pos, 1, alphabet[uniform_index(rng, alphabet.size())]);
        break;
    }
  }
  return text;
}
}  // namespace tau4d::test
