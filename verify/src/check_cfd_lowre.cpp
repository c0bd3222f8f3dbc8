// Check `cfd-vs-reduced-lowre` (issue 4, "CFD against theory"): a heavy sphere
// (rho_p/rho_f = 180) settling onto a wall at Re 0.3 and bouncing with
// e_dc = 1 at h_min = 0.25 a, in the CFD (verify/cases/vs-reduced-lowre.toml)
// and in the reduced Re << 1 model of §5.3 (eq 5.5: Brenner's lambda, eq 5.6,
// and the added-mass fit, eq 5.4), at the same St, rho_p/rho_f and h_min.
//
// The reduced model starts from the CFD's state when the gap first falls to
// 3 a: the CFD sphere starts impulsively in a fluid at rest, and by then that
// start-up (its Basset transient) has faded while the wall has not yet slowed
// the sphere much. Both then approach, jump at h_min and rebound, and both
// report (the same definitions):
//   - eps = V(t_c+) / V_inf (eq 5.1), V_inf the largest approach speed after
//     the start state: within 10% (the issue);
//   - the St = rho_p V_inf d / (9 mu) of the two approaches (the same St);
//   - the camera coefficient V(t_c + dt) / |V(t_c - dt)| with dt = a/V_t, and
//     the height of the rebound apex: reported (the rebound's dissipation; the
//     model has no history force, the CFD has all of it).
// The roughness is 4 cells (quick, a/h = 16), so the film the model's lambda
// describes is on the grid (the Brenner drag is checked to 1.3% down to gap
// 0.2 a at a/h = 25 in cfd-sphere-wall-drag). --full repeats it on a/h = 32
// and reports the grid change.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/gsl.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"
#include "lowre_run.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kEpsTol = 0.10;   // the 10%
// The sweeps' tolerances on the CFD against the model: the numerical
// uncertainty of the CFD value only, from the grid and iteration studies of
// verify --full (a/h 16 -> 32; 30 -> 200 outer iterations):
//  - the slope changes by +5.2% from a/h 16 to 32; twice that bounds the
//    a/h-16 error at first order. The outer loop's error (eps -0.71% from 30
//    to 200 iterations at h_min 0.25 a) shifts the three points alike and
//    leaves the slope: 10.4%.
//  - beta changes by +2.1% from a/h 16 to 32 (x2: 4.2%), and 200 instead of
//    30 iterations lower eps by 0.71%, which raises beta = -St* ln eps by
//    0.71% / |ln 0.76| = 2.6%: 6.8% in all. A CFD-model difference larger
//    than that is a finding about eq 5.5, not numerical error: a miss.
constexpr double kSlopeTol = 0.104;
constexpr const char* kSlopeTolReason =
    "the reduced model (eq 5.5), an independent implementation; 10.4%: 2 x the grid change of the CFD slope "
    "(5.2%, a/h 16 -> 32; the outer loop leaves the slope)";
constexpr double kBetaTol = 2 * 0.021 + 0.026;
constexpr const char* kBetaTolReason =
    "the reduced model (eq 5.5), an independent implementation; 6.8%: 2 x the CFD beta's grid change (2.1%, a/h 16 "
    "-> 32) + the outer loop's 2.6% (the numerical terms only)";

