// Checks `cfd-cylinder-re20` and `cfd-cylinder-re40`: steady flow past a
// fixed circular cylinder, the cylinder a DLM body held still (prescribed
// motion, u_P = 0) in the cfd/ core, against Dennis & Chang (1970).
//
// The run is the case file verify/cases/cylinder-reNN.toml (d = 1, U = 1,
// rho = 1, mu = 1/Re; uniform inflow on the west, outflow on the east, walls
// sliding at U on the north and south; a fine uniform band around the
// cylinder and the near wake, geometric growth outside), time-marched to a
// steady state. The quick default runs the case file's grid (fine h = d/40:
// at d/20 C_D is within tolerance but L/d at Re 40 is 2.14, 3% short of the
// band); --full halves the fine cell width to d/80 (the band and the growth
// stay; not yet measured). The march starts from the
// uniform stream (the case file, run by `bouncekit cfd`, starts from rest).
// Measured:
//  - C_D = F_x / (rho U^2 d / 2), F the hydrodynamic force per unit length
//    on the held body (minus the integrated rigidity force);
//  - C_L (reported, 0 by symmetry);
//  - L / d, the recirculation length from the rear of the cylinder (x = d/2)
//    to where u on the centreline y = 0 changes sign from negative to positive
//    (bilinear probe, then linear interpolation between probe points h/4 apart);
//  - the continuity residual after the last step (direct p' solve: round-off).
// Tolerances (issue 3): C_D within 5% of 2.05 (Re 20) and 1.52 (Re 40), L/d in
// [2.2, 2.35] at Re 40. The DLM makes every face with phi > 0 rigid, so the
// effective body is up to h/2 larger than the cylinder. Measured at Re 40
// (case-file headers): the blockage dominates the error at d/20 (C_D 1.602 /
// 1.533 / 1.506 with the side walls at 10 / 20 / 40 d), and refining d/20 ->
// d/40 raised L/d 2.13 -> 2.23 (walls at 10 d) while C_D moved by ~1%.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/pressure.hpp"
#include "bouncekit/cfd/probe.hpp"
#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/toml_input.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
namespace {

using namespace cfd;

// The axis of the case file with its fine cell width divided by `refine`.
Axis refined_axis(const toml::table& doc, const char* name, double refine) {
  const toml::node_view<const toml::node> r = doc["grid"][name]["refined"];
  if (!r.is_table()) throw InputError(std::string("cylinder check: the case file's [grid.") + name + "] must be 'refined'");
  auto get = [&](const char* k) { return r[k].value<double>().value(); };
  return make_refined_axis(get("lo"), get("hi"), get("focus"), get("band"), get("fine") / refine, get("coarse"),
                           get("growth"));
}

struct CylinderRun {
  long cells = 0;
  int nx = 0, ny = 0;
  double h = 0;
  SteadyReport steady;
  double cd = 0, cl = 0, ld = NAN;
  std::vector<double> t, cd_t;   // C_D during the march
  std::vector<double> xs, us;    // centreline u behind the cylinder
};

CylinderRun run_cylinder(const std::filesystem::path& file, double refine) {
  CfdCase c = load_case(file);
  if (c.particles.size() != 1 || c.particles[0].motion != Motion::prescribed)
    throw InputError(file.string() + ": the cylinder check needs one prescribed (held) particle");
  const ParticleSpec& sp = c.particles[0];
  const double d = 2 * sp.radius, U = c.u_ref;
  const toml::table doc = load_toml_file(file);
  Grid g = refine == 1.0 ? c.grid : Grid(refined_axis(doc, "x", refine), refined_axis(doc, "y", refine), Geometry::planar);
  Material mat(g, c.density, c.viscosity);
  SimpleSolver solver(g, c.boundary, mat, c.simple, c.u_ref, c.particles);
  FlowState s(g);
  solver.particles().impose_rigid_velocity(g, s);
  SteadySettings st;
  st.cfl = c.cfl;
  st.dt_max = c.dt_max;
  st.tol = c.tol;
  st.max_steps = c.max_steps;
  st.max_time = c.t_end > 0 ? c.t_end : 1e9;
  CylinderRun r;
  r.cells = g.cells();
  r.nx = g.nx();
  r.ny = g.ny();
  r.h = std::min(g.x().min_width(), g.y().min_width());
  const double q = 0.5 * c.density * U * U * d;
  // Start from the uniform stream (the body rigid): a shorter march than from rest.
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) s.u(i, j) = U;
  solver.particles().impose_rigid_velocity(g, s);
  const bool progress = std::getenv("BOUNCEKIT_VERIFY_PROGRESS") != nullptr;
  r.steady = march_to_steady(solver, s, st, [&](const StepReport& sr, const FlowState& fs) {
    r.t.push_back(fs.t);
    r.cd_t.push_back(solver.particles().particles()[0].f1 / q);
    if (progress && fs.step % 10 == 0)
      std::fprintf(stderr, "cylinder: step %ld t %.4g outer %d max|du| %.3g rigidity %.2g C_D %.5f\n", fs.step, fs.t,
                   sr.outer, sr.max_du, sr.rigidity, r.cd_t.back());
  });
  if (!r.steady.converged)
    throw NumericalError(file.filename().string() + ": no steady state by t = " + fmt_g(r.steady.t) + " (rate " +
                         fmt_g(r.steady.rate) + ")");
  const ParticleState& p = solver.particles().particles()[0];
  r.cd = p.f1 / q;
  r.cl = p.f2 / q;
  // The centreline behind the cylinder, from its rear to 8 d downstream.
  const double x0 = sp.c1 + sp.radius, dx = r.h / 4;
  const double xend = std::min(x0 + 8 * d, g.x().hi() - r.h);
  bool negative = false;
  for (double x = x0; x <= xend; x += dx) {
    const double u = probe_u(g, c.boundary, s.u, x, sp.c2);
    if (!r.us.empty() && negative && std::isnan(r.ld) && u >= 0) {
      const double xa = r.xs.back(), ua = r.us.back();
      r.ld = (xa + (x - xa) * (-ua) / (u - ua) - x0) / d;
    }
    if (u < 0) negative = true;
    r.xs.push_back(x);
    r.us.push_back(u);
  }
  return r;
}

