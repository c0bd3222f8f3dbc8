// Check `cfd-settling-cylinder`: a single disc settling in a closed 2 x 6
// channel (Glowinski et al. 2001; Wan & Turek; Wang et al. 2008), d = 0.25,
// rho_f = 1, g = 980 (CGS, -y), released from rest at (1, 4), DLM free
// motion (cfd/particles.hpp). Two cases, from verify/cases/:
//   settling-cylinder-re17.toml   rho_p = 1.25, mu = 0.1:  Re_max ~ 17 (Glowinski 17.27)
//   settling-cylinder-re500.toml  rho_p = 1.5,  mu = 0.01: Re_max ~ 500 (Glowinski ~494-503)
// Re = rho_f d |v|max / mu. Tolerance (issue 3, item 6): 5 % of 17 and of 500.
// The case files' grids are replaced: d/h = 8 (quick) or 16 (--full); the
// time step and end time are the case files'. The run stops early when the
// gap to the bottom wall falls below d (no collisions yet).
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

namespace bouncekit::verify {
namespace {

struct SettlingRun {
  int per_d = 0;
  double dt = 0, re_max = 0, t_max = 0, hold_rel = 0, drift = 0, continuity = 0, seconds = 0, t_end = 0;
  long steps = 0, unconverged = 0, outer = 0;
  std::vector<double> t, v, y, re;
};

SettlingRun run_settling(const std::string& file, int per_d) {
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
  r.dt = c.dt ? *c.dt : 1e-3;
  const ParticleState& p0 = solver.particles().particles()[0];
  const double x0 = p0.c1;
  const double weight = std::abs((p0.mass - c.density * p0.volume) * c.gravity2);
  while (s.t < c.t_end - 1e-9 * r.dt) {
    const StepReport sr = solver.step(s, r.dt);
    const ParticleState& p = solver.particles().particles()[0];
    ++r.steps;
    r.outer += sr.outer;
    if (!sr.converged) ++r.unconverged;
    const double re = c.density * d * std::abs(p.u2) / c.viscosity;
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
  const int per_d = ctx.full ? 16 : 8;
  CheckResult res;
  const struct {
    const char* file;
    double re;
  } cases[] = {{"settling-cylinder-re17.toml", 17.0}, {"settling-cylinder-re500.toml", 500.0}};
  std::string summary = "Settling disc d = 0.25 in a closed 2 x 6 channel (Glowinski et al. 2001), DLM free motion, "
                        "uniform MAC grid d/h = " + std::to_string(per_d) + ".";
  std::string dat = "# bouncekit verify cfd-settling-cylinder: t, v, y, Re per case (blocks)\n";
  char buf[600];
  for (const auto& cs : cases) {
    const SettlingRun r = run_settling(cs.file, per_d);
    std::snprintf(buf, sizeof buf,
                  " Re %g case: dt %g, %ld steps to t = %.4g (%ld outer iterations, %ld steps not converged), "
                  "Re_max %.4g at t = %.4g, %.3g s wall.",
                  cs.re, r.dt, r.steps, r.t_end, r.outer, r.unconverged, r.re_max, r.t_max, r.seconds);
    summary += buf;
    const std::string tag = "Re " + std::to_string(int(cs.re)) + ": ";
    res.items.push_back({tag + "Re_max = rho_f d |v|max / mu", r.re_max, cs.re, 0.05, Compare::rel,
                         "issue 3, item 6: within 5 % (Glowinski et al. 2001: 17.27; ~494-503)"});
    res.items.push_back({tag + "time of Re_max", r.t_max, NAN, NAN, Compare::report, "s"});
    res.items.push_back({tag + "max |sum F dV| / buoyant weight", r.hold_rel, 1e-6, 0.0, Compare::below,
                         "eq 3.8: zero net rigidity force on a free particle (round-off)"});
    res.items.push_back({tag + "lateral drift max |x - 1|", r.drift, NAN, NAN, Compare::report,
                         "0 by symmetry; the Gauss-Seidel sweeps are not mirror-symmetric"});
    res.items.push_back({tag + "largest end-of-step continuity residual", r.continuity, 1e-12, 0.0, Compare::below,
                         "direct p' solve: round-off"});
    res.items.push_back({tag + "steps not converged within max_outer", double(r.unconverged), NAN, NAN,
                         Compare::report, "of " + std::to_string(r.steps) + " (the rigidity residual)"});
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g,%.8g\n", r.t[k], r.v[k], r.y[k], r.re[k]);
      dat += buf;
    }
    dat += "\n\n";
  }
  res.summary = summary;
  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "Settling disc (Glowinski et al. 2001), d/h = " + std::to_string(per_d) + ": Re(t) and y(t)";
    f.xlabel = "t [s]";
    f.ylabel = "Re = rho_f d |v| / mu";
    f.ylabel2 = "y [cm]";
    f.multiplot_two_rows = true;
    f.size = "900,800";
    f.key = "bottom right";
    f.preamble = {"set datafile separator ','"};
    const std::string file = "settling_cylinder.dat";
    f.series.push_back({file, "1:($4/17)", "Re / 17, rho_p 1.25, mu 0.1", "lines lw 2", "index 0"});
    f.series.push_back({file, "1:($4/500)", "Re / 500, rho_p 1.5, mu 0.01", "lines lw 2", "index 1"});
    f.series.push_back({file, "1:3", "y, Re 17 case", "lines lw 2", "index 0"});
    f.series.push_back({file, "1:3", "y, Re 500 case", "lines lw 2", "index 1"});
    f.panel_of = {0, 0, 1, 1};
    res.figures.push_back(draw_figure(ctx, file, dat, "settling_cylinder.png", f,
                                      "Settling disc: Re(t) over its expected maximum, and the height y(t)."));
  }
  return res;
}

}  // namespace bouncekit::verify