FigureRef draw_lowre_figure(const CheckContext& ctx, const std::vector<const LowReRun*>& runs) {
  std::string dat = "# bouncekit verify cfd-vs-reduced-lowre: t V_t/a from the start state, gap/a, U/V_t; "
                    "blocks: the CFD per grid, then the reduced model\n";
  char buf[160];
  auto block = [&](const LowReBounce& b) {
    for (std::size_t k = 0; k < b.t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.8g\n", b.t[k], b.h[k], b.U[k]);
      dat += buf;
    }
    dat += "\n\n";
  };
  for (const LowReRun* r : runs) block(r->cfd);
  block(runs.back()->model);
  Figure f;
  f.title = "Heavy sphere bouncing at Re 0.3 (St " + fmt_g(runs.back()->cfd.St, 3) + ", h_min = 0.25 a, e_dc = 1): "
            "CFD against the reduced model";
  f.xlabel = "t V_t / a (from gap 3 a)";
  f.ylabel = "gap / a";
  f.ylabel2 = "U / V_t";
  f.multiplot_two_rows = true;
  f.size = "900,800";
  f.key = "top right";
  f.preamble = {"set datafile separator ','"};
  const std::size_t n = runs.size();
  for (int panel = 0; panel < 2; ++panel) {
    for (std::size_t k = 0; k <= n; ++k) {
      const std::string label = k < n ? "CFD, a/h = " + std::to_string(runs[k]->per_a) : "reduced model (eq 5.5)";
      f.series.push_back({"cfd_vs_reduced_lowre.dat", panel == 0 ? "1:2" : "1:3", label,
                          k < n ? "lines lw 2" : "lines lw 2 dt 2 lc rgb 'black'", "index " + std::to_string(k)});
      f.panel_of.push_back(panel);
    }
  }
  return draw_figure(ctx, "cfd_vs_reduced_lowre.dat", dat, "cfd_vs_reduced_lowre.png", f,
                     "Gap and velocity of the bouncing sphere from the state at gap 3 a: the CFD (per grid) and "
                     "the reduced model started from the same state.");
}

}  // namespace

CheckResult check_cfd_vs_reduced_lowre(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-vs-reduced-lowre");
  const std::vector<int> grids = ctx.full ? std::vector<int>{16, 32} : std::vector<int>{16};
  std::vector<LowReRun> runs;
  for (int n : grids) runs.push_back(run_lowre({.per_a = n}, base / ("a_over_h_" + std::to_string(n))));
  const LowReRun& r = runs.back();
  CheckResult res;
  res.run_dir = (base / ("a_over_h_" + std::to_string(grids.back())) / "run").string();
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "Heavy sphere (rho_p/rho_f = %g, St_t = %g) settling onto a wall at Re %.2f, h_min = %g a, e_dc = %g, "
                "axisymmetric; the reduced model (eq 5.5) started from the CFD's state at gap %.3f a, U = %.4f V_t.",
                r.rho_ratio, r.St_t, r.Re, r.h_min, r.e_dc, r.h_start, r.U_start);
  res.summary = buf;
  for (const LowReRun& g : runs) {
    std::snprintf(buf, sizeof buf, " a/h = %d: dt %g, %d outer iterations, %.1f s.", g.per_a, g.dt, g.max_outer,
                  g.seconds);
    res.summary += buf;
  }
  const std::string at = "a/h " + std::to_string(r.per_a) + ": ";
  res.items.push_back({.name = at + "Re at V_inf",
                       .kind = Kind::invariant,
                       .measured = r.Re,
                       .expected = 0.5,
                       .compare = Compare::below,
                       .source = "a guard on the inputs: the case is in the model's regime, Re <= 0.5 (issue 4)"});
  res.items.push_back({.name = at + "|gap when caught - h_min| / h_min",
                       .kind = Kind::invariant,
                       .measured = std::abs(r.gap_c - r.h_min) / r.h_min,
                       .expected = 0.01,
                       .compare = Compare::below,
                       .source = "contacts are registered only within 1% of h_min (the catch window, issue 4)"});
  res.items.push_back({.name = at + "St of the CFD approach / St of the model's",
                       .kind = Kind::invariant,
                       .measured = r.cfd.St / r.model.St,
                       .expected = 1,
                       .tolerance = 0.02,
                       .compare = Compare::rel,
                       .source = "both start from one state, so their St is the same by construction (2%)"});
  res.items.push_back({.name = at + "eps = V(t_c+)/V_inf (eq 5.1), CFD against the model",
                       .kind = Kind::validation,
                       .measured = r.cfd.eps,
                       .expected = r.model.eps,
                       .tolerance = kEpsTol,
                       .compare = Compare::rel,
                       .source = "the reduced model (eq 5.5), an independent implementation; 10%: issue 4"});
  // Reported, the CFD beside the model (no criterion: these include the
  // rebound, where the model's missing history force matters).
  const struct {
    const char* what;
    double cfd, model;
    const char* note;
  } reported[] = {
      {"V(t_c-) / V_inf", r.cfd.V_c / r.cfd.V_inf, r.model.V_c / r.model.V_inf, "the approach's deceleration by the wall"},
      {"camera coefficient V(t_c + a/V_t) / |V(t_c - a/V_t)|", r.cfd.e_camera, r.model.e_camera,
       "includes the dissipation of the rebound"},
      {"rebound apex gap / a", r.cfd.h_apex, r.model.h_apex, "the rebound's height"},
  };
  for (const auto& q : reported) {
    res.items.push_back({.name = at + q.what + ", CFD",
                         .measured = q.cfd,
                         .note = q.note});
    res.items.push_back({.name = at + q.what + ", reduced model",
                         .measured = q.model,
                         .note = "the same, eq 5.5"});
  }
  if (runs.size() > 1)
    res.items.push_back({.name = "grid change of the CFD eps, a/h " + std::to_string(runs[0].per_a) + " -> " +
                             std::to_string(r.per_a),
                         .measured = r.cfd.eps / runs[0].cfd.eps - 1,
                         .note = "the mesh dependence"});
  if (ctx.full) {
    // The outer loop's error: the case file's 30 iterations per step against 200.
    const LowReRun tight = run_lowre({.per_a = 16, .max_outer = 200}, base / "a_over_h_16_outer_200");
    res.items.push_back({.name = "iteration change of the CFD eps, a/h 16, 30 -> 200 outer iterations",
                         .measured = tight.cfd.eps / runs[0].cfd.eps - 1,
                         .note = "the SIMPLE/DLM loop at nu dt / h^2 = 64, with the viscous pressure term (case file)"});
    std::snprintf(buf, sizeof buf, " a/h = 16 with 200 outer iterations: %.1f s.", tight.seconds);
    res.summary += buf;
  }
  res.notes.push_back("The model has no history force and the isolated-sphere one has no known wall correction "
                      "(paper §5.3); the CFD includes the whole unsteady flow. The roughness, 0.25 a, is resolved by "
                      "the grid: at the paper's sub-micron roughness the film is far below a cell.");
  if (!ctx.report_dir.empty()) {
    std::vector<const LowReRun*> rs;
    for (const LowReRun& g : runs) rs.push_back(&g);
    res.figures.push_back(draw_lowre_figure(ctx, rs));
  }
  return res;
}

