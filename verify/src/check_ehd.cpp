// Checks `ehd-rigid-limit`, `ehd-threshold`, `ehd-convergence`, `ehd-energy`:
// the elastohydrodynamic collision model of Davis, Serayssol & Hinch (1986)
// (reduced/ehd.hpp) against its closed-form rigid limit, the published
// rebound threshold, its own grid/tolerance/domain refinements and its energy
// identity.
#include <cmath>
#include <cstdio>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/convergence.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

namespace {
constexpr double kEps = 1e-4;  // Gondret-like elasticity (eps ~ 1e-6 .. 1e-4 for steel/glass in oils)
std::string fmt(const char* f, double a) {
  char b[128];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
}  // namespace

// Rigid limit. (1) The discrete quasi-steady film force against the lubrication
// force 6 pi mu R^2 V/x (= 1/X in model units) and against the exact
// solution on the truncated domain (p = 0 at rho_max): the latter isolates
// the grid error (second order; 0.13% measured at n = 160), the former adds
// the truncation 2X/(X + rho_max^2/2) <= 0.44% at X = 1. (2) Dynamics: a rigid
// sphere (eps = 0) stalls at X_f = exp(-St) (St dX'/dT = -X'/X); the elastic
// code with eps = 1e-8 must give the same (deformation ~ eps X^{-3/2} <= 1e-5).
CheckResult check_ehd_rigid_limit(const CheckContext&) {
  CheckResult res;
  res.summary = "EHD model, default grid (n = 160, rho_max = 30): quasi-steady rigid film force and the stall "
                "position of a rigid sphere, exp(-St).";
  EhdParams p;
  p.St = 5.0;
  p.epsilon = 0.0;
  const auto op = ehd_operator(p);
  for (double X : {1.0, 0.1, 0.01, 0.001}) {
    const double F = op->rigid_force(X, -1.0);
    res.items.push_back({.name = fmt("force at X = %g vs exact truncated-domain film", X),
                         .kind = Kind::validation,
                         .measured = F,
                         .expected = op->rigid_force_exact_truncated(X, -1.0),
                         .tolerance = 2e-3,
                         .compare = Compare::rel,
                         .source = "the exact film solution on the truncated domain; 0.2%: the grid error of the second-order finite-volume film (0.13% at n = 160)"});
    res.items.push_back({.name = fmt("force at X = %g vs 6 pi mu R^2 V/x", X),
                         .kind = Kind::validation,
                         .measured = F,
                         .expected = 1.0 / X,
                         .tolerance = 6e-3,
                         .compare = Compare::rel,
                         .source = "Reynolds lubrication 6 pi mu R^2 V/x; 0.6%: grid (0.13%) + truncation at rho_max = 30 (<= 0.44%)"});
  }
  const EhdResult rigid = simulate_ehd(p, op);
  res.items.push_back({.name = "eps = 0, St = 5: ln(X_f)/(-St)",
                       .kind = Kind::validation,
                       .measured = std::log(rigid.x_min) / -p.St,
                       .expected = 1.0,
                       .tolerance = 5e-3,
                       .compare = Compare::rel,
                       .source = "closed form X_f = exp(-St); force error <= 0.5% integrated over ln(1/X_f)"});
  p.epsilon = 1e-8;
  const EhdResult soft = simulate_ehd(p);
  res.items.push_back({.name = "eps = 1e-8, St = 5: ln(X_f)/(-St)",
                       .kind = Kind::validation,
                       .measured = std::log(soft.x_min) / -p.St,
                       .expected = 1.0,
                       .tolerance = 5e-3,
                       .compare = Compare::rel,
                       .source = "elastic code in the rigid limit: same closed form"});
  res.items.push_back({.name = "eps = 1e-8: rebounds to x0",
                       .kind = Kind::validation,
                       .measured = double(soft.returned),
                       .expected = 0.0,
                       .source = "a nearly rigid sphere at St = 5 cannot return"});
  return res;
}

const CheckRegistration kEhdRigidLimit{{
    .name = "ehd-rigid-limit",
    .title = "EHD film: rigid limit recovers the lubrication force 6 pi mu R^2 V/x",
    .run = check_ehd_rigid_limit,
    .cost_s = 1,
    .area = Area::ehd,
}};

// Threshold and trend at eps = 1e-4 (n = 80: e is within 0.5% of n = 320 there,
// see ehd-convergence). Davis et al. (1986) find no rebound below a critical
// St that grows slowly as eps decreases, about 10 for the eps of the
// experiments (Gondret et al. 2002 quote St_c ~ 10). The criterion is the
// band [6, 20] around that value; e must increase monotonically toward 1.
CheckResult check_ehd_threshold(const CheckContext& ctx) {
  CheckResult res;
  EhdParams p;
  p.epsilon = kEps;
  p.grid.n = 80;
  p.St = 10.0;
  res.summary = "EHD model, eps = 1e-4, n = 80: critical St by bisection (0.5%) on 'returns to x0', and e(St).";
  const double St_c = ehd_critical_stokes(p, 2.0, 100.0, 5e-3);
  res.items.push_back({.name = "critical St (eps = 1e-4)",
                       .measured = St_c,
                       .expected = 10.0,
                       .note = "no rebound to x0 below it"});
  res.items.push_back({.name = "critical St >= 6",
                       .kind = Kind::validation,
                       .measured = St_c,
                       .expected = 6.0,
                       .compare = Compare::above,
                       .source = "Gondret et al. 2002, Joseph et al. 2001: no rebound below St ~ 10; the band [6, 20] of the header"});
  res.items.push_back({.name = "critical St <= 20",
                       .kind = Kind::validation,
                       .measured = St_c,
                       .expected = 20.0,
                       .compare = Compare::below,
                       .source = "Gondret et al. 2002, Joseph et al. 2001: no rebound below St ~ 10; the band [6, 20] of the header"});
  const std::vector<double> St = {15, 20, 30, 50, 100, 300, 1000, 10000};
  const auto pts = ehd_curve(p, St, ctx.jobs);
  double prev = 0.0, worst = INFINITY;
  std::string dat = "# EHD e(St), eps = 1e-4, n = 80\n# columns: St,e\n";
  for (const auto& q : pts) {
    worst = std::min(worst, q.r.e - prev);
    prev = q.r.e;
    dat += fmt("%.8g,", q.St) + fmt("%.8g\n", q.r.e);
    res.items.push_back({.name = fmt("e(St = %g)", q.St),
                         .measured = q.r.e});
  }
  res.items.push_back({.name = "smallest increase of e between successive St",
                       .kind = Kind::validation,
                       .measured = worst,
                       .expected = 0.0,
                       .compare = Compare::above,
                       .source = "Davis, Serayssol & Hinch 1986: e rises monotonically with St"});
  res.items.push_back({.name = "e(St = 1e4)",
                       .kind = Kind::validation,
                       .measured = pts.back().r.e,
                       .expected = 0.97,
                       .compare = Compare::above,
                       .source = "Davis et al. 1986: e -> 1 as St -> infinity (losses ~ ln(1/h)/St)"});
  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "EHD collision (Davis, Serayssol & Hinch 1986): e(St), eps = 1e-4";
    f.xlabel = "St";
    f.ylabel = "e";
    f.logx = true;
    f.yrange = "[0:1]";
    f.preamble = {"set arrow from " + fmt("%g", St_c) + ",0 to " + fmt("%g", St_c) + ",1 nohead dt 2"};
    f.series = {{"ehd_threshold.dat", "1:2", "EHD model", "linespoints lw 2 pt 7", ""}};
    res.figures.push_back(draw_figure(ctx, "ehd_threshold.dat", dat, "ehd_threshold.png", f,
                                      "e(St) with the critical St (dashed)."));
  }
  return res;
}

