// Check `cfd-singh2003` (issue 4, case c; the paper's section 5.2, Figs. 9-11):
// two discs (d = 0.2 cm, rho_p/rho_f = 1.1, mu = 0.08) settling one above the
// other, centres 0.3 cm apart on the centreline of a 2 cm channel, in a 6 cm
// domain that follows the leading disc; verify/cases/singh2003.toml, contact
// of section 4 at h_min = 0.01% d with e_dc = 0.
// Checked (the base case):
//   - Re_max = rho_f |v|max d / mu against the paper's "about 10": 10%, the
//     reading of a value printed to one significant figure;
//   - the contact: caught within 1% of h_min, never below 0.99 h_min;
//   - no rebound: over the 0.3 s after the contact the gap stays within 2% of
//     h_min (the 1% catch window plus 1%): the pair falls as one.
// Reported: the impact St = rho_p w d / (9 mu) from the relative approach
// speed w at the contact against the paper's ~0.3 (and at the fastest
// approach), and the contact force N over a disc's buoyant weight while the
// pair falls together.
// Measured (quick, 33 s on a shared core): Re_max 9.76; caught at 1.0072 h_min;
// the gap stays there; impact St 0.040 against the paper's ~0.3 (the film
// below a cell brakes the approach: the pair's relative speed falls from its
// peak at a gap of ~d/4 to 0.13 cm/s at the contact); N = 0.59 W.
// --full runs the base case to t = 4 s and adds, as the paper does,
//   - h_min = 3.7% d (Fig. 10): the contact starts earlier;
//   - the trailing disc moved right by 0.5% d (Fig. 11): the separation time
//     changes, the velocities after it do not;
//   - the band at h = 0.01 cm (d/h 20) with dt 0.0025, to just past the
//     contact: the velocities before it should not change (the paper's
//     "independent of mesh size and time step before collision").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kReRef = 10.0, kStRef = 0.3;
constexpr double kHold = 0.3;  // [s] the no-rebound window after the contact

struct SinghRun {
  std::string label;
  double h = 0, dt = 0, h_min = 0, d = 0, rho_p = 0, mu = 0, rho_f = 0, weight = 0, seconds = 0;
  double t_c = NAN, t_sep = NAN, gap_c = NAN, w_c = NAN, min_gap = NAN;
  std::vector<double> t, v1, v2, u1, u2, gap, N;
};

SinghRun run_singh(const std::string& label, const CaseVariant& variant, const fs::path& dir) {
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "singh2003.toml";
  SinghRun r;
  r.label = label;
  r.seconds = run_case_variant(file, variant, dir);
  const cfd::CfdCase c = cfd::load_case(dir / "case.toml");
  const auto& p = c.particles.at(0);
  r.h = c.grid.x().width(c.grid.nx() / 2);
  r.dt = *c.dt;
  r.h_min = c.simple.collision.h_min;
  r.d = 2 * p.radius;
  r.rho_p = p.density;
  r.rho_f = c.density;
  r.mu = c.viscosity;
  r.weight = (p.density - c.density) * std::numbers::pi * p.radius * p.radius * std::abs(c.gravity2);
  auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
  r.t = ts.at("t");
  r.v1 = ts.at("p1_v");
  r.v2 = ts.at("p2_v");
  r.u1 = ts.at("p1_u");
  r.u2 = ts.at("p2_u");
  r.gap = ts.at("p1_gap");
  r.N = ts.at("p1_N");
  r.min_gap = *std::min_element(r.gap.begin(), r.gap.end());
  auto cs = read_csv_columns(dir / "run" / "contacts.csv");
  if (!cs["t_start"].empty()) {
    r.t_c = cs.at("t_start")[0];
    r.t_sep = cs.at("t_end")[0];  // NaN: still in contact at the end
    r.gap_c = cs.at("gap_start")[0];
    r.w_c = std::abs(cs.at("w_pre")[0]);
  }
  return r;
}

