#pragma once
// Helpers of the checks that read a run's outputs back: text, CSV columns,
// the first contact (case_variant.hpp makes and runs the cases).
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "case_variant.hpp"  // the checks that read outputs also make the runs

namespace bouncekit::verify {

// The whole file; InputError naming it if it cannot be read.
std::string read_text_file(const std::filesystem::path& f);
// A CSV with '#' comment lines and a header row: each column by name.
std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& csv);

// The first contact of a run, from dir/contacts.csv: the number of contacts
// and the first one's start and end times, gap, normal velocities and
// whether it is still active (NaN when there is none). A wall below the
// sphere has n = -z, so its approach speed is -w_pre (w = n.(0 - U)).
struct FirstContact {
  std::size_t count = 0;
  double t_start = NAN, t_end = NAN, gap = NAN, w_pre = NAN, w_jump = NAN, active = NAN;
  double approach_speed() const { return -w_pre; }
};
FirstContact read_first_contact(const std::filesystem::path& run_dir);

// y(at) by linear interpolation in increasing x; NaN outside [x.front(), x.back()].
double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace bouncekit::verify
