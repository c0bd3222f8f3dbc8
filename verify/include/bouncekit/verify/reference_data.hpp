#pragma once
// Reference tables in data/: CSV with '#' provenance lines and a header row.
#include <filesystem>
#include <string>
#include <vector>

namespace bouncekit::verify {

struct Table {
  std::filesystem::path file;
  std::vector<std::string> provenance;  // the '#' lines, without '#'
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::string>> text;  // the cells as written (for printed precision)
  std::vector<double> column(const std::string& name) const;  // InputError if absent
  std::size_t index(const std::string& name) const;
};

Table read_table(const std::filesystem::path& file);  // InputError naming file:line on bad cells

// Half a unit in the last printed digit of a number written as `text`
// (e.g. "101.896" -> 5e-4): the precision of a printed table entry.
double half_unit_last_digit(const std::string& text);

}  // namespace bouncekit::verify
