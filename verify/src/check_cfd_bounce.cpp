// Check `cfd-sphere-wall-bounce` (issue 4, case d; paper §5.3, Fig. 12): a
// steel sphere (d = 0.3 cm, rho_p = 7.8) released from rest, its centre 0.6 cm
// above a glass wall in oil (rho_f = 0.935, mu = 0.1 P), axisymmetric, contact at
// h_min = 0.302 um with e_dc = 0.97 (the collision strategy of §4). It runs
// verify/cases/sphere-wall-bounce.toml through run_case on two grids, the
// case file's d/h = 16 and d/h = 32 (--full: 32 and 64), dt halved with h.
// Items, on every grid (invariants: the collision strategy guarantees them):
//   - the contact is caught within the window: |gap - h_min| <= 1% h_min (the issue);
//   - the gap never goes below h_min by more than the window (no overlap);
//   - the jump is -e_dc times the approach velocity (eq 4.8, a wall): round-off;
// on the finer grid, validation against the paper (§5.3):
//   - the approach Re = rho_f V d / mu against 62.7 and St = rho_p V d / (9 mu)
//     against 58, within 5% (the reading of printed values); V is the
//     largest approach speed;
//   - the velocity drop over the last part of the approach against the
//     paper's 5% (half a unit of the printed digit);
//   - eps = V(t_c + 1 ms) / V(t_c^-) against the paper's 0.5 at this h_min
//     (Fig. 13), within 10%.
// The film below a cell is not resolved on these grids (the paper's method,
// no film model), so the last two miss: accepted findings (verify/accepted.toml).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kReRef = 62.7, kStRef = 58.0, kEpsRef = 0.5, kDropRef = 0.05;

struct BounceRun {
  int per_d = 0;
  double dt = 0, h_min = 0, e_dc = 0, d = 0, rho_f = 0, rho_p = 0, mu = 0;
  double u_in = 0, h_rebound = NAN;  // the initial speed; the largest gap after the first contact
  double v_max = 0, v_c = 0, t_c = NAN, gap_c = NAN, w_jump = NAN, min_gap = NAN, eps_1ms = NAN, seconds = 0;
  std::size_t contacts = 0;
  std::vector<double> t, h, v;
};

// Runs verify/cases/<name>.toml with its grid refined from the file's d/h =
// per_d0 (smallest cell `fine0`, step dt0) to per_d (dt scaled with h).
BounceRun run_bounce(const std::string& name, double fine0, double dt0, int per_d0, int per_d, const fs::path& dir) {
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / (name + ".toml");
  const cfd::CfdCase c = CaseVariant{}.scale_grid_and_step(fine0, dt0, double(per_d0) / per_d).load(file, dir);
  const double seconds = run_loaded_case(c, dir);
  const fs::path out = dir / "run";
  BounceRun r;
  r.u_in = -c.particles.at(0).u1;
  r.seconds = seconds;
  r.per_d = per_d;
  r.dt = *c.dt;
  r.h_min = c.simple.collision.h_min;
  r.e_dc = c.simple.collision.e_dc;
  r.d = 2 * c.particles.at(0).radius;
  r.rho_f = c.density;
  r.rho_p = c.particles[0].density;
  r.mu = c.viscosity;
  auto ts = read_csv_columns(out / "timeseries.csv");
  r.t = ts.at("t");
  r.h = ts.at("p1_gap");
  r.v = ts.at("p1_u");
  r.min_gap = *std::min_element(r.h.begin(), r.h.end());
  const FirstContact fc = read_first_contact(out);
  r.contacts = fc.count;
  if (r.contacts > 0) {
    r.t_c = fc.t_start;
    r.gap_c = fc.gap;
    r.v_c = fc.approach_speed();
    r.w_jump = fc.w_jump;
    r.eps_1ms = interpolate_linear(r.t, r.v, r.t_c + 1e-3) / r.v_c;
  }
  for (std::size_t k = 0; k < r.t.size() && !(r.t[k] > r.t_c); ++k) r.v_max = std::max(r.v_max, -r.v[k]);
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] > r.t_c) r.h_rebound = std::isnan(r.h_rebound) ? r.h[k] : std::max(r.h_rebound, r.h[k]);
  return r;
}

// h(t) and V(t) of the runs, one data block each, in a two-panel figure (the paper's Fig. 12).
FigureRef draw_bounce_figure(const CheckContext& ctx, const std::string& stem, const std::string& title,
                             const std::vector<const BounceRun*>& runs, const std::string& caption) {
  std::vector<TimeSeriesRun> series;
  for (const BounceRun* r : runs) series.push_back({"CFD, d/h = " + std::to_string(r->per_d), r->t, {r->h, r->v}});
  return draw_time_series(ctx,
                          {.stem = stem,
                           .title = title,
                           .header = stem + ": t [s], h = gap [cm], V [cm/s]; one block per grid",
                           .xlabel = "t [s]",
                           .ylabels = {"h [cm]", "V [cm/s]"}},
                          series, caption);
}

}  // namespace

