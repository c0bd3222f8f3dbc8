// `campaign collect` (collect.hpp): the finished tasks into one CSV and a figure.
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/campaign/collect.hpp"
#include "bouncekit/campaign/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/version.hpp"
#include "campaign_internal.hpp"

namespace bouncekit::campaign {
namespace fs = std::filesystem;
using nlohmann::json;

std::string array_list(const std::vector<std::size_t>& tasks) {
  std::string s;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    // Appended piecewise: GCC 12 warns on a chain of operator+ (PR 105329).
    if (!s.empty()) s += ',';
    s += std::to_string(tasks[i]);
    if (j > i) {
      s += '-';
      s += std::to_string(tasks[j]);
    }
    i = j + 1;
  }
  return s;
}

namespace {

std::string missing_reason(const Campaign& c, std::size_t task) {
  const fs::path dir = c.task_dir(task);
  if (!fs::exists(dir / "inputs.json")) return "not started";
  if (!fs::exists(dir / "summary.json")) return "no summary.json: running, or stopped before its end (run it again to resume)";
  json s;
  try {
    s = json::parse(std::ifstream(dir / "summary.json"));
  } catch (const json::exception&) {
    return "summary.json unreadable";
  }
  if (s.value("status", "") == "failed") return "failed: " + s.value("message", "");
  return "inputs changed since it ran (the campaign file was edited): run it again";
}

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (const auto& x : cells) {
    if (!line.empty()) line += ',';
    line += x;
  }
  return line;
}

// The data lines of a task's results.csv (its header and comments skipped).
std::vector<std::string> data_rows(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError(file.string() + ": cannot read");
  std::vector<std::string> rows;
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    rows.push_back(line);
  }
  return rows;
}

std::string cell(const json& v) {
  if (v.is_null()) return "nan";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  return exact_g(v.get<double>());
}

// y against x, one block per value of the series column (gnuplot's index).
std::string figure(const Campaign& c, const std::vector<std::string>& header, const std::vector<std::string>& lines,
                   Collected& out) {
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : int(it - header.begin());
  };
  const std::string xn = c.fig_x.empty() ? "St_impact" : c.fig_x, yn = c.fig_y.empty() ? "eps" : c.fig_y;
  // By default one line per value of the axis with the fewest values (more than one) other than x.
  std::string sn = c.fig_series;
  std::size_t fewest = SIZE_MAX;
  if (sn.empty())
    for (const Axis& a : c.axes)
      if (a.name != xn && a.values.size() > 1 && a.values.size() < fewest) sn = a.name, fewest = a.values.size();
  const int ix = col(xn), iy = col(yn), is = sn.empty() ? -1 : col(sn);
  if (ix < 0 || iy < 0 || (!sn.empty() && is < 0)) return "no column '" + (ix < 0 ? xn : iy < 0 ? yn : sn) + "'";
  std::map<std::string, std::vector<std::pair<double, double>>> series;
  std::vector<std::string> order;
  double lo = INFINITY, hi = -INFINITY;
  for (const std::string& line : lines) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) cells.push_back(x);
    const double x = std::stod(cells[ix]), y = std::stod(cells[iy]);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    std::string key;
    if (is >= 0) {
      double v = 0;
      const auto r = std::from_chars(cells[is].data(), cells[is].data() + cells[is].size(), v);
      key = r.ec == std::errc() && r.ptr == cells[is].data() + cells[is].size() ? fmt_g(v, 4) : cells[is];
    }
    if (!series.count(key)) order.push_back(key);
    series[key].push_back({x, y});
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (series.empty()) return "no finite (" + xn + ", " + yn + ") pair";
  std::string dat = "# bouncekit " + std::string(version_string()) + " campaign " + c.file.string() + ": " + yn +
                    " against " + xn + (sn.empty() ? "" : ", one block per " + sn) + "\n";
  Figure f;
  for (std::size_t b = 0; b < order.size(); ++b) {
    auto& pts = series[order[b]];
    std::sort(pts.begin(), pts.end());
    dat += "# " + (sn.empty() ? yn : sn + " = " + order[b]) + "\n";
    for (const auto& [x, y] : pts) {
      dat += exact_g(x);
      dat += ',';
      dat += exact_g(y);
      dat += '\n';
    }
    dat += "\n\n";
    f.series.push_back({c.name + "_figure.dat", "1:2", sn.empty() ? yn : sn + " = " + order[b], "linespoints lw 2 pt 7",
                        "index " + std::to_string(b)});
  }
  write_file_atomic(c.out / (c.name + "_figure.dat"), dat);
  f.png = c.out / (c.name + "_figure.png");
  f.title = "campaign " + c.name + ": " + yn + " against " + xn;
  f.xlabel = xn;
  f.ylabel = yn;
  f.logx = lo > 0 && hi / lo > 20;
  f.key = "outside right";
  const PlotResult r = make_figure(f);
  if (r.made) out.figure = f.png;
  return r.made ? "" : r.message;
}

}  // namespace

Collected collect(const Campaign& c) {
  Collected out;
  std::vector<std::string> lines;
  std::vector<std::string> header{c.kind == Kind::cfd ? "task" : "point"};
  for (const Axis& a : c.axes) header.push_back(a.name);
  for (const auto& r : result_columns(c.kind)) header.push_back(r);
  if (c.kind == Kind::cfd) header.push_back("run_status");
  for (std::size_t k = 0; k < c.tasks; ++k) {
    json s;
    if (!task_done(c, k, &s)) {
      out.missing.push_back({k, missing_reason(c, k)});
      continue;
    }
    ++out.finished;
    if (c.kind == Kind::reduced) {
      for (auto& row : data_rows(c.task_dir(k) / "results.csv")) lines.push_back(std::move(row));
      continue;
    }
    std::vector<std::string> cells{std::to_string(k)};
    for (const Value& v : c.point(k)) cells.push_back(v.str());
    for (const auto& r : result_columns(c.kind)) cells.push_back(cell(s["results"][r]));
    cells.push_back(cell(s["results"]["run_status"]));
    lines.push_back(join(cells));
  }
  if (out.finished == 0) {
    std::string list;
    for (std::size_t i = 0; i < out.missing.size() && i < 20; ++i)
      list += "\n  task " + std::to_string(out.missing[i].task) + ": " + out.missing[i].reason;
    if (out.missing.size() > 20) list += "\n  ... and " + std::to_string(out.missing.size() - 20) + " more";
    throw InputError(c.file.string() + ": no task has finished (" + std::to_string(c.tasks) + " missing):" + list);
  }
  ensure_directory(c.out);
  out.csv = c.out / (c.name + ".csv");
  AtomicFile f(out.csv);
  auto& o = f.stream();
  o << "# bouncekit " << version_string() << " campaign " << c.file.string() << ": " << out.finished << " of "
    << c.tasks << " task(s) finished";
  if (!out.missing.empty()) o << "; missing: " << array_list([&] {
                                std::vector<std::size_t> m;
                                for (const auto& x : out.missing) m.push_back(x.task);
                                return m;
                              }());
  o << "\n";
  for (std::size_t i = 0; i < header.size(); ++i) o << (i ? "," : "") << header[i];
  o << "\n";
  for (const auto& l : lines) o << l << "\n";
  f.commit();
  out.rows = lines.size();
  out.figure_note = figure(c, header, lines, out);
  return out;
}

}  // namespace bouncekit::campaign
