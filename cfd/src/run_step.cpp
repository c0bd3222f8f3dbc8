// The steps of a run's loop (run_session.hpp): choose dt, advance (one
// SIMPLE step, redone shorter near a contact), record, write, observe.
#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "run_session.hpp"

namespace bouncekit::cfd::detail {

bool RunSession::done() const {
  if (stopped_) return true;
  if (tot_.converged || s_.step >= c_.max_steps) return true;
  if (!c_.steady) return s_.t >= c_.t_end - 1e-9 * dt_nominal_;
  return c_.t_end > 0 && s_.t >= c_.t_end;
}

// Progress: steps for a fixed dt; otherwise per mille of t_end, or for steady
// runs per mille of the way from the first rate down to tol in log scale
// (the rate falls about exponentially in t, so the ETA is meaningful).
void RunSession::start_progress() {
  by_steps_ = !c_.steady && c_.dt && !collisions_;  // contacts shorten steps: then by time
  const std::size_t total =
      by_steps_ ? std::size_t(std::min<double>(double(c_.max_steps), std::ceil(c_.t_end / *c_.dt - 1e-9))) : 1000;
  if (!opt_.quiet) progress_ = std::make_unique<Progress>("cfd " + c_.file.filename().string(), total);
}

// Choose dt: the case's, or the CFL step (the first one no longer than a
// cell crossed at the boundary speed), cut to end at t_end, then to catch a
// contact within its window (§4) and to stop a prescribed body at a step's end.
// Returns it with the step before the contact cuts (dt_free).
double RunSession::choose_dt(double& dt_free) {
  double dt = c_.dt ? *c_.dt : cfl_time_step(g_, s_, c_.cfl, c_.dt_max);
  if (!c_.dt && s_.step == 0 && u_bc_ > 0) dt = std::min(dt, c_.cfl * h_ / u_bc_);
  if (!c_.steady && s_.t + dt > c_.t_end + 1e-9 * dt) dt = c_.t_end - s_.t;
  dt_free = dt;
  dt = solver_.particles().contact_time_step(dt);  // a contact is caught within its window (§4)
  dt = solver_.particles().stop_time_step(s_.t, dt);  // a prescribed body stops at the end of a step
  return dt;
}

// Advance: one time step (SimpleSolver::step), redone shorter when a gap went
// past the catch window; a numerical failure writes the outputs and the reason.
StepReport RunSession::advance(double& dt, double dt_free) {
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
    if (solver_.particles().contact_near(dt) || cut_short()) before.emplace(s_, solver_.snapshot(), frame_);
    for (int attempt = 0;; ++attempt) {
      frame_.begin_step(solver_, s_, dt);  // a Galilean change of frame (no-op without [frame])
      sr = solver_.step(s_, dt);
      frame_.end_step(dt);
      if (!solver_.particles().overshoot()) break;
      if (!before || attempt == 20)
        throw NumericalError("step " + std::to_string(s_.step) + " at t = " + fmt_g(s_.t) +
                             ": a gap went past h_min and the catch window (collision)" +
                             (before ? " after 20 shorter steps" : " without a saved state to redo the step"));
      const double shorter = solver_.particles().retry_time_step(dt);
      s_ = std::get<0>(*before);
      solver_.restore(std::get<1>(*before));
      frame_ = std::get<2>(*before);
      dt = shorter;
    }
    if (before && cut_short()) {
      const FlowState& given = std::get<0>(*before);
      s_.p = given.p;
      s_.fx = given.fx;
      s_.fy = given.fy;
    }
    if (!std::isfinite(sr.max_du) || !std::isfinite(sr.continuity))
      throw NumericalError("step " + std::to_string(s_.step) + " at t = " + fmt_g(s_.t) + ": NaN in the velocity");
  } catch (const NumericalError& e) {
    const std::string kept = last_ckpt_ >= 0 ? "the last checkpoint (step " + std::to_string(last_ckpt_) + ", " +
                                                   ckpt_file_.string() + ") is kept"
                                             : "no checkpoint was written";
    const std::string msg = std::string(e.what()) + "; " + kept;
    try {
      write_series();
      write_summary("failed", msg);
    } catch (const std::exception&) {
    }
    if (progress_) progress_->finish();
    throw NumericalError(msg);
  }
  return sr;
}

// Record: the totals, the step's row of the time series.
void RunSession::record(const StepReport& sr, double dt, double seconds) {
  tot_.s_step += seconds;
  step_seconds_.push_back(seconds);
  tot_.s_momentum += sr.seconds_momentum;
  tot_.s_pressure += sr.seconds_pressure;
  tot_.s_rigidity += sr.seconds_rigidity;
  tot_.s_mix += sr.seconds_mix;
  tot_.outer += sr.outer;
  tot_.sweeps += sr.sweeps;
  if (!sr.converged) ++tot_.unconverged;
  tot_.continuity = sr.continuity;
  tot_.max_continuity = std::max(tot_.max_continuity, sr.continuity);
  tot_.rate = sr.max_du / dt;
  tot_.outer_change = sr.velocity_change;
  tot_.last_dt = dt;
  if (c_.steady && s_.step > 1 && tot_.rate < c_.tol) tot_.converged = true;  // summary.json has the last outer change too
  std::vector<double> row{s_.t, dt, double(sr.outer), sr.mass_residual, sr.continuity, tot_.rate, sr.rigidity};
  for (const ParticleState& qm : solver_.particles().particles()) {
    const ParticleState q = frame_.to_lab(qm);
    tot_.min_gap = std::min(tot_.min_gap, q.gap);
    tot_.max_speed = std::max(tot_.max_speed, std::hypot(qm.u1, qm.u2));
    row.insert(row.end(), {q.c1, q.c2, q.u1, q.u2, q.omega, q.f1, q.f2, q.torque, q.gap});
    if (collisions_) row.push_back(q.contact_force);
  }
  if (frame_.enabled()) row.insert(row.end(), {frame_.offset(), frame_.velocity()});
  if (s_.step % c_.every_timeseries == 0) ts_.add_row(row);
  last_row_ = row;
}

// Write: the frames and checkpoints that fall on this step.
void RunSession::write_outputs() {
  if (c_.every_vtk > 0 && s_.step % c_.every_vtk == 0) write_frame();
  if (c_.every_checkpoint > 0 && s_.step % c_.every_checkpoint == 0) {
    write_series();
    save_checkpoint();
  }
}

// The caller's observers (RunOptions::on_step, stop_after), then the progress line.
void RunSession::observe() {
  const StepView view{g_, s_, solver_.particles().particles(), solver_.particles().cell_fraction()};
  if (opt_.on_step) opt_.on_step(view);
  if (opt_.stop_after && opt_.stop_after(view)) stopped_ = true;
  if (!progress_) return;
  std::size_t done_now = 0;
  if (by_steps_) {
    done_now = std::size_t(s_.step);
  } else if (c_.steady) {
    if (rate0_ == 0) rate0_ = std::max(tot_.rate, 10 * c_.tol);
    const double f = std::log(rate0_ / std::max(tot_.rate, 1e-300)) / std::log(rate0_ / c_.tol);
    done_now = tot_.converged ? 1000 : std::size_t(1000 * std::clamp(f, 0.0, 0.999));
  } else {
    done_now = std::size_t(1000 * std::min(1.0, s_.t / c_.t_end));
  }
  shown_ = std::max(shown_, done_now);
  progress_->update(shown_);
}

}  // namespace bouncekit::cfd::detail
