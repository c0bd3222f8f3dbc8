// Checks `cfd-stokes-tube` and `cfd-sphere-wall-drag`: the first CFD-versus-
// theory regressions of the DLM particles (issue 3, item 4). Both are steady
// Stokes flows (Re << 1) past a sphere on the axis of an axisymmetric grid,
// held at a prescribed velocity with its position frozen (motion =
// "prescribed", moves = false), marched to a steady state by backward Euler
// SIMPLEC steps. The drag is the holding force, F = -sum F_rigid dV
// (particles.hpp), reported as F / (6 pi mu a U).
//
// cfd-stokes-tube: a sphere translating along the axis of a closed tube of
//   radius R = 4a (lambda = a/R = 0.25), ends 10a away. Reference: the wall
//   correction of Haberman & Sayre (1958),
//     K(l) = (1 - 0.75857 l^5) / (1 - 2.1050 l + 2.0865 l^3 - 1.7068 l^5 + 0.72603 l^6),
//   K(0.25) = 1.8222 (Bohlin 1960's series gives 1.8227 for comparison).
//   Tolerance 3% (issue 3).
// cfd-sphere-wall-drag: a sphere approaching a plane wall (the west side) at
//   fixed speed, one steady solve per gap h; reference Brenner (1961),
//   lambda(h) of reduced/brenner.hpp. Tolerance 5% (issue 3) down to h/a = 0.2.
//
// The DLM body's rim (RigiditySettings::rim, blended by default) sets the
// discretisation error: first order in h/a. The rigid rim (every face with
// phi > 0 pinned) made the body up to half a cell larger, the drag high by
// O(h/gap): at gap 0.5 a, h = 0.04 a, lambda +4.9%; the blended rim gives
// +1.3% at gap 0.2 a on the same grid (measured).
//
// Grids: cfd-stokes-tube solves one grid (a/h = 10) in the quick mode and a
// second (a/h = 20) with --full, where SIMPLEC's outer iterations converge
// slowly (~20000 iterations: the per-iteration contraction rises to ~0.9999
// whatever the under-relaxation, sweeps, dt or DLM relaxation, and the
// march's stopping test max |du| / dt < tol is met before the drag stops
// drifting at the 1e-4 level). cfd-sphere-wall-drag solves every gap on two
// grids, cells h and h/2 in the gap (quick h = 0.08 a, --full h = 0.04 a):
// the finer value is judged, and the change between the grids and the
// first-order Richardson value 2 F(h/2) - F(h) are reported as its error
// estimate.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/simple.hpp"
#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/convergence.hpp"

