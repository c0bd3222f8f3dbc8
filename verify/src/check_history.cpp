// Checks `history-startup`, `history-kernel` and `history-roughness`: the
// isolated-sphere Basset force of the reduced model (reduced/history.hpp).
//
// history-startup. A sphere released from rest under gravity in unbounded
// fluid (wall_drag = false, C_M = 1/2), with the Basset term, obeys
//   M U' = -1 - U - B ∫_0^t U'(tau) (t - tau)^(-1/2) dtau,  M = St_t (1 + 1/(2R)), B = 3 sqrt(St_t/(2 pi R)),
// whose Laplace-transform solution is U(t) = -(1 - Phi(t)) with
//   Phi(t) = (2 beta/pi) ∫_0^∞ exp(-u^2 t) du / ((1 - M u^2)^2 + beta^2 u^2),  beta = B sqrt(pi).
// Expected: the CVODE solution with the fitted kernel matches to 1e-6 V_t.
// Observed 1.1e-7: the kernel's relative error (~1e-5) times the history
// share of the force. Without the Basset term U = -(1 - exp(-t/M)), to the
// integration tolerance.
//
// history-kernel. Relative error of the exponential sum against t^(-1/2) over
// the lag ranges of typical runs; expected below 1e-4 (3 nodes per decade).
//
// history-roughness. Fig. 23 recomputed with and without the history force:
// eps against ln h_min for St_t in {30, 58, 100, 301, 1000}. The Basset force
// resists the deceleration in the film, so the impact velocity and eps rise:
// the intercepts move up; the slopes, set by the lubrication drag, barely
// change. The wall correction of the history force is unknown.
#include <cmath>
#include <cstdio>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/gsl.hpp"
#include "bouncekit/reduced/history.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

namespace {
constexpr double kRhoRatio = 7.8 / 0.935;  // steel in oil, §5.3
std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

SphereWallParams release_from_rest(double St, bool history) { return basset_release_case(St, kRhoRatio, history); }
}  // namespace

CheckResult check_history_startup(const CheckContext& ctx) {
  CheckResult res;
  res.summary = "Sphere released from rest under gravity in unbounded Stokes flow with the Basset force, against "
                "the Laplace-transform solution; rho_p/rho_f = 8.342, up to t = 20 St_t.";
  res.items.push_back({.name = "closed form Phi(0)",
                       .kind = Kind::invariant,
                       .measured = basset_release_closed_form(0.0, 30.0, 2.0),
                       .expected = 1.0,
                       .tolerance = 1e-10,
                       .source = "the reference's own quadrature: ∫ du/((1-Mu^2)^2 + beta^2 u^2) = pi/(2 beta) exactly, to 1e-12"});
  std::string dat = "# bouncekit: start-up of a sphere released from rest, unbounded fluid\n"
                    "# columns: t/St_t, U (with history), U closed form, U without history; one block per St_t\n";
  for (double St : {1.0, 30.0, 300.0}) {
    const double M = St * (1.0 + 0.5 / kRhoRatio), B = history_coefficient(St, kRhoRatio);
    const SphereWallResult r = simulate(release_from_rest(St, true));
    const SphereWallResult r0 = simulate(release_from_rest(St, false));
    double worst = 0, at = 0;
    for (const auto& q : r.trajectory) {
      const double ex = -(1.0 - basset_release_closed_form(q.t, M, B));
      if (std::abs(q.U - ex) > worst) worst = std::abs(q.U - ex), at = q.t;
      dat += fmt("%.8g,%.10g,%.10g,%.10g\n", q.t / St, q.U, ex, -(1.0 - std::exp(-q.t / M)));
    }
    dat += "\n\n";
    double worst0 = 0;
    for (const auto& q : r0.trajectory) worst0 = std::max(worst0, std::abs(q.U + (1.0 - std::exp(-q.t / M))));
    res.items.push_back({.name = fmt("St_t = %g: max |U - U_exact| with history", St),
                         .kind = Kind::validation,
                         .measured = worst,
                         .expected = 0.0,
                         .tolerance = 1e-6,
                         .source = "the Laplace-transform solution (header); 1e-6: the kernel's relative error ~1e-5 "
                                   "times the history share of the force",
                         .note = fmt("at t = %.4g; %.0f exponentials, kernel error %.1e", at, double(r.history.terms),
                             r.history.kernel_error_run)});
    res.items.push_back({.name = fmt("St_t = %g: max |U - U_exact| without history", St),
                         .kind = Kind::validation,
                         .measured = worst0,
                         .expected = 0.0,
                         .tolerance = 1e-7,
                         .source = "the exact solution -(1 - exp(-t/M)); 1e-7: rtol 1e-10 over the run"});
    const double Ue = r.trajectory.back().U, Ue0 = r0.trajectory.back().U;
    res.items.push_back({.name = fmt("St_t = %g: U(20 St_t), history / none", St),
                         .measured = Ue / Ue0,
                         .note = "the Basset memory slows the approach to terminal velocity (Phi ~ beta/sqrt(pi t))"});
  }
  res.notes.push_back(kHistoryWallNote);
  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "Sphere released from rest: Basset start-up against the closed form";
    f.xlabel = "t / St_t";
    f.ylabel = "U / V_t";
    f.logx = true;
    f.xrange = "[1e-3:20]";
    f.key = "top right";
    const char* names[] = {"St_t = 1", "St_t = 30", "St_t = 300"};
    for (int k = 0; k < 3; ++k) {
      const std::string idx = "index " + std::to_string(k);
      f.series.push_back({"history_startup.dat", "1:2", std::string(names[k]) + ", CVODE + kernel", "lines lw 3", idx});
      f.series.push_back({"history_startup.dat", "1:3", "closed form", "points pt 6 ps 0.5 lc rgb 'black'", idx + " every 20"});
    }
    f.series.push_back({"history_startup.dat", "1:4", "no history force", "lines lw 1 dt 2 lc rgb 'gray'", "index 0"});
    res.figures.push_back(draw_figure(ctx, "history_startup.dat", dat, "history_startup.png", f,
                                      "Start-up with the Basset force: CVODE with the exponential-sum kernel "
                                      "against the Laplace-transform solution."));
  }
  return res;
}

