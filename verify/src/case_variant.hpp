#pragma once
// A check's case: a case file of verify/cases with some of its keys changed
// (a quicker grid, another viscosity), by key path and typed. The parser
// stays the one place that validates a case and derives its grid, its
// recorded parameters and its hashes: the variant edits the file's TOML
// document, writes it as dir/case.toml (the run's record) and loads that.
//
//   CaseVariant v;
//   v.scale_grid_and_step(0.0625, 0.05, 0.5);   // both refined axes and dt, halved
//   v.set("fluid.viscosity", mu).set("simple.max_outer", 60).add("collision.jump", "free");
//   cfd::CfdCase c = v.load(file, dir);
//
// A path names a key as TOML does, with [k] for the k-th element (from 0) of
// an array of tables: "particle[0].u", "grid.z.segments[2].cells". set()
// needs the key in the file and of the same type (a float stays a float, an
// integer an integer); add() needs it absent, in a table the file has. Either
// failing is an InputError naming the file and the path.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"

namespace bouncekit::verify {

// x as a case file writes it with `digits` significant digits (%.*g): the
// value the parser then reads. The checks' swept values are given so, as
// their case variants have always been.
double as_written(double x, int digits);

class CaseVariant {
 public:
  using Value = std::variant<double, std::int64_t, bool, std::string>;

  CaseVariant& set(const std::string& path, double v) { return edit(path, v, false); }
  CaseVariant& set(const std::string& path, int v) { return edit(path, std::int64_t{v}, false); }
  CaseVariant& set(const std::string& path, const std::string& v) { return edit(path, v, false); }
  CaseVariant& add(const std::string& path, double v) { return edit(path, v, true); }
  CaseVariant& add(const std::string& path, int v) { return edit(path, std::int64_t{v}, true); }
  CaseVariant& add(const std::string& path, const std::string& v) { return edit(path, v, true); }
  CaseVariant& add(const std::string& path, const char* v) { return edit(path, std::string(v), true); }
  // The refined grid's smallest cell, `fine` on both axes, which the file
  // must give as fine0 (the check's recipe and the file edited together),
  // at 10 significant digits.
  CaseVariant& set_fine_cell(double fine0, double fine);
  // set_fine_cell(fine0, fine0 factor) and the step dt, which the file must
  // give as dt0, times `factor` (< 1: finer) at 10 significant digits.
  CaseVariant& scale_grid_and_step(double fine0, double dt0, double factor);
  // The end time, applied to the loaded case (NaN: the file's). It is not
  // recorded as a parameter (t_end is not hashed; a run may be extended).
  double t_end = NAN;
  CaseVariant& until(double t) {
    t_end = t;
    return *this;
  }

  // The variant of `file` written as dir/case.toml and loaded.
  cfd::CfdCase load(const std::filesystem::path& file, const std::filesystem::path& dir) const;

 private:
  struct Edit {
    std::string path;
    Value value;
    bool add = false;
  };
  CaseVariant& edit(const std::string& path, Value v, bool add);
  std::vector<Edit> edits_;
  double fine0_ = NAN, fine_ = NAN, dt0_ = NAN, dt_ = NAN;
};

// A loaded case run into dir/run (emptied first), on_step watching it if
// set; the wall time [s].
double run_loaded_case(const cfd::CfdCase& c, const std::filesystem::path& dir,
                       std::function<void(const cfd::StepView&)> on_step = {});
// v.load(file, dir), then run_loaded_case.
double run_case_variant(const std::filesystem::path& file, const CaseVariant& v, const std::filesystem::path& dir);

}  // namespace bouncekit::verify
