// `bouncekit assess TRAJECTORY --case CASE.toml`: the restitution measures of
// any code's or an experiment's trajectory, judged against Legendre's
// correlation, the reduced model and Brenner's drag (verify/assess.hpp,
// docs/assess.md).
#include <cstdio>
#include <iostream>
#include <memory>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/verify/assess.hpp"
#include "bouncekit/verify/junit.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {

namespace {

std::string est(const reduced::Estimate& e) {
  if (!std::isfinite(e.value)) return "—";
  char b[96];
  std::snprintf(b, sizeof b, "%.5g [%.4g, %.4g]", e.value, e.lo, e.hi);
  return b;
}

void print(const verify::AssessResult& r) {
  const auto u = reduced::labels(r.c.units);
  std::printf("%s\n", r.check.summary.c_str());
  std::printf("per bounce, value [lo, hi] with k = %g; velocities in %s, times in %s:\n", r.analysis.coverage,
              u.velocity, u.time);
  std::printf("%-3s %-32s %-32s %-28s %-28s %-28s\n", "#", "t_c", "V_inf", "eps", "e_dt", "e_out");
  for (const auto& m : r.analysis.bounces)
    std::printf("%-3d %-32s %-32s %-28s %-28s %-28s\n", m.index, est(m.t_contact).c_str(), est(m.V_inf).c_str(),
                est(m.eps).c_str(), est(m.e_dt).c_str(), est(m.e_out).c_str());
  for (const auto& m : r.check.items) {
    std::printf("   %-6s %-10s %-58s measured %-12.6g", m.verdict_text().c_str(), verify::to_string(m.kind),
                m.name.c_str(), m.measured);
    if (m.kind != verify::Kind::report) std::printf(" expected %-12.6g %s", m.expected, m.criterion().c_str());
    std::printf("\n");
    if (!m.source.empty()) std::printf("          source: %s\n", m.source.c_str());
    if (!m.note.empty()) std::printf("          %s\n", m.note.c_str());
    if (!m.failure().empty()) std::printf("          FAILS: %s\n", m.failure().c_str());
  }
  for (const auto& n : r.check.notes) std::printf("   note: %s\n", n.c_str());
  std::printf("time: read %.3f s, measures %.3f s, reduced model %.3f s\n", r.seconds_read, r.seconds_measure,
              r.seconds_model);
}

}  // namespace

Runner add_assess(CLI::App& app) {
  auto o = std::make_shared<verify::AssessOptions>();
  auto json = std::make_shared<bool>(false);
  auto report = std::make_shared<std::string>();
  auto junit = std::make_shared<std::string>();
  std::string t_path, c_path;
  auto* cmd = app.add_subcommand("assess", "restitution of any code's or an experiment's trajectory, judged against "
                                           "Legendre, the reduced model and Brenner (docs/assess.md)");
  cmd->add_option("trajectory", o->trajectory, "CSV or whitespace-separated file of t, gap and optionally U = d gap/dt")
      ->required();
  cmd->add_option("--case", o->case_file, "the particle and fluid: a reduced-model case file (SI or CGS TOML)")
      ->required();
  cmd->add_option("--columns", o->format.columns,
                  "columns by name or number from 1, e.g. t=1,gap=3,u=4 or t=t,gap=p1_gap,u=p1_u (default: t or "
                  "time, gap or h, no velocity: it is differentiated from the gap)");
  cmd->add_option("--units", o->format.units, "the trajectory's units: SI (s, m), CGS (s, cm), mm-ms (ms, mm); "
                                              "default the case's")
      ->check(CLI::IsMember({"SI", "CGS", "mm-ms"}));
  cmd->add_option("--scale", o->format.scale,
                  "factors applied to columns as read, before the units, e.g. lattice units t=2.5e-5,gap=1.5e-4,u=6 "
                  "or a sign u=-1");
  cmd->add_option("--camera-dt", o->camera_dt, "e_dt's interval, seconds (default the case's camera_dt, 1 ms)")
      ->check(real_in(1e-9, 1e3));
  cmd->add_option("--film-height", o->film_height,
                  "e_out's gap is max(0.1 a, this), in the case's length unit (a film model's h_f)")
      ->check(real_in(0.0, 1e6));
  cmd->add_option("--window", o->window, "samples per local fit (default 7)")->check(integer_in(5, 101));
  cmd->add_option("--coverage", o->coverage, "k of the intervals value +- k u (default 2, about 95%)")
      ->check(real_in(1.0, 5.0));
  cmd->add_option("--bounces", o->bounces, "measure only the first N bounces (default all)")->check(integer_in(1, 10000));
  cmd->add_option("--added-mass", o->added_mass, "the reduced model's added mass: fit | milne-thomson | constant | exact")
      ->check(CLI::IsMember(reduced::added_mass_names()));
  cmd->add_flag("--added-mass-gradient", o->added_mass_gradient, "the reduced model with the -1/2 m_f C_M' U^2 force");
  cmd->add_flag("--history", o->history, "the reduced model with the isolated-sphere history force");
  cmd->add_option("--ehd", o->ehd,
                  "PARTICLE[:WALL], materials of data/materials.csv: e at --film-height beside Davis, Serayssol & "
                  "Hinch's (1986) elastohydrodynamic collision at the trajectory's St and elasticity (a report)");
  cmd->add_flag("--json", *json, "print the measures and items as one JSON object");
  cmd->add_option("--report", *report, "write index.md, index.html, summary.json and figures to this directory")
      ->check(non_empty_path());
  cmd->add_option("--junit", *junit, "also write the items as JUnit XML (one test case each) for CI")
      ->check(non_empty_path());
  return [o, json, report, junit] {
    if (!report->empty()) check_output_dir(*report, "--report");  // before the measures, not after them
    if (!junit->empty()) check_output_file(*junit, "--junit");
    const verify::AssessResult r = verify::assess(*o);
    if (!report->empty()) verify::write_assess_report(r, *report);
    if (!junit->empty()) verify::write_junit(*junit, {r.check}, "bouncekit.assess");
    // Exit 1 when a validation item fails (a miss: an external trajectory has
    // no accepted band) or an invariant is broken.
    const bool ok = r.check.count(verify::Verdict::failed) == 0 && r.check.count(verify::Verdict::broken) == 0;
    if (*json) {
      std::cout << verify::to_json(r).dump(2) << "\n";
    } else {
      print(r);
      if (!report->empty()) std::printf("report: %s/index.html and index.md written\n", report->c_str());
      std::printf("%s\n", ok ? "every judged item met" : "SOME ITEMS FAILED");
    }
    return ok ? 0 : 1;
  };
}

}  // namespace bouncekit::app
