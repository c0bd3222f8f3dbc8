#pragma once
// The steady driver: time-marches with SIMPLE steps until the flow stops
// changing, max |u^{n+1} - u^n| / dt < tol (in units of U_ref^2 / L_ref... the
// caller chooses tol in the units of the case), with dt from a CFL number:
//   dt = min(dt_max, cfl / max_cells(|u|/dx + |v|/dy)).
#include <functional>
#include <limits>

#include "bouncekit/cfd/simple.hpp"

namespace bouncekit::cfd {

struct SteadySettings {
  double cfl = 1.0;
  double dt_max = 1.0;        // also the first step's dt when the field is at rest
  double tol = 1e-5;          // on max |du| / dt
  // On the last outer iteration's velocity change / U_ref (StepReport) as
  // well, if finite: the rate alone accepts an oscillation inside a step that
  // returns to its start (measured: the Re 1000 cavity at CFL 15 with 2 outer
  // iterations "settled" 0.048 from Ghia with a last change of 0.10). Off by
  // default: with the blended DLM rim the change stays above 1e-6 (measured
  // 2026-12-17: with 1e-6 the Re 20 cylinder marches twice as long, C_D
  // -0.13%, and the Re 40 one's rate then rises back to 1.7e-5 by t = 400).
  double outer_tol = std::numeric_limits<double>::infinity();
  long max_steps = 100000;
  double max_time = 1e9;
  void validate() const;
};

struct SteadyReport {
  bool converged = false;
  long steps = 0;
  long outer_total = 0;
  double t = 0;
  double rate = 0;            // last max |du| / dt
  double continuity = 0;      // continuity residual after the last step
  double max_continuity = 0;  // largest end-of-step continuity residual over the run
  double seconds = 0, seconds_momentum = 0, seconds_pressure = 0, seconds_factor = 0;
  long unconverged_steps = 0; // steps that hit max_outer
  double last_mass_residual = 0;  // of the last step's last outer iteration (before its correction)
  double last_velocity_change = 0;  // of that iteration, / U_ref: the steady equations' residual
  bool settled = false;       // ended by the caller's `settled` test, not by the rate
};

double cfl_time_step(const Grid& g, const FlowState& s, double cfl, double dt_max);

// `settled` (optional), asked after every step: true ends the march as
// converged (report.settled), for a caller whose quantity of interest has
// stopped changing while the rate test still stalls.
SteadyReport march_to_steady(SimpleSolver& solver, FlowState& s, const SteadySettings& set,
                             const std::function<void(const StepReport&, const FlowState&)>& on_step = {},
                             const std::function<bool(const FlowState&)>& settled = {});

}  // namespace bouncekit::cfd
