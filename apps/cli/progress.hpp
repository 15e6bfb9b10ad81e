#pragma once
// Progress on standard error: a redrawn bar on a terminal, a line every few seconds otherwise.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace tau4d::cli {

class Progress {
 public:
  Progress(std::string label, bool quiet)
      : label_(std::move(label)), quiet_(quiet), tty_(::isatty(2) != 0) {}
  void update(int done, int total, const std::string& detail = {}) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool finished = done >= total;
    if (!finished && since < (tty_ ? 0.1 : 5.0)) return;
    last_ = now;
    const double frac = total > 0 ? static_cast<double>(done) / total : 1.0;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(frac * kWidth);
      std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %d/%d %.1fs %s", label_.c_str(),
                   std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                   100 * frac, done, total, elapsed, detail.c_str());
      if (finished) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "%s: %d/%d (%.0f%%) %.1fs %s\n", label_.c_str(), done, total, 100 * frac,
                   elapsed, detail.c_str());
    }
    std::fflush(stderr);
  }

 private:
  std::string label_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace tau4d::cli
