// Check `cfd-vortex-eames-dalziel` (issue 4, case e; paper §5.4, Fig. 24): a
// sphere driven at constant speed U onto a wall at Re = U d / nu = 850, from
// L = 7.5 d, stopping when its gap is h_min (the contact with e_dc = 0),
// axisymmetric. The motion is prescribed (stop_time; the case file says why
// a free heavy sphere with [collision] is not used). It runs
// verify/cases/vortex-eames-dalziel.toml through run_case and takes the
// vorticity at the paper's frame times t - t_c = -tau', 0, tau', ..., 5 tau'
// (tau' = d / U) through RunOptions::on_step; the frames go to VTK (ParaView)
// and to one gnuplot figure like Fig. 24, with a streakline (dye released at
// the sphere's equator, vortex_frames.hpp). A second, coarser run to t_c gives
// the mesh dependence of the approach.
// Vorticity: omega = du_r/dz - du_z/dr (cfd::vorticity). The sphere moves
// towards -z, so its boundary layer and wake (the primary ring) have omega < 0;
// the sign is measured at -tau', not assumed. The secondary ring has the other sign.
// Items:
//   - invariants of the prescribed motion: the stop at the gap h_min = 9.2 um
//     (d = 1 cm) within 1% (the catch window), and the sphere stays there;
//   - validation against the paper's statements (§5.4, Fig. 24): the stop
//     raises a secondary vortex (opposite-sign circulation in a shell around
//     the sphere's upper half, at tau' after the stop against the same at
//     -tau'); the primary ring's core moves down and radially out along the
//     wall after the stop (Fig. 24 c-g);
//   - the wake's circulation at -tau' and 0 on two grids, d/h 12 -> 16
//     (quick) and 16 -> 32 (--full), within 5% (the mesh dependence; --full
//     also reports 24 -> 32). On --full the 16 -> 32 change is about 5%: the
//     boundary layer (d / Re^1/2 = d/29) is under-resolved at d/h 16, and the
//     three grids fit an order of about 0.5 (verify/accepted.toml).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/cfd/vtk.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"
#include "vortex_frames.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr int kFileGrid = 16;        // d/h of the case file
constexpr double kFileFine = 0.0625;  // its smallest cell (= 1/16 d)
constexpr double kFileDt = 0.0125;
constexpr int kFirstFrame = -1, kLastFrame = 5;  // Fig. 24 (a)-(g): t - t_c = k tau'
constexpr double kHminOverD = 9.2e-4;            // Fig. 24: h_min = 9.2 um, d taken as 1 cm
constexpr double kStreakR = 1.1;                 // [a] the streakline's release point, at the equator

// A frame at t - t_c = k tau' (k an integer here), taken at the first step at or after it.
using Frame = VortexFrame;

struct VortexRun {
  int per_d = 0;
  double dt = 0, seconds = 0;
  double u0 = 0, z0 = 0;
  double t_c = NAN, gap_c = NAN;  // the stop (stop_time) and the gap then
  VortexGeometry geo;
  std::vector<double> t, u, gap;
  std::vector<Frame> frames;
  double tau() const { return 2 * geo.a / u0; }
};

