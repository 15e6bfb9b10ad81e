#include "tau4d/core/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>

namespace tau4d {

void parallel_for(std::size_t n, std::size_t grain,
                  const std::function<void(std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  grain = std::max<std::size_t>(1, grain);
  if (n <= grain) {
    body(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

void parallel_for_each_dynamic(std::size_t n, const std::function<void(std::size_t)>& body) {
  if (n == 0) return;
  const auto workers =
      std::min(n, static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()));
  std::atomic<std::size_t> next{0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, workers, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t w = r.begin(); w < r.end(); ++w) {
          for (std::size_t i = next++; i < n; i = next++) body(i);
        }
      },
      tbb::simple_partitioner());
}

struct ThreadLimit::Impl {
  explicit Impl(std::size_t threads)
      : control(tbb::global_control::max_allowed_parallelism, threads) {}
  tbb::global_control control;
};

ThreadLimit::ThreadLimit(int threads)
    : impl_(std::make_unique<Impl>(static_cast<std::size_t>(std::max(1, threads)))) {}

ThreadLimit::~ThreadLimit() = default;

}  // namespace tau4d