const CheckRegistration kHistoryStartup{{
    .name = "history-startup",
    .title = "Basset start-up of a released sphere against the closed form",
    .run = check_history_startup,
    .cost_s = 1,
    .area = Area::reduced,
}};

CheckResult check_history_kernel(const CheckContext& ctx) {
  CheckResult res;
  res.summary = "Sum-of-exponentials fit of t^(-1/2) (3 nodes per decade, least squares on the relative error) "
                "over the lag ranges of typical runs.";
  struct Range {
    double lo, hi;
    const char* what;
  };
  const Range ranges[] = {{1e-6, 250.0, "St_t = 30, h_min = 1e-5 a (default range)"},
                          {1e-11, 5e3, "St_t = 1000, h_min = 1e-10 a"},
                          {1e-4, 1e2, "h_min = 1e-3 a, short run"}};
  std::string dat = "# bouncekit: history kernel K(t) sqrt(t) - 1, one block per fitted range\n# columns: t, error\n";
  for (const auto& r : ranges) {
    const HistoryKernel k = fit_history_kernel(r.lo, r.hi);
    res.items.push_back({.name = fmt("[%.0e, %.0e]: max |K sqrt(t) - 1|", r.lo, r.hi),
                         .kind = Kind::validation,
                         .measured = k.max_rel_error(r.lo, r.hi, 4000),
                         .expected = 0.0,
                         .tolerance = 1e-4,
                         .source = "t^(-1/2) exactly; 1e-4: the kernel's design accuracy (3 nodes per decade)",
                         .note = fmt("%.0f exponentials; ", double(k.w.size())) + r.what});
    res.items.push_back({.name = fmt("[%.0e, %.0e]: short-lag weight error", r.lo, r.hi),
                         .kind = Kind::invariant,
                         .measured = k.short_lag_weight_error(),
                         .expected = 0.0,
                         .tolerance = 1e-6,
                         .source = "a constraint imposed by the fit: ∫_0^t_min K / (2 sqrt(t_min)) = 1"});
    for (int j = 0; j <= 400; ++j) {
      const double t = r.lo * std::pow(r.hi / r.lo, j / 400.0);
      dat += fmt("%.8g,%.6g\n", t, k(t) * std::sqrt(t) - 1.0);
    }
    dat += "\n\n";
  }
  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "Relative error of the exponential-sum history kernel";
    f.xlabel = "lag t [a/V_t]";
    f.ylabel = "K(t) sqrt(t) - 1";
    f.logx = true;
    f.key = "bottom left";
    for (int k = 0; k < 3; ++k)
      f.series.push_back({"history_kernel.dat", "1:2", ranges[k].what, "lines lw 2", "index " + std::to_string(k)});
    res.figures.push_back(draw_figure(ctx, "history_kernel.dat", dat, "history_kernel.png", f,
                                      "Kernel approximation error over the fitted lag ranges."));
  }
  return res;
}

const CheckRegistration kHistoryKernel{{
    .name = "history-kernel",
    .title = "Exponential-sum approximation of the history kernel",
    .run = check_history_kernel,
    .cost_s = 1,
    .area = Area::reduced,
}};

