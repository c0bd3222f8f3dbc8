// Check `cfd-settling-cylinder`: a single disc settling in a closed 2 x 6
// channel (Glowinski et al. 2001; Wan & Turek; Wang et al. 2008), d = 0.25,
// rho_f = 1, g = 980 (CGS, -y), released from rest at (1, 4), DLM free
// motion (cfd/particles.hpp). Two cases, from verify/cases/:
//   settling-cylinder-re17.toml   rho_p = 1.25, mu = 0.1:  Re_max 17.27 (Glowinski)
//   settling-cylinder-re500.toml  rho_p = 1.5,  mu = 0.01: Re_max ~494-503 (Glowinski, by grid)
// Tolerance (issue 3, item 6): 5 % of 17 and of 500.
//
// Which Reynolds number: both readings occur in the literature of this
// group. The DKT pair of Glowinski et al. 1999 (the paper's §5.2, Re 470 at
// 18.8 cm/s) is built on the fluid's density. For this single disc the
// wording of Glowinski et al. 2001 could not be consulted here (the stored
// copies hold its abstract only), so the reading is taken from the benchmark's
// own numbers, which admit only the particle's density: with rho_f, Re 17.27
// is |v| = 6.9 and a terminal drag equal to the buoyant weight 12.03 means
// C_D = 2.0, below the unbounded cylinder's 2.2 at that Re in a channel that
// can only add drag; Re 494 would mean C_D = 0.49 at Re ~500. With rho_p they
// are C_D = 3.2 (Re_f 13.8) and 1.1 (Re_f 330), and our own held disc in the
// same channel (walls and inflow at U, steady, d/h 8 to 32) has drag 11.87 at
// U = 5.5 (the free disc's terminal speed: weight 12.03) and 16.5 at U = 6.9,
// grid-independent to 0.6 %. Both Re are shown; the rho_p one is judged.
//
// Grids: uniform, d/h = 8 (quick) or 16 (--full) for the Re 17 case. The
// Re 500 case runs on d/h 8 and 16 (--full: 8, 16, 24) and is judged on the
// finest grid; the first-order Richardson value and (--full) the observed
// order are reported. Richardson was the verdict until a full run (2026-12-15)
// gave Re_max 465.3, 483.5 and 500.0 on d/h 8, 16 and 24: increments of 18.2
// and 16.5 that do not shrink as first order requires (that would be 18.2 and
// 6.1), so no order can be fitted, the extrapolation (533) is not valid, and
// Re_max may still be rising at d/h 24 (GCI practice: report the finest grid
// and its last change). With --full the time
// step scales with h (the case file's dt at d/h = 8: a fixed CFL number);
// the quick mode keeps the case file's dt on both grids (CFL 0.83 at d/h 16,
// U 13 cm/s): measured at d/h 16, dt 0.001 against 0.0005 moves Re_max by
// +0.13% (479.1 against 478.5), and it halves the check's costliest run;
// the end time is the case file's. A run stops early when the gap to the
// bottom wall falls below d (no collisions yet).
// The case files take 10 outer iterations per step, every step (with the
// blended rim the residual converges by ~3% per iteration; the case files say what 10
// instead of 20 changes: Re_max +0.01% at d/h 16). --full with 10
// (2026-12-16, 646 s against 1352 s with 20): Re_max 17.58 (Re 17, d/h 16);
// 457.5, 478.5 and 495.2 at d/h 8, 16, 24 (with 20: 458.8, 478.4, 495.5).
// Also measured: max |sum F dV| / (buoyant weight) over the steps (eq 3.8:
// ~0 for a free particle), the lateral drift max |x - 1| (0 by symmetry),
// the continuity residual (round-off) and the steps whose SIMPLE/rigidity
// iteration did not converge within max_outer.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/simple.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/convergence.hpp"