double re_max(const SinghRun& r) {
  double v = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) v = std::max({v, std::abs(r.v1[k]), std::abs(r.v2[k])});
  return r.rho_f * v * r.d / r.mu;
}

// The largest gap over [t_c, t_c + kHold].
double gap_after_contact(const SinghRun& r) {
  double g = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= r.t_c && r.t[k] <= r.t_c + kHold) g = std::max(g, r.gap[k]);
  return g;
}

FigureRef draw_singh_figure(const CheckContext& ctx, const std::vector<const SinghRun*>& runs) {
  std::string dat = "# bouncekit verify cfd-singh2003: t [s], v1, v2, u1, u2 [cm/s] (1 leading, 2 trailing), gap "
                    "[cm]; one block per run\n";
  char buf[200];
  for (const SinghRun* r : runs) {
    for (std::size_t k = 0; k < r->t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n", r->t[k], r->v1[k], r->v2[k], r->u1[k],
                    r->u2[k], r->gap[k]);
      dat += buf;
    }
    dat += "\n\n";
  }
  Figure f;
  f.title = "Two discs settling at Re ~ 10 (paper Figs. 9-11): vertical and horizontal velocities";
  f.xlabel = "t [s]";
  f.ylabel = "v [cm/s]";
  f.ylabel2 = "u [cm/s]";
  f.multiplot_two_rows = true;
  f.size = "900,900";
  f.key = "top right";
  f.preamble = {"set datafile separator ','"};
  for (int panel = 0; panel < 2; ++panel)
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string idx = "index " + std::to_string(k);
      f.series.push_back({"cfd_singh2003.dat", panel == 0 ? "1:2" : "1:4", "leading, " + runs[k]->label,
                          "lines lw 2", idx});
      f.series.push_back({"cfd_singh2003.dat", panel == 0 ? "1:3" : "1:5", "trailing, " + runs[k]->label,
                          "lines lw 2 dt 2", idx});
      f.panel_of.insert(f.panel_of.end(), {panel, panel});
    }
  return draw_figure(ctx, "cfd_singh2003.dat", dat, "cfd_singh2003.png", f,
                     "Vertical (top) and horizontal (bottom) velocities of the two discs; the variants are the "
                     "paper's Figs. 10 (roughness) and 11 (a lateral offset).");
}

}  // namespace

