// Checks `cfd-cavity-re100` and `cfd-cavity-re1000`: the lid-driven cavity
// of Ghia, Ghia & Shin (1982) with the cfd/ core (MAC finite volume, CN,
// deferred-correction QUICK, SIMPLE), marched to steady state on a
// uniform grid (Re 100 time-accurately, Re 1000 in backward-Euler
// pseudo-time: cavity.hpp): 64^2 in the default quick mode, 128^2 (the grid)
// with --full. u is sampled on the vertical centreline and v on the
// horizontal one at Ghia's points (bilinear, walls included).
//
// Tolerances (issue 3): max |computed - Ghia| <= 0.01 at Re 100, <= 0.02 at
// Re 1000. Ghia's own 129^2 solution differs from spectral references by
// about 3e-3 at Re 100, so this is a comparison with a reference of that
// accuracy, not a convergence test (the observed order is measured in
// tests/unit/test_cfd_cavity.cpp against a Richardson-extrapolated value).
// The continuity residual after the last step is reported; the p' solve is
// a direct LDLT, so it sits at round-off (< 1e-12 is required).
#include <cstdio>

#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/cavity.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
namespace {

CheckResult cavity_check(const CheckContext& ctx, double re, double tol) {
  const int n = ctx.full ? 128 : 64;
  // Re 1000 marches in backward-Euler pseudo-time (cavity.hpp: the same
  // steady state, 4x fewer outer iterations); Re 100 time-accurately.
  const CavityMarch march = re > 500 ? pseudo_time_march() : CavityMarch{};
  const CavityResult r = run_cavity(n, re, ctx.data_dir, march);
  CheckResult res;
  char buf[500];
  std::snprintf(buf, sizeof buf,
                "Lid-driven cavity Re %g, uniform %d^2 MAC grid, deferred-correction QUICK, SIMPLE; marched by %s at "
                "CFL %g with at most %d outer iterations per step; steady at "
                "t = %.4g after %ld steps (%ld outer iterations), %.3g s wall (momentum %.3g s, p' %.3g s, "
                "factor %.3g s): %.3g us per cell per outer iteration.",
                re, n, march.theta == 1 ? "backward Euler" : "Crank-Nicolson", march.cfl, march.max_outer, r.steady.t,
                r.steady.steps, r.steady.outer_total, r.steady.seconds, r.steady.seconds_momentum,
                r.steady.seconds_pressure, r.steady.seconds_factor,
                1e6 * r.steady.seconds / double(r.steady.outer_total) / double(r.cells));
  res.summary = buf;
  const char* why = re < 500 ? "issue 3: max centreline deviation <= 0.01 at Re 100"
                             : "issue 3: max centreline deviation <= 0.02 at Re 1000";
  res.items.push_back({.name = "max |u - u_Ghia| on x = 0.5",
                       .kind = Kind::validation,
                       .measured = r.dev_u,
                       .expected = 0.0,
                       .tolerance = tol,
                       .source = why});
  res.items.push_back({.name = "max |v - v_Ghia| on y = 0.5",
                       .kind = Kind::validation,
                       .measured = r.dev_v,
                       .expected = 0.0,
                       .tolerance = tol,
                       .source = why});
  res.items.push_back({.name = "continuity residual after the last step",
                       .kind = Kind::invariant,
                       .measured = r.steady.continuity,
                       .expected = 1e-12,
                       .compare = Compare::below,
                       .source = "direct p' solve: round-off (max |net outflow| / (U face area))"});
  // The steady state solves the steady equations only if SIMPLE has
  // converged there; run_cavity's march requires it (SteadySettings::
  // outer_tol = SIMPLE's 1e-6), so a march that does not settle fails above.
  res.items.push_back({.name = "last outer iteration's velocity change / U",
                       .measured = r.steady.last_velocity_change,
                       .note = "the march's end requires < 1e-6 (SIMPLE's tolerance)"});
  res.items.push_back({.name = "last outer iteration's mass residual",
                       .measured = r.steady.last_mass_residual,
                       .note = "before its p' correction"});
  res.items.push_back({.name = "largest end-of-step continuity residual",
                       .measured = r.steady.max_continuity,
                       .note = "over all steps"});
  res.items.push_back({.name = "steps with SIMPLE not converged to 1e-6",
                       .measured = double(r.steady.unconverged_steps),
                       .note = "of " + std::to_string(r.steady.steps) +
                           (march.theta == 1 ? " (pseudo-time: a step need not converge, the steady state does)" : "")});
  if (!ctx.report_dir.empty()) {
    std::string dat = "# bouncekit cfd cavity: u(0.5, y) and v(x, 0.5) against Ghia et al. 1982\n"
                      "# block 0: y, u, u_Ghia; block 1: x, v, v_Ghia\n";
    for (std::size_t k = 0; k < r.y.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g\n", r.y[k], r.u[k], r.u_ghia[k]);
      dat += buf;
    }
    dat += "\n\n";
    for (std::size_t k = 0; k < r.x.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g\n", r.x[k], r.v[k], r.v_ghia[k]);
      dat += buf;
    }
    Figure f;
    std::snprintf(buf, sizeof buf, "Lid-driven cavity Re %g, %d^2: centreline velocities", re, n);
    f.title = buf;
    f.xlabel = "y (u) or x (v)";
    f.ylabel = "velocity";
    f.key = "bottom right";
    const std::string file = "cavity_re" + std::to_string(int(re)) + ".dat";
    f.series.push_back({file, "1:2", "u(0.5, y), bouncekit", "lines lw 2", "index 0"});
    f.series.push_back({file, "1:3", "u, Ghia 1982", "points pt 6 ps 1.2", "index 0"});
    f.series.push_back({file, "1:2", "v(x, 0.5), bouncekit", "lines lw 2", "index 1"});
    f.series.push_back({file, "1:3", "v, Ghia 1982", "points pt 4 ps 1.2", "index 1"});
    res.figures.push_back(draw_figure(ctx, file, dat, "cavity_re" + std::to_string(int(re)) + ".png", f,
                                      "Centreline velocities against Ghia et al. 1982, Tables I-II."));
  }
  return res;
}

}  // namespace

CheckResult check_cfd_cavity_re100(const CheckContext& ctx) { return cavity_check(ctx, 100, 0.01); }

const CheckRegistration kCfdCavityRe100{{
    .name = "cfd-cavity-re100",
    .title = "Lid-driven cavity Re 100 against Ghia et al. 1982 (CFD core)",
    .run = check_cfd_cavity_re100,
    .cost_s = 7,
    .area = Area::cfd_core,
}};
CheckResult check_cfd_cavity_re1000(const CheckContext& ctx) { return cavity_check(ctx, 1000, 0.02); }

const CheckRegistration kCfdCavityRe1000{{
    .name = "cfd-cavity-re1000",
    .title = "Lid-driven cavity Re 1000 against Ghia et al. 1982 (CFD core)",
    .run = check_cfd_cavity_re1000,
    .cost_s = 4,
    .area = Area::cfd_core,
}};

}  // namespace bouncekit::verify
