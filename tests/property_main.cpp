// Test main for tau4d: GoogleTest plus `--cases N --seed S` (also TAU4D_CASES / TAU4D_SEED) for
// the randomised property suites. CI runs many cases, a developer few; a failure prints its seed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "property.hpp"

namespace tau4d::test {
namespace {
long g_cases = 2000;
std::uint64_t g_seed = 1;
}  // namespace
long cases() { return g_cases; }
std::uint64_t seed() { return g_seed; }
}  // namespace tau4d::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (const char* env = std::getenv("TAU4D_CASES")) tau4d::test::g_cases = std::atol(env);
  if (const char* env = std::getenv("TAU4D_SEED"))
    tau4d::test::g_seed = std::strtoull(env, nullptr, 10);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--cases") == 0) tau4d::test::g_cases = std::atol(argv[i + 1]);
    if (std::strcmp(argv[i], "--seed") == 0)
      tau4d::test::g_seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  return RUN_ALL_TESTS();
}
