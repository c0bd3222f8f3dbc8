#pragma once
// Helpers of the checks that run a case file with a few lines changed (a
// quicker grid, another parameter) and read its CSV outputs back.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace bouncekit::verify {

// The whole file; InputError naming it if it cannot be read.
std::string read_text_file(const std::filesystem::path& f);
// Replaces the first occurrence of `from`; InputError naming the file if there is none.
void replace_once(std::string& text, const std::string& from, const std::string& to,
                  const std::filesystem::path& file);
// A CSV with '#' comment lines and a header row: each column by name.
std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& csv);
// y(at) by linear interpolation in increasing x; NaN outside [x.front(), x.back()].
double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace bouncekit::verify
