#include "bouncekit/gnuplot.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <regex>

namespace bouncekit {
namespace fs = std::filesystem;

namespace {
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The PNG a script writes: its `set output '...'` line.
std::optional<fs::path> output_of(const fs::path& script) {
  std::ifstream in(script);
  std::string line;
  const std::regex re(R"(^\s*set\s+output\s+['"]([^'"]+)['"])");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, re)) return script.parent_path() / m[1].str();
  return std::nullopt;
}
}  // namespace

std::optional<std::string> gnuplot_version() {
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen("gnuplot --version 2>/dev/null", "r"), ::pclose);
  if (!p) return std::nullopt;
  std::array<char, 256> buf{};
  std::string out;
  while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  const int status = ::pclose(p.release());
  if (status != 0 || out.empty()) return std::nullopt;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

PlotResult run_gnuplot(const fs::path& script) {
  static const std::optional<std::string> version = gnuplot_version();
  if (!version) return {false, "gnuplot is not installed; data and script are beside this note"};
  const auto png = output_of(script);
  if (!png) return {false, "script " + script.string() + " sets no output file"};
  std::error_code ec;
  fs::remove(*png, ec);
  const std::string dir = script.parent_path().empty() ? "." : script.parent_path().string();
  const std::string cmd = "cd " + shell_quote(dir) + " && gnuplot " + shell_quote(script.filename().string()) +
                          " > " + shell_quote(script.filename().string() + ".log") + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (status != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return {false, "gnuplot failed on " + script.string() + " (see " + script.string() + ".log)"};
  if (!fs::exists(*png) || fs::file_size(*png, ec) == 0)
    return {false, "gnuplot wrote no image for " + script.string()};
  fs::remove(fs::path(script.string() + ".log"), ec);
  return {true, ""};
}

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace bouncekit

#include <sstream>

#include "bouncekit/atomic_file.hpp"

namespace bouncekit {

PlotResult make_figure(const Figure& fig) {
  std::filesystem::path gp = fig.png;
  gp.replace_extension(".gp");
  std::ostringstream s;
  s << "# written by bouncekit; run `gnuplot " << gp.filename().string() << "` to remake the figure\n";
  s << "set terminal pngcairo size " << fig.size << " noenhanced font 'Sans,11'\n";
  s << "set output " << gnuplot_quote(fig.png.filename().string()) << "\n";
  s << "set datafile separator ','\nset datafile commentschars '#'\nset grid\n";
  s << "set key " << fig.key << "\n";
  for (const auto& l : fig.preamble) s << l << "\n";
  auto axes = [&](const std::string& ylabel) {
    s << "set xlabel " << gnuplot_quote(fig.xlabel) << "\nset ylabel " << gnuplot_quote(ylabel) << "\n";
    s << (fig.logx ? "set logscale x\nset format x '%g'\n" : "unset logscale x\n")
      << (fig.logy ? "set logscale y\nset format y '%g'\n" : "unset logscale y\n");
    if (!fig.xrange.empty()) s << "set xrange " << fig.xrange << "\n";
    if (!fig.yrange.empty()) s << "set yrange " << fig.yrange << "\n";
  };
  auto plot = [&](int panel) {
    bool first = true;
    for (std::size_t i = 0; i < fig.series.size(); ++i) {
      if (fig.multiplot_two_rows && (i < fig.panel_of.size() ? fig.panel_of[i] : 0) != panel) continue;
      const auto& sr = fig.series[i];
      s << (first ? "plot " : ", \\\n     ");
      first = false;
      if (sr.data_file.empty()) s << sr.using_spec;  // a function expression
      else s << gnuplot_quote(sr.data_file) << ' ' << sr.extra << " using " << sr.using_spec;
      s << " with " << sr.style << " title " << gnuplot_quote(sr.title);
    }
    s << "\n";
  };
  if (fig.multiplot_two_rows) {
    s << "set multiplot layout 2,1 title " << gnuplot_quote(fig.title) << "\n";
    axes(fig.ylabel);
    plot(0);
    axes(fig.ylabel2);
    plot(1);
    s << "unset multiplot\n";
  } else {
    s << "set title " << gnuplot_quote(fig.title) << "\n";
    axes(fig.ylabel);
    plot(0);
  }
  write_file_atomic(gp, s.str());
  return run_gnuplot(gp);
}

}  // namespace bouncekit
