// Check `cfd-vortex-falling` (paper §5.4, Figs. 25-26): a heavy sphere
// (rho_p / rho_f = 8.342, our choice: steel in oil as §5.3) released on the
// axis 5 d above a wall at Re 510, falling under gravity to the contact at
// h_min (Re 865 there in the paper), where its velocity jumps to -e_dc times
// the approach velocity (§4); axisymmetric. It runs
// verify/cases/vortex-falling.toml (d = g = rho_f = 1, tau' = sqrt(d/g) = 1;
// the file's header gives nu and how it was calibrated) for e_dc = 0, 0.5
// and 1 through run_case and takes the vorticity (cfd::vorticity) through
// RunOptions::on_step before the contact (the first step with gap <= d/2:
// the paper's frame (a) gives no time) and at the paper's frame times after
// it, t - t_c = 0.76, 1.56, 2.36, 3.16, 3.39 (Fig. 25), 4.76, 5.56 tau' (Fig. 26).
// The frames go to VTK (ParaView) and to two gnuplot figures like Figs. 25
// and 26 (left halves e_dc = 0, right halves 0.5 or 1).
// One approach, stopped at a gap of 0.25 d after frame (a), and the three
// e_dc runs branched from its checkpoint (RunOptions::branch_from).
// Items:
//   - reported: Re at the contact (from contacts.csv, w_pre) beside the
//     paper's 865 (nu was calibrated to give it: an input);
//   - invariants of the collision strategy: the contact caught within 1% of
//     h_min, e_dc = 0 at rest at h_min after it, the jump V+ = -e_dc V-
//     (eq 4.8, a wall), the rebound below its drag-free height;
//   - validation against the paper's statements (§5.4): the secondary vortex
//     ring forms after the contact (circulation of the sign opposite to the
//     wake's in a shell round the sphere, more than before the contact), for
//     each e_dc; and at 1.56 tau' it is larger for e_dc = 1 than for e_dc = 0
//     and 0.5 (Fig. 26's text, against both halves of Fig. 25);
//   - --full: d/h 16 beside the quick d/h 8, the grid change of the key
//     values (reported). The rings are not grid-converged at d/h 8 (+14% to
//     +40% from d/h 8 to 16), which is why their items are ratios.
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

constexpr int kFileGrid = 8;         // d/h of the case file (the quick grid)
constexpr double kFileFine = 0.125;  // its smallest cell (= 1/8 d)
constexpr double kFileDt = 0.01;
constexpr double kReContact = 865;   // the paper: Re at the collision
constexpr double kHminOverD = 9.8e-4;  // Figs. 25-26: h_min = 9.8 um, d taken as 1 cm
constexpr double kBeforeGap = 0.5;     // [d] frame (a): the first step with the gap at most this
// [d] where the e_dc runs branch: below frame (a), above 4 dt V (0.1 d at d/h 8) + h_min (run.cpp's reach)
constexpr double kBranchGap = 0.25;
// The paper's frame times after the contact [tau']: Fig. 25 (b)-(f) and Fig. 26 (b)-(e), then 26 (f)-(g).
constexpr double kAfter[] = {0.76, 1.56, 2.36, 3.16, 3.39, 4.76, 5.56};
constexpr double kLastFig25 = 3.39;
constexpr double kShell = 0.5;  // [d] the shell round the sphere where the secondary ring is measured
constexpr double kWallBand = 0.1;  // [d] excluded above the wall (its own boundary layer, of the secondary's sign)

struct FallRun {
  int per_d = 0;
  double e_dc = 0, dt = 0, seconds = 0, nu = 0, u0 = 0, h_min = 0, tau = 1;
  VortexGeometry geo;
  double t_c = NAN;  // the first step at the gap h_min (on_step), checked against contacts.csv
  double t_start = NAN, gap_c = NAN, w_pre = NAN, w_jump = NAN;  // the first contact (contacts.csv)
  std::size_t contacts = 0;
  double active_at_end = NAN;  // the first contact still active at t_end (1) or not (0)
  double rho_ratio = 0;        // rho_p / rho_f
  std::vector<double> t, z, u, gap;
  std::vector<VortexFrame> frames;  // [0] before the contact, then the kAfter ones the run reached
  double d() const { return 2 * geo.a; }
  double v_c() const { return -w_pre; }  // the approach speed: w = n.(0 - U) with n = -z
  double re_c() const { return v_c() * d() / nu; }
};

