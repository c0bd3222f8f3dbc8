#include "bouncekit/cfd/run.hpp"

#include "bouncekit/cfd/film_calibration.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/moving_frame.hpp"
#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/cfd/vtk.hpp"
#include "bouncekit/checkpoint.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/progress.hpp"
#include "bouncekit/reduced/bounce_measures.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::cfd {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void TimeSeries::add_columns(const std::vector<std::string>& names) {
  const std::size_t old = columns_.size(), n = rows();
  std::vector<double> d;
  d.reserve(n * (old + names.size()));
  for (std::size_t r = 0; r < n; ++r) {
    d.insert(d.end(), data_.begin() + long(r * old), data_.begin() + long((r + 1) * old));
    d.insert(d.end(), names.size(), std::numeric_limits<double>::quiet_NaN());
  }
  data_ = std::move(d);
  columns_.insert(columns_.end(), names.begin(), names.end());
}

void TimeSeries::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) throw std::logic_error("TimeSeries: row of the wrong length");
  data_.insert(data_.end(), values.begin(), values.end());
}

void TimeSeries::restore(std::vector<double> data) {
  if (data.size() % columns_.size() != 0) throw InputError("checkpoint: time series of the wrong shape");
  data_ = std::move(data);
}

void TimeSeries::write(const fs::path& file, const std::vector<std::string>& comments) const {
  AtomicFile f(file);
  auto& o = f.stream();
  for (const auto& c : comments) o << "# " << c << "\n";
  for (std::size_t k = 0; k < columns_.size(); ++k) o << (k ? "," : "") << columns_[k];
  o << "\n";
  char b[40];
  const std::size_t nc = columns_.size();
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t k = 0; k < nc; ++k) {
      std::snprintf(b, sizeof b, "%.17g", data_[r * nc + k]);
      o << (k ? "," : "") << b;
    }
    o << "\n";
  }
  f.commit();
}

namespace {

// The most numbers the in-memory time series may hold (1.6 GB).
constexpr double kMaxSeriesValues = 2e8;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A particle's dynamic state in a checkpoint.
constexpr std::size_t kParticleFields = kParticleCheckpointFields;
void pack(const ParticleState& p, double* a) {
  const double v[kParticleFields] = {p.c1, p.c2, p.angle, p.u1, p.u2, p.omega, p.f1, p.f2,
                                     p.torque, p.hold1, p.hold2, p.hold_torque, p.gap};
  std::copy(v, v + kParticleFields, a);
}
void unpack(const double* a, ParticleState& p) {
  double* v[kParticleFields] = {&p.c1, &p.c2, &p.angle, &p.u1, &p.u2, &p.omega, &p.f1, &p.f2,
                                &p.torque, &p.hold1, &p.hold2, &p.hold_torque, &p.gap};
  for (std::size_t n = 0; n < kParticleFields; ++n) *v[n] = a[n];
}

// Accumulated over the whole run (kept in the checkpoint, so a resumed run's summary covers it all).
struct Totals {
  long outer = 0, unconverged = 0;
  long sweeps = 0;  // ADI sweeps of the momentum predictor, u and v
  double max_continuity = 0, continuity = 0, rate = 0, last_dt = 0;
  double outer_change = 0;  // the last outer iteration's velocity change / U_ref
  double s_momentum = 0, s_pressure = 0, s_rigidity = 0, s_mix = 0, s_io = 0, s_step = 0;
  bool converged = false;
  // Over every step so far: the smallest gap and the largest particle speed
  // (whether a run may branch with another h_min, RunOptions::branch_from).
  double min_gap = std::numeric_limits<double>::infinity(), max_speed = 0;
};

// The checkpoint entries of Totals: one table drives both save and restore
// (the file's entries are sorted by name, so its bytes do not depend on the
// order here). Optional: added after the first checkpoints were written; a
// file without it (an older bouncekit) keeps the default on restore.
struct TotalsEntry {
  const char* name;
  double Totals::*real = nullptr;
  long Totals::*integer = nullptr;
  bool optional = false;
};
constexpr TotalsEntry kTotalsEntries[] = {
    {"dt", &Totals::last_dt},
    {"outer_total", nullptr, &Totals::outer},
    {"unconverged_steps", nullptr, &Totals::unconverged},
    {"sweeps_total", nullptr, &Totals::sweeps, true},
    {"max_continuity", &Totals::max_continuity},
    {"continuity", &Totals::continuity},
    {"rate", &Totals::rate},
    {"seconds_momentum", &Totals::s_momentum},
    {"seconds_pressure", &Totals::s_pressure},
    {"seconds_rigidity", &Totals::s_rigidity},
    {"seconds_mix", &Totals::s_mix, nullptr, true},
    {"seconds_io", &Totals::s_io},
    {"seconds_step", &Totals::s_step},
    {"min_gap", &Totals::min_gap, nullptr, true},
    {"max_speed", &Totals::max_speed, nullptr, true},
};

void save_totals(const Totals& t, Checkpoint& k) {
  for (const TotalsEntry& e : kTotalsEntries) {
    if (e.real) k.set(e.name, t.*e.real);
    else k.set(e.name, std::int64_t(t.*e.integer));
  }
  k.set("converged", std::int64_t(t.converged));
}

void restore_totals(const Checkpoint& k, Totals& t) {
  for (const TotalsEntry& e : kTotalsEntries) {
    if (e.optional && !k.has(e.name)) continue;
    if (e.real) t.*e.real = k.real(e.name);
    else t.*e.integer = long(k.integer(e.name));
  }
  t.converged = k.integer("converged") != 0;
}

void plot(const fs::path& dir, const std::string& units) {
  const std::string tu = units == "nondimensional" ? "" : (units == "SI" ? " [s]" : " [s] (CGS)");
  Figure r;
  r.png = dir / "timeseries_residuals.png";
  r.title = "CFD run: residuals per time step";
  r.xlabel = "t" + tu;
  r.ylabel = "residual";
  r.logy = true;
  r.key = "top right";
  r.preamble = {"set datafile separator ','"};
  r.series = {{"timeseries.csv", "1:4", "mass residual (last predictor)", "lines lw 2", "every ::1"},
              {"timeseries.csv", "1:5", "continuity after the step", "lines lw 2", "every ::1"},
              {"timeseries.csv", "1:6", "max |du|/dt", "lines lw 2", "every ::1"}};
  Figure s;
  s.png = dir / "timeseries_steps.png";
  s.title = "CFD run: time step and SIMPLE outer iterations";
  s.xlabel = "t" + tu;
  s.ylabel = "dt" + tu;
  s.ylabel2 = "outer iterations";
  s.multiplot_two_rows = true;
  s.size = "900,800";
  s.key = "top right";
  s.preamble = {"set datafile separator ','"};
  s.series = {{"timeseries.csv", "1:2", "dt", "lines lw 2", "every ::1"},
              {"timeseries.csv", "1:3", "outer iterations", "lines lw 2", "every ::1"}};
  s.panel_of = {0, 1};
  for (const Figure* f : {&r, &s}) {
    const PlotResult p = make_figure(*f);
    if (!p.made) std::cerr << "bouncekit cfd: note: no plot " << f->png.filename().string() << ": " << p.message << "\n";
  }
}

}  // namespace

