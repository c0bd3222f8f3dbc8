// Check `cfd-feng-sedimentation` (issue 3, item 5; paper §5.1, Fig. 3): a
// cylinder (disc, d = 0.5 cm, rho_p / rho_f = 1.3, mu = 0.1157 P, g = 981,
// CGS) released at rest 0.6 d from the left wall of a vertical channel of
// width W = 1.5 d, in a computational domain that moves with it (10 d
// upstream, 15 d downstream; cfd/include/bouncekit/cfd/moving_frame.hpp).
// It runs verify/cases/feng-sedimentation.toml through run_case, in chunks of
// 0.4 s extended with --resume, until the fall has settled: over the last
// chunk the lab-frame velocity changed by less than 0.1% and the lateral
// position by less than 0.001 d (or t = t_max).
//   quick (ctest): d/h = 20 (30 cells across, 0.025 cm near the particle,
//     stretched by 5% per cell to 0.1 cm), dt = 0.004, t_max = 6 s; both with the case file's 10 outer iterations per step
//     (they stall at a mass residual ~1e-3 in the start-up whatever their number:
//     50 and 300 gave the same velocity to 0.2%);
//   --full: the paper's grid (100 x 583 cells here, smallest cell 0.0075), t_max = 8 s,
//     and the same at W = 4 d (feng-sedimentation-w4d.toml).
// Items:
//   - terminal Re = rho_f d |V| / mu, reported against 6.28. Issue 3 asks for
//     6.28 within 3% and, if W = 1.5 d cannot reach it, for W = 4 d as well
//     (--full) with both reported. It cannot: the held disc below needs 7-9%
//     more than the buoyant weight at the speed of Re 6.28 once its drag is
//     extrapolated to h = 0, and the free disc on the paper's grid settles
//     at Re 5.870 (measured, 6 s, blended rim);
//   - a held disc on the same grid, in its own frame, towed at the free
//     disc's terminal speed: its drag is the buoyant weight within 2% (free
//     and held are the same body; the rigid DLM rim failed this by 12%: the
//     free disc rocked between the walls, RigiditySettings);
//   - the held disc's drag at the speed of Re 6.28 on d/h = 20 (--full: 40
//     and 80 too, and the Richardson value), reported with the Re they imply;
//   - final |x - W/2| / d <= 0.01: the particle starts 0.15 d off the
//     centreline, so 0.01 d is under 7% of the initial offset, and it is 0.2 h
//     on the quick grid (a settled position nearer than that is the centreline
//     within the grid's resolution of the DLM's phi);
//   - the continuity residual after every step below 1e-10 (direct p' solve: round-off);
//   - reported: the timings (wall time per step, us per cell per outer iteration).
// The figure is the paper's Fig. 3: x / d against the distance fallen / d.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/convergence.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kReRef = 6.28;
constexpr double kPi = 3.14159265358979323846;

struct Trajectory {
  std::vector<double> t, x, y, v;
};

Trajectory read_trajectory(const fs::path& csv) {
  std::istringstream in(read_text_file(csv));
  std::string line;
  std::vector<std::string> cols;
  Trajectory tr;
  int it = -1, ix = -1, iy = -1, iv = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (cols.empty()) {
      cols = f;
      for (int k = 0; k < int(f.size()); ++k) {
        if (f[std::size_t(k)] == "t") it = k;
        if (f[std::size_t(k)] == "p1_x") ix = k;
        if (f[std::size_t(k)] == "p1_y") iy = k;
        if (f[std::size_t(k)] == "p1_v") iv = k;
      }
      if (it < 0 || ix < 0 || iy < 0 || iv < 0) throw InputError(csv.string() + ": no p1_x, p1_y, p1_v columns");
      continue;
    }
    tr.t.push_back(std::stod(f[std::size_t(it)]));
    tr.x.push_back(std::stod(f[std::size_t(ix)]));
    tr.y.push_back(std::stod(f[std::size_t(iy)]));
    tr.v.push_back(std::stod(f[std::size_t(iv)]));
  }
  return tr;
}

