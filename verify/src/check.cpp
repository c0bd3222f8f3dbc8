#include "bouncekit/verify/check.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <thread>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/toml_input.hpp"

namespace bouncekit::verify {

const char* to_string(Kind k) {
  switch (k) {
    case Kind::validation: return "validation";
    case Kind::invariant: return "invariant";
    case Kind::report: return "report";
  }
  return "?";
}

bool Measurement::meets() const {
  // A NaN or infinite value (or reference: a model that failed) fails every
  // criterion; inf <= tol * inf would otherwise pass a relative test.
  if (!std::isfinite(measured) || !std::isfinite(expected)) return false;
  switch (compare) {
    case Compare::abs: return std::abs(measured - expected) <= tolerance;
    case Compare::rel: return std::abs(measured - expected) <= tolerance * std::abs(expected);
    case Compare::below: return measured <= expected;
    case Compare::above: return measured >= expected;
  }
  return false;
}

std::string Measurement::criterion() const {
  if (kind == Kind::report) return "reported";
  char buf[96];
  switch (compare) {
    case Compare::abs: std::snprintf(buf, sizeof buf, "|Δ| ≤ %.3g", tolerance); break;
    case Compare::rel: std::snprintf(buf, sizeof buf, "|Δ|/|expected| ≤ %.3g", tolerance); break;
    case Compare::below: std::snprintf(buf, sizeof buf, "≤ expected"); break;
    case Compare::above: std::snprintf(buf, sizeof buf, "≥ expected"); break;
  }
  return buf;
}

namespace {
bool in_band(const Measurement& m) {
  return m.accepted && std::isfinite(m.measured) && std::abs(m.measured - m.accepted->value) <= m.accepted->band;
}
}  // namespace

Verdict Measurement::verdict() const {
  switch (kind) {
    case Kind::report: return Verdict::info;
    case Kind::invariant: return meets() && !source.empty() ? Verdict::held : Verdict::broken;
    case Kind::validation:
      if (source.empty()) return Verdict::failed;
      if (meets()) return Verdict::met;
      return in_band(*this) ? Verdict::missed : Verdict::failed;
  }
  return Verdict::failed;
}

std::string Measurement::verdict_text() const {
  switch (verdict()) {
    case Verdict::met: return "met";
    case Verdict::missed: return "missed";
    case Verdict::failed: return "FAILED";
    case Verdict::held: return "held";
    case Verdict::broken: return "BROKEN";
    case Verdict::info: return "info";
  }
  return "?";
}

std::string Measurement::failure() const {
  const Verdict v = verdict();
  if (v != Verdict::failed && v != Verdict::broken) return "";
  if (source.empty())
    return kind == Kind::validation ? "a validation item without a tolerance source (verify/README.md)"
                                    : "an invariant without the reason it holds (verify/README.md)";
  if (kind == Kind::invariant) return "the invariant does not hold";
  if (!accepted) return "misses its reference and is not an accepted miss (verify/accepted.toml)";
  char buf[200];
  std::snprintf(buf, sizeof buf, "left its regression band: accepted %.6g ± %.3g (verify/accepted.toml)",
                accepted->value, accepted->band);
  return buf;
}

bool CheckResult::pass() const {
  bool any = false;
  for (const auto& m : items) {
    const Verdict v = m.verdict();
    if (v == Verdict::failed || v == Verdict::broken) return false;
    any = any || v != Verdict::info;
  }
  return any;
}

std::size_t CheckResult::count(Verdict v) const {
  return std::size_t(std::count_if(items.begin(), items.end(), [v](const Measurement& m) { return m.verdict() == v; }));
}

nlohmann::json CheckResult::to_json() const {
  nlohmann::json j{{"name", name}, {"title", title}, {"summary", summary}, {"pass", pass()}, {"seconds", seconds},
                   {"run_dir", run_dir}};
  j["measurements"] = nlohmann::json::array();
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  for (const auto& m : items) {
    nlohmann::json e{{"name", m.name},         {"kind", to_string(m.kind)},    {"measured", num(m.measured)},
                     {"expected", num(m.expected)}, {"tolerance", num(m.tolerance)}, {"criterion", m.criterion()},
                     {"source", m.source},     {"verdict", m.verdict_text()}, {"note", m.note}};
    if (m.kind != Kind::report) e["meets"] = m.meets();
    if (!m.failure().empty()) e["failure"] = m.failure();
    if (m.accepted)
      e["accepted"] = {{"value", m.accepted->value}, {"band", m.accepted->band},
                       {"band_source", m.accepted->band_source}, {"reason", m.accepted->reason}};
    j["measurements"].push_back(std::move(e));
  }
  j["counts"] = {{"validation_met", count(Verdict::met)}, {"validation_missed", count(Verdict::missed)},
                 {"validation_failed", count(Verdict::failed)}, {"invariants_held", count(Verdict::held)},
                 {"invariants_broken", count(Verdict::broken)}, {"reported", count(Verdict::info)}};
  j["notes"] = notes;
  j["figures"] = nlohmann::json::array();
  for (const auto& f : figures)
    j["figures"].push_back({{"png", f.png}, {"caption", f.caption}, {"made", f.made}, {"message", f.message}});
  return j;
}

Tally tally_results(const std::vector<CheckResult>& results) {
  Tally t;
  for (const CheckResult& r : results) {
    ++t.checks;
    if (!r.pass()) ++t.checks_failed;
    t.met += r.count(Verdict::met);
    t.missed += r.count(Verdict::missed);
    t.failed += r.count(Verdict::failed);
    t.held += r.count(Verdict::held);
    t.broken += r.count(Verdict::broken);
    t.reported += r.count(Verdict::info);
  }
  return t;
}

std::string Tally::sentence() const {
  auto n = [](std::size_t k, const char* one, const char* many) {
    return std::to_string(k) + " " + (k == 1 ? one : many);
  };
  std::string s = n(met, "validation item met", "validation items met") + ", " + std::to_string(missed) +
                  " missed (accepted findings, listed with measured and expected)";
  if (failed) s += ", " + std::to_string(failed) + " FAILED";
  s += "; " + n(held, "invariant held", "invariants held");
  if (broken) s += ", " + std::to_string(broken) + " BROKEN";
  s += "; " + std::to_string(reported) + " reported. ";
  if (!ok())
    s += std::to_string(checks_failed) + " of " + std::to_string(checks) + " checks FAILED.";
  else if (missed == 0)
    s += "Every check passed.";
  else
    s += "No check failed; " + std::to_string(missed) +
         (missed == 1 ? " validation item misses its reference." : " validation items miss their reference.");
  return s;
}

nlohmann::json Tally::to_json() const {
  return {{"checks", checks}, {"checks_failed", checks_failed}, {"validation_met", met},
          {"validation_missed", missed}, {"validation_failed", failed}, {"invariants_held", held},
          {"invariants_broken", broken}, {"reported", reported}};
}

std::filesystem::path default_accepted_file() {
  if (const char* env = std::getenv("BOUNCEKIT_ACCEPTED"); env && *env) return env;
  return BOUNCEKIT_ACCEPTED_FILE;
}

std::vector<AcceptedMiss> load_accepted(const std::filesystem::path& file) {
  std::vector<AcceptedMiss> out;
  if (file.empty()) return out;
  const toml::table doc = load_toml_file(file);
  TomlReader top(doc, file);
  std::vector<std::string> names;
  for (const Check& c : all_checks()) names.push_back(c.name);
  for (TomlReader e : top.tables("miss")) {
    AcceptedMiss a;
    a.check = e.choice("check", names);
    a.item = e.text("item");
    a.mode = e.choice("mode", {"quick", "full"});
    a.accepted.value = e.real("value", -1e300, 1e300);
    a.accepted.band = e.real("band", 0, 1e300);
    a.accepted.band_source = e.text("band_source");
    a.accepted.reason = e.text("reason");
    a.where = e.where("item");
    e.reject_unknown_keys();
    for (const AcceptedMiss& b : out)
      if (b.check == a.check && b.item == a.item && b.mode == a.mode)
        throw InputError(a.where + ": a second entry for this item of " + a.check + " (" + a.mode + ")");
    out.push_back(std::move(a));
  }
  top.reject_unknown_keys();
  return out;
}

void apply_accepted(CheckResult& r, const std::vector<AcceptedMiss>& accepted, bool full) {
  const std::string mode = full ? "full" : "quick";
  for (Measurement& m : r.items) {
    if (m.kind != Kind::validation) continue;
    for (const AcceptedMiss& a : accepted)
      if (a.check == r.name && a.item == m.name && a.mode == mode) m.accepted = a.accepted;
  }
  for (const AcceptedMiss& a : accepted) {
    if (a.check != r.name || a.mode != mode) continue;
    const auto it = std::find_if(r.items.begin(), r.items.end(), [&](const Measurement& m) { return m.name == a.item; });
    if (it == r.items.end())
      r.notes.push_back(a.where + ": no item '" + a.item + "' in this check: a stale entry in the accepted misses");
    else if (it->meets())
      r.notes.push_back("'" + a.item + "' now meets its reference: its accepted miss (" + a.where + ") can go");
  }
}

FigureRef draw_figure(const CheckContext& ctx, const std::string& data_file, const std::string& data,
                      const std::string& png_name, Figure fig, const std::string& caption) {
  const auto dir = ctx.figure_dir();
  ensure_directory(dir);
  if (!data_file.empty()) write_file_atomic(dir / data_file, data);
  fig.png = dir / png_name;
  const PlotResult r = make_figure(fig);
  return {std::filesystem::relative(fig.png, ctx.report_dir).string(), caption, r.made, r.message};
}

FigureRef draw_time_series(const CheckContext& ctx, const TimeSeriesFigure& fig, const std::vector<TimeSeriesRun>& runs,
                           const std::string& caption) {
  std::string dat = "# bouncekit verify " + fig.header + "\n";
  char buf[40];
  for (const TimeSeriesRun& r : runs) {
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g", r.t[k]);
      dat += buf;
      for (const std::vector<double>& y : r.y) {
        std::snprintf(buf, sizeof buf, ",%.8g", y.at(k));
        dat += buf;
      }
      dat += "\n";
    }
    dat += "\n\n";
  }
  Figure f;
  f.title = fig.title;
  f.xlabel = fig.xlabel;
  f.ylabel = fig.ylabels.at(0);
  f.multiplot_two_rows = fig.ylabels.size() == 2;
  if (f.multiplot_two_rows) f.ylabel2 = fig.ylabels[1];
  f.size = fig.size;
  f.key = fig.key;
  f.preamble = {"set datafile separator ','"};
  for (std::size_t q = 0; q < fig.ylabels.size(); ++q)
    for (std::size_t k = 0; k < runs.size(); ++k) {
      f.series.push_back({fig.stem + ".dat", "1:" + std::to_string(q + 2), runs[k].label, "lines lw 2",
                          "index " + std::to_string(k)});
      if (f.multiplot_two_rows) f.panel_of.push_back(int(q));
    }
  return draw_figure(ctx, fig.stem + ".dat", dat, fig.stem + ".png", f, caption);
}