const CheckRegistration kEhdThreshold{{
    .name = "ehd-threshold",
    .title = "EHD collision: critical St for rebound (Davis et al. 1986) and e(St) -> 1",
    .run = check_ehd_threshold,
    .cost_s = 1,
    .area = Area::ehd,
}};

// Mesh, tolerance and domain independence of e at St = 30, eps = 1e-4: each
// variant within 1% of the reference (n = 240, rtol 1e-7, rho_max = 30).
CheckResult check_ehd_convergence(const CheckContext&) {
  CheckResult res;
  res.summary = "EHD model, St = 30, eps = 1e-4: e on grids n = 60, 120, 240, tolerances 1e-6, 1e-8, rho_max 15, 60.";
  EhdParams p;
  p.St = 30.0;
  p.epsilon = kEps;
  auto e_of = [&](int n, double rtol, double rho_max) {
    EhdParams q = p;
    q.grid.n = n;
    q.rtol = rtol;
    q.grid.rho_max = rho_max;
    return simulate_ehd(q).e;
  };
  const double e60 = e_of(60, 1e-7, 30), e120 = e_of(120, 1e-7, 30), e240 = e_of(240, 1e-7, 30);
  res.items.push_back({.name = "e, n = 240 (reference)",
                       .measured = e240});
  res.items.push_back({.name = "e, n = 60",
                       .kind = Kind::validation,
                       .measured = e60,
                       .expected = e240,
                       .tolerance = 1e-2,
                       .compare = Compare::rel,
                       .source = "grid study: mesh independence to 1% (issue 5)"});
  res.items.push_back({.name = "e, n = 120",
                       .kind = Kind::validation,
                       .measured = e120,
                       .expected = e240,
                       .tolerance = 1e-2,
                       .compare = Compare::rel,
                       .source = "grid study: mesh independence to 1% (issue 5)"});
  ConvergenceTable grids;
  grids.add(60, e60);
  grids.add(120, e120);
  grids.add(240, e240);
  res.items.push_back({.name = "observed order of e in n",
                       .measured = grids.order_from_three(grids.finest()),
                       .note = "finite volumes + piecewise-linear Boussinesq: ~2 expected"});
  res.items.push_back({.name = "e, n = 120, rtol 1e-6",
                       .kind = Kind::validation,
                       .measured = e_of(120, 1e-6, 30),
                       .expected = e120,
                       .tolerance = 1e-2,
                       .compare = Compare::rel,
                       .source = "step study: tolerance independence to 1% (issue 5)"});
  res.items.push_back({.name = "e, n = 120, rtol 1e-8",
                       .kind = Kind::validation,
                       .measured = e_of(120, 1e-8, 30),
                       .expected = e120,
                       .tolerance = 1e-2,
                       .compare = Compare::rel,
                       .source = "step study: tolerance independence to 1% (issue 5)"});
  res.items.push_back({.name = "e, n = 120, rho_max = 15",
                       .kind = Kind::validation,
                       .measured = e_of(120, 1e-7, 15),
                       .expected = e120,
                       .tolerance = 1e-2,
                       .compare = Compare::rel,
                       .source = "domain study: the outer boundary p = 0 far enough, to 1% (issue 5)"});
  res.items.push_back({.name = "e, n = 120, rho_max = 60",
                       .kind = Kind::validation,
                       .measured = e_of(120, 1e-7, 60),
                       .expected = e120,
                       .tolerance = 1e-2,
                       .compare = Compare::rel,
                       .source = "domain study: the outer boundary p = 0 far enough, to 1% (issue 5)"});
  return res;
}

