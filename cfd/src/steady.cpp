#include "bouncekit/cfd/steady.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bouncekit/error.hpp"

namespace bouncekit::cfd {

void SteadySettings::validate() const {
  if (!(cfl > 0) || !(dt_max > 0) || !(tol > 0) || !(outer_tol > 0) || max_steps < 1 || !(max_time > 0))
    throw InputError("steady: need cfl, dt_max, tol, outer_tol, max_time > 0 and max_steps >= 1");
}

double cfl_time_step(const Grid& g, const FlowState& s, double cfl, double dt_max) {
  double rate = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double uc = 0.5 * std::abs(s.u(i, j) + s.u(i + 1, j)), vc = 0.5 * std::abs(s.v(i, j) + s.v(i, j + 1));
      rate = std::max(rate, uc / g.x().width(i) + vc / g.y().width(j));
    }
  return rate > 0 ? std::min(dt_max, cfl / rate) : dt_max;
}

SteadyReport march_to_steady(SimpleSolver& solver, FlowState& s, const SteadySettings& set,
                             const std::function<void(const StepReport&, const FlowState&)>& on_step,
                             const std::function<bool(const FlowState&)>& settled) {
  set.validate();
  SteadyReport r;
  r.seconds_factor = solver.seconds_factor();
  const auto t0 = std::chrono::steady_clock::now();
  // At rest, the first step's CFL number is set by the boundary speed over the first cell.
  const Grid& g = solver.grid();
  double u_bc = 0;
  for (const auto& b : solver.boundary().side) u_bc = std::max({u_bc, std::abs(b.tangential), std::abs(b.normal)});
  const double h = std::min(g.x().min_width(), g.y().min_width());
  while (r.steps < set.max_steps && s.t < set.max_time) {
    double dt = cfl_time_step(g, s, set.cfl, set.dt_max);
    if (r.steps == 0 && u_bc > 0) dt = std::min(dt, set.cfl * h / u_bc);
    const StepReport sr = solver.step(s, dt);
    ++r.steps;
    r.outer_total += sr.outer;
    if (!sr.converged) ++r.unconverged_steps;
    r.seconds_momentum += sr.seconds_momentum;
    r.seconds_pressure += sr.seconds_pressure;
    r.continuity = sr.continuity;
    r.last_mass_residual = sr.mass_residual;
    r.last_velocity_change = sr.velocity_change;
    r.max_continuity = std::max(r.max_continuity, sr.continuity);
    r.rate = sr.max_du / dt;
    r.t = s.t;
    if (on_step) on_step(sr, s);
    if (r.steps > 1 && r.rate < set.tol && sr.velocity_change < set.outer_tol) {
      r.converged = true;
      break;
    }
    if (settled && settled(s)) {
      r.converged = r.settled = true;
      break;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace bouncekit::cfd