const CheckRegistration kCfdVsReducedLowre{{
    .name = "cfd-vs-reduced-lowre",
    .title = "Sphere bouncing on a wall at Re 0.3 with a resolved roughness: CFD eps against the reduced model (eq 5.5) within 10%",
    .run = check_cfd_vs_reduced_lowre,
    .cost_s = 16,
    .area = Area::collisions,
}};

namespace {

// The sweeps below end soon after the contact: eps needs only the jump.
constexpr double kSweepEnd = 9.5;

// beta of eps / e_dc = exp(-beta / St*) (eq 5.3), least squares in ln(eps / e_dc) through the origin.
double fit_beta(const std::vector<double>& St_star, const std::vector<double>& eps_over_edc) {
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < St_star.size(); ++k) {
    const double x = 1 / St_star[k];
    sxy += x * std::log(eps_over_edc[k]);
    sxx += x * x;
  }
  return -sxy / sxx;
}

}  // namespace

// Check `cfd-roughness-slope` (issue 4, "CFD against theory"): the slope of
// eps against ln h_min from a CFD sweep, beside the reduced model's. The
// sphere of cfd-vs-reduced-lowre (St_t 8, Re 0.3) with h_min = 0.15, 0.25
// and 0.4 a (2.4 to 6.4 cells at a/h 16): the three runs share their
// trajectory up to the first contact, so the model starts from one state.
// The paper (Fig. 23, §5.3) finds eps linear in ln h_min; here eps rises with
// the roughness (a rougher sphere meets the wall before the film brakes it).
CheckResult check_cfd_roughness_slope(const CheckContext& ctx) {
  const std::string name = "cfd-roughness-slope";
  const fs::path base = ctx.run_root(name);
  const std::vector<double> h_mins{0.15, 0.25, 0.4};
  const std::vector<int> grids = ctx.full ? std::vector<int>{16, 32} : std::vector<int>{16};
  struct Sweep {
    int per_a;
    std::vector<LowReRun> runs;
    double slope_cfd = NAN, slope_model = NAN, seconds = 0;
  };
  std::vector<Sweep> sweeps;
  for (int n : grids) {
    Sweep sw{n, {}};
    std::vector<double> x, yc, ym;
    for (double h : h_mins) {
      char dir[64];
      std::snprintf(dir, sizeof dir, "a_over_h_%d_hmin_%g", n, h);
      sw.runs.push_back(run_lowre({.per_a = n, .h_min = h, .t_end = kSweepEnd}, base / dir));
      const LowReRun& r = sw.runs.back();
      sw.seconds += r.seconds;
      x.push_back(std::log(h));
      yc.push_back(r.cfd.eps);
      ym.push_back(r.model.eps);
    }
    sw.slope_cfd = gsl::fit_linear(x, yc).slope;
    sw.slope_model = gsl::fit_linear(x, ym).slope;
    sweeps.push_back(std::move(sw));
  }
  const Sweep& fine = sweeps.back();
  CheckResult res;
  res.run_dir = base.string();
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "Heavy sphere of cfd-vs-reduced-lowre (St_t %g, rho_p/rho_f %g, Re %.2f, e_dc %g) with h_min = 0.15, "
                "0.25, 0.4 a; eps = V(t_c+)/V_inf fitted against ln(h_min/a), the CFD beside the reduced model started "
                "from the CFD's state at gap 3 a.",
                fine.runs[0].St_t, fine.runs[0].rho_ratio, fine.runs[0].Re, fine.runs[0].e_dc);
  res.summary = buf;
  for (const Sweep& sw : sweeps) {
    std::snprintf(buf, sizeof buf, " a/h = %d: 3 runs, %.1f s.", sw.per_a, sw.seconds);
    res.summary += buf;
    for (const LowReRun& r : sw.runs) {
      std::snprintf(buf, sizeof buf, "a/h %d, h_min %g a: eps, CFD / model", sw.per_a, r.h_min);
      res.items.push_back({.name = buf,
                           .kind = Kind::validation,
                           .measured = r.cfd.eps / r.model.eps,
                           .expected = 1,
                           .tolerance = kEpsTol,
                           .compare = Compare::rel,
                           .source = "the reduced model (eq 5.5) from the same state; 10%: issue 4, as cfd-vs-reduced-lowre"});
    }
  }
  const std::string at = "a/h " + std::to_string(fine.per_a) + ": ";
  res.items.push_back({.name = at + "d eps / d ln h_min, CFD",
                       .kind = Kind::validation,
                       .measured = fine.slope_cfd,
                       .expected = 0,
                       .compare = Compare::above,
                       .source = "§5.3, Figs. 13, 21, 23: eps rises with the roughness (the paper's statement)"});
  res.items.push_back({.name = at + "d eps / d ln h_min, CFD against the model",
                       .kind = Kind::validation,
                       .measured = fine.slope_cfd,
                       .expected = fine.slope_model,
                       .tolerance = kSlopeTol,
                       .compare = Compare::rel,
                       .source = kSlopeTolReason});
  res.items.push_back({.name = at + "d eps / d ln h_min, reduced model",
                       .measured = fine.slope_model,
                       .note = "the same sweep in eq 5.5"});
  if (sweeps.size() > 1)
    res.items.push_back({.name = "grid change of the CFD slope, a/h 16 -> 32",
                         .measured = fine.slope_cfd / sweeps[0].slope_cfd - 1,
                         .note = "the mesh dependence behind the tolerance"});
  if (!ctx.report_dir.empty()) {
    // The CFD points per grid and the model's curve from the same state.
    std::string dat = "# bouncekit verify cfd-roughness-slope: h_min/a, eps; blocks: the CFD per grid, the model\n";
    for (const Sweep& sw : sweeps) {
      for (const LowReRun& r : sw.runs) {
        std::snprintf(buf, sizeof buf, "%.8g,%.8g\n", r.h_min, r.cfd.eps);
        dat += buf;
      }
      dat += "\n\n";
    }
    for (double h = 0.1; h <= 0.6 + 1e-9; h *= 1.1) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g\n", h, model_bounce(fine.runs[1], h).eps);
      dat += buf;
    }
    Figure f;
    f.title = "eps against the roughness at St " + fmt_g(fine.runs[1].cfd.St, 3) + ", Re 0.3: CFD and the reduced model";
    f.xlabel = "h_min / a";
    f.ylabel = "eps = V(t_c+) / V_inf";
    f.logx = true;
    f.xrange = "[0.1:0.6]";
    f.preamble = {"set datafile separator ','"};
    for (std::size_t k = 0; k < sweeps.size(); ++k)
      f.series.push_back({"cfd_roughness_slope.dat", "1:2", "CFD, a/h = " + std::to_string(sweeps[k].per_a),
                          "points pt 7 ps 1.5", "index " + std::to_string(k)});
    f.series.push_back({"cfd_roughness_slope.dat", "1:2", "reduced model (eq 5.5), same start state",
                        "lines lw 2 lc rgb 'black'", "index " + std::to_string(sweeps.size())});
    res.figures.push_back(draw_figure(ctx, "cfd_roughness_slope.dat", dat, "cfd_roughness_slope.png", f,
                                      "eps against h_min: the CFD sweep and the reduced model (paper Figs. 13, 23)."));
  }
  return res;
}