namespace {
struct Registered {
  Check check;
  std::string file;
  unsigned line = 0;
};
// Filled during static initialisation (a function-local static: no order
// fiasco), read after main() has started.
std::vector<Registered>& registry() {
  static std::vector<Registered> r;
  return r;
}
}  // namespace

CheckRegistration::CheckRegistration(Check c, std::source_location where) {
  for (const Registered& r : registry())
    if (r.check.name == c.name)
      throw std::logic_error("verify: check '" + c.name + "' registered twice (" + r.file + ", " + where.file_name() + ")");
  registry().push_back({std::move(c), where.file_name(), unsigned(where.line())});
}

const std::vector<Check>& all_checks() {
  static const std::vector<Check> checks = [] {
    std::vector<Registered> r = registry();
    std::stable_sort(r.begin(), r.end(), [](const Registered& a, const Registered& b) {
      return std::tie(a.check.area, a.file, a.line) < std::tie(b.check.area, b.file, b.line);
    });
    std::vector<Check> v;
    for (Registered& e : r) v.push_back(std::move(e.check));
    return v;
  }();
  return checks;
}

std::filesystem::path CheckContext::run_root(const std::string& name) const {
  if (!report_dir.empty()) return report_dir / "runs" / name;
  if (!scratch_dir.empty()) return scratch_dir / name;
  return std::filesystem::temp_directory_path() / ("bouncekit-verify-" + name);
}