CheckResult check_history_roughness(const CheckContext& ctx) {
  CheckResult res;
  const std::vector<double> stokes = {30, 58, 100, 301, 1000};
  const auto hmin = parse_range("1e-5:1e-2:7log", "hmin");
  SphereWallParams base;
  base.rho_ratio = kRhoRatio;
  base.e_dc = 0.97;
  base.St_t = 1.0;
  base.h_min = 1e-3;
  const auto rows0 = run_sweep(stokes, hmin, base, ctx.jobs);
  base.history.enabled = true;
  const auto rows1 = run_sweep(stokes, hmin, base, ctx.jobs);
  res.summary = "Fig. 23 with and without the isolated-sphere history force: eps against ln(h_min/a), 7 roughness "
                "heights 1e-5..1e-2 a per St_t, rho_p/rho_f = 8.342, e_dc = 0.97, C_M from eq 5.4.";
  res.notes.push_back(kHistoryWallNote);
  res.notes.push_back("Finding: §5.3 attributes the CFD's lower intercepts to the neglected history force, but the "
                      "isolated-sphere Basset force raises the model's eps (it resists the film's deceleration of the "
                      "sphere as it resists any change of velocity), moving the model further from the CFD. In this "
                      "model the history term does not explain that gap; a wall-corrected kernel might.");
  std::string dat = "# bouncekit: eps against h_min/a without and with the history force (cf. paper Fig. 23)\n"
                    "# note: " + std::string(kHistoryWallNote) + "\n# columns: h_min/a, eps (none), eps (history); one block per St_t\n";
  for (std::size_t i = 0; i < stokes.size(); ++i) {
    std::vector<double> x, y0, y1;
    for (std::size_t j = 0; j < hmin.size(); ++j) {
      x.push_back(std::log(hmin[j]));
      y0.push_back(rows0[i * hmin.size() + j].bounce.eps);
      y1.push_back(rows1[i * hmin.size() + j].bounce.eps);
      dat += fmt("%.8g,%.10g,%.10g\n", hmin[j], y0.back(), y1.back());
    }
    dat += "\n\n";
    const auto f0 = gsl::fit_linear(x, y0), f1 = gsl::fit_linear(x, y1);
    const double St = stokes[i];
    res.items.push_back({.name = fmt("St_t = %g: R^2 with history", St),
                         .kind = Kind::validation,
                         .measured = f1.r_squared,
                         .expected = 0.99,
                         .compare = Compare::above,
                         .source = "§5.3 (Fig. 23): eps linear in ln h_min, R^2 > 0.99"});
    res.items.push_back({.name = fmt("St_t = %g: intercept shift (eps at h_min = a)", St),
                         .measured = f1.intercept - f0.intercept,
                         .expected = 0.0,
                         .note = fmt("%.5f -> %.5f; the Basset force resists the film's deceleration, so eps rises",
                             f0.intercept, f1.intercept)});
    res.items.push_back({.name = fmt("St_t = %g: slope with / without history", St),
                         .measured = f1.slope / f0.slope,
                         .note = fmt("slopes %.6g -> %.6g", f0.slope, f1.slope)});
    res.items.push_back({.name = fmt("St_t = %g: eps shift at h_min = 1e-5 a", St),
                         .measured = y1.front() - y0.front(),
                         .note = fmt("eps %.5f -> %.5f", y0.front(), y1.front())});
  }
  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "eps against h_min with (dashed) and without (solid) the history force (cf. paper Fig. 23)";
    f.xlabel = "h_min / a";
    f.ylabel = "eps";
    f.logx = true;
    f.key = "outside right";
    f.size = "1000,600";
    for (std::size_t i = 0; i < stokes.size(); ++i) {
      const std::string idx = "index " + std::to_string(i);
      const std::string lc = " lc " + std::to_string(i + 1);
      f.series.push_back({"history_roughness.dat", "1:2", fmt("St_t = %g", stokes[i]), "linespoints lw 2 pt 7" + lc, idx});
      f.series.push_back({"history_roughness.dat", "1:3", fmt("St_t = %g + history", stokes[i]),
                          "linespoints lw 2 dt 2 pt 6" + lc, idx});
    }
    res.figures.push_back(draw_figure(ctx, "history_roughness.dat", dat, "history_roughness.png", f,
                                      "Fig. 23 recomputed with the isolated-sphere history force (its wall correction is unknown)."));
  }
  return res;
}

const CheckRegistration kHistoryRoughness{{
    .name = "history-roughness",
    .title = "Fig. 23 with and without the history force: intercept shift",
    .run = check_history_roughness,
    .cost_s = 1,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
