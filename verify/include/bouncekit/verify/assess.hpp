#pragma once
// `bouncekit assess TRAJECTORY --case CASE.toml`: any code's or an
// experiment's sphere–wall trajectory judged as bouncekit judges its own
// (docs/assess.md). The measures per bounce come from
// reduced::measure_bounces; this layer reads the file, converts its units,
// and compares the measures with
//   - Legendre et al. (2006)'s correlation e/e_dry = exp(-35/St*) (eq 5.3) with
//     the experiments' scatter about it (issue 24: +-0.1 for St* >= 50, +-0.15 below);
//   - the reduced model (eq 5.5) at the case's parameters, where Re << 1;
//   - Brenner's lambda(h) (eq 5.6) against the drag the approach implies, where Re << 1.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bouncekit/reduced/bounce_measures.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {

// How the trajectory file is read. Columns by name (the header row, or the
// last '#' line before the data when its fields match the data's, as
// waLBerla writes them) or by number from 1; scale factors multiply a column
// as read (lattice units, a sign), before the units apply.
struct TrajectoryFormat {
  std::string columns;  // "t=1,gap=3,u=4" or "t=t,gap=p1_gap,u=p1_u"; default t/time, gap/h, no u
  std::string units;    // "SI" | "CGS" | "mm-ms"; empty: the case's
  std::string scale;    // "t=2.5e-5,gap=1.5e-4,u=6" (empty: none)
};

struct Trajectory {
  std::filesystem::path file;
  std::vector<double> t, gap, u;  // in the case's units; u empty when not given
  std::string column_t, column_gap, column_u;  // as found in the file
  std::string units;  // the file's units, as read
  std::vector<std::string> provenance;  // the file's first '#' lines
  // Two consecutive rows at one time with one gap and a velocity column are
  // a jump written as before and after (bouncekit reduced --csv writes its
  // contacts so): kept as a known contact, the second row dropped.
  std::vector<reduced::ContactRecord> jumps;
  std::size_t data_lines = 0;
};

// Reads and converts; InputError naming file:line (and the column) for a bad
// value, an unknown column (listing the known ones), times that do not
// increase strictly (but for a jump, above), or a file too large to hold
// (> 2e7 rows or 2 GiB).
Trajectory read_trajectory(const std::filesystem::path& file, const TrajectoryFormat& format,
                           reduced::Units case_units);

struct AssessOptions {
  std::filesystem::path trajectory, case_file;
  TrajectoryFormat format;
  std::optional<double> camera_dt;    // seconds; default the case's camera_dt (1 ms)
  std::optional<double> film_height;  // e_out's gap is max(0.1 a, this), in the case's units
  int window = 7;
  double coverage = 2;
  int bounces = 0;  // the first N only (0: all)
  // The reduced model's options (reduced --case): added mass, its gradient, the history force.
  std::optional<std::string> added_mass;
  bool added_mass_gradient = false, history = false;
  // "PARTICLE[:WALL]", materials of data/materials.csv: e at film_height beside
  // Davis, Serayssol & Hinch (1986) (assess_ehd.cpp). Needs film_height.
  std::optional<std::string> ehd;
};

struct AssessResult {
  AssessOptions options;
  reduced::DimensionalCase c;
  Trajectory trajectory;
  reduced::BounceAnalysis analysis;
  std::optional<reduced::SphereWallResult> model;  // absent when it failed (the reason in check.notes)
  CheckResult check;  // the items, in verify's format
  double seconds_read = 0, seconds_measure = 0, seconds_model = 0;
};

AssessResult assess(const AssessOptions& o);

// The per-bounce measures as JSON (value, lo, hi for each), and the whole
// result as `bouncekit assess --json` prints it.
nlohmann::json to_json(const reduced::BounceMeasures& m);
nlohmann::json to_json(const AssessResult& r);

// --report DIR: index.md, index.html, summary.json and figures (with their
// .dat and .gp), each written atomically.
void write_assess_report(const AssessResult& r, const std::filesystem::path& dir);

// Legendre et al. 2006 (eq 5.3, beta = 35) and the band issue 24 gives it.
double legendre_correlation(double St_star);
double legendre_band(double St_star);

}  // namespace bouncekit::verify
