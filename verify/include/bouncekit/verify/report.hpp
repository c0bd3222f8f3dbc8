#pragma once
// `bouncekit report`: every verify check with its numbers, the sweep figures,
// the versions of the code and its libraries, as index.md and index.html.
#include <filesystem>

namespace bouncekit::verify {

struct ReportOptions {
  std::filesystem::path out;
  int jobs = 1;
  bool full = false;  // paper-resolution sweeps
};

// Returns true when every check passed.
bool write_report(const ReportOptions& o);

}  // namespace bouncekit::verify