// Runs the case with d/h = per_d (dt scaled with h) to t_end (NaN: the
// file's), keeping the frames up to the last one before t_end; writes them as
// VTK into dir/frames if vtk.
VortexRun run_vortex(int per_d, double t_end, const fs::path& dir, bool vtk) {
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "vortex-eames-dalziel.toml";
  CaseVariant v;
  v.scale_grid_and_step(kFileFine, kFileDt, double(kFileGrid) / per_d).until(t_end);
  // The check writes VTK at the frame times itself; the file's every-d/U fields are for `bouncekit cfd`.
  v.set("output.vtk", 0);
  const cfd::CfdCase c = v.load(file, dir);
  if (c.particles.size() != 1 || c.particles[0].motion != cfd::Motion::prescribed || !(c.particles[0].u1 < 0) ||
      !std::isfinite(c.particles[0].stop_time))
    throw InputError(file.string() + ": the check needs one prescribed sphere moving towards -z with a stop_time");

  VortexRun r;
  r.per_d = per_d;
  r.dt = *c.dt;
  r.geo.a = c.particles[0].radius;
  r.u0 = -c.particles[0].u1;
  r.z0 = c.particles[0].c1;
  r.t_c = c.particles[0].stop_time;
  r.geo.zf = c.grid.x().face;
  r.geo.rf = c.grid.y().face;
  std::optional<cfd::VtkSeries> series;
  if (vtk) series.emplace(dir / "frames", "eames_dalziel");
  int next = kFirstFrame;
  // Dye released at the sphere's equator, 0.1 a outside its surface: the streakline of Fig. 24 (our choice of
  // the point; the paper does not say where its dye comes from).
  Streakline streak(c.boundary, 0.0, kStreakR * r.geo.a, 0.0);
  // Each frame at the first step at or after t_c + k tau' (a step ends on t_c).
  r.seconds = run_loaded_case(c, dir, [&](const cfd::StepView& s) {
    const cfd::ParticleState& p = s.particles[0];
    streak.advance(s);
    if (std::abs(s.state.t - r.t_c) < 1e-9 * r.dt) r.gap_c = p.gap;
    if (next > kLastFrame || s.state.t < r.t_c + next * r.tau() - 1e-9 * r.dt) return;
    r.frames.push_back(take_frame(s, next++, series ? &*series : nullptr));
    r.frames.back().streak = streak.points();
  });
  auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
  r.t = ts.at("t");
  r.u = ts.at("p1_u");
  r.gap = ts.at("p1_gap");
  return r;
}

const Frame* frame(const VortexRun& r, int k) {
  for (const Frame& f : r.frames)
    if (f.k == k) return &f;
  return nullptr;
}

// The shell around the sphere's upper half where Fig. 24(c) has the secondary
// ring: outside the sphere, within 0.5 d of its surface, above its equator.
auto upper_shell(const VortexRun& run, const Frame& f) {
  return [&run, zc = f.zc](double z, double r) {
    const double dist = std::hypot(z - zc, r);
    return z >= zc && dist > run.geo.a && dist < run.geo.a + 0.5 * 2 * run.geo.a;
  };
}

// The primary ring's core: its sign's extremum away from the surfaces, i.e.
// more than 0.1 d from the sphere and the wall (their boundary layers carry
// the largest |omega| on these grids, the cores the next).
Blob primary_core(const VortexRun& run, const Frame& f, double s) {
  const double band = 0.1 * 2 * run.geo.a;
  return blob(run.geo, f, s, [&](double z, double r) { return z > band && std::hypot(z - f.zc, r) > run.geo.a + band; });
}