std::string e_name(double e_dc) { return "e_dc_" + fmt_g(e_dc); }

// The case with d/h = per_d (dt scaled with h) and e_dc, to t_end (NaN: the file's).
cfd::CfdCase load_fall(int per_d, double e_dc, double t_end, const fs::path& dir) {
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "vortex-falling.toml";
  CaseVariant v;
  v.scale_grid_and_step(kFileFine, kFileDt, double(kFileGrid) / per_d).until(t_end);
  v.set("collision.e_dc", as_written(e_dc, 8));
  // The check writes VTK at the frame times itself; the file's every-tau' fields are for `bouncekit cfd`.
  v.set("output.vtk", 0);
  cfd::CfdCase c = v.load(file, dir);
  if (c.particles.size() != 1 || c.particles[0].motion != cfd::Motion::free || !(c.particles[0].u1 < 0) ||
      !c.simple.collision.enabled || !(c.gravity1 < 0))
    throw InputError(file.string() + ": the check needs one free sphere released towards the wall z = 0, gravity "
                                     "along -z and [collision]");
  return c;
}

// The approach, the same for every e_dc: run to a gap of kBranchGap d (after
// frame (a)), its end checkpoint the branch point of the three e_dc runs.
struct Approach {
  fs::path checkpoint;
  VortexFrame before;
  double seconds = 0;
};
Approach run_approach(int per_d, const fs::path& dir) {
  cfd::CfdCase c = load_fall(per_d, 0.0, NAN, dir);
  c.every_checkpoint = 1'000'000'000;  // written once, at the end
  const double d = 2 * c.particles[0].radius;
  cfd::VtkSeries series(dir / "frames", "falling_approach");
  std::optional<VortexFrame> before;
  cfd::RunOptions o;
  o.out = dir / "run";
  o.quiet = true;
  o.on_step = [&](const cfd::StepView& s) {
    if (!before && s.particles[0].gap <= kBeforeGap * d) before = take_frame(s, NAN, &series);
  };
  o.stop_after = [&](const cfd::StepView& s) { return s.particles[0].gap <= kBranchGap * d; };
  fs::remove_all(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  cfd::run_case(c, o);
  Approach a;
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!before || !fs::exists(o.out / "checkpoint.bkc"))
    throw NumericalError("cfd-vortex-falling, d/h " + std::to_string(per_d) +
                         ": the sphere did not come within " + fmt_g(kBranchGap) + " d of the wall by t = " +
                         fmt_g(c.t_end));
  a.before = *before;
  a.checkpoint = o.out / "checkpoint.bkc";
  return a;
}

