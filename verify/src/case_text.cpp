#include "case_text.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "bouncekit/error.hpp"

namespace bouncekit::verify {

std::string read_text_file(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw InputError(f.string() + ": cannot read");
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

FirstContact read_first_contact(const std::filesystem::path& run_dir) {
  auto cs = read_csv_columns(run_dir / "contacts.csv");
  FirstContact c;
  c.count = cs["t_start"].size();
  if (c.count > 0) {
    c.t_start = cs.at("t_start")[0];
    c.t_end = cs.at("t_end")[0];
    c.gap = cs.at("gap_start")[0];
    c.w_pre = cs.at("w_pre")[0];
    c.w_jump = cs.at("w_jump")[0];
    c.active = cs.at("active")[0];
  }
  return c;
}

std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& csv) {
  std::istringstream in(read_text_file(csv));
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> out;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (names.empty()) {
      names = f;
      continue;
    }
    if (f.size() != names.size())
      throw InputError(csv.string() + ":" + std::to_string(line_no) + ": " + std::to_string(f.size()) +
                       " fields, the header has " + std::to_string(names.size()));
    for (std::size_t k = 0; k < f.size(); ++k) {
      double v = 0;
      try {
        v = std::stod(f[k]);
      } catch (const std::exception&) {
        v = std::numeric_limits<double>::quiet_NaN();  // text fields (a contact's body) read as NaN
      }
      out[names[k]].push_back(v);
    }
  }
  return out;
}

double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.end()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::size_t(it - x.begin());
  if (k == 0) return at == x[0] ? y[0] : std::numeric_limits<double>::quiet_NaN();
  return y[k - 1] + (at - x[k - 1]) / (x[k] - x[k - 1]) * (y[k] - y[k - 1]);
}

}  // namespace bouncekit::verify