namespace {

// The restitution of every bounce of a sphere on the axis against an axial
// wall, measured the way the experiments measure it (reduced/bounce_measures.hpp,
// the function `bouncekit assess` uses): V_inf, V_impact, eps (eq 5.1),
// e_dt (1 ms), e_out (the largest rebound speed once the gap exceeds 0.1 a,
// over V_inf), the apex and its time. Empty for other runs, or when the
// record cannot be judged (its reason in "note").
nlohmann::json bounce_measures_json(const CfdCase& c, const TimeSeries& ts, const std::vector<Contact>& contacts) {
  nlohmann::json out = nlohmann::json::array();
  if (c.grid.geometry() != Geometry::axisymmetric || c.particles.size() != 1) return out;
  const auto& cols = ts.columns();
  auto col = [&](const std::string& name) {
    std::vector<double> v;
    const auto it = std::find(cols.begin(), cols.end(), name);
    if (it == cols.end()) return v;
    const std::size_t k = std::size_t(it - cols.begin()), n = cols.size();
    for (std::size_t r = 0; r < ts.rows(); ++r) v.push_back(ts.data()[r * n + k]);
    return v;
  };
  const std::vector<double> t = col("t"), gap = col("p1_gap");
  std::vector<double> u = col("p1_u");
  reduced::BounceMeasureSettings set;
  set.radius = c.particles[0].radius;
  set.h_min = c.simple.collision.h_min;
  set.e_dc = c.simple.collision.e_dc > 0 ? c.simple.collision.e_dc : 1.0;
  set.camera_dt = 1e-3;  // the paper's 1 ms (§5.3), in the case's seconds
  bool east = false;
  for (const Contact& k : contacts) {
    if (!is_wall(k.b) || (wall_side(k.b) != int(Side::west) && wall_side(k.b) != int(Side::east))) continue;
    east = wall_side(k.b) == int(Side::east);
    set.contacts.push_back({k.t_start, k.w_pre, k.w_jump});  // w = d gap/dt
  }
  if (east)
    for (double& x : u) x = -x;  // d gap/dt for the wall above
  try {
    const reduced::BounceAnalysis a = reduced::measure_bounces(t, gap, u, set);
    auto num = [](const reduced::Estimate& e) { return e.known() ? nlohmann::json(e.value) : nlohmann::json(nullptr); };
    for (const reduced::BounceMeasures& b : a.bounces)
      out.push_back({{"bounce", b.index}, {"t_contact", num(b.t_contact)}, {"V_inf", num(b.V_inf)},
                     {"V_impact", num(b.V_impact)}, {"eps", num(b.eps)}, {"e_dt", num(b.e_dt)},
                     {"e_out", num(b.e_out)}, {"h_apex", num(b.h_apex)}, {"t_apex", num(b.t_apex)},
                     {"rebound", b.rebound}, {"note", b.note}});
  } catch (const std::exception& e) {
    out.push_back({{"note", std::string("not measured: ") + e.what()}});
  }
  return out;
}

}  // namespace