CheckResult check_cfd_singh2003(const CheckContext& ctx) {
  const fs::path base = ctx.report_dir.empty() ? fs::temp_directory_path() / "bouncekit-verify-singh2003"
                                               : ctx.report_dir / "runs" / "cfd-singh2003";
  std::vector<SinghRun> runs;
  runs.push_back(run_singh("base", {{}, ctx.full ? 4.0 : 1.0}, base / "base"));
  if (ctx.full) {
    runs.push_back(run_singh("h_min = 3.7% d", {{{"\nh_min = 2e-5\n", "\nh_min = 0.0074\n"}}, 4.0}, base / "rough"));
    runs.push_back(run_singh("offset 0.5% d", {{{"\nx = 1.0\ny = 2.8\n", "\nx = 1.001\ny = 2.8\n"}}, 4.0}, base / "offset"));
    runs.push_back(run_singh("h = 0.01, dt 0.0025",
                             {{{"fine = 0.014,", "fine = 0.01,"}, {"fine = 0.014,", "fine = 0.01,"},
                               {"\ndt = 0.0035\n", "\ndt = 0.0025\n"}},
                              0.6},
                             base / "fine"));
  }
  const SinghRun& r = runs.front();
  CheckResult res;
  res.run_dir = (base / "base" / "run").string();
  res.summary = "Two discs (d = 0.2 cm, rho_p/rho_f = 1.1, mu = 0.08) settling 0.3 cm apart on the centreline of a "
                "2 cm channel, moving domain 6 cm tall, contact at h_min = 0.01% d with e_dc = 0 (paper §5.2, Fig. 9).";
  for (const SinghRun& g : runs) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " %s: h = %g cm on the band, dt %g, to t = %g s, %.1f s.", g.label.c_str(), g.h,
                  g.dt, g.t.back(), g.seconds);
    res.summary += buf;
  }
  res.items.push_back({"Re_max = rho_f |v|max d / mu", re_max(r), kReRef, 0.10, Compare::rel,
                       "the paper's 'about 10' (one significant figure)"});
  res.items.push_back({"contact: |gap when caught - h_min| / h_min", std::abs(r.gap_c - r.h_min) / r.h_min, 0.01, 0,
                       Compare::below, "the catch window: within 1% of h_min (issue 4)"});
  res.items.push_back({"smallest gap / h_min", r.min_gap / r.h_min, 0.99, 0, Compare::above, "no overlap"});
  res.items.push_back({"largest gap over the 0.3 s after the contact / h_min", gap_after_contact(r) / r.h_min, 1.02, 0,
                       Compare::below, "no rebound: the pair falls together (window 1% + 1%)"});
  res.items.push_back({"impact St = rho_p w d / (9 mu), w the approach speed at contact",
                       r.rho_p * r.w_c * r.d / (9 * r.mu), kStRef, NAN, Compare::report,
                       "the paper: about 0.3; the film below a cell slows the approach here"});
  double w_peak = 0;  // the trailing disc (2, above) approaches while v1 - v2 > 0
  for (std::size_t k = 0; k < r.t.size() && r.t[k] < r.t_c; ++k) w_peak = std::max(w_peak, r.v1[k] - r.v2[k]);
  res.items.push_back({"largest St of the relative approach before the contact", r.rho_p * w_peak * r.d / (9 * r.mu),
                       kStRef, NAN, Compare::report, "the same St at the fastest approach"});
  res.items.push_back({"time of the contact [s]", r.t_c, NAN, NAN, Compare::report, ""});
  res.items.push_back({"N / buoyant weight of a disc, 0.3 s after the contact",
                       interpolate_linear(r.t, r.N, r.t_c + kHold) / r.weight, NAN, NAN, Compare::report,
                       "eq 4.6: the trailing disc, in the wake, pushes the leading one"});
  if (ctx.full) {
    const SinghRun &rough = runs[1], &offset = runs[2], &fine = runs[3];
    res.items.push_back({"separation time, base [s]", r.t_sep, NAN, NAN, Compare::report,
                         "NaN: still in contact at the end (on the centreline nothing breaks the symmetry)"});
    res.items.push_back({"contact time, h_min = 3.7% d, minus the base's [s]", rough.t_c - r.t_c, NAN, NAN,
                         Compare::report, "the paper's Fig. 10: the contact starts earlier"});
    res.items.push_back({"h_min = 3.7% d: |gap when caught - h_min| / h_min", std::abs(rough.gap_c - rough.h_min) / rough.h_min,
                         0.01, 0, Compare::below, "the catch window"});
    res.items.push_back({"separation time, offset 0.5% d [s]", offset.t_sep, NAN, NAN, Compare::report,
                         "the paper's Fig. 11: changes with the offset"});
    double dv = 0, vmax = 0;
    for (std::size_t k = 0; k < fine.t.size() && fine.t[k] < r.t_c; ++k) {
      dv = std::max(dv, std::abs(interpolate_linear(r.t, r.v2, fine.t[k]) - fine.v2[k]));
      vmax = std::max(vmax, std::abs(fine.v2[k]));
    }
    res.items.push_back({"before the contact: max |v2(h 0.014) - v2(h 0.01)| / max |v2|", dv / vmax, NAN, NAN,
                         Compare::report, "the mesh and time-step dependence before the collision"});
  }
  if (!ctx.report_dir.empty()) {
    std::vector<const SinghRun*> rs;
    for (const SinghRun& g : runs) rs.push_back(&g);
    res.figures.push_back(draw_singh_figure(ctx, rs));
  }
  return res;
}

}  // namespace bouncekit::verify