// Fig. 24 as one gnuplot figure: a panel per frame, omega in the r-z plane
// near the wall, the sphere's outline.
FigureRef draw_frames(const CheckContext& ctx, const VortexRun& run, double clip) {
  const double z_hi = 4.5, r_hi = 3.0;  // [d]: the window of Fig. 24
  std::string dat = "# bouncekit verify cfd-vortex-eames-dalziel: r/d, z/d, omega d/U per cell (d/h = " +
                    std::to_string(run.per_d) + "); one block per frame t - t_c = k tau', k = -1..5\n";
  std::string outline = "# the sphere's outline per frame: r/d, z/d\n";
  std::string streak = "# the streakline per frame (dye released at the equator, r = 1.1 a): r/d, z/d\n";
  for (const Frame& f : run.frames) {
    dat += contour_block(run.geo, f, 2 * run.geo.a / run.u0, r_hi, z_hi, false);
    outline += outline_block(run.geo, f, false);
    streak += streak_block(run.geo, f, false);
  }
  const fs::path dir = ctx.figure_dir();
  ensure_directory(dir);
  write_file_atomic(dir / "vortex_eames_dalziel.dat", dat);
  write_file_atomic(dir / "vortex_eames_dalziel_outline.dat", outline);
  write_file_atomic(dir / "vortex_eames_dalziel_streak.dat", streak);
  std::string gp = "# bouncekit verify cfd-vortex-eames-dalziel: the paper's Fig. 24 (data written by the check)\n" +
                   contour_preamble("vortex_eames_dalziel.png", "1600,900", clip, 0, r_hi, z_hi, "{/Symbol w} d / U") +
                   "set multiplot layout 2,4 title 'Sphere stopping at a wall, Re 850 (paper Fig. 24): vorticity at t "
                   "- t_c = k d/U, d/h = " + std::to_string(run.per_d) + "'\n";
  for (std::size_t n = 0; n < run.frames.size(); ++n) {
    gp += "set title 't - t_c = " + fmt_g(run.frames[n].k) + " d/U'\n";
    gp += contour_splot("vortex_eames_dalziel.dat", "vortex_eames_dalziel_outline.dat", {int(n)}, clip,
                        "vortex_eames_dalziel_streak.dat");
  }
  gp += "unset multiplot\n";
  write_file_atomic(dir / "vortex_eames_dalziel.gp", gp);
  const PlotResult p = run_gnuplot(dir / "vortex_eames_dalziel.gp");
  return {fs::relative(dir / "vortex_eames_dalziel.png", ctx.report_dir).string(),
          "Vorticity omega d/U near the wall at the times of the paper's Fig. 24 (red: omega > 0, the secondary "
          "ring; blue: the wake's sign), clipped at +-" + fmt_g(clip) + "; the sphere in black; black dots: the "
          "streakline of dye released at the sphere's equator (r = 1.1 a).",
          p.made, p.message};
}

}  // namespace

