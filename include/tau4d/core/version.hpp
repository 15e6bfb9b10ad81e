#pragma once
/// What made a result: the library's version and revision, and the machine it ran on (every
/// result file's "provenance").
#include <string>
#include <string_view>

namespace tau4d {

/// The library version, e.g. "0.2.0" (CHANGELOG.md).
std::string_view version();

/// The git revision the library was configured from (short hash), or "unknown".
std::string_view git_revision();

/// The host's CPU model ("AMD EPYC 7B13", from /proc/cpuinfo), or "unknown".
std::string host_cpu();

/// The logical cores the host offers (std::thread::hardware_concurrency), at least 1.
int host_cores();

}  // namespace tau4d
