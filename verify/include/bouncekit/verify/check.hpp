#pragma once
// A verify check: named measurements, each with its expected value, its
// tolerance (justified where the check is defined) and PASS/FAIL.
#include <filesystem>
#include <cmath>
#include <functional>
#include <optional>
#include <source_location>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bouncekit {
struct Figure;
}

namespace bouncekit::verify {

// What an item is (verify/README.md, "How a check is written"):
//   validation  against an independent reference (a paper's table or figure,
//               an exact or manufactured solution, an experiment, an
//               independent implementation), with a tolerance whose source is
//               written in `source`: the reference's stated uncertainty, the
//               issue's number, or a grid/step study made before comparing;
//   invariant   true by construction or conservation (the jump, the catch
//               window, the sum of the rigidity force): a guard, never
//               counted as validation; `source` says why it must hold;
//   report      a number shown, not judged (calibrated inputs among them).
enum class Kind { validation, invariant, report };

enum class Compare {
  abs,    // |measured - expected| <= tolerance
  rel,    // |measured - expected| <= tolerance |expected|
  below,  // measured <= expected
  above,  // measured >= expected
};

// A validation item that misses its reference, accepted as a finding
// (verify/accepted.toml, one entry per check, item and mode): the value last
// accepted and a band from the item's own numerical uncertainty. While the
// value stays in the band the miss is shown, first in the report, and does
// not fail; out of the band it fails. Changing an entry is a commit of its own.
struct Accepted {
  double value = 0, band = 0;
  std::string band_source, reason;
};

enum class Verdict {
  met,       // validation: the criterion holds
  missed,    // validation: it does not, as accepted (within the band)
  failed,    // validation: it does not and is not accepted, left its band, or has no source
  held,      // invariant: holds
  broken,    // invariant: does not
  info,      // report
};

// Build with designated initialisers; a report item needs only name, measured
// (and a note), e.g.
//   {.name = "C_D", .kind = Kind::validation, .measured = cd, .expected = 2.045,
//    .tolerance = 0.05, .compare = Compare::rel, .source = "Dennis & Chang 1970; 5%: ..."}
struct Measurement {
  std::string name;
  Kind kind = Kind::report;
  double measured = NAN, expected = NAN, tolerance = 0;
  Compare compare = Compare::abs;
  std::string source{};  // validation: reference and tolerance source; invariant: why it holds
  std::string note{};    // anything else worth saying
  std::optional<Accepted> accepted{};  // set by run_checks from verify/accepted.toml
  bool meets() const;              // the criterion holds (false for NaN/inf values or references)
  std::string criterion() const;   // "|Δ| ≤ 1e-05" etc.; "reported" for a report item
  Verdict verdict() const;
  std::string verdict_text() const;  // "met", "missed", "FAILED", "held", "BROKEN", "info"
  std::string failure() const;       // why a failed/broken item fails (empty otherwise)
};
const char* to_string(Kind k);

struct FigureRef {
  std::string png;      // relative to the report directory
  std::string caption;
  bool made = false;
  std::string message;  // why not made
};

struct CheckResult {
  std::string name, title, summary;
  std::vector<Measurement> items;
  std::vector<std::string> notes;
  std::vector<FigureRef> figures;
  std::string run_dir;  // where a check that runs a case keeps its outputs (empty: none)
  double seconds = 0;
  // No failed validation item, no broken invariant, and at least one judged item.
  bool pass() const;
  std::size_t count(Verdict v) const;
  nlohmann::json to_json() const;
};

// The verdicts of a set of checks, counted by kind.
struct Tally {
  std::size_t checks = 0, checks_failed = 0;
  std::size_t met = 0, missed = 0, failed = 0;  // validation items
  std::size_t held = 0, broken = 0;             // invariants
  std::size_t reported = 0;
  bool ok() const { return checks_failed == 0; }  // nothing failed (accepted misses do not fail)
  // "N validation items met, M missed, K invariants held; ..." The words
  // "every check passed" only when no validation item is missed or failed.
  std::string sentence() const;
  nlohmann::json to_json() const;
};
Tally tally_results(const std::vector<CheckResult>& results);

// The accepted misses (verify/accepted.toml) and their use.
struct AcceptedMiss {
  std::string check, item, mode;  // mode: "quick" or "full"
  Accepted accepted;
  std::string where;  // file:line:col of the entry, for messages
};
std::vector<AcceptedMiss> load_accepted(const std::filesystem::path& file);
std::filesystem::path default_accepted_file();  // $BOUNCEKIT_ACCEPTED or the source tree's verify/accepted.toml
// Attaches the accepted entry of each validation item of r that misses.
void apply_accepted(CheckResult& r, const std::vector<AcceptedMiss>& accepted, bool full);

struct CheckContext {
  std::filesystem::path report_dir;  // empty: no figures
  std::filesystem::path data_dir;
  int jobs = 1;
  bool full = false;  // paper resolution (report --full, verify --full); default: the coarse CI version
  std::filesystem::path accepted_file = default_accepted_file();  // the accepted misses
  // Without a report: this process's own directory for the checks' runs
  // (`bouncekit verify` makes one), so that two processes never share one.
  std::filesystem::path scratch_dir;
  std::filesystem::path figure_dir() const { return report_dir / "figures"; }
  // Where check `name` keeps its case runs: report_dir/runs/name, else
  // scratch_dir/name, else (no scratch_dir) the temp directory's
  // bouncekit-verify-name.
  std::filesystem::path run_root(const std::string& name) const;
};

// Where a check sits in the report and in `verify all`: by area in this
// order, then by file and by its place in the file.
enum class Area { reduced, ehd, cfd_core, collisions, film, experiments };

struct Check {
  std::string name, title;
  std::function<CheckResult(const CheckContext&)> run;
  // Quick-mode wall time on one core [s], measured in a report (2026-12-16,
  // two workers; 1: a few seconds or less): the order in which run_checks
  // starts checks on several workers (costliest first).
  double cost_s = 1.0;
  Area area = Area::reduced;
};

// A check registers itself in its own file, beside its definition, so that a
// new check is that file (verify/CMakeLists.txt builds every src/*.cpp) and
// its case file:
//   const CheckRegistration kBrenner{{
//       .name = "brenner", .title = "...", .run = check_brenner, .cost_s = 1, .area = Area::reduced}};
// A second check of the same name is a logic_error at start-up.
struct CheckRegistration {
  explicit CheckRegistration(Check c, std::source_location where = std::source_location::current());
};

// A check's figure: writes `data` as ctx.figure_dir()/data_file, points the
// figure at ctx.figure_dir()/png_name and draws it. Returns the reference for
// the report. Call only when ctx.report_dir is set.
FigureRef draw_figure(const CheckContext& ctx, const std::string& data_file, const std::string& data,
                      const std::string& png_name, Figure fig, const std::string& caption);

// A figure of runs' time series: the data file has one block per run (t and
// its quantities, comma-separated, %.8g), the figure one panel per quantity
// (one or two) with one curve per run, titled by the run's label.
struct TimeSeriesRun {
  std::string label;
  std::vector<double> t;
  std::vector<std::vector<double>> y;  // one per quantity, each as long as t
};
struct TimeSeriesFigure {
  std::string stem;    // stem.dat and stem.png in the figure directory
  std::string title;
  std::string header;  // the data file's first line, after "# bouncekit verify "
  std::string xlabel;
  std::vector<std::string> ylabels;  // one per quantity
  std::string key = "top right", size = "900,800";
};
FigureRef draw_time_series(const CheckContext& ctx, const TimeSeriesFigure& fig, const std::vector<TimeSeriesRun>& runs,
                           const std::string& caption);

const std::vector<Check>& all_checks();  // every registered check, in the report's order
std::filesystem::path default_data_dir();  // $BOUNCEKIT_DATA or the source tree's data/

// Runs the named checks ("all" or empty: every one); unknown names -> InputError listing the known ones.
std::vector<CheckResult> run_checks(const std::vector<std::string>& names, const CheckContext& ctx);
// Runs the given checks on ctx.jobs workers, results in their order. A check
// whose run throws NumericalError gets one FAIL item naming it (the others
// are kept); any other exception is rethrown once every check has ended.
std::vector<CheckResult> run_checks(const std::vector<const Check*>& checks, const CheckContext& ctx);

}  // namespace bouncekit::verify