RunResult run_case(const CfdCase& c, const RunOptions& opt) {
  const auto t_run = Clock::now();
  if (opt.out.empty()) throw InputError("cfd: the output directory (--out) is empty");
  ensure_directory(opt.out);
  remove_stale_temporaries(opt.out);  // left by a killed run; a resumed run writes its own
  const fs::path ckpt_file = opt.out / "checkpoint.bkc";
  const Grid& g = c.grid;
  Material mat(g, c.density, c.viscosity);
  mat.gravity1 = c.gravity1;  // the rho g body force of eq 2.14; fx, fy stay for the rigidity force
  mat.gravity2 = c.gravity2;
  SimpleSolver solver(g, c.boundary, mat, c.simple, c.u_ref, c.particles);
  if (c.simple.film.model != FilmModel::none) {
    // The grid's own lambda_grid (film.hpp): from the cache, or measured now.
    double seconds = 0;
    const FilmTable table = film_table_for(c, 0, default_film_cache(), &seconds);
    write_file_atomic(opt.out / "film_table.csv",
                      table.to_csv(std::string("# bouncekit ") + version_string() + ": lambda_grid of this run's grid (" +
                                   (seconds > 0 ? "measured in " + fmt_g(seconds, 3) + " s" : "from the cache") +
                                   "); film model " + to_string(c.simple.film.model) + "\n"));
    solver.set_film_table(std::make_shared<const FilmTable>(table));
  }
  FlowState s(g);
  solver.particles().impose_rigid_velocity(g, s);
  MovingFrame frame(c.frame, g, c.boundary, c.particles, c.u_ref);  // disabled without [frame]  // the particles start rigid at their initial velocity

  TimeSeries ts({"t", "dt", "outer", "mass_residual", "continuity", "max_du_dt", "rigidity"});
  const bool collisions = c.simple.collision.enabled;
  const std::size_t np = c.particles.size();
  {
    std::vector<std::string> pk;
    const std::string a1 = g.name1(), a2 = g.name2();
    std::vector<std::string> q = {a1, a2, "u", "v", "omega", "f" + a1, "f" + a2, "torque", "gap"};
    if (collisions) q.push_back("N");
    for (std::size_t k = 1; k <= np; ++k)
      for (const std::string& n : q) {
        std::string name = "p";  // appended piecewise: GCC 12 warns on a chain of operator+ (PR 105329)
        name += std::to_string(k);
        name += '_';
        name += n;
        pk.push_back(name);
      }
    ts.add_columns(pk);
    if (frame.enabled()) ts.add_columns({"frame_offset", "frame_velocity"});
  }
  // The time series is kept whole in memory (and in each checkpoint): bounded before the run starts.
  const double steps_max = !c.steady && c.dt && !collisions
                               ? std::min(double(c.max_steps), std::ceil(c.t_end / *c.dt) + 1)
                               : double(c.max_steps);
  const std::uintmax_t max_rows = std::uintmax_t(steps_max / double(c.every_timeseries)) + 2;
  if (double(max_rows) * double(ts.columns().size()) > kMaxSeriesValues)
    throw InputError(c.file.string() + ": the time series may reach " + fmt_g(double(max_rows), 3) + " rows x " +
                     std::to_string(ts.columns().size()) + " columns (" + fmt_g(steps_max, 3) +
                     " steps, one row every [output] timeseries = " + std::to_string(c.every_timeseries) + "), " +
                     fmt_g(8e-9 * double(max_rows) * double(ts.columns().size()), 3) + " GB, above the limit of " +
                     fmt_g(8e-9 * kMaxSeriesValues, 3) + " GB; raise [output] timeseries or lower [time] max_steps");
  const std::uintmax_t ckpt_bytes = checkpoint_bytes_bound(c, ts.columns().size(), max_rows);
  VtkSeries vtk(opt.out, "fields");
  Totals tot;
  std::vector<double> step_seconds;  // this invocation's steps, for the median cost per step
  long resumed_from = -1;
  if (opt.resume && !opt.branch_from.empty()) throw InputError("--resume and --branch-from exclude each other");
  // The state, totals and series of a checkpoint (of this run, or of the run branched from).
  auto restore = [&](const Checkpoint& k, const fs::path& file) {
    check_checkpoint(k, c, ts.columns().size(), file);
    const auto& u = k.array("u");
    const auto& v = k.array("v");
    const auto& p = k.array("p");
    if (u.size() != s.u.data().size() || v.size() != s.v.data().size() || p.size() != s.p.data().size())
      throw InputError(file.string() + ": field sizes do not match the grid");
    s.u.data() = u;
    s.v.data() = v;
    s.p.data() = p;
    s.fx.data() = k.array("fx");
    s.fy.data() = k.array("fy");
    if (np > 0) {
      const auto& a = k.array("particles");
      if (a.size() != np * kParticleFields) throw InputError(file.string() + ": particle state of the wrong size");
      std::vector<ParticleState> ps(solver.particles().particles());
      for (std::size_t q = 0; q < np; ++q) unpack(a.data() + q * kParticleFields, ps[q]);
      // Sub-grid lubrication's film gap (collision.hpp); without it restore_particles derives it.
      const std::vector<double> lub = k.has("lub_gaps") ? k.array("lub_gaps") : std::vector<double>(np, 0.0);
      for (std::size_t q = 0; q < np && q < lub.size(); ++q) ps[q].lub_gap = lub[q];
      solver.restore_particles(ps, collisions ? unpack_contacts(k.array("contacts")) : std::vector<Contact>{});
      if (c.simple.film.model == FilmModel::ehd) solver.restore_film_state(k.has("ehd_film") ? k.array("ehd_film") : std::vector<double>{});
    }
    if (frame.enabled()) {
      const auto& a = k.array("frame");
      if (a.size() != 2) throw InputError(file.string() + ": no moving-frame state");
      frame.restore(a[0], a[1]);
    }
    s.t = k.real("t");
    s.step = long(k.integer("step"));
    restore_totals(k, tot);
    ts.restore(k.array("timeseries"));
  };
  if (opt.resume) {
    if (!fs::exists(ckpt_file)) throw InputError(ckpt_file.string() + ": no checkpoint to resume from");
    const Checkpoint k = Checkpoint::load(ckpt_file, ckpt_bytes);
    if (k.text("case_hash") != c.physics_hash)
      throw InputError(ckpt_file.string() + ": written for another case (physics hash " + k.text("case_hash") +
                       ", this case file " + c.physics_hash + "); only t_end and max_steps may change on --resume");
    restore(k, ckpt_file);
    const auto& ft = k.array("vtk_times");
    std::vector<std::pair<double, std::string>> frames;
    std::istringstream names(k.text("vtk_files"));
    std::string name;
    for (double t : ft) {
      std::getline(names, name);
      frames.emplace_back(t, name);
    }
    vtk.restore(std::move(frames));
    resumed_from = s.step;
  }
  // A branch: the parent's approach, then this case's contact parameters. Its
  // VTK frames stay in the parent's directory; this run's start at the branch.
  std::string branched;  // the parent, for the outputs
  if (!opt.branch_from.empty()) {
    const fs::path& from = opt.branch_from;
    if (!fs::exists(from)) throw InputError(from.string() + ": no checkpoint to branch from");
    std::error_code ec;
    if (fs::equivalent(from.parent_path().empty() ? fs::path(".") : from.parent_path(), opt.out, ec))
      throw InputError(from.string() + ": a branch writes to another directory than its parent's (--out)");
    const Checkpoint k = Checkpoint::load(from, ckpt_bytes);
    if (!k.has("branch_hash"))
      throw InputError(from.string() + ": written by an older bouncekit (no branch hash); rerun the parent");
    if (k.text("branch_hash") != c.branch_hash)
      throw InputError(from.string() + ": written for another case; a branch may change only collision.h_min, "
                       "collision.e_dc, collision.lubrication_cutoff and [output] (branch hash " + k.text("branch_hash") + ", this case file " +
                       c.branch_hash + ")");
    if (!collisions) throw InputError(from.string() + ": a branch changes the contact parameters: the case has no [collision]");
    if (!k.array("contacts").empty())
      throw InputError(from.string() + ": the parent run had a contact before its checkpoint; a branch must start "
                       "before the first contact");
    restore(k, from);
    // Away from contact the step does not depend on h_min: contact_near and
    // contact_time_step act within 2 dt of the largest speed plus two windows
    // of h_min (particles.cpp). Twice that is kept, for the old and new h_min.
    const CollisionSettings& col = c.simple.collision;
    double r_min = std::numeric_limits<double>::infinity();
    for (const auto& q : c.particles) r_min = std::min(r_min, q.radius);
    CollisionSettings old = col;
    old.h_min = k.real("h_min");
    // Sub-grid lubrication acts below its cutoff: that gap counts as h_min does.
    const double h_old = std::max(old.h_min, k.has("lubrication_cutoff") ? k.real("lubrication_cutoff") : 0.0),
                 h_new = std::max(col.h_min, col.lubrication_cutoff);
    const double reach = 4 * (c.dt ? *c.dt : c.dt_max) * tot.max_speed + 4 * std::max(old.window(r_min), col.window(r_min));
    if (!(tot.min_gap - std::max(h_old, h_new) > reach))
      throw InputError(from.string() + ": branched too late: the smallest gap so far, " + fmt_g(tot.min_gap) +
                       ", is within " + fmt_g(reach) + " (4 dt x the largest speed + 4 catch windows) of h_min or the lubrication cutoff " +
                       fmt_g(std::max(h_old, h_new)) + "; take the parent's checkpoint earlier");
    branched = from.string() + " (step " + std::to_string(s.step) + ", t = " + fmt_g(s.t) + ", h_min " +
               fmt_g(old.h_min) + ", e_dc " + fmt_g(k.real("e_dc")) + ", physics hash " + k.text("case_hash") + ")";
  }

  std::vector<std::string> comments{std::string("bouncekit ") + version_string() + ": bouncekit cfd " + c.file.string(),
                                    "case physics hash " + c.physics_hash + ", units " + c.units};
  {
    std::string line = "parameters:";
    for (const auto& [k, v] : c.parameters) line += " " + k + "=" + v;
    comments.push_back(line);
    if (!branched.empty()) comments.push_back("branched from " + branched);
  }
  comments.push_back("columns: t, dt, SIMPLE outer iterations, mass residual of the last predictor, continuity "
                     "residual after the step (both relative to u_ref), max |u^{n+1}-u^n|/dt, rigidity residual "
                     "max phi|u-u_P|/u_ref; per particle k: centre, velocity, omega, hydrodynamic force without "
                     "the hydrostatic buoyancy, torque, gap to the nearest wall or particle (whole body in "
                     "axisymmetric runs)" + std::string(collisions ? "; N: the normal contact force on the "
                     "particle (eq 4.6, > 0 pushing it away; contacts.csv lists each contact)" : ""));
  if (frame.enabled())
    comments.push_back(std::string("moving frame (moving_frame.hpp) along ") + (c.frame.axis == 1 ? g.name1() : g.name2()) +
                       " following particle " + std::to_string(c.frame.follow + 1) +
                       ": the pk_* positions and velocities are lab-frame (mesh + frame_offset, mesh + "
                       "frame_velocity along the axis); frame_offset = int V dt, frame_velocity = V of the step");

  const double h = std::min(g.x().min_width(), g.y().min_width());
  double u_bc = 0;
  for (const auto& b : c.boundary.side) u_bc = std::max({u_bc, std::abs(b.tangential), std::abs(b.normal)});
  const double dt_nominal = c.dt ? *c.dt : c.dt_max;
  long last_ckpt = resumed_from;

  auto save_checkpoint = [&] {
    const auto t0 = Clock::now();
    Checkpoint k;
    k.set("case_hash", c.physics_hash);
    k.set("branch_hash", c.branch_hash);
    k.set("h_min", c.simple.collision.h_min);
    k.set("e_dc", c.simple.collision.e_dc);
    k.set("lubrication_cutoff", c.simple.collision.lubrication_cutoff);
    k.set("code_version", std::string(version_string()));
    k.set("u", s.u.data());
    k.set("v", s.v.data());
    k.set("p", s.p.data());
    k.set("fx", s.fx.data());  // F* of the next step: needed for a bit-identical resume
    k.set("fy", s.fy.data());
    if (np > 0) {
      std::vector<double> a(np * kParticleFields);
      for (std::size_t q = 0; q < np; ++q) pack(solver.particles().particles()[q], a.data() + q * kParticleFields);
      k.set("particles", a);
      std::vector<double> lub(np);
      for (std::size_t q = 0; q < np; ++q) lub[q] = solver.particles().particles()[q].lub_gap;
      k.set("lub_gaps", lub);
      if (c.simple.film.model == FilmModel::ehd) k.set("ehd_film", solver.particles().film_state());
    }
    if (collisions) k.set("contacts", pack_contacts(solver.particles().contacts()));
    if (frame.enabled()) k.set("frame", std::vector<double>{frame.offset(), frame.velocity()});
    k.set("t", s.t);
    k.set("step", std::int64_t(s.step));
    save_totals(tot, k);
    k.set("timeseries", ts.data());
    std::vector<double> ft;
    std::string names;
    for (const auto& [t, n] : vtk.frames()) {
      ft.push_back(t);
      names += n + "\n";
    }
    k.set("vtk_times", ft);
    k.set("vtk_files", names);
    k.save(ckpt_file);
    last_ckpt = s.step;
    tot.s_io += since(t0);
  };
  auto write_frame = [&] {
    const auto t0 = Clock::now();
    FlowFields f;
    f.u = &s.u;
    f.v = &s.v;
    f.p = &s.p;
    if (np > 0) f.extra.emplace_back("phi", &solver.particles().cell_fraction());
    vtk.write(g, f, s.t, version_string());
    tot.s_io += since(t0);
  };
  auto write_series = [&] {
    const auto t0 = Clock::now();
    ts.write(opt.out / "timeseries.csv", comments);
    if (collisions) {
      std::vector<std::string> cc{comments[0], comments[1],
                                  "one row per contact (paper §4): particle, the body it touches, contact start and "
                                  "end time, gap when caught, relative normal velocity n.(U_b - U_a) before, "
                                  "imposed by the jump (-e_dc w_pre), after the first contact step, at the end; "
                                  "largest normal force N, impulse sum N dt, the normal n from a to b, still active"};
      write_file_atomic(opt.out / "contacts.csv",
                        contacts_csv(solver.particles().contacts(), {"west", "east", "south", "north"}, cc));
    }
    tot.s_io += since(t0);
  };
  auto write_summary = [&](const std::string& status, const std::string& message) {
    nlohmann::json j;
    j["code_version"] = version_string();
    nlohmann::json libs;
    for (const auto& [n, v] : library_versions()) libs[n] = v;
    j["libraries"] = libs;
    j["case_file"] = c.file.string();
    j["case_physics_hash"] = c.physics_hash;
    nlohmann::json par;
    for (const auto& [k, v] : c.parameters) par[k] = v;
    j["parameters"] = par;
    j["status"] = status;
    if (!message.empty()) j["message"] = message;
    j["steady"] = c.steady;
    j["converged"] = tot.converged;
    j["steps"] = s.step;
    j["t"] = s.t;
    j["last_dt"] = tot.last_dt;
    j["final_rate_max_du_dt"] = tot.rate;
    j["final_outer_velocity_change"] = tot.outer_change;
    j["final_continuity"] = tot.continuity;
    j["max_continuity"] = tot.max_continuity;
    j["outer_iterations_total"] = tot.outer;
    j["unconverged_steps"] = tot.unconverged;
    j["momentum_sweeps_per_solve"] = tot.outer > 0 ? double(tot.sweeps) / (2.0 * double(tot.outer)) : 0.0;
    j["cells"] = g.cells();
    j["resumed_from_step"] = resumed_from;
    if (!branched.empty()) j["branched_from"] = branched;
    j["last_checkpoint_step"] = last_ckpt;
    j["timings_s"] = {{"momentum", tot.s_momentum},
                      {"pressure", tot.s_pressure},
                      {"pressure_factorisation", solver.seconds_factor()},
                      {"rigidity", tot.s_rigidity},
                      {"anderson", tot.s_mix},
                      {"steps_total", tot.s_step},
                      {"io", tot.s_io},
                      {"this_invocation_wall", since(t_run)}};
    if (!step_seconds.empty()) {
      std::vector<double> t = step_seconds;
      std::nth_element(t.begin(), t.begin() + long(t.size() / 2), t.end());
      j["median_step_seconds"] = t[t.size() / 2];
    }
    j["us_per_cell_per_outer_iteration"] =
        tot.outer > 0 ? 1e6 * tot.s_step / (double(g.cells()) * double(tot.outer)) : 0.0;
    j["vtk_frames"] = vtk.frames().size();
    nlohmann::json parts = nlohmann::json::array();
    for (const ParticleState& qm : solver.particles().particles()) {
      const ParticleState q = frame.to_lab(qm);  // lab frame
      parts.push_back({{g.name1(), q.c1}, {g.name2(), q.c2}, {"u", q.u1}, {"v", q.u2}, {"omega", q.omega},
                       {std::string("f") + g.name1(), q.f1}, {std::string("f") + g.name2(), q.f2},
                       {"torque", q.torque}, {"gap", q.gap}, {"mass", q.mass}, {"radius", q.spec.radius},
                       {"motion", to_string(q.spec.motion)}});
    }
    j["particles"] = parts;
    if (collisions) {
      const CollisionSettings& col = c.simple.collision;
      nlohmann::json cj = nlohmann::json::array();
      for (const Contact& k : solver.particles().contacts()) {
        auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
        cj.push_back({{"particle", k.a + 1},
                      {"other", is_wall(k.b) ? nlohmann::json(std::string("wall_") +
                                                              std::array{"west", "east", "south", "north"}[std::size_t(wall_side(k.b))])
                                             : nlohmann::json(k.b + 1)},
                      {"t_start", k.t_start}, {"t_end", num(k.t_end)}, {"gap_start", k.gap_start},
                      {"w_pre", k.w_pre}, {"w_jump", k.w_jump}, {"w_post", k.w_post}, {"w_end", num(k.w_end)},
                      {"N_max", k.N_max}, {"impulse", k.impulse}, {"active", k.active}});
      }
      j["collision"] = {{"h_min", col.h_min}, {"e_dc", col.e_dc}, {"catch_fraction", col.catch_fraction},
                        {"contacts", cj}};
      j["bounces"] = bounce_measures_json(c, ts, solver.particles().contacts());
    }
    if (frame.enabled())
      j["frame"] = {{"axis", c.frame.axis == 1 ? g.name1() : g.name2()},
                    {"follow", c.frame.follow + 1},
                    {"offset", frame.offset()},
                    {"velocity", frame.velocity()},
                    {"note", "particle positions and velocities above are lab-frame (mesh + offset, mesh + velocity "
                             "along the axis)"}};
    write_file_atomic(opt.out / "summary.json", j.dump(2) + "\n");
  };

  bool stopped = false;  // by opt.stop_after
  auto done = [&] {
    if (stopped) return true;
    if (tot.converged || s.step >= c.max_steps) return true;
    if (!c.steady) return s.t >= c.t_end - 1e-9 * dt_nominal;
    return c.t_end > 0 && s.t >= c.t_end;
  };

  std::unique_ptr<Progress> progress;
  // Progress: steps for a fixed dt; otherwise per mille of t_end, or for steady
  // runs per mille of the way from the first rate down to tol in log scale
  // (the rate falls about exponentially in t, so the ETA is meaningful).
  const bool by_steps = !c.steady && c.dt && !collisions;  // contacts shorten steps: then by time
  const std::size_t total =
      by_steps ? std::size_t(std::min<double>(double(c.max_steps), std::ceil(c.t_end / *c.dt - 1e-9))) : 1000;
  double rate0 = 0;
  std::vector<double> last_row;  // the last step's row, recorded at the end if the interval missed it
  std::size_t shown = 0;
  if (!opt.quiet) progress = std::make_unique<Progress>("cfd " + c.file.filename().string(), total);

  // Choose dt: the case's, or the CFL step (the first one no longer than a
  // cell crossed at the boundary speed), cut to end at t_end, then to catch a
  // contact within its window (§4) and to stop a prescribed body at a step's end.
  // Returns it with the step before the contact cuts (dt_free).
  auto choose_dt = [&](double& dt_free) {
    double dt = c.dt ? *c.dt : cfl_time_step(g, s, c.cfl, c.dt_max);
    if (!c.dt && s.step == 0 && u_bc > 0) dt = std::min(dt, c.cfl * h / u_bc);
    if (!c.steady && s.t + dt > c.t_end + 1e-9 * dt) dt = c.t_end - s.t;
    dt_free = dt;
    dt = solver.particles().contact_time_step(dt);  // a contact is caught within its window (§4)
    dt = solver.particles().stop_time_step(s.t, dt);  // a prescribed body stops at the end of a step
    return dt;
  };

  // Advance: one time step (SimpleSolver::step), redone shorter when a gap went
  // past the catch window; a numerical failure writes the outputs and the reason.
  auto advance = [&](double& dt, double dt_free) {
    StepReport sr;
    try {
      // Near a contact the step is redone, shorter, if a gap went past the
      // catch window: the state before it is kept.
      std::optional<std::tuple<FlowState, SimpleSolver::Snapshot, MovingFrame>> before;
      // A step cut to a tenth or less (to catch a contact, or redone shorter)
      // hands on the pressure and rigidity force it was given, not its own.
      // Its unconverged outer iterations leave corrections of order
      // rho U h / dt in both, which the next, full-length step would start
      // from. Measured (cfd-dkt-uhlmann): max |p| rose from 640 to 1.4e5 over
      // catch steps down to 5.7e-7 s, and the jump step after them began with
      // a velocity change of 93 U_ref (345 with Anderson, which then
      // diverged); handing on the earlier p and F, 0.52 (0.39).
      const auto cut_short = [&] { return dt < 0.1 * dt_free; };
      if (solver.particles().contact_near(dt) || cut_short()) before.emplace(s, solver.snapshot(), frame);
      for (int attempt = 0;; ++attempt) {
        frame.begin_step(solver, s, dt);  // a Galilean change of frame (no-op without [frame])
        sr = solver.step(s, dt);
        frame.end_step(dt);
        if (!solver.particles().overshoot()) break;
        if (!before || attempt == 20)
          throw NumericalError("step " + std::to_string(s.step) + " at t = " + fmt_g(s.t) +
                               ": a gap went past h_min and the catch window (collision)" +
                               (before ? " after 20 shorter steps" : " without a saved state to redo the step"));
        const double shorter = solver.particles().retry_time_step(dt);
        s = std::get<0>(*before);
        solver.restore(std::get<1>(*before));
        frame = std::get<2>(*before);
        dt = shorter;
      }
      if (before && cut_short()) {
        const FlowState& given = std::get<0>(*before);
        s.p = given.p;
        s.fx = given.fx;
        s.fy = given.fy;
      }
      if (!std::isfinite(sr.max_du) || !std::isfinite(sr.continuity))
        throw NumericalError("step " + std::to_string(s.step) + " at t = " + fmt_g(s.t) + ": NaN in the velocity");
    } catch (const NumericalError& e) {
      const std::string kept = last_ckpt >= 0 ? "the last checkpoint (step " + std::to_string(last_ckpt) + ", " +
                                                    ckpt_file.string() + ") is kept"
                                              : "no checkpoint was written";
      const std::string msg = std::string(e.what()) + "; " + kept;
      try {
        write_series();
        write_summary("failed", msg);
      } catch (const std::exception&) {
      }
      if (progress) progress->finish();
      throw NumericalError(msg);
    }
    return sr;
  };

  // Record: the totals, the step's row of the time series.
  auto record = [&](const StepReport& sr, double dt, double seconds) {
    tot.s_step += seconds;
    step_seconds.push_back(seconds);
    tot.s_momentum += sr.seconds_momentum;
    tot.s_pressure += sr.seconds_pressure;
    tot.s_rigidity += sr.seconds_rigidity;
    tot.s_mix += sr.seconds_mix;
    tot.outer += sr.outer;
    tot.sweeps += sr.sweeps;
    if (!sr.converged) ++tot.unconverged;
    tot.continuity = sr.continuity;
    tot.max_continuity = std::max(tot.max_continuity, sr.continuity);
    tot.rate = sr.max_du / dt;
    tot.outer_change = sr.velocity_change;
    tot.last_dt = dt;
    if (c.steady && s.step > 1 && tot.rate < c.tol) tot.converged = true;  // summary.json has the last outer change too
    std::vector<double> row{s.t, dt, double(sr.outer), sr.mass_residual, sr.continuity, tot.rate, sr.rigidity};
    for (const ParticleState& qm : solver.particles().particles()) {
      const ParticleState q = frame.to_lab(qm);
      tot.min_gap = std::min(tot.min_gap, q.gap);
      tot.max_speed = std::max(tot.max_speed, std::hypot(qm.u1, qm.u2));
      row.insert(row.end(), {q.c1, q.c2, q.u1, q.u2, q.omega, q.f1, q.f2, q.torque, q.gap});
      if (collisions) row.push_back(q.contact_force);
    }
    if (frame.enabled()) row.insert(row.end(), {frame.offset(), frame.velocity()});
    if (s.step % c.every_timeseries == 0) ts.add_row(row);
    last_row = row;
  };

  // Write: the frames and checkpoints that fall on this step.
  auto write_outputs = [&] {
    if (c.every_vtk > 0 && s.step % c.every_vtk == 0) write_frame();
    if (c.every_checkpoint > 0 && s.step % c.every_checkpoint == 0) {
      write_series();
      save_checkpoint();
    }
  };

  // The caller's observers (RunOptions::on_step, stop_after), then the progress line.
  auto observe = [&] {
    const StepView view{g, s, solver.particles().particles(), solver.particles().cell_fraction()};
    if (opt.on_step) opt.on_step(view);
    if (opt.stop_after && opt.stop_after(view)) stopped = true;
    if (!progress) return;
    std::size_t done_now = 0;
    if (by_steps) {
      done_now = std::size_t(s.step);
    } else if (c.steady) {
      if (rate0 == 0) rate0 = std::max(tot.rate, 10 * c.tol);
      const double f = std::log(rate0 / std::max(tot.rate, 1e-300)) / std::log(rate0 / c.tol);
      done_now = tot.converged ? 1000 : std::size_t(1000 * std::clamp(f, 0.0, 0.999));
    } else {
      done_now = std::size_t(1000 * std::min(1.0, s.t / c.t_end));
    }
    shown = std::max(shown, done_now);
    progress->update(shown);
  };

  // The run: choose dt -> advance -> record -> write.
  while (!done()) {
    double dt_free = 0;
    double dt = choose_dt(dt_free);
    const auto t0 = Clock::now();
    const StepReport sr = advance(dt, dt_free);
    record(sr, dt, since(t0));
    write_outputs();
    observe();
  }
  if (progress) progress->finish();
  // The end: a checkpoint (so the run can be extended), then a last frame if the interval missed it.
  if (c.every_checkpoint > 0 && last_ckpt != s.step) save_checkpoint();
  // Both after the checkpoint, so that a run extended by --resume stays the same as an uninterrupted one.
  if (c.every_vtk > 0 && (vtk.frames().empty() || s.step % c.every_vtk != 0)) write_frame();
  if (!last_row.empty() && s.step % c.every_timeseries != 0) ts.add_row(last_row);
  write_series();
  {
    const auto t0 = Clock::now();
    plot(opt.out, c.units);
    tot.s_io += since(t0);
  }
  // A transient run that ends short of t_end ran out of steps (max_steps).
  const bool short_of_end = !c.steady && !stopped && s.t < c.t_end - 1e-9 * dt_nominal;
  const std::string status = stopped          ? "stopped"
                             : short_of_end   ? "stopped_at_max_steps"
                             : c.steady && !tot.converged ? "not_converged"
                                                         : "completed";
  const std::string message =
      stopped        ? "stopped by its caller after step " + std::to_string(s.step) + ", t = " + fmt_g(s.t)
      : short_of_end ? "stopped at max_steps = " + std::to_string(c.max_steps) + " (t = " + fmt_g(s.t) +
                           ") before t_end = " + fmt_g(c.t_end) + "; raise [time] max_steps and run with --resume to go on"
                     : "";
  write_summary(status, message);

  RunResult r;
  r.status = status;
  r.steps = s.step;
  r.t = s.t;
  r.converged = tot.converged;
  r.max_continuity = tot.max_continuity;
  r.summary_file = (opt.out / "summary.json").string();
  return r;
}

}  // namespace bouncekit::cfd
