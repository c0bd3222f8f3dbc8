// `bouncekit cfd`: a case run to its end (run.hpp). The session's pieces are
// in run_step.cpp (the loop's steps), run_restart.cpp (checkpoint, resume,
// branch) and run_outputs.cpp.
#include "bouncekit/cfd/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/film_calibration.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/version.hpp"
#include "run_session.hpp"

namespace bouncekit::cfd {

namespace fs = std::filesystem;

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

namespace detail {
namespace {

// The output directory made (and a killed run's temporaries removed) before anything is built.
fs::path prepare_output(const RunOptions& opt) {
  if (opt.out.empty()) throw InputError("cfd: the output directory (--out) is empty");
  ensure_directory(opt.out);
  remove_stale_temporaries(opt.out);  // left by a killed run; a resumed run writes its own
  return opt.out / "checkpoint.bkc";
}

// The rho g body force of eq 2.14; fx, fy stay for the rigidity force.
Material material(const CfdCase& c) {
  Material mat(c.grid, c.density, c.viscosity);
  mat.gravity1 = c.gravity1;
  mat.gravity2 = c.gravity2;
  return mat;
}

}  // namespace

RunSession::RunSession(const CfdCase& c, const RunOptions& opt)
    : c_(c), opt_(opt), t_run_(Clock::now()), ckpt_file_(prepare_output(opt)), g_(c.grid),
      solver_(g_, c.boundary, material(c), c.simple, c.u_ref, c.particles), s_(g_),
      frame_(c.frame, g_, c.boundary, c.particles, c.u_ref),  // disabled without [frame]
      ts_({"t", "dt", "outer", "mass_residual", "continuity", "max_du_dt", "rigidity"}),
      collisions_(c.simple.collision.enabled), np_(c.particles.size()), vtk_(opt.out, "fields") {
  if (c.simple.film.model != FilmModel::none) {
    // The grid's own lambda_grid (film.hpp): from the cache, or measured now.
    double seconds = 0;
    const FilmTable table = film_table_for(c, 0, default_film_cache(), &seconds);
    write_file_atomic(opt.out / "film_table.csv",
                      table.to_csv(std::string("# bouncekit ") + version_string() + ": lambda_grid of this run's grid (" +
                                   (seconds > 0 ? "measured in " + fmt_g(seconds, 3) + " s" : "from the cache") +
                                   "); film model " + to_string(c.simple.film.model) + "\n"));
    solver_.set_film_table(std::make_shared<const FilmTable>(table));
  }
  solver_.particles().impose_rigid_velocity(g_, s_);  // the particles start rigid at their initial velocity
  add_series_columns();
  check_series_bound();
  if (opt.resume && !opt.branch_from.empty()) throw InputError("--resume and --branch-from exclude each other");
  if (opt.resume) resume();
  if (!opt.branch_from.empty()) branch();
  make_comments();
  h_ = std::min(g_.x().min_width(), g_.y().min_width());
  for (const auto& b : c.boundary.side) u_bc_ = std::max({u_bc_, std::abs(b.tangential), std::abs(b.normal)});
  dt_nominal_ = c.dt ? *c.dt : c.dt_max;
  last_ckpt_ = resumed_from_;
  start_progress();
}

// Per particle k: pk_<axis 1>, pk_<axis 2>, pk_u, pk_v, pk_omega, the force, torque, gap (and N with contacts).
void RunSession::add_series_columns() {
  std::vector<std::string> pk;
  const std::string a1 = g_.name1(), a2 = g_.name2();
  std::vector<std::string> q = {a1, a2, "u", "v", "omega", "f" + a1, "f" + a2, "torque", "gap"};
  if (collisions_) q.push_back("N");
  for (std::size_t k = 1; k <= np_; ++k)
    for (const std::string& n : q) {
      std::string name = "p";  // appended piecewise: GCC 12 warns on a chain of operator+ (PR 105329)
      name += std::to_string(k);
      name += '_';
      name += n;
      pk.push_back(name);
    }
  ts_.add_columns(pk);
  if (frame_.enabled()) ts_.add_columns({"frame_offset", "frame_velocity"});
}

// The time series is kept whole in memory (and in each checkpoint): bounded before the run starts.
void RunSession::check_series_bound() {
  const CfdCase& c = c_;
  const double steps_max = !c.steady && c.dt && !collisions_
                               ? std::min(double(c.max_steps), std::ceil(c.t_end / *c.dt) + 1)
                               : double(c.max_steps);
  const std::uintmax_t max_rows = std::uintmax_t(steps_max / double(c.every_timeseries)) + 2;
  const double values = double(max_rows) * double(ts_.columns().size());
  if (values > kMaxSeriesValues)
    throw InputError(c.file.string() + ": the time series may reach " + fmt_g(double(max_rows), 3) + " rows x " +
                     std::to_string(ts_.columns().size()) + " columns (" + fmt_g(steps_max, 3) +
                     " steps, one row every [output] timeseries = " + std::to_string(c.every_timeseries) + "), " +
                     fmt_g(8e-9 * values, 3) + " GB, above the limit of " + fmt_g(8e-9 * kMaxSeriesValues, 3) +
                     " GB; raise [output] timeseries or lower [time] max_steps");
  ckpt_bytes_ = checkpoint_bytes_bound(c, ts_.columns().size(), max_rows);
}

// The header lines of timeseries.csv (the first two head contacts.csv too).
void RunSession::make_comments() {
  comments_ = {std::string("bouncekit ") + version_string() + ": bouncekit cfd " + c_.file.string(),
               "case physics hash " + c_.physics_hash + ", units " + c_.units};
  std::string line = "parameters:";
  for (const auto& [k, v] : c_.parameters) line += " " + k + "=" + v;
  comments_.push_back(line);
  if (!branched_.empty()) comments_.push_back("branched from " + branched_);
  comments_.push_back("columns: t, dt, SIMPLE outer iterations, mass residual of the last predictor, continuity "
                      "residual after the step (both relative to u_ref), max |u^{n+1}-u^n|/dt, rigidity residual "
                      "max phi|u-u_P|/u_ref; per particle k: centre, velocity, omega, hydrodynamic force without "
                      "the hydrostatic buoyancy, torque, gap to the nearest wall or particle (whole body in "
                      "axisymmetric runs)" + std::string(collisions_ ? "; N: the normal contact force on the "
                      "particle (eq 4.6, > 0 pushing it away; contacts.csv lists each contact)" : ""));
  if (frame_.enabled())
    comments_.push_back(std::string("moving frame (moving_frame.hpp) along ") +
                        (c_.frame.axis == 1 ? g_.name1() : g_.name2()) + " following particle " +
                        std::to_string(c_.frame.follow + 1) +
                        ": the pk_* positions and velocities are lab-frame (mesh + frame_offset, mesh + "
                        "frame_velocity along the axis); frame_offset = int V dt, frame_velocity = V of the step");
}

// The run: choose dt -> advance -> record -> write, then the end's outputs.
RunResult RunSession::run() {
  while (!done()) {
    double dt_free = 0;
    double dt = choose_dt(dt_free);
    const auto t0 = Clock::now();
    const StepReport sr = advance(dt, dt_free);
    record(sr, dt, since(t0));
    write_outputs();
    observe();
  }
  if (progress_) progress_->finish();
  // The end: a checkpoint (so the run can be extended), then a last frame if the interval missed it.
  if (c_.every_checkpoint > 0 && last_ckpt_ != s_.step) save_checkpoint();
  // Both after the checkpoint, so that a run extended by --resume stays the same as an uninterrupted one.
  if (c_.every_vtk > 0 && (vtk_.frames().empty() || s_.step % c_.every_vtk != 0)) write_frame();
  if (!last_row_.empty() && s_.step % c_.every_timeseries != 0) ts_.add_row(last_row_);
  write_series();
  {
    const auto t0 = Clock::now();
    plot();
    tot_.s_io += since(t0);
  }
  // A transient run that ends short of t_end ran out of steps (max_steps).
  const bool short_of_end = !c_.steady && !stopped_ && s_.t < c_.t_end - 1e-9 * dt_nominal_;
  const std::string status = stopped_                       ? "stopped"
                             : short_of_end                 ? "stopped_at_max_steps"
                             : c_.steady && !tot_.converged ? "not_converged"
                                                            : "completed";
  const std::string message =
      stopped_       ? "stopped by its caller after step " + std::to_string(s_.step) + ", t = " + fmt_g(s_.t)
      : short_of_end ? "stopped at max_steps = " + std::to_string(c_.max_steps) + " (t = " + fmt_g(s_.t) +
                           ") before t_end = " + fmt_g(c_.t_end) + "; raise [time] max_steps and run with --resume to go on"
                     : "";
  write_summary(status, message);

  RunResult r;
  r.status = status;
  r.steps = s_.step;
  r.t = s_.t;
  r.converged = tot_.converged;
  r.max_continuity = tot_.max_continuity;
  r.summary_file = (opt_.out / "summary.json").string();
  return r;
}

}  // namespace detail

RunResult run_case(const CfdCase& c, const RunOptions& opt) { return detail::RunSession(c, opt).run(); }

}  // namespace bouncekit::cfd