// The run with e_dc branched from the approach, to t_end (NaN: the file's);
// frames as above, written as VTK into dir/frames.
FallRun run_fall(int per_d, double e_dc, double t_end, const Approach& ap, const fs::path& dir) {
  const cfd::CfdCase c = load_fall(per_d, e_dc, t_end, dir);
  FallRun r;
  r.per_d = per_d;
  r.e_dc = c.simple.collision.e_dc;
  r.dt = *c.dt;
  r.nu = c.viscosity / c.density;
  r.u0 = -c.particles[0].u1;
  r.rho_ratio = c.particles[0].density / c.density;
  r.h_min = c.simple.collision.h_min;
  r.geo.a = c.particles[0].radius;
  r.geo.zf = c.grid.x().face;
  r.geo.rf = c.grid.y().face;
  r.tau = std::sqrt(r.d() / -c.gravity1);
  r.frames.push_back(ap.before);
  cfd::VtkSeries series(dir / "frames", "falling_" + e_name(e_dc));
  std::size_t next = 0;  // the next of kAfter
  cfd::RunOptions o;
  o.out = dir / "run";
  o.quiet = true;
  o.branch_from = ap.checkpoint;
  o.on_step = [&](const cfd::StepView& s) {
    const cfd::ParticleState& p = s.particles[0];
    if (std::isnan(r.t_c) && p.gap <= 1.5 * r.h_min) r.t_c = s.state.t;  // the catch window is 1%
    if (std::isnan(r.t_c) || next == std::size(kAfter) ||
        s.state.t < r.t_c + kAfter[next] * r.tau - 1e-9 * r.dt)
      return;
    r.frames.push_back(take_frame(s, kAfter[next++], &series));
  };
  fs::remove_all(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  cfd::run_case(c, o);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (std::isnan(r.t_c))
    throw NumericalError("cfd-vortex-falling, " + e_name(e_dc) + ", d/h " + std::to_string(per_d) +
                         ": the sphere did not reach the wall by t = " + fmt_g(c.t_end));
  r.frames[0].k = (r.frames[0].t - r.t_c) / r.tau;
  auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
  r.t = ts.at("t");
  r.z = ts.at("p1_z");
  r.u = ts.at("p1_u");
  r.gap = ts.at("p1_gap");
  const FirstContact fc = read_first_contact(dir / "run");
  r.contacts = fc.count;
  if (r.contacts == 0)
    throw NumericalError("cfd-vortex-falling, " + e_name(e_dc) + ": the gap reached h_min at t = " + fmt_g(r.t_c) +
                         " but contacts.csv lists no contact");
  r.t_start = fc.t_start;
  r.gap_c = fc.gap;
  r.w_pre = fc.w_pre;
  r.w_jump = fc.w_jump;
  r.active_at_end = fc.active;
  return r;
}

const VortexFrame* frame(const FallRun& r, double k) {
  for (const VortexFrame& f : r.frames)
    if (std::abs(f.k - k) < 1e-9) return &f;
  return nullptr;
}

// Circulation of sign s in the shell within kShell d of the sphere's surface,
// above the wall's band, in units of U0 d.
double shell_circulation(const FallRun& r, const VortexFrame& f, double s) {
  const double d = r.d();
  const Blob b = blob(r.geo, f, s, [&](double z, double rr) {
    const double dist = std::hypot(z - f.zc, rr);
    return z > kWallBand * d && dist > r.geo.a && dist < r.geo.a + kShell * d;
  });
  return b.circulation / (r.u0 * d);
}

// After the contact: the largest gap and |U|.
struct After {
  double max_gap = 0, max_speed = 0, u_first = NAN;
};
After after_contact(const FallRun& r) {
  After a;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] > r.t_c + 1e-9 * r.dt) {
      if (std::isnan(a.u_first)) a.u_first = r.u[k];
      a.max_gap = std::max(a.max_gap, r.gap[k]);
      a.max_speed = std::max(a.max_speed, std::abs(r.u[k]));
    }
  return a;
}