namespace bouncekit::verify {
namespace {

using namespace cfd;
constexpr double kPi = std::numbers::pi;

std::filesystem::path cases_dir() { return BOUNCEKIT_CASES_DIR; }

// Haberman & Sayre (1958): sphere on the axis of a tube, lambda = a / R.
double haberman_sayre(double l) {
  const double l3 = l * l * l, l5 = l3 * l * l, l6 = l5 * l;
  return (1 - 0.75857 * l5) / (1 - 2.1050 * l + 2.0865 * l3 - 1.7068 * l5 + 0.72603 * l6);
}
// Bohlin (1960), as quoted by Happel & Brenner (1965) for a sphere on the axis of a tube.
double bohlin(double l) {
  const double l2 = l * l, l3 = l2 * l, l5 = l3 * l2, l6 = l5 * l, l8 = l6 * l2, l10 = l8 * l2;
  return 1.0 / (1 - 2.10443 * l + 2.08877 * l3 - 0.94813 * l5 - 1.372 * l6 + 3.87 * l8 - 4.19 * l10);
}

struct Solve {
  double h = 0;        // fine cell width (units of a)
  double ratio = 0;    // F / (6 pi mu a U)
  long cells = 0, steps = 0, outer = 0, unconverged = 0;
  double seconds = 0;
  bool converged = false, settled = false;  // settled: ended by the drag test, not the rate
};

// Marches the case to its steady state (fixed dt from the case file) and
// returns the drag of particle 1 over 6 pi mu a U.
Solve solve_steady(const CfdCase& c, double h) {
  Material mat(c.grid, c.density, c.viscosity);
  SimpleSolver solver(c.grid, c.boundary, mat, c.simple, c.u_ref, c.particles);
  FlowState s(c.grid);
  solver.particles().impose_rigid_velocity(c.grid, s);
  SteadySettings st;
  st.cfl = 1e30;  // dt = dt_max: the case's fixed step
  st.dt_max = c.dt.value_or(1.0);
  st.tol = c.tol;
  st.max_steps = c.max_steps;
  st.max_time = c.t_end > 0 ? c.t_end : 1e9;
  // The rate test max |du| / dt < tol stalls near 3e-6 on the a/h = 50 grids
  // (--full: the contraction per step is ~0.9999) while the drag has settled:
  // also stop once the drag moves by less than 1e-6 of itself over 100 steps,
  // which at that contraction leaves a drift of ~1e-4 of it.
  std::vector<double> drag;
  auto settled = [&](const FlowState&) {
    drag.push_back(solver.particles().particles().at(0).f1);
    const std::size_t n = drag.size();
    return n > 100 && std::abs(drag[n - 1] - drag[n - 101]) < 1e-6 * std::abs(drag[n - 1]);
  };
  const SteadyReport r = march_to_steady(solver, s, st, {}, settled);
  const ParticleState& p = solver.particles().particles().at(0);
  Solve out;
  out.h = h;
  out.ratio = -p.f1 / (6 * kPi * c.viscosity * p.spec.radius * p.spec.u1);
  out.cells = c.grid.cells();
  out.steps = r.steps;
  out.outer = r.outer_total;
  out.unconverged = r.unconverged_steps;
  out.seconds = r.seconds + r.seconds_factor;
  out.converged = r.converged;
  out.settled = r.settled;
  if (!r.converged)
    throw NumericalError(c.file.string() + ": no steady state after " + std::to_string(r.steps) + " steps (rate " +
                         fmt_g(r.rate) + ")");
  return out;
}

// ---- the tube ---------------------------------------------------------------
// Grid recipe (the case file spells out the quick one): z in [-10, 10] with a
// uniform band of cells h over |z| < 1.3 growing by 1.1 up to 4h; r in [0, 4]
// uniform h up to r = 1.3, then growing by 1.05 up to 2h (the quick grid is
// the lead's: h_max = 0.4 in z). Keeping h_max / h fixed does not speed up the
// fine grid: measured at a/h = 20, h_max = 0.4 and h_max = 0.2 both took 815
// steps, 24450 outer iterations (every step at max_outer), K/K_HS = 1.0186
// and 1.0189 -- above the a/h = 10 value 1.0159, i.e. not converged or not
// monotone in h.
Grid tube_grid(double h) {
  return Grid(make_refined_axis(-10.0, 10.0, 0.0, 2.6, h, 4 * h, 1.1),
              make_refined_axis(0.0, 4.0, 0.0, 2.6, h, 2 * h, 1.05), Geometry::axisymmetric);
}

std::string row(const Solve& s, double ref) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "a/h = %g: %ld cells, F/(6 pi mu a U) = %.5f (%.2f%% from theory), %ld steps, %ld outer "
                "iterations (%ld steps at max_outer), %.3g s",
                1.0 / s.h, s.cells, s.ratio, 100 * (s.ratio / ref - 1), s.steps, s.outer, s.unconverged, s.seconds);
  return std::string(buf) + (s.settled ? "; ended by the drag test" : "");
}