std::filesystem::path default_data_dir() {
  if (const char* env = std::getenv("BOUNCEKIT_DATA"); env && *env) return env;
  return BOUNCEKIT_DATA_DIR;
}

std::vector<CheckResult> run_checks(const std::vector<std::string>& names, const CheckContext& ctx) {
  std::vector<const Check*> selected;
  const bool all = names.empty() || (names.size() == 1 && names[0] == "all");
  for (const auto& c : all_checks())
    if (all) selected.push_back(&c);
  if (!all) {
    for (const auto& n : names) {
      const Check* found = nullptr;
      for (const auto& c : all_checks())
        if (c.name == n) found = &c;
      if (!found) {
        std::string known;
        for (const auto& c : all_checks()) known += " " + c.name;
        throw InputError("verify: unknown check '" + n + "' (known:" + known + ", or all)");
      }
      selected.push_back(found);
    }
  }
  return run_checks(selected, ctx);
}

std::vector<CheckResult> run_checks(const std::vector<const Check*>& selected, const CheckContext& ctx) {
  // Each check is serial inside (its sweeps use ctx.jobs threads when run
  // alone); several checks run side by side on ctx.jobs workers, the
  // costliest first, so the longest check starts at once and the others fill
  // the remaining workers. The results keep the selection order.
  std::vector<CheckResult> out(selected.size());
  std::vector<std::exception_ptr> failed(selected.size());
  const std::vector<AcceptedMiss> accepted = load_accepted(ctx.accepted_file);  // a bad file: before any run
  auto run_one = [&](std::size_t k, const CheckContext& c_ctx) {
    const auto t0 = std::chrono::steady_clock::now();
    CheckResult r;
    try {
      r = selected[k]->run(c_ctx);
    } catch (const NumericalError& e) {
      // A run that failed numerically is this check's failure, not the
      // others': it is reported as FAIL with the message, and the remaining
      // checks and their results are kept (a full report lost an hour of
      // finished checks to one steady solve that did not converge).
      r = CheckResult{};
      r.items.push_back({.name = "completed without a numerical failure",
                         .kind = Kind::invariant,
                         .measured = 0,
                         .expected = 1,
                         .source = "a run must not fail numerically",
                         .note = e.what()});
      r.notes.push_back(std::string("numerical failure: ") + e.what());
    } catch (...) {
      failed[k] = std::current_exception();  // bad input or a bug: rethrown once every check has ended
    }
    r.name = selected[k]->name;
    r.title = selected[k]->title;
    apply_accepted(r, accepted, c_ctx.full);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out[k] = std::move(r);
  };
  const std::size_t workers = std::min<std::size_t>(std::max(1, ctx.jobs), selected.size());
  if (workers <= 1) {
    for (std::size_t k = 0; k < selected.size(); ++k) run_one(k, ctx);
  } else {
    std::vector<std::size_t> order(selected.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return selected[a]->cost_s > selected[b]->cost_s; });
    CheckContext inner = ctx;
    inner.jobs = 1;  // the workers already fill the machine
    std::atomic<std::size_t> next{0};
    std::vector<std::jthread> pool;
    for (std::size_t w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        for (std::size_t i; (i = next.fetch_add(1)) < order.size();) run_one(order[i], inner);
      });
    pool.clear();  // joins
  }
  for (std::size_t k = 0; k < selected.size(); ++k)
    if (failed[k]) std::rethrow_exception(failed[k]);
  return out;
}

}  // namespace bouncekit::verify