CheckResult cylinder_check(const CheckContext& ctx, int re, double cd_ref) {
  const std::filesystem::path file =
      std::filesystem::path(BOUNCEKIT_CASES_DIR) / ("cylinder-re" + std::to_string(re) + ".toml");
  // Quick: the case file's grid (h = d/40, ~66 s on one core at Re 40); --full: h = d/80.
  const double refine = ctx.full ? 2.0 : 1.0;
  const CylinderRun r = run_cylinder(file, refine);
  CheckResult res;
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "Fixed cylinder (a DLM body held still) at Re %d, case file verify/cases/cylinder-re%d.toml%s: "
                "%dx%d = %ld cells, fine h = d/%.3g; steady at t = %.4g after %ld steps (%ld outer iterations), "
                "%.3g s wall. C_D = %.4f, C_L = %.2g, L/d = %.4f.",
                re, re, ctx.full ? " with the fine cell width halved" : "", r.nx, r.ny, r.cells, 1.0 / r.h, r.steady.t,
                r.steady.steps, r.steady.outer_total, r.steady.seconds, r.cd, r.cl, r.ld);
  res.summary = buf;
  res.items.push_back({.name = "C_D",
                       .kind = Kind::validation,
                       .measured = r.cd,
                       .expected = cd_ref,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "issue 3: within 5% of Dennis & Chang 1970 (literature 2.00-2.09 at Re 20, 1.50-1.58 at Re "
                       "40); the DLM body is up to h/2 larger, so C_D is high by O(h/d)"});
  res.items.push_back({.name = "C_L",
                       .measured = r.cl,
                       .note = "0 by symmetry"});
  if (re == 40) {
    res.items.push_back({.name = "L/d >= 2.2",
                         .kind = Kind::validation,
                         .measured = r.ld,
                         .expected = 2.2,
                         .compare = Compare::above,
                         .source = "issue 3: recirculation length in [2.2, 2.35] d"});
    res.items.push_back({.name = "L/d <= 2.35",
                         .kind = Kind::validation,
                         .measured = r.ld,
                         .expected = 2.35,
                         .compare = Compare::below,
                         .source = "issue 3: recirculation length in [2.2, 2.35] d"});
  } else {
    res.items.push_back({.name = "L/d",
                         .measured = r.ld,
                         .note = "Dennis & Chang 1970: 0.94 at Re 20"});
  }
  res.items.push_back({.name = "continuity residual after the last step",
                       .kind = Kind::invariant,
                       .measured = r.steady.continuity,
                       .expected = 1e-12,
                       .compare = Compare::below,
                       .source = "direct p' solve: round-off (max |net outflow| / (U face area))"});
  res.items.push_back({.name = "steps with SIMPLE not converged",
                       .measured = double(r.steady.unconverged_steps),
                       .note = "of " + std::to_string(r.steady.steps)});
  if (!ctx.report_dir.empty()) {
    std::string dat = "# bouncekit cfd cylinder Re " + std::to_string(re) +
                      ": block 0: x (rear at 0.5), u(x, 0) on the centreline; block 1: t, C_D(t)\n";
    for (std::size_t k = 0; k < r.xs.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.8g\n", r.xs[k], r.us[k]);
      dat += buf;
    }
    dat += "\n\n";
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.8g\n", r.t[k], r.cd_t[k]);
      dat += buf;
    }
    Figure f;
    std::snprintf(buf, sizeof buf, "Cylinder Re %d: centreline u behind the cylinder (L/d = %.3f)", re, r.ld);
    f.title = buf;
    f.xlabel = "x / d (cylinder centre at 0, rear at 0.5)";
    f.ylabel = "u / U on y = 0";
    f.key = "bottom right";
    const std::string stem = "cylinder_re" + std::to_string(re);
    f.preamble.push_back("set grid");
    f.series.push_back({stem + ".dat", "1:2", "bouncekit", "lines lw 2", "index 0"});
    if (re == 40) {
      f.preamble.push_back("set arrow from 2.7,graph 0 to 2.7,graph 1 nohead dt 2");
      f.preamble.push_back("set arrow from 2.85,graph 0 to 2.85,graph 1 nohead dt 2");
      f.preamble.push_back("set label 'L/d = 2.2-2.35' at 2.9,-0.1");
    }
    res.figures.push_back(draw_figure(ctx, stem + ".dat", dat, stem + ".png", f,
                                      "Centreline velocity behind the cylinder; its zero is the end of the "
                                      "recirculation (issue 3: L/d in [2.2, 2.35] at Re 40)."));
  }
  return res;
}

}  // namespace

CheckResult check_cfd_cylinder_re20(const CheckContext& ctx) { return cylinder_check(ctx, 20, 2.05); }

const CheckRegistration kCfdCylinderRe20{{
    .name = "cfd-cylinder-re20",
    .title = "Fixed cylinder Re 20: C_D against Dennis & Chang 1970 (CFD core, DLM body held still)",
    .run = check_cfd_cylinder_re20,
    .cost_s = 45,
    .area = Area::cfd_core,
}};
CheckResult check_cfd_cylinder_re40(const CheckContext& ctx) { return cylinder_check(ctx, 40, 1.52); }

const CheckRegistration kCfdCylinderRe40{{
    .name = "cfd-cylinder-re40",
    .title = "Fixed cylinder Re 40: C_D and recirculation length against Dennis & Chang 1970 (CFD core, DLM)",
    .run = check_cfd_cylinder_re40,
    .cost_s = 37,
    .area = Area::cfd_core,
}};

}  // namespace bouncekit::verify