// ---- the sphere approaching a wall ------------------------------------------
// The wall is the west side z = 0, the sphere centre at z = gap + a, moving
// towards it at U. Grid recipe: z in [0, kWallLz] uniform h from the wall to
// 0.3a behind the sphere, then growing by 1.1 up to a; r in [0, kWallR]
// uniform h up to r = 1.5a, then growing by 1.1 up to a.
constexpr double kWallLz = 20.0, kWallR = 15.0, kWallCoarse = 1.0, kWallGrowth = 1.1;
Grid wall_grid(double gap, double h) {
  return Grid(make_refined_axis(0.0, kWallLz, 0.0, 2 * (gap + 2.3), h, kWallCoarse, kWallGrowth),
              make_refined_axis(0.0, kWallR, 0.0, 3.0, h, kWallCoarse, kWallGrowth), Geometry::axisymmetric);
}

// The first-order Richardson value from h and h/2 (the DLM body's half-cell
// inflation makes the error O(h/a)).
double richardson(double coarse, double fine) {
  ConvergenceTable t;
  t.add(1, coarse);
  t.add(2, fine);
  return t.richardson(1.0);
}

}  // namespace

CheckResult check_cfd_stokes_tube(const CheckContext& ctx) {
  const std::filesystem::path file = cases_dir() / "stokes-tube.toml";
  CfdCase c = load_case(file);
  const double a = c.particles.at(0).radius, R = c.grid.y().hi(), lam = a / R;
  const double h_quick = 0.1 * a;
  if (c.grid.cells() != tube_grid(h_quick).cells())
    throw InputError(file.string() + ": its grid is not the check's recipe at a/h = 10 (edit both together)");
  const double K = haberman_sayre(lam), Kb = bohlin(lam);
  // Quick: one grid (a/h = 10, ~1 s). A second grid (a/h = 20) is --full only:
  // SIMPLEC's outer iterations converge so slowly there (see tube_grid) that
  // it takes minutes.
  const std::vector<double> hs = ctx.full ? std::vector<double>{0.1, 0.05} : std::vector<double>{0.1};
  std::vector<Solve> runs;
  for (double h : hs) {
    c.grid = tube_grid(h * a);
    runs.push_back(solve_steady(c, h));
  }
  CheckResult res;
  const double re = c.density * std::abs(c.particles[0].u1) * a / c.viscosity;
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "Sphere (radius a) translating along the axis of a closed tube of radius R = %g a (lambda = %g), ends "
                "%g a away, Re = rho U a / mu = %g; prescribed velocity, frozen position, backward Euler SIMPLEC steps "
                "of dt = %g to a steady state. Haberman-Sayre K(%g) = %.5f (Bohlin %.5f).",
                R / a, lam, c.grid.x().hi() / a, re, c.dt.value_or(1.0), lam, K, Kb);
  res.summary = buf;
  const char* why_raw = "issue 3: 3%; the DLM body (every face with phi > 0) is up to half a cell larger, O(h/a)";
  for (const Solve& s : runs) {
    res.notes.push_back(row(s, K));
    std::snprintf(buf, sizeof buf, "K measured / K_Haberman-Sayre, a/h = %g", 1.0 / s.h);
    res.items.push_back({.name = buf,
                         .kind = Kind::validation,
                         .measured = s.ratio / K,
                         .expected = 1.0,
                         .tolerance = 0.03,
                         .compare = Compare::rel,
                         .source = why_raw});
  }
  ConvergenceTable table;  // a/h and K
  table.set_exact(K);
  for (const Solve& s : runs) table.add(1.0 / s.h, s.ratio);
  const Solve& f2 = runs.back();
  const Solve& f1 = runs.size() > 1 ? runs[runs.size() - 2] : runs.back();
  const double rich = runs.size() > 1 ? table.richardson(1.0) : f2.ratio;
  if (runs.size() > 1) {
    std::snprintf(buf, sizeof buf, "Richardson 2 K(a/h = %g) - K(a/h = %g), over K_Haberman-Sayre", 1.0 / f2.h, 1.0 / f1.h);
    res.items.push_back({.name = buf,
                         .kind = Kind::validation,
                         .measured = rich / K,
                         .expected = 1.0,
                         .tolerance = 0.03,
                         .compare = Compare::rel,
                         .source = "issue 3: 3%; first-order extrapolation of the two finest grids"});
    res.items.push_back(table.report_order("observed order of the drag error (two finest grids, against Haberman-Sayre)",
                                           table.finest(), "log2 of the error ratio; 1 expected for the phi > 0 rigid region"));
    res.items.push_back({.name = "Richardson value over Bohlin's K",
                         .measured = rich / Kb,
                         .note = "Bohlin 1960 (series), for comparison"});
  } else {
    res.items.push_back({.name = "K measured / Bohlin's K, a/h = 10",
                         .measured = rich / Kb,
                         .note = "Bohlin 1960 (series), for comparison"});
    res.notes.push_back("One grid in the quick mode: no Richardson extrapolation (verify --full adds a/h = 20).");
  }
  if (!ctx.report_dir.empty()) {
    std::string dat = "# bouncekit cfd-stokes-tube: h/a, K measured, K Haberman-Sayre, K Bohlin\n";
    for (const Solve& s : runs) {
      std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g,%.8g\n", s.h, s.ratio, K, Kb);
      dat += buf;
    }
    if (runs.size() > 1) {
      std::snprintf(buf, sizeof buf, "0,%.8g,%.8g,%.8g\n", rich, K, Kb);
      dat += buf;
    }
    Figure f;
    std::snprintf(buf, sizeof buf, "Sphere in a tube, a/R = %g: drag against grid size", lam);
    f.title = buf;
    f.xlabel = "h / a (0: Richardson extrapolation)";
    f.ylabel = "F / (6 pi mu a U)";
    f.key = "top left";
    f.series.push_back({"stokes_tube.dat", "1:2", "bouncekit DLM", "linespoints lw 2 pt 7", ""});
    f.series.push_back({"stokes_tube.dat", "1:3", "Haberman & Sayre 1958", "lines dt 2 lw 2", ""});
    f.series.push_back({"stokes_tube.dat", "1:4", "Bohlin 1960", "lines dt 3 lw 1", ""});
    res.figures.push_back(draw_figure(ctx, "stokes_tube.dat", dat, "stokes_tube.png", f,
                                      "Drag of a sphere on the axis of a tube against the grid size, with the "
                                      "Haberman-Sayre and Bohlin wall corrections."));
  }
  return res;
}