struct FengRun {
  double W = 0, d = 0, x0 = 0, y0 = 0, re = 0, offset_d = 0, t = 0, dv_rel = 0, dx_d = 0;
  long steps = 0, outer = 0, cells = 0;
  double max_continuity = 0, seconds_steps = 0, us_per_cell_outer = 0;
  bool settled = false;
  Trajectory tr;
  std::string grid;
};

FengRun run_feng(const fs::path& case_file, bool quick, double t_max, const fs::path& dir) {
  CaseVariant quick_grid;  // 30 cells across the channel, 0.025 cm in the band (the file: 100, 0.0075)
  quick_grid.set("grid.x.segments[0].cells", 30).set("grid.y.refined.fine", 0.025);
  quick_grid.set("grid.y.refined.coarse", 0.1).set("grid.y.refined.growth", 1.05);
  cfd::CfdCase c = (quick ? quick_grid : CaseVariant{}).load(case_file, dir);
  FengRun r;
  r.W = c.grid.x().hi() - c.grid.x().lo();
  r.d = 2 * c.particles.at(0).radius;
  r.x0 = c.particles[0].c1;
  r.y0 = c.particles[0].c2;
  r.cells = long(c.grid.cells());
  r.grid = std::to_string(c.grid.nx()) + " x " + std::to_string(c.grid.ny()) + " cells";
  const double chunk = 0.4;
  cfd::RunOptions opt;
  opt.out = dir / "run";
  opt.quiet = true;
  fs::remove_all(opt.out);
  double prev_v = NAN, prev_x = NAN;
  for (double t_end = chunk; t_end <= t_max + 1e-9; t_end += chunk) {
    c.t_end = t_end;
    opt.resume = t_end > chunk;
    cfd::run_case(c, opt);
    r.tr = read_trajectory(opt.out / "timeseries.csv");
    const double v = r.tr.v.back();
    r.offset_d = std::abs(r.tr.x.back() - (c.grid.x().lo() + 0.5 * r.W)) / r.d;
    r.dv_rel = std::abs(v - prev_v) / std::abs(v);
    r.dx_d = std::abs(r.tr.x.back() - prev_x) / r.d;
    prev_v = v;
    prev_x = r.tr.x.back();
    if (r.dv_rel < 1e-3 && r.dx_d < 1e-3) {
      r.settled = true;
      break;
    }
  }
  const auto j = nlohmann::json::parse(read_text_file(opt.out / "summary.json"));
  r.t = j["t"].get<double>();
  r.steps = j["steps"].get<long>();
  r.outer = j["outer_iterations_total"].get<long>();
  r.max_continuity = j["max_continuity"].get<double>();
  r.seconds_steps = j["timings_s"]["steps_total"].get<double>();
  r.us_per_cell_outer = j["us_per_cell_per_outer_iteration"].get<double>();
  r.re = c.density * r.d * std::abs(r.tr.v.back()) / c.viscosity;
  return r;
}

std::string describe(const FengRun& r, const char* label) {
  char b[700];
  std::snprintf(b, sizeof b,
                "%s: W = %.3g d, %s; %ld steps to t = %.3g s (%s: |dV/V| = %.2g and |dx| = %.2g d over the "
                "last 0.4 s, |x - W/2| = %.3g d), terminal V = %.4g cm/s, Re = %.4g; %.3g s wall for the steps (%.3g s per step, "
                "%.3g outer iterations per step, %.3g us per cell per outer iteration).",
                label, r.W / r.d, r.grid.c_str(), r.steps, r.t, r.settled ? "settled" : "NOT settled", r.dv_rel,
                r.dx_d, r.offset_d, std::abs(r.tr.v.back()), r.re, r.seconds_steps, r.seconds_steps / double(r.steps),
                double(r.outer) / double(r.steps), r.us_per_cell_outer);
  return b;
}

