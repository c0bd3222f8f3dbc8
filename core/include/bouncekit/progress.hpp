#pragma once
// Progress for long runs: a self-overwriting line with ETA on a terminal,
// plain log lines (at most one per interval) otherwise.
#include <chrono>
#include <cstddef>
#include <string>

namespace bouncekit {

class Progress {
 public:
  Progress(std::string label, std::size_t total, double log_interval_s = 10.0);
  ~Progress();
  void update(std::size_t done);  // thread-compatible: call from one thread
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  double log_interval_s_;
  bool tty_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace bouncekit