CheckResult check_cfd_vortex_eames_dalziel(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-vortex-eames-dalziel");
  // The mesh dependence is judged between d/h 12 and 16 (quick) or 16 and 32
  // (--full: the pair the check was designed with); --full also reports the
  // change from d/h 24.
  const int fine_n = ctx.full ? 32 : 16, coarse_n = ctx.full ? 16 : 12;
  const VortexRun run = run_vortex(fine_n, NAN, base / ("d_over_h_" + std::to_string(fine_n)), true);
  // The coarser grids only to just past the contact (frames -1 and 0): the mesh dependence of the approach.
  auto approach = [&](int n) {
    return run_vortex(n, run.t_c + 0.1 * run.tau(), base / ("d_over_h_" + std::to_string(n)), false);
  };
  const VortexRun coarse = approach(coarse_n);
  const std::optional<VortexRun> middle = ctx.full ? std::optional<VortexRun>(approach(24)) : std::nullopt;

  CheckResult res;
  res.run_dir = (base / ("d_over_h_" + std::to_string(fine_n)) / "run").string();
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "Sphere at constant speed onto a wall, Re 850, from 7.5 d, stopping at the gap h_min (e_dc = 0), "
                "axisymmetric (paper §5.4, Fig. 24; Eames & Dalziel 2000). d/h = %d, dt %g: %.1f s; d/h = %d to "
                "the contact, dt %g: %.1f s.",
                run.per_d, run.dt, run.seconds, coarse.per_d, coarse.dt, coarse.seconds);
  res.summary = buf;
  const double u0 = run.u0;

  // The stop and after it.
  const double d = 2 * run.geo.a;
  double u_after = 0, moved_after = 0;
  for (std::size_t k = 0; k < run.t.size(); ++k)
    if (run.t[k] > run.t_c + 1e-9 * run.dt) {
      u_after = std::max(u_after, std::abs(run.u[k]) / u0);
      moved_after = std::max(moved_after, std::abs(run.gap[k] - run.gap_c) / d);
    }
  res.items.push_back({.name = "|gap at the stop - h_min| / h_min",
                       .kind = Kind::invariant,
                       .measured = std::abs(run.gap_c / d - kHminOverD) / kHminOverD,
                       .expected = 0.01,
                       .compare = Compare::below,
                       .source = "the issue's catch window, 1% of h_min: a step ends on stop_time"});
  res.items.push_back({.name = "max |U| / U0 after the stop",
                       .kind = Kind::invariant,
                       .measured = u_after,
                       .expected = 0,
                       .source = "at rest: exactly 0"});
  res.items.push_back({.name = "max |gap - gap at the stop| / d after it",
                       .kind = Kind::invariant,
                       .measured = moved_after,
                       .expected = 0,
                       .tolerance = 1e-12,
                       .source = "it stays at the wall: round-off"});
  res.items.push_back({.name = "frames taken (of 7)",
                       .kind = Kind::invariant,
                       .measured = double(run.frames.size()),
                       .expected = 7,
                       .source = "-tau' .. 5 tau' (Fig. 24 a-g)"});

  const Frame* before = frame(run, -1);
  if (!before || run.frames.size() != 7) {
    res.notes.push_back("frames missing: the run ended before 5 tau' after the contact");
    return res;
  }
  // The primary sign: that of the wake's circulation above the sphere's centre at -tau'.
  const double s = primary_sign(run.geo, *before);
  res.items.push_back({.name = "sign of the primary (wake) vorticity",
                       .kind = Kind::invariant,
                       .measured = s,
                       .expected = -1,
                       .source = "omega = du_r/dz - du_z/dr of a sphere moving to -z: negative"});

  // The secondary ring (Fig. 24 c): opposite-sign circulation in the shell
  // round the sphere's upper half, over the primary's there. Measured (quick,
  // d/h 16): 0.065 at -tau' (the rear separation of the moving sphere), 0.064
  // at 0, 0.40 at tau', 0.34 at 2 tau'.
  auto shell_ratio = [&](int k) {
    const Frame& f = *frame(run, k);
    const Blob sec = blob(run.geo, f, -s, upper_shell(run, f)), pri = blob(run.geo, f, s, upper_shell(run, f));
    res.items.push_back({.name = "k = " + fmt_g(k) + ": secondary, primary circulation in the upper shell / U d",
                         .measured = sec.circulation / (u0 * d),
                         .expected = pri.circulation / (u0 * d),
                         .note = "measured; expected column: the primary's"});
    res.items.push_back({.name = "k = " + fmt_g(k) + ": secondary peak omega d/U in the shell",
                         .measured = sec.peak * d / u0,
                         .note = "grid-dependent (a boundary layer): reported"});
    return sec.circulation / pri.circulation;
  };
  const double ratio_before = shell_ratio(-1);
  shell_ratio(0);
  const double ratio_after = shell_ratio(1);
  shell_ratio(2);
  res.items.push_back({.name = "secondary / primary circulation in the upper shell at tau'",
                       .measured = ratio_after,
                       .note = "no reference value: the next item judges its rise"});
  res.items.push_back({.name = "the same at tau' over at -tau'",
                       .kind = Kind::validation,
                       .measured = ratio_after / ratio_before,
                       .expected = 1,
                       .compare = Compare::above,
                       .source = "§5.4, Fig. 24(c): the stop raises a secondary ring that the approach does not have "
                                 "(the paper's statement: a rise)"});

  // The primary core's path after the stop (Fig. 24 d-g): down to the wall, then radially out.
  std::vector<Blob> core;
  for (const Frame& f : run.frames) {
    core.push_back(primary_core(run, f, s));
    res.items.push_back({.name = "k = " + fmt_g(f.k) + ": primary core z/d, r/d",
                         .measured = core.back().z / d,
                         .expected = core.back().r / d,
                         .note = "the extremum > 0.1 d from the sphere and wall; peak omega d/U " +
                             fmt_g(core.back().peak * d / u0, 4)});
  }
  // core[n] is frame k = n - 1.
  int back = 0;
  for (int n = 3; n <= 6; ++n) back += core[n].r < core[n - 1].r;
  res.items.push_back({.name = "primary core: frames (tau'..5 tau') where r decreases",
                       .kind = Kind::validation,
                       .measured = double(back),
                       .expected = 0,
                       .source = "§5.4, Fig. 24(d-g): the primary ring spreads out along the wall, never back",
                       .note = "positions on a cell-centre lattice, so steps of h"});
  res.items.push_back({.name = "primary core: r(5 tau') - r(tau'), in d",
                       .kind = Kind::validation,
                       .measured = (core[6].r - core[2].r) / d,
                       .expected = 0,
                       .compare = Compare::above,
                       .source = "§5.4, Fig. 24(d-g): the primary ring spreads out along the wall (the paper's statement)"});
  res.items.push_back({.name = "primary core: z(3 tau') - z(tau'), in d",
                       .kind = Kind::validation,
                       .measured = (core[4].z - core[2].z) / d,
                       .expected = 0,
                       .compare = Compare::below,
                       .source = "§5.4, Fig. 24(d): the primary ring moves down to the wall (the paper's statement)"});
  // The streakline against the vorticity: dye released at the equator rolls
  // up in the primary ring, so at 5 tau' its core is where the dye gathers.
  {
    const Frame& last = run.frames.back();
    std::size_t near = 0;
    for (const auto& x : last.streak) near += std::hypot(x[0] - core.back().z, x[1] - core.back().r) < 0.3 * d;
    res.items.push_back({.name = "k = " + fmt_g(last.k) + ": streakline dye within 0.3 d of the primary core, fraction",
                         .measured = last.streak.empty() ? 0.0 : double(near) / double(last.streak.size()),
                         .note = std::to_string(last.streak.size()) + " dye points in the domain (one released per step)"});
  }
  // Mesh dependence of the approach: the wake's circulation above the sphere's centre.
  auto wake = [&](const VortexRun& r, int k) {
    const Frame* f = frame(r, k);
    if (!f) throw NumericalError("cfd-vortex-eames-dalziel: frame " + fmt_g(k) + " missing (d/h " +
                                 std::to_string(r.per_d) + ")");
    return blob(r.geo, *f, s, [zc = f->zc](double z, double) { return z > zc; }).circulation;
  };
  for (int k : {-1, 0}) {
    const double gf = wake(run, k);
    res.items.push_back({.name = "k = " + fmt_g(k) + ": wake circulation, grid change d/h " +
                             std::to_string(coarse.per_d) + " -> " + std::to_string(run.per_d),
                         .kind = Kind::validation,
                         .measured = gf / wake(coarse, k) - 1,
                         .expected = 0,
                         .tolerance = 0.05,
                         .source = "grid study: the approach's wake independent of the mesh to 5% (three times the quick "
                                   "d/h 12 -> 16 change, fixed before --full was run)"});
    if (middle)
      res.items.push_back({.name = "k = " + fmt_g(k) + ": wake circulation, grid change d/h 24 -> " +
                               std::to_string(run.per_d),
                           .measured = gf / wake(*middle, k) - 1,
                           .note = "the two finest grids"});
  }
  res.notes.push_back("The sphere's motion is prescribed (stop_time), as Eames & Dalziel drove theirs; see the case "
                      "file. The streakline (Fig. 24's black line) is dye released every step 0.1 a outside the sphere's "
                      "equator (our choice: the paper does not say where its dye enters), advected with the probed "
                      "velocity (Heun).");
  if (!ctx.report_dir.empty()) res.figures.push_back(draw_frames(ctx, run, 10.0));
  return res;
}

const CheckRegistration kCfdVortexEamesDalziel{{
    .name = "cfd-vortex-eames-dalziel",
    .title = "Sphere at constant speed stopping at a wall, Re 850: the contact, the secondary vortex ring, the primary ring along the wall (§5.4, Fig. 24)",
    .run = check_cfd_vortex_eames_dalziel,
    .cost_s = 60,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