// Fig. 25 or 26 as one gnuplot figure: a panel per frame time, e_dc = 0 on
// the left half (r < 0), the other run on the right.
FigureRef draw_pair(const CheckContext& ctx, const std::string& stem, const std::string& title, const FallRun& left,
                    const FallRun& right, const std::vector<double>& times, double clip) {
  const std::string gp_title = "Sphere falling onto a wall, Re 865, e_{dc} 0 (left) | " + fmt_g(right.e_dc) +
                               " (right): paper Fig. " + (right.e_dc == 0.5 ? "25" : "26");
  const double z_hi = 5.0, r_hi = 2.5;  // [d]
  std::string dat = "# bouncekit verify cfd-vortex-falling: r/d, z/d, omega tau' per cell (d/h = " +
                    std::to_string(right.per_d) + "); per panel two blocks: e_dc = 0 (r < 0), e_dc = " +
                    fmt_g(right.e_dc) + " (r > 0)\n";
  std::string outline = "# the sphere's outline per block: r/d, z/d\n";
  const std::string gpname = stem + ".gp", datname = stem + ".dat", olname = stem + "_outline.dat";
  std::string panels;
  int block = 0;
  for (double k : times) {
    const VortexFrame* fl = std::isnan(k) ? &left.frames.front() : frame(left, k);
    const VortexFrame* fr = std::isnan(k) ? &right.frames.front() : frame(right, k);
    if (!fl || !fr) continue;
    dat += contour_block(left.geo, *fl, left.tau, r_hi, z_hi, true) +
           contour_block(right.geo, *fr, right.tau, r_hi, z_hi, false);
    outline += outline_block(left.geo, *fl, true) + outline_block(right.geo, *fr, false);
    // gnuplot titles: no primes (the strings are single-quoted); tau' = (d/g)^{1/2}.
    const std::string when = std::isnan(k) ? "before the contact, t - t_c = " + fmt_g(fl->k, 2) + " (d/g)^{1/2}"
                                           : "t - t_c = " + fmt_g(k) + " (d/g)^{1/2}";
    panels += "set title '" + when + "'\n" + contour_splot(datname, olname, {block, block + 1}, clip);
    block += 2;
  }
  const fs::path dir = ctx.figure_dir();
  ensure_directory(dir);
  write_file_atomic(dir / datname, dat);
  write_file_atomic(dir / olname, outline);
  const int n = block / 2, cols = 4, rows = (n + cols - 1) / cols;
  const std::string gp = "# bouncekit verify cfd-vortex-falling: " + title + " (data written by the check)\n" +
                         contour_preamble(stem + ".png", "1600," + std::to_string(520 * rows), clip, -r_hi, r_hi,
                                          z_hi, "{/Symbol w} (d/g)^{1/2}") +
                         "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) + " title '" +
                         gp_title + ", d/h = " + std::to_string(right.per_d) + "'\n" + panels + "unset multiplot\n";
  write_file_atomic(dir / gpname, gp);
  const PlotResult p = run_gnuplot(dir / gpname);
  return {fs::relative(dir / (stem + ".png"), ctx.report_dir).string(),
          title + ": vorticity omega tau' (red > 0: the secondary's sign; blue: the wake's), clipped at +-" +
              fmt_g(clip) + "; left half e_dc = 0, right half e_dc = " + fmt_g(right.e_dc) + "; the sphere in black.",
          p.made, p.message};
}

// The three runs on one grid: e_dc = 0 to the file's t_end (5.56 tau' after
// its contact), then 0.5 and 1 only as far as their figure needs.
struct FallSet {
  Approach approach;
  FallRun e0, e05, e1;
};
FallSet run_set(int per_d, const fs::path& base) {
  const fs::path dir = base / ("d_over_h_" + std::to_string(per_d));
  FallSet s;
  s.approach = run_approach(per_d, dir / "approach");
  s.e0 = run_fall(per_d, 0.0, NAN, s.approach, dir / e_name(0.0));
  const double margin = 2 * s.e0.dt;
  s.e05 = run_fall(per_d, 0.5, s.e0.t_c + kLastFig25 * s.e0.tau + margin, s.approach, dir / e_name(0.5));
  s.e1 = run_fall(per_d, 1.0, s.e0.t_c + std::end(kAfter)[-1] * s.e0.tau + margin, s.approach, dir / e_name(1.0));
  return s;
}

}  // namespace

