#include "bouncekit/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace bouncekit {
using clock_type = std::chrono::steady_clock;

Progress::Progress(std::string label, std::size_t total, double log_interval_s)
    : label_(std::move(label)), total_(total), log_interval_s_(log_interval_s), tty_(::isatty(STDERR_FILENO) != 0),
      start_(clock_type::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done) {
  const auto now = clock_type::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.2 : log_interval_s_) && done < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = done > 0 ? elapsed * double(total_ - done) / double(done) : 0.0;
  const double pct = total_ ? 100.0 * double(done) / double(total_) : 100.0;
  if (tty_)
    std::fprintf(stderr, "\r%s: %zu/%zu (%.0f%%) elapsed %.1fs ETA %.1fs   ", label_.c_str(), done, total_, pct,
                 elapsed, eta);
  else
    std::fprintf(stderr, "%s: %zu/%zu (%.0f%%) elapsed %.1fs ETA %.1fs\n", label_.c_str(), done, total_, pct,
                 elapsed, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace bouncekit