const CheckRegistration kCfdStokesTube{{
    .name = "cfd-stokes-tube",
    .title = "Stokes drag of a sphere in a tube against Haberman-Sayre 1958 (CFD core, DLM)",
    .run = check_cfd_stokes_tube,
    .cost_s = 1,
    .area = Area::cfd_core,
}};

CheckResult check_cfd_sphere_wall_drag(const CheckContext& ctx) {
  const std::filesystem::path file = cases_dir() / "sphere-wall-drag.toml";
  CfdCase c = load_case(file);
  const double a = c.particles.at(0).radius;
  if (a != 1.0) throw InputError(file.string() + ": the check's grid recipe is in units of a = 1");
  const double gap_case = c.particles[0].c1 - a;
  const double h_quick = 0.04;
  if (c.grid.cells() != wall_grid(gap_case, h_quick).cells())
    throw InputError(file.string() + ": its grid is not the check's recipe at h = 0.04 a (edit both together)");
  const std::vector<double> gaps{2.0, 1.0, 0.5, 0.3, 0.2};
  const double h1 = ctx.full ? 0.04 : 0.08, h2 = 0.5 * h1;
  CheckResult res;
  char buf[600];
  std::string dat = "# bouncekit cfd-sphere-wall-drag: gap/a, lambda(h), lambda(h/2), Richardson, Brenner\n";
  for (double gap : gaps) {
    ParticleSpec& p = c.particles[0];
    p.c1 = gap + a;
    c.grid = wall_grid(gap, h1);
    const Solve s1 = solve_steady(c, h1);
    c.grid = wall_grid(gap, h2);
    // The march slows as h falls: at h = 0.02 a (--full) 2000 steps left the
    // rate at 3.4e-6 > tol 1e-6 (measured); allow 4x as many there.
    // The step limit is max_steps and t_end / dt, whichever comes first: both scale.
    const long quick_steps = c.max_steps;
    const double quick_t_end = c.t_end;
    if (h2 < 0.04 - 1e-12) {
      c.max_steps = 4 * quick_steps;
      c.t_end = 4 * quick_t_end;
    }
    const Solve s2 = solve_steady(c, h2);
    c.max_steps = quick_steps;
    c.t_end = quick_t_end;
    const double lb = reduced::brenner(gap / a).lambda;
    const double rich = richardson(s1.ratio, s2.ratio);
    res.notes.push_back("gap " + fmt_g(gap) + " a: " + row(s1, lb));
    res.notes.push_back("gap " + fmt_g(gap) + " a: " + row(s2, lb));
    std::snprintf(buf, sizeof buf, "lambda measured / Brenner, gap %g a, a/h = %g (raw)", gap, 1.0 / h2);
    res.items.push_back({.name = buf,
                         .kind = Kind::validation,
                         .measured = s2.ratio / lb,
                         .expected = 1.0,
                         .tolerance = 0.05,
                         .compare = Compare::rel,
                         .source = "issue 3: 5% down to gap 0.2 a, on the finer grid"});
    std::snprintf(buf, sizeof buf, "lambda change a/h %g -> %g, over Brenner, gap %g a", 1.0 / h1, 1.0 / h2, gap);
    res.items.push_back({.name = buf,
                         .measured = (s2.ratio - s1.ratio) / lb,
                         .note = "first order: about the finer value's discretisation error"});
    std::snprintf(buf, sizeof buf, "lambda Richardson / Brenner, gap %g a (a/h = %g, %g)", gap, 1.0 / h1, 1.0 / h2);
    res.items.push_back({.name = buf,
                         .measured = rich / lb,
                         .expected = 1.0,
                         .note = "first-order extrapolation of the two grids"});
    std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g,%.8g,%.8g\n", gap, s1.ratio, s2.ratio, rich, lb);
    dat += buf;
  }
  std::snprintf(buf, sizeof buf,
                "Sphere (radius a) approaching a plane wall at fixed speed in a closed tube of radius %g a and length "
                "%g a, quasi-steady Stokes (Re = %g): prescribed velocity, frozen position, one steady solve per gap on "
                "two grids (fine cells h = %g a and %g a from the wall to behind the sphere and out to r = 1.5 a). "
                "Reference: Brenner 1961 (reduced/brenner.hpp).",
                kWallR, kWallLz, c.density * a / c.viscosity, h1, h2);
  res.summary = buf;
  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "Sphere approaching a wall: drag correction lambda against the gap";
    f.xlabel = "gap / a";
    f.ylabel = "lambda = F / (6 pi mu a U)";
    f.logx = true;
    f.logy = true;
    f.key = "top right";
    std::snprintf(buf, sizeof buf, "bouncekit, h = %g a", h1);
    f.series.push_back({"sphere_wall.dat", "1:2", buf, "points pt 4 ps 1.2", ""});
    std::snprintf(buf, sizeof buf, "bouncekit, h = %g a", h2);
    f.series.push_back({"sphere_wall.dat", "1:3", buf, "points pt 6 ps 1.2", ""});
    f.series.push_back({"sphere_wall.dat", "1:4", "Richardson", "points pt 7 ps 1.2", ""});
    f.series.push_back({"sphere_wall.dat", "1:5", "Brenner 1961", "lines lw 2", ""});
    res.figures.push_back(draw_figure(ctx, "sphere_wall.dat", dat, "sphere_wall.png", f,
                                      "Stokes drag of a sphere approaching a plane wall against Brenner's series."));
  }
  return res;
}

const CheckRegistration kCfdSphereWallDrag{{
    .name = "cfd-sphere-wall-drag",
    .title = "Sphere approaching a wall at Re << 1: drag against Brenner's lambda(h) (CFD core, DLM)",
    .run = check_cfd_sphere_wall_drag,
    .cost_s = 100,
    .area = Area::cfd_core,
}};

}  // namespace bouncekit::verify