CheckResult check_cfd_vortex_falling(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-vortex-falling");
  const FallSet quick = run_set(kFileGrid, base);
  std::optional<FallSet> fine;
  if (ctx.full) fine = run_set(2 * kFileGrid, base);
  const FallSet& main = fine ? *fine : quick;

  CheckResult res;
  res.run_dir = (base / ("d_over_h_" + std::to_string(main.e0.per_d)) / e_name(0.0) / "run").string();
  const FallRun& r0 = main.e0;
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "Sphere (rho_p/rho_f 8.342, our choice) falling under gravity from 5 d onto a wall, Re 510 at the "
                "release, contact at h_min = 9.8e-4 d with e_dc 0, 0.5, 1, axisymmetric (paper §5.4, Figs. 25-26); "
                "d = g = rho_f = 1, nu = %.6g (1/%.4g), U0 = %.6g. d/h = %d, dt %g: approach %.1f s, then e_dc 0 / "
                "0.5 / 1 branched from it %.1f + %.1f + %.1f s.",
                r0.nu, 1 / r0.nu, r0.u0, r0.per_d, r0.dt, main.approach.seconds, main.e0.seconds, main.e05.seconds,
                main.e1.seconds);
  res.summary = buf;
  if (fine) {
    std::snprintf(buf, sizeof buf, " d/h = %d, dt %g: %.1f + %.1f + %.1f + %.1f s.", quick.e0.per_d, quick.e0.dt,
                  quick.approach.seconds, quick.e0.seconds, quick.e05.seconds, quick.e1.seconds);
    res.summary += buf;
  }

  // Re at the contact: an input. nu was calibrated once on d/h 16 (the case
  // file's header) to give the paper's 865, so it is reported, not judged.
  res.items.push_back({.name = "Re at the contact, V- d / nu (d/h " + std::to_string(r0.per_d) + ")",
                       .measured = r0.re_c(),
                       .expected = kReContact,
                       .note = "an input: nu was calibrated on d/h 16 to give the paper's 865"});
  std::vector<double> secondary_156;  // per e_dc: the secondary circulation at 1.56 tau'
  for (const FallRun* r : {&main.e0, &main.e05, &main.e1}) {
    const std::string e = "e_dc " + fmt_g(r->e_dc) + ": ";
    const After a = after_contact(*r);
    res.items.push_back({.name = e + "|gap when caught - h_min| / h_min",
                         .kind = Kind::invariant,
                         .measured = std::abs(r->gap_c / r->d() - kHminOverD) / kHminOverD,
                         .expected = 0.01,
                         .compare = Compare::below,
                         .source = "the issue's catch window, 1% of h_min (measured 0.48% at d/h 8, 0.87% at d/h 16)"});
    res.items.push_back({.name = e + "contact time - e_dc 0's, in tau'",
                         .kind = Kind::invariant,
                         .measured = (r->t_start - r0.t_start) / r0.tau,
                         .expected = 0,
                         .source = "one approach, branched (bit-identical to a run from the start: unit.cfd_collision)"});
    res.items.push_back({.name = e + "contact step seen by the frames - contacts.csv t_start",
                         .kind = Kind::invariant,
                         .measured = r->t_c - r->t_start,
                         .expected = 0,
                         .source = "the frames are timed from the solver's own contact: the same step"});
    if (r->e_dc == 0) {
      // Fig. 25/26 left halves: the sphere stays on the wall.
      res.items.push_back({.name = e + "contacts, and still active at the end",
                           .kind = Kind::invariant,
                           .measured = double(r->contacts) + r->active_at_end,
                           .expected = 2,
                           .source = "one contact (1) that lasts to t_end (+1): no rebound"});
      res.items.push_back({.name = e + "largest gap after the contact - gap caught, / d",
                           .kind = Kind::invariant,
                           .measured = (a.max_gap - r->gap_c) / r->d(),
                           .expected = 0,
                           .tolerance = 1e-12,
                           .source = "it stays at h_min: round-off (measured 0)"});
      res.items.push_back({.name = e + "largest |U| after the contact / V-",
                           .kind = Kind::invariant,
                           .measured = a.max_speed / r->v_c(),
                           .expected = 0,
                           .tolerance = 1e-12,
                           .source = "at rest: round-off (measured 9e-20)"});
    } else {
      res.items.push_back({.name = e + "jump / (-e_dc V-) - 1",
                           .kind = Kind::invariant,
                           .measured = r->w_jump / (r->e_dc * r->v_c()) - 1,
                           .expected = 0,
                           .tolerance = 1e-12,
                           .source = "eq 4.8 for a wall, V+ = -e_dc V-: round-off"});
      res.items.push_back({.name = e + "U after the contact step / (e_dc V-) - 1",
                           .kind = Kind::invariant,
                           .measured = a.u_first / (r->e_dc * r->v_c()) - 1,
                           .expected = 0,
                           .tolerance = 1e-12,
                           .source = "the sphere leaves the wall upwards at e_dc V-: round-off"});
      // Then it rises: the height reached against the drag-free one,
      // (e_dc V-)^2 / (2 g'), g' = (rho_p - rho_f) g / (rho_p + rho_f / 2).
      const double gp = (r->rho_ratio - 1) / (r->rho_ratio + 0.5) / (r->tau * r->tau / r->d());
      const double ballistic = std::pow(r->e_dc * r->v_c(), 2) / (2 * gp);
      const double rise = (a.max_gap - r->gap_c) / ballistic;
      res.items.push_back({.name = e + "rebound height / drag-free (e_dc V-)^2 / (2 g')",
                           .measured = rise,
                           .note = "the drag's share of the rebound (no reference value)"});
      res.items.push_back({.name = e + "the same, at most 1",
                           .kind = Kind::invariant,
                           .measured = rise,
                           .expected = 1,
                           .compare = Compare::below,
                           .source = "drag only takes energy away (the drag-free height is reached only in vacuum)"});
      res.items.push_back({.name = e + "rebound height / d",
                           .measured = (a.max_gap - r->gap_c) / r->d(),
                           .note = "the largest gap after the first contact"});
    }
    const std::size_t want = r->e_dc == 0.5 ? 6 : 8;  // Fig. 25 needs 3.39 tau', Fig. 26 5.56 tau' after the contact
    res.items.push_back({.name = e + "frames taken",
                         .kind = Kind::invariant,
                         .measured = double(r->frames.size()),
                         .expected = double(want),
                         .source = "before the contact and each of the paper's times this run reaches"});
    if (r->frames.size() != want) continue;
    const VortexFrame& before = r->frames.front();
    const double s = primary_sign(r->geo, before);
    res.items.push_back({.name = e + "sign of the primary (wake) vorticity",
                         .kind = Kind::invariant,
                         .measured = s,
                         .expected = -1,
                         .source = "omega = du_r/dz - du_z/dr of a sphere moving to -z: negative"});
    for (const VortexFrame& f : r->frames)
      res.items.push_back({.name = e + "t - t_c = " + fmt_g(f.k, 3) + " tau': secondary, primary circulation in the shell / U0 d",
                           .measured = shell_circulation(*r, f, -s),
                           .expected = shell_circulation(*r, f, s),
                           .note = "measured; expected column: the primary's. Sphere at z/d " + fmt_g(f.zc / r->d(), 4) +
                               ", U " + fmt_g(f.u / r->u0, 3) + " U0"});
    // The secondary ring forms after the contact (Figs. 25b, 26b): its
    // circulation round the sphere at 0.76 tau' over the same before the
    // contact exceeds 1 (the paper shows a ring that was not there).
    const double ratio = shell_circulation(*r, r->frames[1], -s) / shell_circulation(*r, before, -s);
    res.items.push_back({.name = e + "secondary circulation in the shell at 0.76 tau' / before the contact",
                         .kind = Kind::validation,
                         .measured = ratio,
                         .expected = 1,
                         .compare = Compare::above,
                         .source = "§5.4, Figs. 25b, 26b: the contact raises a secondary ring (the paper's statement)"});
    secondary_156.push_back(shell_circulation(*r, *frame(*r, 1.56), -s));
  }
  // Fig. 26's text: at 1.56 tau' (c) the secondary vortex for e_dc = 1 is
  // larger than in Fig. 25: the ratio exceeds 1.
  if (secondary_156.size() == 3) {
    res.items.push_back({.name = "secondary circulation at 1.56 tau': e_dc 1 / e_dc 0",
                         .kind = Kind::validation,
                         .measured = secondary_156[2] / secondary_156[0],
                         .expected = 1,
                         .compare = Compare::above,
                         .source = "§5.4, Fig. 26c against 25c (left): larger (the paper's statement)"});
    res.items.push_back({.name = "secondary circulation at 1.56 tau': e_dc 1 / e_dc 0.5",
                         .kind = Kind::validation,
                         .measured = secondary_156[2] / secondary_156[1],
                         .expected = 1,
                         .compare = Compare::above,
                         .source = "§5.4, Fig. 26c against 25c (right): larger (the paper's statement)"});
  }
  if (fine) {
    // The mesh dependence of the key values, d/h 8 -> 16 (reported).
    res.items.push_back({.name = "grid change of Re at the contact, d/h 8 -> 16",
                         .measured = fine->e0.re_c() / quick.e0.re_c() - 1,
                         .note = "measured +2.9% (2026-12-15)"});
    for (const auto& [q, f] : {std::pair{&quick.e05, &fine->e05}, std::pair{&quick.e1, &fine->e1}}) {
      const double hq = after_contact(*q).max_gap - q->gap_c, hf = after_contact(*f).max_gap - f->gap_c;
      res.items.push_back({.name = "grid change of the rebound height, e_dc " + fmt_g(q->e_dc) + ", d/h 8 -> 16",
                           .measured = hf / hq - 1,
                           .note = "measured +14%, +15% (e_dc 0.5, 1); d/h 16: " + fmt_g(hf / f->d(), 4) + " d"});
    }
    // The secondary's sign is +1 (the wake's is -1, an item above).
    for (const auto& [q, f] : {std::pair{&quick.e0, &fine->e0}, std::pair{&quick.e1, &fine->e1}}) {
      const VortexFrame *fq = frame(*q, 1.56), *ff = frame(*f, 1.56);
      if (!fq || !ff) continue;
      res.items.push_back({.name = "grid change of the secondary circulation at 1.56 tau', e_dc " + fmt_g(q->e_dc) +
                               ", d/h 8 -> 16",
                           .measured = shell_circulation(*f, *ff, 1) / shell_circulation(*q, *fq, 1) - 1,
                           .note = "measured +14%, +40% (e_dc 0, 1): the rings are not grid-converged at d/h 8; d/h 16: " +
                               fmt_g(shell_circulation(*f, *ff, 1), 4) + " U0 d"});
    }
  }
  res.notes.push_back("rho_p / rho_f = 8.342 (steel in oil, as §5.3) and d = 1 cm (for h_min) are our choices: the "
                      "paper gives neither. nu is set so that Re is 865 at the contact (case file header).");
  res.notes.push_back("Three full runs: the approach is identical for every e_dc (checked), but --resume refuses a "
                      "checkpoint of another physics hash and e_dc is in it, so it is not branched.");
  if (!ctx.report_dir.empty()) {
    const double clip = 20;
    res.figures.push_back(draw_pair(ctx, "vortex_falling_fig25",
                                    "Sphere falling onto a wall, Re 865, e_dc 0 | 0.5 (paper Fig. 25)", main.e0,
                                    main.e05, {NAN, 0.76, 1.56, 2.36, 3.16, 3.39}, clip));
    res.figures.push_back(draw_pair(ctx, "vortex_falling_fig26",
                                    "Sphere falling onto a wall, Re 865, e_dc 0 | 1 (paper Fig. 26)", main.e0, main.e1,
                                    {NAN, 0.76, 1.56, 2.36, 3.16, 4.76, 5.56}, clip));
  }
  return res;
}

const CheckRegistration kCfdVortexFalling{{
    .name = "cfd-vortex-falling",
    .title = "Sphere falling under gravity onto a wall, Re 865, e_dc 0, 0.5, 1: Re at the contact, the jump, the rebound, the secondary vortex ring (§5.4, Figs. 25-26)",
    .run = check_cfd_vortex_falling,
    .cost_s = 46,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
