// Check `cfd-dkt-uhlmann` (issue 4, case b): two discs drafting, kissing and
// tumbling in a closed 2 x 6 cm box (Uhlmann 2005, J. Comput. Phys. 209:448,
// section 5.2, Figs. 6; the setup is in verify/cases/dkt-uhlmann.toml), with
// the contact strategy of the paper's section 4 (h_min = 0.01% d, e_dc = 0).
// Reference: data/uhlmann2005_fig6{a,b}_{leading,trailing}.csv, Uhlmann's
// positions s (down from the top wall: s = 6 - y) and velocities w = -v.
// Checked, up to the kiss (the issue: within 5% up to t ~ 0.17 s):
//   - each disc's position, max |s - s_ref| / s_ref over the reference points
//     with t <= kWindow;
//   - each disc's velocity, max |w - w_ref| / max w_ref over the same points
//     (the L-infinity norm relative to the peak: w starts at 0, where a
//     pointwise ratio means nothing);
//   - the contact: at least one, and the gap never below 0.99 h_min (no overlap).
// Reported: the time of the first contact against Uhlmann's 0.169 s, the peak
// speeds before it (19.30 trailing, 18.03 leading), the largest N over the
// buoyant weight of a disc, and which disc leads at the end (the tumbling is
// chaotic, the paper's section 5.2: reported, not checked).
// Grids: the case file's, d/h = 25 (h = 0.01 cm) on the band the discs cross
// before the kiss, stretched to 0.04 cm at the walls, dt 5e-4, run to just
// past the kiss (t = 0.19 s). --full runs it on to t = 0.4 (the tumbling) and
// adds the band at d/h = 12.5 (the mesh dependence) and dt 2.5e-4 (the
// time-step dependence). Measured: halving dt changes the velocities at
// t = 0.05 s by 0.4% and the time of the kiss by 0.9%.
// Measured (quick, 33 s, 2026-12-18): positions within 0.9% (leading) and
// 1.9% (trailing), velocities within 2.2% and 3.5% of the peak; the contact
// at t = 0.1768 s; peak speeds 19.54 (trailing) and 15.56 (leading, before
// the contact).
// The contact itself is not converged in the outer iterations: the discs
// touch at 0.1768 / 0.1777 / 0.1777 s approaching at 2.55 / 1.54 / 1.17 cm/s
// with 8 / 30 plain and 20 Anderson-mixed iterations per step; with 10 times
// as many in the last steps of the approach (tried, not kept) they had not
// touched by t = 0.2 s, the film holding the gap at 1/4 to 1/8 of a cell.
// Hence the window ends at Uhlmann's kiss, before the film.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/reference_data.hpp"
#include "pair_run.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kWindow = 0.17;  // [s] the comparison ends at Uhlmann's kiss (the issue: t ~ 0.17 s)
constexpr double kKissRef = 0.169, kPeakTrailing = 19.30, kPeakLeading = 18.03;
constexpr double kTopWall = 6.0;  // s = kTopWall - y

struct DktRun {
  double per_d = 0, dt = 0, h_min = 0, weight = 0, seconds = 0, t_kiss = NAN, min_gap = NAN;
  std::size_t contacts = 0;
  std::vector<double> t, s1, s2, w1, w2, N;  // 1 leading (the lower disc at the start), 2 trailing
};

// The case file with its band's cell (0.01 cm) scaled to d / per_d, and the step dt.
DktRun run_dkt(double per_d, double step, double t_end, const fs::path& dir) {
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "dkt-uhlmann.toml";
  CaseVariant variant;
  variant.set_fine_cell(0.01, 0.01 * 25.0 / per_d).set("time.dt", as_written(step, 10));
  variant.t_end = t_end;
  const double seconds = run_case_variant(file, variant, dir);
  const cfd::CfdCase c = cfd::load_case(dir / "case.toml");
  const fs::path out = dir / "run";
  DktRun r;
  r.seconds = seconds;
  r.per_d = per_d;
  r.dt = *c.dt;
  r.h_min = c.simple.collision.h_min;
  const auto& p = c.particles.at(0);
  r.weight = (p.density - c.density) * M_PI * p.radius * p.radius * std::abs(c.gravity2);
  auto ts = read_csv_columns(out / "timeseries.csv");
  r.t = ts.at("t");
  for (double y : ts.at("p1_y")) r.s1.push_back(kTopWall - y);
  for (double y : ts.at("p2_y")) r.s2.push_back(kTopWall - y);
  for (double v : ts.at("p1_v")) r.w1.push_back(-v);
  for (double v : ts.at("p2_v")) r.w2.push_back(-v);
  r.N = ts.at("p1_N");
  const auto& gap = ts.at("p1_gap");
  r.min_gap = *std::min_element(gap.begin(), gap.end());
  const FirstContact fc = read_first_contact(out);
  r.contacts = fc.count;
  r.t_kiss = fc.t_start;
  return r;
}

struct Curve {
  std::vector<double> t, value;
};

Curve read_curve(const CheckContext& ctx, const std::string& stem) {
  const Table tab = read_table(ctx.data_dir / (stem + ".csv"));
  return {tab.column("t_s"), tab.column(tab.columns.at(1))};
}

