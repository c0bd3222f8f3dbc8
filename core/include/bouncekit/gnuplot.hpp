#pragma once
// The gnuplot driver. Data and script are written first (they are results in
// their own right); the PNG is made from them if gnuplot is installed.
// Plots never decide pass or fail.
#include <filesystem>
#include <optional>
#include <string>

namespace bouncekit {

// "gnuplot 5.4 patchlevel 4", or nullopt when gnuplot is not on PATH.
std::optional<std::string> gnuplot_version();

struct PlotResult {
  bool made = false;    // the PNG exists and is not empty
  std::string message;  // why not, when made is false
};

// Runs `gnuplot script` in the script's directory. Never throws.
PlotResult run_gnuplot(const std::filesystem::path& script);

// Quotes a path for a gnuplot string literal.
std::string gnuplot_quote(const std::string& s);

}  // namespace bouncekit

#include <vector>

namespace bouncekit {

// One line plot written as a .gp script beside its PNG; the data files it
// reads are written by the caller first.
struct Series {
  std::string data_file;  // relative to the figure's directory
  std::string using_spec; // e.g. "1:2"
  std::string title;
  std::string style = "lines lw 2";
  std::string extra;      // e.g. "every ::1" or "index 0"
};

struct Figure {
  std::filesystem::path png;  // the .gp is written as png with extension .gp
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::string xrange, yrange;   // e.g. "[0:1]"; empty: automatic
  std::string key = "top left";
  std::vector<std::string> preamble;  // extra gnuplot lines (functions, labels)
  std::vector<Series> series;
  std::string size = "900,600";
  bool multiplot_two_rows = false;  // series split: first half top panel, rest bottom panel
  std::string ylabel2;              // bottom panel's label when multiplot_two_rows
  std::vector<int> panel_of;        // series -> panel (0 top, 1 bottom) when multiplot_two_rows
};

// Writes the script atomically and runs gnuplot on it (if installed).
PlotResult make_figure(const Figure& fig);

}  // namespace bouncekit