// The same disc held still on the centreline of the same channel, in its
// own frame: walls and the upstream inflow at +U, outflow downstream;
// marched to the steady state. Its drag at the free disc's terminal speed
// must be the buoyant weight (a free-versus-held consistency check), and its
// drag at the speed of Re 6.28 says whether that Re is reachable at all.
struct Held {
  double drag = 0, seconds = 0;
  long steps = 0;
};

Held run_held(const cfd::CfdCase& free_case, double h, double U, const fs::path& dir) {
  const double W = free_case.grid.x().hi() - free_case.grid.x().lo();
  const double d = 2 * free_case.particles.at(0).radius;
  char text[2400];
  std::snprintf(text, sizeof text,
                "units = \"CGS\"\n[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = %.17g, cells = %d}]\n"
                "[grid.y]\nrefined = {lo = 0.0, hi = 12.5, focus = 5.0, band = 2.0, fine = %.17g, coarse = %.17g, "
                "growth = 1.05}\n[fluid]\ndensity = %.17g\nviscosity = %.17g\n"
                "[boundary.west]\nkind = \"wall\"\ntangential = %.17g\n[boundary.east]\nkind = \"wall\"\ntangential = %.17g\n"
                "[boundary.south]\nkind = \"inflow\"\nnormal = %.17g\n[boundary.north]\nkind = \"outflow\"\n"
                "[time]\ncfl = 5.0\ndt_max = 0.05\nsteady = true\ntol = 1e-5\nt_end = 50.0\n"
                "[simple]\ntheta = 1.0\nsimplec = true\nmax_outer = 10\n"
                "[[particle]]\nradius = %.17g\ndensity = %.17g\nx = %.17g\ny = 5.0\nmotion = \"prescribed\"\n"
                "u = 0.0\nv = 0.0\nmoves = false\n[output]\ntimeseries = 1\n",
                W, int(std::lround(W / h)), h, 4 * h, free_case.density, free_case.viscosity, U, U, U, 0.5 * d,
                free_case.density, free_case.grid.x().lo() + 0.5 * W);
  ensure_directory(dir);
  write_file_atomic(dir / "case.toml", text);
  cfd::CfdCase c = cfd::load_case(dir / "case.toml");
  cfd::RunOptions opt;
  opt.out = dir / "run";
  opt.quiet = true;
  fs::remove_all(opt.out);
  cfd::run_case(c, opt);
  const auto j = nlohmann::json::parse(read_text_file(opt.out / "summary.json"));
  if (!j["converged"].get<bool>()) throw NumericalError((dir / "case.toml").string() + ": no steady state by t = 50 s");
  Held r;
  r.drag = j["particles"][0]["fy"].get<double>();
  r.steps = j["steps"].get<long>();
  r.seconds = j["timings_s"]["steps_total"].get<double>();
  return r;
}

}  // namespace