CheckResult check_cfd_sphere_wall_bounce(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-sphere-wall-bounce");
  const std::vector<int> grids = ctx.full ? std::vector<int>{32, 64} : std::vector<int>{16, 32};
  std::vector<BounceRun> runs;
  for (int n : grids)
    runs.push_back(run_bounce("sphere-wall-bounce", 0.01875, 2e-4, 16, n, base / ("d_over_h_" + std::to_string(n))));
  CheckResult res;
  res.run_dir = (base / ("d_over_h_" + std::to_string(grids.back())) / "run").string();
  res.summary = "Steel sphere (d = 0.3, rho_p = 7.8) released from rest in oil (rho_f = 0.935, mu = 0.1), "
                "axisymmetric, contact at h_min = 0.302 um, e_dc = 0.97 (paper §5.3, Fig. 12); centre released 0.6 cm "
                "above the wall.";
  for (const BounceRun& r : runs) {
    const std::string g = "d/h " + std::to_string(r.per_d) + ": ";
    char buf[200];
    std::snprintf(buf, sizeof buf, " d/h = %d: dt %g, %.1f s.", r.per_d, r.dt, r.seconds);
    res.summary += buf;
    res.items.push_back({.name = g + "contacts",
                         .kind = Kind::invariant,
                         .measured = double(r.contacts),
                         .expected = 1,
                         .compare = Compare::above,
                         .source = "the bounce (and later ones; the items below are the first's)"});
    res.items.push_back({.name = g + "|gap when caught - h_min| / h_min",
                         .kind = Kind::invariant,
                         .measured = std::abs(r.gap_c - r.h_min) / r.h_min,
                         .expected = 0.01,
                         .compare = Compare::below,
                         .source = "contacts are registered only within 1% of h_min (the catch window, issue 4)"});
    res.items.push_back({.name = g + "smallest gap / h_min",
                         .kind = Kind::invariant,
                         .measured = r.min_gap / r.h_min,
                         .expected = 0.99,
                         .compare = Compare::above,
                         .source = "never below the window: no overlap"});
    res.items.push_back({.name = g + "jump / (-e_dc V-) - 1",
                         .kind = Kind::invariant,
                         .measured = r.w_jump / (r.e_dc * r.v_c) - 1,
                         .expected = 0,
                         .tolerance = 1e-12,
                         .source = "the code sets V+ = -e_dc V- (eq 4.8 for a wall) and writes it: round-off"});
    if (&r == &runs.back()) continue;  // the finer grid's are judged below
    res.items.push_back({.name = g + "velocity drop before contact (V_max - V_c) / V_max",
                         .measured = (r.v_max - r.v_c) / r.v_max,
                         .expected = kDropRef,
                         .note = "the coarser grid"});
    res.items.push_back({.name = g + "eps = V(t_c + 1 ms) / V(t_c-)",
                         .measured = r.eps_1ms,
                         .expected = kEpsRef,
                         .note = "the coarser grid"});
  }
  const BounceRun& fine = runs.back();
  const BounceRun& coarse = runs.front();
  const double re = fine.rho_f * fine.v_max * fine.d / fine.mu, st = fine.rho_p * fine.v_max * fine.d / (9 * fine.mu);
  const std::string at = "d/h " + std::to_string(fine.per_d) + ": ";
  res.items.push_back({.name = at + "velocity drop before contact (V_max - V_c) / V_max",
                       .kind = Kind::validation,
                       .measured = (fine.v_max - fine.v_c) / fine.v_max,
                       .expected = kDropRef,
                       .tolerance = 0.005,
                       .source = "the paper's 5% decrease before the rebound (§5.3); half a unit of its printed digit"});
  res.items.push_back({.name = at + "eps = V(t_c + 1 ms) / V(t_c-)",
                       .kind = Kind::validation,
                       .measured = fine.eps_1ms,
                       .expected = kEpsRef,
                       .tolerance = 0.10,
                       .compare = Compare::rel,
                       .source = "the paper's 0.5 at this h_min (§5.3, Fig. 13); 10%: a value read off its figure"});
  res.items.push_back({.name = "grid change of the approach speed, d/h " + std::to_string(coarse.per_d) + " -> " +
                           std::to_string(fine.per_d),
                       .measured = fine.v_max / coarse.v_max - 1,
                       .note = "the mesh dependence"});
  res.items.push_back({.name = "approach Re = rho_f V d / mu, d/h " + std::to_string(fine.per_d),
                       .kind = Kind::validation,
                       .measured = re,
                       .expected = kReRef,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "the paper's 62.7 (§5.3); 5%: the reading of a printed value"});
  res.items.push_back({.name = "impact St = rho_p V d / (9 mu), d/h " + std::to_string(fine.per_d),
                       .kind = Kind::validation,
                       .measured = st,
                       .expected = kStRef,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "the paper's 58 (§5.3); 5%: the reading of a printed value"});
  res.notes.push_back("The DLM does not resolve the film below a cell, and with [collision] a wall's first cell layer "
                      "stays fluid along the wall (cfd particles.cpp), so these grids give the dry jump and the "
                      "fluid's deceleration after it, not the lubrication before it.");
  if (!ctx.report_dir.empty()) {
    std::vector<const BounceRun*> rs;
    for (const BounceRun& r : runs) rs.push_back(&r);
    res.figures.push_back(draw_bounce_figure(ctx, "sphere_wall_bounce",
                                             "Steel sphere bouncing on a wall in oil (paper Fig. 12): gap and velocity",
                                             rs, "Gap h(t) and velocity V(t) of the sphere, as in the paper's Fig. 12."));
  }
  return res;
}

const CheckRegistration kCfdSphereWallBounce{{
    .name = "cfd-sphere-wall-bounce",
    .title = "Steel sphere bouncing on a wall in oil: contact caught at h_min, the jump, approach Re and St against the paper (§4, §5.3, Fig. 12)",
    .run = check_cfd_sphere_wall_bounce,
    .cost_s = 25,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
