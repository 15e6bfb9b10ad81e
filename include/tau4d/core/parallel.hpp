#pragma once
/// Data-parallel loops over independent items (oneTBB underneath, kept out of this header). Every
/// body writes only to its own item's slots, so a result never depends on how the range is split:
/// outputs are identical for any thread count.
#include <cstddef>
#include <functional>
#include <memory>

namespace tau4d {

/// Calls body(begin, end) over disjoint chunks covering [0, n), in parallel where chunks of at
/// least `grain` items are worth it; the order of the calls is unspecified.
void parallel_for(std::size_t n, std::size_t grain,
                  const std::function<void(std::size_t begin, std::size_t end)>& body);

/// Calls body(i) once for each i in [0, n), handing the indices out in order to whichever thread
/// is free: for items of very unequal cost, put the longest first.
void parallel_for_each_dynamic(std::size_t n, const std::function<void(std::size_t i)>& body);

/// Caps the worker threads of every parallel loop while it lives (the CLI's `--threads`).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);  ///< threads ≥ 1
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tau4d