// max over the reference points with t <= kWindow of |run - ref| / scale,
// scale = |ref| (positions) or max |ref| over the window (velocities).
double window_error(const std::vector<double>& t, const std::vector<double>& y, const Curve& ref, bool by_peak) {
  double peak = 0;
  for (std::size_t k = 0; k < ref.t.size(); ++k)
    if (ref.t[k] <= kWindow) peak = std::max(peak, std::abs(ref.value[k]));
  double err = 0;
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    if (ref.t[k] > kWindow || ref.t[k] < t.front()) continue;
    const double e = std::abs(interpolate_linear(t, y, ref.t[k]) - ref.value[k]) /
                     (by_peak ? peak : std::abs(ref.value[k]));
    err = std::isnan(e) ? e : std::max(err, e);
    if (std::isnan(err)) break;
  }
  return err;
}

double peak_before(const std::vector<double>& t, const std::vector<double>& w, double t_stop) {
  double m = 0;
  for (std::size_t k = 0; k < t.size() && !(t[k] > t_stop); ++k) m = std::max(m, w[k]);
  return m;
}

FigureRef draw_dkt_figure(const CheckContext& ctx, const std::vector<const DktRun*>& runs, const Curve refs[4]) {
  std::string dat = "# bouncekit verify cfd-dkt-uhlmann: t [s], s1, s2 [cm] (down from the top), w1, w2 [cm/s] "
                    "(downwards), N [dyn]; 1 leading, 2 trailing; one block per grid, then Uhlmann's four curves\n";
  char buf[240];
  for (const DktRun* r : runs) {
    for (std::size_t k = 0; k < r->t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n", r->t[k], r->s1[k], r->s2[k], r->w1[k],
                    r->w2[k], r->N[k]);
      dat += buf;
    }
    dat += "\n\n";
  }
  for (int c = 0; c < 4; ++c) {
    for (std::size_t k = 0; k < refs[c].t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g\n", refs[c].t[k], refs[c].value[k]);
      dat += buf;
    }
    dat += "\n\n";
  }
  Figure f;
  f.title = "Drafting, kissing and tumbling (Uhlmann 2005, Fig. 6): position and velocity";
  f.xlabel = "t [s]";
  f.ylabel = "s = distance below the top [cm]";
  f.ylabel2 = "w = downward velocity [cm/s]";
  f.multiplot_two_rows = true;
  f.size = "900,900";
  f.key = "top left";
  f.preamble = {"set datafile separator ','"};
  const std::string ref_index[4] = {"index " + std::to_string(runs.size()), "index " + std::to_string(runs.size() + 1),
                                    "index " + std::to_string(runs.size() + 2),
                                    "index " + std::to_string(runs.size() + 3)};
  for (int panel = 0; panel < 2; ++panel) {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string g = ", d/h = " + fmt_g(runs[k]->per_d);
      f.series.push_back({"cfd_dkt_uhlmann.dat", panel == 0 ? "1:2" : "1:4", "leading, CFD" + g, "lines lw 2",
                          "index " + std::to_string(k)});
      f.series.push_back({"cfd_dkt_uhlmann.dat", panel == 0 ? "1:3" : "1:5", "trailing, CFD" + g, "lines lw 2",
                          "index " + std::to_string(k)});
      f.panel_of.insert(f.panel_of.end(), {panel, panel});
    }
    f.series.push_back({"cfd_dkt_uhlmann.dat", "1:2", "leading, Uhlmann 2005", "points pt 6 ps 0.6",
                        ref_index[2 * panel]});
    f.series.push_back({"cfd_dkt_uhlmann.dat", "1:2", "trailing, Uhlmann 2005", "points pt 4 ps 0.6",
                        ref_index[2 * panel + 1]});
    f.panel_of.insert(f.panel_of.end(), {panel, panel});
  }
  return draw_figure(ctx, "cfd_dkt_uhlmann.dat", dat, "cfd_dkt_uhlmann.png", f,
                     "Positions and velocities of the two discs against Uhlmann (2005), Fig. 6a-b; the comparison "
                     "window ends at t = " + fmt_g(kWindow) + " s.");
}

}  // namespace