CheckResult check_cfd_feng_sedimentation(const CheckContext& ctx) {
  const fs::path cases = BOUNCEKIT_CASES_DIR;
  const fs::path base = ctx.run_root("cfd-feng-sedimentation");
  const bool quick = !ctx.full;
  const FengRun a = run_feng(cases / "feng-sedimentation.toml", quick, quick ? 6.0 : 8.0, base / "w1.5d");
  CheckResult res;
  res.run_dir = (base / "w1.5d" / "run").string();
  res.summary = describe(a, quick ? "Quick (d/h = 20)" : "Paper grid (d/h = 66.7)");
  const cfd::CfdCase fc = cfd::load_case(base / "w1.5d" / "case.toml");
  const double weight = (fc.particles[0].density - fc.density) * kPi * 0.25 * a.d * a.d * std::abs(fc.gravity2);
  const double V = std::abs(a.tr.v.back()), V_ref = kReRef * fc.viscosity / (fc.density * a.d);
  res.items.push_back({.name = "terminal Re = rho_f d V / mu, W = 1.5 d",
                       .kind = Kind::validation,
                       .measured = a.re,
                       .expected = kReRef,
                       .tolerance = 0.03,
                       .compare = Compare::rel,
                       .source = "the paper's 6.28 (§5.1, Fig. 3); 3%: issue 3",
                       .note = quick ? "on the quick grid, whose Re is the grid's: the held-disc items below say what "
                                       "the converged solution gives"
                                     : "the held-disc items below say what the converged solution gives"});
  res.items.push_back({.name = "final |x - W/2| / d, W = 1.5 d",
                       .kind = Kind::validation,
                       .measured = a.offset_d,
                       .expected = 0.01,
                       .compare = Compare::below,
                       .source = "Feng, Hu & Joseph 1994 and the paper's Fig. 3: the disc migrates to the centreline; "
                                 "0.01 d: under 7% of the initial offset 0.15 d (0.2 h on the quick grid)"});
  res.items.push_back({.name = "largest continuity residual after a step",
                       .kind = Kind::invariant,
                       .measured = a.max_continuity,
                       .expected = 1e-10,
                       .compare = Compare::below,
                       .source = "direct p' solve: round-off"});
  const double h_free = quick ? a.d / 20 : 0.0075;  // the free run's cell at the particle
  const Held at_v = run_held(fc, h_free, V, base / "held-at-V");
  res.items.push_back({.name = "held disc's drag at the free terminal speed / buoyant weight, d/h " + fmt_g(a.d / h_free, 3),
                       .kind = Kind::invariant,
                       .measured = at_v.drag / weight,
                       .expected = 1.0,
                       .tolerance = 0.02,
                       .compare = Compare::rel,
                       .source = "force balance: a free body at its terminal speed carries its buoyant weight, and free "
                                 "and held are one body on one grid; 2%: the steady tolerance and the free fall's "
                                 "residual drift"});
  // The drag at the speed of Re 6.28 on refined grids: a smooth first-order
  // sequence (blended rim), extrapolated. Reported, not judged, so the finer
  // grids are --full's: d/h 40 was 57 of the quick check's 103 s (2026-12-16).
  std::vector<int> grids = quick ? std::vector<int>{20} : std::vector<int>{20, 40, 80};
  ConvergenceTable drag;  // d/h and the held drag
  for (int n : grids) {
    drag.add(n, run_held(fc, a.d / n, V_ref, base / ("held-re6.28-" + std::to_string(n))).drag);
    res.items.push_back({.name = "held disc's drag at Re 6.28 / buoyant weight, d/h " + std::to_string(n),
                         .measured = drag.value(drag.finest()) / weight,
                         .note = "1 if Re 6.28 were the terminal Re"});
  }
  double order = 1.0;
  if (drag.size() >= 3) {
    order = drag.order_from_three(drag.finest());
    res.items.push_back({.name = "observed order of the held drag in h",
                         .measured = order,
                         .note = "grid ratio 2"});
    if (!std::isfinite(order) || order <= 0) order = 1.0;
  }
  if (drag.size() >= 2) {
    const double extrap = drag.richardson(order);
    res.items.push_back({.name = "held drag at Re 6.28, extrapolated to h = 0 / buoyant weight",
                         .measured = extrap / weight,
                         .note = "Richardson, order " + fmt_g(order)});
    // At Re ~ 6 the drag is linear in U to 2% (measured 1.124 for 1.121 in U),
    // so the terminal Re of the converged solution is about 6.28 weight / drag.
    res.items.push_back({.name = "terminal Re implied by the extrapolated held drag",
                         .measured = kReRef * weight / extrap,
                         .expected = kReRef,
                         .note = "the grid-converged answer at W = 1.5 d (drag linear in U)"});
  }
  res.items.push_back({.name = "wall time per step [s]",
                       .measured = a.seconds_steps / double(a.steps),
                       .note = a.grid + ", " + std::to_string(a.steps) + " steps"});
  res.items.push_back({.name = "us per cell per outer iteration",
                       .measured = a.us_per_cell_outer,
                       .note = "summary.json"});
  res.notes.push_back(
      "Issue 3 asks for Re 6.28 within 3% at W = 1.5 d, and for W = 4 d as well if 6.28 cannot be reached at "
      "W = 1.5 d. It cannot: the held disc's drag at the speed of Re 6.28 exceeds the buoyant weight once "
      "extrapolated to h = 0 (measured: by 9.5% from d/h 20 and 40 with order 1; by 6.9% from d/h 20, 40, 80 with "
      "the observed order 1.46; the rigid DLM rim's noisier sequence points to the same limit), so these "
      "parameters give a terminal Re of 5.7-5.9 (the free disc on the paper's grid: 5.870). The free disc's Re on a coarse grid is the grid's, not the paper's.");
  std::vector<const FengRun*> runs{&a};
  FengRun b;
  if (ctx.full) {
    b = run_feng(cases / "feng-sedimentation-w4d.toml", false, 8.0, base / "w4d");
    res.summary += " " + describe(b, "W = 4 d (Feng, Hu & Joseph 1994)");
    res.items.push_back({.name = "terminal Re, W = 4 d (Feng, Hu & Joseph 1994)",
                         .measured = b.re,
                         .expected = kReRef,
                         .note = "the channel of the 1994 paper"});
    res.items.push_back({.name = "final |x - W/2| / d, W = 4 d",
                         .measured = b.offset_d});
    runs.push_back(&b);
  }
  if (!ctx.report_dir.empty()) {
    std::string dat = "# bouncekit verify cfd-feng-sedimentation: lab-frame trajectory of the disc\n"
                      "# t [s], x / d from the left wall, distance fallen / d, V [cm/s]; one block per channel width\n";
    char buf[200];
    for (const FengRun* r : runs) {
      for (std::size_t k = 0; k < r->tr.t.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g,%.8g\n", r->tr.t[k], r->tr.x[k] / r->d,
                      (r->y0 - r->tr.y[k]) / r->d, r->tr.v[k]);
        dat += buf;
      }
      dat += "\n\n";
    }
    Figure f;
    f.title = "Sedimenting cylinder (rho_p/rho_f = 1.3, Re ~ 6): lateral position against distance fallen";
    f.xlabel = "x / d (from the left wall)";
    f.ylabel = "distance fallen / d";
    f.key = "top right";
    f.preamble = {"set datafile separator ','"};
    f.series.push_back({"feng_sedimentation.dat", "2:3", "W = 1.5 d", "lines lw 2", "index 0"});
    f.series.push_back({"feng_sedimentation.dat", "(0.75):3", "centreline W = 1.5 d", "lines dt 2 lc rgb 'gray'", "index 0"});
    if (runs.size() > 1) {
      f.series.push_back({"feng_sedimentation.dat", "2:3", "W = 4 d", "lines lw 2", "index 1"});
      f.series.push_back({"feng_sedimentation.dat", "(2.0):3", "centreline W = 4 d", "lines dt 3 lc rgb 'gray'", "index 1"});
    }
    res.figures.push_back(draw_figure(ctx, "feng_sedimentation.dat", dat, "feng_sedimentation.png", f,
                                      "Trajectory of the disc as in the paper's Fig. 3 (lab frame)."));
  }
  return res;
}

const CheckRegistration kCfdFengSedimentation{{
    .name = "cfd-feng-sedimentation",
    .title = "Cylinder sedimenting in a vertical channel: centreline migration, free against held drag, terminal Re against 6.28 (DLM, moving domain)",
    .run = check_cfd_feng_sedimentation,
    .cost_s = 30,
    .area = Area::cfd_core,
}};

}  // namespace bouncekit::verify