namespace bouncekit::verify {
namespace {

struct SettlingRun {
  int per_d = 0;
  double dt = 0, rho_ratio = 1, re_max = 0, t_max = 0, hold_rel = 0, drift = 0, continuity = 0, seconds = 0, t_end = 0;
  long steps = 0, unconverged = 0, outer = 0;
  std::vector<double> t, v, y, re;
};

SettlingRun run_settling(const std::string& file, int per_d, bool scale_dt) {
  using namespace cfd;
  const auto t0 = std::chrono::steady_clock::now();
  CfdCase c = load_case(std::filesystem::path(BOUNCEKIT_CASES_DIR) / file);
  const double d = 2 * c.particles.at(0).radius;
  const double h = d / per_d;
  const int nx = int(std::lround((c.grid.x().hi() - c.grid.x().lo()) / h));
  const int ny = int(std::lround((c.grid.y().hi() - c.grid.y().lo()) / h));
  Grid g(make_axis(c.grid.x().lo(), {{c.grid.x().hi() - c.grid.x().lo(), nx, 1.0}}),
         make_axis(c.grid.y().lo(), {{c.grid.y().hi() - c.grid.y().lo(), ny, 1.0}}), Geometry::planar);
  Material mat(g, c.density, c.viscosity);
  mat.gravity1 = c.gravity1;
  mat.gravity2 = c.gravity2;
  SimpleSolver solver(g, c.boundary, mat, c.simple, c.u_ref, c.particles);
  FlowState s(g);
  solver.particles().impose_rigid_velocity(g, s);
  SettlingRun r;
  r.per_d = per_d;
  r.dt = (c.dt ? *c.dt : 1e-3) * (scale_dt ? 8.0 / per_d : 1.0);  // the case file's dt is for d/h = 8
  const ParticleState& p0 = solver.particles().particles()[0];
  const double x0 = p0.c1;
  r.rho_ratio = c.density / p0.spec.density;
  const double weight = std::abs((p0.mass - c.density * p0.volume) * c.gravity2);
  while (s.t < c.t_end - 1e-9 * r.dt) {
    const StepReport sr = solver.step(s, r.dt);
    const ParticleState& p = solver.particles().particles()[0];
    ++r.steps;
    r.outer += sr.outer;
    if (!sr.converged) ++r.unconverged;
    const double re = p.spec.density * d * std::abs(p.u2) / c.viscosity;  // rho_p: see the header
    if (re > r.re_max) {
      r.re_max = re;
      r.t_max = s.t;
    }
    r.hold_rel = std::max(r.hold_rel, std::hypot(p.hold1, p.hold2) / weight);
    r.drift = std::max(r.drift, std::abs(p.c1 - x0));
    r.continuity = std::max(r.continuity, sr.continuity);
    r.t.push_back(s.t);
    r.v.push_back(p.u2);
    r.y.push_back(p.c2);
    r.re.push_back(re);
    if (p.c2 - p.spec.radius - g.y().lo() < d) break;  // near the bottom: stop before contact
  }
  r.t_end = s.t;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

CheckResult check_cfd_settling_cylinder(const CheckContext& ctx) {
  struct Case {
    const char* file;
    double re;              // expected Re_max
    const char* reference;  // where it comes from
    std::vector<int> per_d;  // grids, coarse to fine
  };
  const std::vector<Case> cases{
      {"settling-cylinder-re17.toml", 17.27, "Glowinski et al. 2001: 17.27 (issue 3: ~17 within 5 %)",
       {ctx.full ? 16 : 8}},
      {"settling-cylinder-re500.toml", 500.0, "issue 3: ~500 within 5 % (Glowinski et al. 2001: ~494-503 by grid)",
       ctx.full ? std::vector<int>{8, 16, 24} : std::vector<int>{8, 16}}};
  CheckResult res;
  std::string summary = "Settling disc d = 0.25 in a closed 2 x 6 channel (Glowinski et al. 2001), DLM free motion, "
                        "uniform MAC grids, dt " + std::string(ctx.full ? "scaled with h" : "the case file's on every grid") +
                        "; Re = rho_p d |v|max / mu.";
  std::string dat = "# bouncekit verify cfd-settling-cylinder: t, v, y, Re per run (blocks: the Re 17 case, then the "
                    "Re 500 case coarse to fine)\n";
  char buf[700];
  for (const auto& cs : cases) {
    std::vector<SettlingRun> runs;
    for (int n : cs.per_d) runs.push_back(run_settling(cs.file, n, ctx.full));
    const std::string tag = "Re " + std::to_string(int(cs.re)) + ": ";
    for (const SettlingRun& r : runs) {
      std::snprintf(buf, sizeof buf,
                    " Re %g case, d/h = %d: dt %g, %ld steps to t = %.4g (%ld outer iterations, %ld steps not "
                    "converged), Re_max %.4g (rho_f: %.4g) at t = %.4g, %.3g s wall.",
                    cs.re, r.per_d, r.dt, r.steps, r.t_end, r.outer, r.unconverged, r.re_max,
                    r.re_max * r.rho_ratio, r.t_max, r.seconds);
      summary += buf;
      const std::string g = tag + "d/h " + std::to_string(r.per_d) + ": ";
      const bool judged = &r == &runs.back();  // the finest grid
      // Both readings of Re are shown; the finest grid's is judged by the reading under which the
      // benchmark's own numbers satisfy its force balance (the header): rho_p.
      if (judged)
        res.items.push_back({.name = g + "Re_max = rho_p d |v|max / mu",
                             .kind = Kind::validation,
                             .measured = r.re_max,
                             .expected = cs.re,
                             .tolerance = 0.05,
                             .compare = Compare::rel,
                             .source = std::string(cs.reference) + "; the finest grid"});
      else
        res.items.push_back({.name = g + "Re_max = rho_p d |v|max / mu", .measured = r.re_max, .expected = cs.re,
                             .note = "a coarser grid"});
      res.items.push_back({.name = g + "Re_max = rho_f d |v|max / mu (the other reading)",
                           .measured = r.re_max * r.rho_ratio,
                           .expected = cs.re,
                           .note = "with the fluid's density the benchmark's Re_max would need a drag coefficient "
                                   "below the unbounded cylinder's (the header): shown, not judged"});
      res.items.push_back({.name = g + "time of Re_max",
                           .measured = r.t_max,
                           .note = "s"});
      res.items.push_back({.name = g + "max |sum F dV| / buoyant weight",
                           .kind = Kind::invariant,
                           .measured = r.hold_rel,
                           .expected = 1e-6,
                           .compare = Compare::below,
                           .source = "eq 3.8: zero net rigidity force on a free particle (round-off)"});
      res.items.push_back({.name = g + "lateral drift max |x - 1|",
                           .measured = r.drift,
                           .note = "0 by symmetry; the Gauss-Seidel sweeps are not mirror-symmetric"});
      res.items.push_back({.name = g + "largest end-of-step continuity residual",
                           .kind = Kind::invariant,
                           .measured = r.continuity,
                           .expected = 1e-12,
                           .compare = Compare::below,
                           .source = "direct p' solve: round-off"});
      res.items.push_back({.name = g + "steps not converged within max_outer",
                           .measured = double(r.unconverged),
                           .note = "of " + std::to_string(r.steps) + " (the rigidity residual)"});
      for (std::size_t k = 0; k < r.t.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g,%.8g\n", r.t[k], r.v[k], r.y[k], r.re[k]);
        dat += buf;
      }
      dat += "\n\n";
    }
    if (runs.size() >= 2) {
      ConvergenceTable table;  // d/h and Re_max
      for (const SettlingRun& r : runs) table.add(r.per_d, r.re_max);
      const SettlingRun& c1 = runs[runs.size() - 2];
      const SettlingRun& c2 = runs.back();
      double order = 1.0;  // the DLM body's half-cell inflation: first order
      if (runs.size() >= 3) {
        order = table.order_from_three(table.finest());
        res.items.push_back({.name = tag + "observed order of Re_max in h",
                             .measured = order,
                             .note = "from the three finest grids"});
        if (!std::isfinite(order)) order = 1.0;
      }
      const double rich = table.richardson(order);
      std::snprintf(buf, sizeof buf, "Richardson Re_max from d/h %d and %d (order %.3g)", c1.per_d, c2.per_d, order);
      res.items.push_back({.name = tag + buf,
                           .measured = rich,
                           .expected = cs.re,
                           .note = "reported, not judged: --full's d/h 8, 16, 24 gave 465.3, 483.5, 500.0, increments that do "
                           "not shrink, so the grids are not in the asymptotic range (see check_cfd_settling.cpp)"});
    }
  }
  res.summary = summary;
  if (!ctx.report_dir.empty()) {
    const int n500 = int(cases[1].per_d.size());
    const std::string fine = "index " + std::to_string(n500);  // the finest Re 500 run
    Figure f;
    f.title = "Settling disc (Glowinski et al. 2001): Re(t) and y(t); Re 500 case at d/h = " +
              std::to_string(cases[1].per_d.back());
    f.xlabel = "t [s]";
    f.ylabel = "Re = rho_p d |v| / mu, over the expected maximum";
    f.ylabel2 = "y [cm]";
    f.multiplot_two_rows = true;
    f.size = "900,800";
    f.key = "bottom right";
    f.preamble = {"set datafile separator ','"};
    const std::string file = "settling_cylinder.dat";
    f.series.push_back({file, "1:($4/17.27)", "Re / 17.27, rho_p 1.25, mu 0.1", "lines lw 2", "index 0"});
    f.series.push_back({file, "1:($4/500)", "Re / 500, rho_p 1.5, mu 0.01", "lines lw 2", fine});
    f.series.push_back({file, "1:3", "y, Re 17 case", "lines lw 2", "index 0"});
    f.series.push_back({file, "1:3", "y, Re 500 case", "lines lw 2", fine});
    f.panel_of = {0, 0, 1, 1};
    res.figures.push_back(draw_figure(ctx, file, dat, "settling_cylinder.png", f,
                                      "Settling disc: Re(t) over its expected maximum, and the height y(t)."));
  }
  return res;
}

const CheckRegistration kCfdSettlingCylinder{{
    .name = "cfd-settling-cylinder",
    .title = "Settling disc in a closed channel, Re_max 17 and 500 (Glowinski et al. 2001; DLM)",
    .run = check_cfd_settling_cylinder,
    .cost_s = 100,
    .area = Area::cfd_core,
}};

}  // namespace bouncekit::verify