CheckResult check_cfd_dkt_uhlmann(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-dkt-uhlmann");
  const Curve refs[4] = {read_curve(ctx, "uhlmann2005_fig6a_leading"), read_curve(ctx, "uhlmann2005_fig6a_trailing"),
                         read_curve(ctx, "uhlmann2005_fig6b_leading"), read_curve(ctx, "uhlmann2005_fig6b_trailing")};
  std::vector<DktRun> runs;  // the checked run last
  if (ctx.full) {
    runs.push_back(run_dkt(12.5, 5e-4, 0.4, base / "d_over_h_12.5"));
    runs.push_back(run_dkt(25, 2.5e-4, 0.4, base / "dt_2.5e-4"));
  }
  runs.push_back(run_dkt(25, 5e-4, ctx.full ? 0.4 : 0.19, base / "d_over_h_25"));
  const DktRun& r = runs.back();
  CheckResult res;
  res.run_dir = (base / "d_over_h_25" / "run").string();
  res.summary = "Two discs (d = 0.25 cm, rho_p/rho_f = 1.5, nu = 0.01) settling in a closed 2 x 6 cm box, contact "
                "at h_min = 0.01% d with e_dc = 0 (paper §4), against Uhlmann 2005, Fig. 6.";
  for (const DktRun& g : runs) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " d/h = %g on the band (0.04 cm at the walls): dt %g, to t = %g s, %.1f s.",
                  g.per_d, g.dt, g.t.back(), g.seconds);
    res.summary += buf;
  }
  const std::string window = "t <= " + fmt_g(kWindow) + " s";
  const char* who[2] = {"leading", "trailing"};
  const std::vector<double>* s[2] = {&r.s1, &r.s2};
  const std::vector<double>* w[2] = {&r.w1, &r.w2};
  for (int k = 0; k < 2; ++k) {
    res.items.push_back({.name = std::string(who[k]) + " disc's position, max |s - s_ref| / s_ref, " + window,
                         .kind = Kind::validation,
                         .measured = window_error(r.t, *s[k], refs[k], false),
                         .expected = 0.05,
                         .compare = Compare::below,
                         .source = "Uhlmann 2005, Fig. 6 (digitised, ~1% of the axis, data/README.md); 5%: issue 4, up to the kiss"});
    res.items.push_back({.name = std::string(who[k]) + " disc's velocity, max |w - w_ref| / max w_ref, " + window,
                         .kind = Kind::validation,
                         .measured = window_error(r.t, *w[k], refs[2 + k], true),
                         .expected = 0.05,
                         .compare = Compare::below,
                         .source = "Uhlmann 2005, Fig. 6 (digitised, ~1% of the axis); 5% of the peak speed: issue 4, up to the kiss"});
  }
  res.items.push_back({.name = "contacts between the discs",
                       .kind = Kind::validation,
                       .measured = double(r.contacts),
                       .expected = 1,
                       .compare = Compare::above,
                       .source = "Uhlmann 2005, Fig. 6: the discs kiss"});
  add_contact_invariants(NAN, r.min_gap, r.h_min, res.items);
  res.items.push_back({.name = "time of the first contact [s]",
                       .measured = r.t_kiss,
                       .expected = kKissRef,
                       .note = "Uhlmann: the gap falls below 0.05 d at t ~ 0.169 s"});
  res.items.push_back({.name = "trailing disc's peak speed before the contact [cm/s]",
                       .measured = peak_before(r.t, r.w2, r.t_kiss),
                       .expected = kPeakTrailing,
                       .note = "Uhlmann: 19.30 at t = 0.165 s"});
  res.items.push_back({.name = "leading disc's peak speed before the contact [cm/s]",
                       .measured = peak_before(r.t, r.w1, r.t_kiss),
                       .expected = kPeakLeading,
                       .note = "Uhlmann: 18.03 at t = 0.204 s (after his kiss)"});
  res.items.push_back({.name = "largest contact force N / buoyant weight of a disc",
                       .measured = *std::max_element(r.N.begin(), r.N.end()) / r.weight,
                       .note = "eq 4.6, from the sums of the rigidity force"});
  res.items.push_back({.name = "s_trailing - s_leading at the end [cm]",
                       .measured = r.s2.back() - r.s1.back(),
                       .note = "negative: still drafting; positive: the trailing disc has passed (tumbling, chaotic)"});
  for (std::size_t g = 0; g + 1 < runs.size(); ++g)
    for (int k = 0; k < 2; ++k)
      res.items.push_back({.name = std::string(who[k]) + " disc's velocity at d/h " + fmt_g(runs[g].per_d) + ", dt " +
                               fmt_g(runs[g].dt) + ", max |w - w_ref| / max w_ref, " + window,
                           .measured = window_error(runs[g].t, k == 0 ? runs[g].w1 : runs[g].w2, refs[2 + k], true),
                           .note = g == 0 ? "the mesh dependence" : "the time-step dependence"});
  res.notes.push_back("The comparison window ends at Uhlmann's kiss, t = " + fmt_g(kWindow) +
                      " s. After it the gap is below a cell, the film between the discs is not resolved, and the "
                      "tumbling that follows is chaotic (the paper, §5.2): reported, not checked.");
  if (!ctx.report_dir.empty()) {
    std::vector<const DktRun*> rs;
    for (const DktRun& g : runs) rs.push_back(&g);
    res.figures.push_back(draw_dkt_figure(ctx, rs, refs));
    res.figures.push_back(draw_normal_force_figure(ctx, "cfd_dkt_uhlmann_N",
                                                   "Drafting, kissing and tumbling: the normal force between the discs",
                                                   r.t, r.N, r.weight, "d/h = " + fmt_g(r.per_d)));
  }
  return res;
}

const CheckRegistration kCfdDktUhlmann{{
    .name = "cfd-dkt-uhlmann",
    .title = "Two discs drafting, kissing and tumbling in a closed box against Uhlmann 2005, Fig. 6 (§4, §5.2)",
    .run = check_cfd_dkt_uhlmann,
    .cost_s = 90,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