const CheckRegistration kCfdRoughnessSlope{{
    .name = "cfd-roughness-slope",
    .title = "Slope of eps against ln h_min from a CFD sweep (Re 0.3, resolved roughness) beside the reduced model's (§5.3)",
    .run = check_cfd_roughness_slope,
    .cost_s = 40,
    .area = Area::collisions,
}};

// Check `cfd-legendre-beta` (issue 4, "CFD against theory"): beta of Legendre's
// correlation eps / e_dc = exp(-beta / St*) (eq 5.3) fitted to a CFD e(St),
// beside the model's and the paper's 35. St is swept through rho_p/rho_f =
// 90, 180, 360 (St_t 4, 8, 16) at V_t, Re and h_min = 0.25 a fixed; each run
// has its own start state for the model. beta = 35 belongs to the experiments'
// sub-micron roughness; the 0.25 a here dissipates far less (the model's beta
// falls with h_min: check `legendre`), so 35 is reported, not judged.
CheckResult check_cfd_legendre_beta(const CheckContext& ctx) {
  const std::string name = "cfd-legendre-beta";
  const fs::path base = ctx.run_root(name);
  const std::vector<double> rhos{90, 180, 360};
  const int per_a = ctx.full ? 32 : 16;
  std::vector<LowReRun> runs;
  std::vector<double> xc, yc, xm, ym;
  double seconds = 0;
  for (double rho : rhos) {
    char dir[64];
    std::snprintf(dir, sizeof dir, "a_over_h_%d_rho_%g", per_a, rho);
    runs.push_back(run_lowre({.per_a = per_a, .rho_p = rho, .t_end = kSweepEnd}, base / dir));
    const LowReRun& r = runs.back();
    seconds += r.seconds;
    xc.push_back(r.cfd.St_star);
    yc.push_back(r.cfd.eps / r.e_dc);
    xm.push_back(r.model.St_star);
    ym.push_back(r.model.eps / r.e_dc);

  }
  const double beta_cfd = fit_beta(xc, yc), beta_model = fit_beta(xm, ym);
  double rms = 0;
  for (std::size_t k = 0; k < xc.size(); ++k) rms += std::pow(std::log(yc[k]) + beta_cfd / xc[k], 2);
  rms = std::sqrt(rms / xc.size());
  CheckResult res;
  res.run_dir = base.string();
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "Heavy sphere of cfd-vs-reduced-lowre at rho_p/rho_f = 90, 180, 360 (St_t 4, 8, 16; V_t, Re 0.3 and "
                "h_min = 0.25 a fixed), a/h = %d: beta of eq 5.3 fitted to the CFD and to the reduced model; %.1f s.",
                per_a, seconds);
  res.summary = buf;
  for (const LowReRun& r : runs) {
    std::snprintf(buf, sizeof buf, "rho_p/rho_f %g (St* %.2f): eps, CFD / model", r.rho_ratio, r.cfd.St_star);
    res.items.push_back({.name = buf,
                         .kind = Kind::validation,
                         .measured = r.cfd.eps / r.model.eps,
                         .expected = 1,
                         .tolerance = kEpsTol,
                         .compare = Compare::rel,
                         .source = "the reduced model (eq 5.5) from the same state; 10%: issue 4, as cfd-vs-reduced-lowre"});
  }
  res.items.push_back({.name = "beta fitted to the CFD e(St*)",
                       .kind = Kind::validation,
                       .measured = beta_cfd,
                       .expected = beta_model,
                       .tolerance = kBetaTol,
                       .compare = Compare::rel,
                       .source = kBetaTolReason});
  res.items.push_back({.name = "beta fitted to the model's e(St*)",
                       .measured = beta_model,
                       .note = "eq 5.5, same states"});
  res.items.push_back({.name = "beta, CFD, beside the paper's",
                       .measured = beta_cfd,
                       .expected = 35,
                       .note = "35 fits experiments with sub-micron roughness; h_min = 0.25 a dissipates far less"});
  res.items.push_back({.name = "rms of ln(eps/e_dc) about the fitted correlation, CFD",
                       .measured = rms,
                       .note = "how well one beta describes the three points"});
  if (!ctx.report_dir.empty()) {
    std::string dat = "# bouncekit verify cfd-legendre-beta: St*, eps/e_dc; blocks: CFD, model\n";
    for (int b = 0; b < 2; ++b) {
      for (std::size_t k = 0; k < xc.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.8g,%.8g\n", b ? xm[k] : xc[k], b ? ym[k] : yc[k]);
        dat += buf;
      }
      dat += "\n\n";
    }
    Figure f;
    f.title = "eps / e_dc against St* at h_min = 0.25 a, Re 0.3: CFD, the reduced model and eq 5.3";
    f.xlabel = "St* = (rho_p + rho_f / 2) V_inf d / (9 mu)";
    f.ylabel = "eps / e_dc";
    f.logx = true;
    f.xrange = "[2:200]";
    f.yrange = "[0:1]";
    f.preamble = {"set datafile separator ','", "bc = " + fmt_g(beta_cfd), "bm = " + fmt_g(beta_model)};
    f.series.push_back({"cfd_legendre_beta.dat", "1:2", "CFD, a/h = " + std::to_string(per_a), "points pt 7 ps 1.5",
                        "index 0"});
    f.series.push_back({"cfd_legendre_beta.dat", "1:2", "reduced model (eq 5.5)", "points pt 6 ps 1.5", "index 1"});
    f.series.push_back({"", "exp(-bc/x)", "eq 5.3, beta fitted to the CFD = " + fmt_g(beta_cfd, 3), "lines lw 2", ""});
    f.series.push_back({"", "exp(-35/x)", "eq 5.3, beta = 35 (Legendre et al. 2006)", "lines lw 2 dt 2", ""});
    res.figures.push_back(draw_figure(ctx, "cfd_legendre_beta.dat", dat, "cfd_legendre_beta.png", f,
                                      "Legendre's correlation (eq 5.3) fitted to the CFD and the model, with beta = 35."));
  }
  return res;
}

const CheckRegistration kCfdLegendreBeta{{
    .name = "cfd-legendre-beta",
    .title = "beta of eq 5.3 fitted to a CFD e(St*) (Re 0.3, h_min 0.25 a) beside the model's and 35 (§5.3)",
    .run = check_cfd_legendre_beta,
    .cost_s = 30,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