const CheckRegistration kEhdConvergence{{
    .name = "ehd-convergence",
    .title = "EHD collision: e independent of grid, tolerance and outer radius to 1%",
    .run = check_ehd_convergence,
    .cost_s = 4,
    .area = Area::ehd,
}};

// Energy: KE_in = KE_out + dissipated + elastic (+ the initial elastic energy),
// exact for the semi-discrete system (the symmetrised Boussinesq matrix and
// the finite-volume flux satisfy the identity in ehd.hpp), so what is left is
// the time-integration error: bounded by 20 rtol (global error of ~5e3 steps;
// measured 1-5 rtol).
CheckResult check_ehd_energy(const CheckContext&) {
  CheckResult res;
  res.summary = "EHD model, eps = 1e-4, n = 120: energy bookkeeping at two tolerances and two St.";
  for (double St : {15.0, 100.0})
    for (double rtol : {1e-6, 1e-8}) {
      EhdParams p;
      p.St = St;
      p.epsilon = kEps;
      p.grid.n = 120;
      p.rtol = rtol;
      const auto r = simulate_ehd(p);
      char name[96];
      std::snprintf(name, sizeof name, "St = %g, rtol = %g: max |balance| / KE_in", St, rtol);
      res.items.push_back({.name = name,
                           .kind = Kind::invariant,
                           .measured = r.energy_error,
                           .expected = 20 * rtol,
                           .compare = Compare::below,
                           .source = "energy conservation: kinetic in = out + dissipated + elastic, to the "
                                     "integration tolerance (20 rtol)"});
      std::snprintf(name, sizeof name, "St = %g, rtol = %g: dissipated / KE_in", St, rtol);
      res.items.push_back({.name = name,
                           .measured = r.dissipated / r.ke_in,
                           .note = fmt("KE_out/KE_in = e^2 = %.5f", r.ke_out / r.ke_in) +
                               fmt(", elastic left %.2g", r.elastic_end / r.ke_in) +
                               fmt(", peak elastic %.4f", r.elastic_max / r.ke_in)});
    }
  return res;
}

const CheckRegistration kEhdEnergy{{
    .name = "ehd-energy",
    .title = "EHD collision: kinetic energy in = out + dissipated + elastic",
    .run = check_ehd_energy,
    .cost_s = 1,
    .area = Area::ehd,
}};

}  // namespace bouncekit::verify
