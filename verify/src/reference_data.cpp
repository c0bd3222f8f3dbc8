#include "bouncekit/verify/reference_data.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "bouncekit/error.hpp"

namespace bouncekit::verify {

std::size_t Table::index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw InputError(file.string() + ": no column '" + name + "'");
}

std::vector<double> Table::column(const std::string& name) const {
  const std::size_t i = index(name);
  std::vector<double> out;
  for (const auto& r : rows) out.push_back(r[i]);
  return out;
}

Table read_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open reference data file");
  Table t;
  t.file = file;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.provenance.push_back(line.substr(line.find_first_not_of("# ") == std::string::npos ? line.size()
                                                                                              : line.find_first_not_of("# ")));
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(file.string() + ":" + std::to_string(lineno) + ": expected " +
                       std::to_string(t.columns.size()) + " cells, found " + std::to_string(cells.size()));
    std::vector<double> row;
    for (const auto& c : cells) {
      std::size_t used = 0;
      double v = NAN;
      try {
        v = std::stod(c, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0) throw InputError(file.string() + ":" + std::to_string(lineno) + ": '" + c + "' is not a number");
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.text.push_back(std::move(cells));
  }
  if (t.rows.empty()) throw InputError(file.string() + ": no data rows");
  return t;
}

double half_unit_last_digit(const std::string& text) {
  std::string mant = text;
  int exp10 = 0;
  if (auto e = text.find_first_of("eE"); e != std::string::npos) {
    mant = text.substr(0, e);
    exp10 = std::stoi(text.substr(e + 1));
  }
  const auto dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : int(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, exp10 - decimals);
}

}  // namespace bouncekit::verify
