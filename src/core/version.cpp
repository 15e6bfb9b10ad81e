#include "tau4d/core/version.hpp"

#include <fstream>
#include <thread>

#ifndef TAU4D_GIT_REVISION
#define TAU4D_GIT_REVISION "unknown"
#endif

namespace tau4d {

std::string_view version() { return TAU4D_VERSION; }

std::string_view git_revision() { return TAU4D_GIT_REVISION; }

std::string host_cpu() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    const auto first = line.find_first_not_of(" \t", colon + 1);
    return first == std::string::npos ? "unknown" : line.substr(first);
  }
  return "unknown";
}

int host_cores() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

}  // namespace tau4d
