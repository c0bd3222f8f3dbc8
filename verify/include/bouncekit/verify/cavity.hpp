#pragma once
// The lid-driven cavity (unit square, lid u = 1 at y = 1, Re = 1/nu) run to
// steady state on a uniform n x n grid, sampled on Ghia et al.'s (1982)
// centreline points (data/ghia1982_*.csv).
#include <filesystem>
#include <vector>

#include "bouncekit/cfd/steady.hpp"

namespace bouncekit::verify {

struct CavityResult {
  int n = 0;
  double re = 0;
  std::vector<double> y, u, u_ghia;  // u(0.5, y)
  std::vector<double> x, v, v_ghia;  // v(x, 0.5)
  double dev_u = 0, dev_v = 0;       // max |computed - Ghia|
  cfd::SteadyReport steady;
  long cells = 0;
};

// How the steady state is reached. The default is the time-accurate march
// (Crank-Nicolson at CFL 1, SIMPLE converged in every step). The steady state
// does not depend on these: at u^{n+1} = u^n the time term and theta drop out.
struct CavityMarch {
  double theta = 0.5;  // MomentumSettings::theta (1: backward Euler)
  double cfl = 1.0;
  int max_outer = 50;  // SIMPLE outer iterations per step (SimpleSettings)
  double steady_tol = 1e-5;  // max |du| / dt at the steady state
  int max_sweeps = cfd::MomentumSettings{}.max_sweeps;  // ADI sweeps per momentum solve
};
// Backward-Euler pseudo-time at CFL 4 with 3 outer iterations per step and
// one ADI sweep per momentum solve, for Re 1000. Measured on 128^2
// (2026-12-17, two runs at a time on 2 cores): 6431 outer iterations, 38 s,
// against 28 000 and 142 s for the default march; the centreline deviations
// from Ghia 0.00383 / 0.01142 against 0.00390 / 0.01148 (u / v). One sweep
// instead of the default's 2.8 (the step need not converge): 6573 outer
// iterations (+2%) at 15% less per iteration, 33.1 s against 38.7 s in the
// same hour, deviations 0.00381 / 0.01141. CFL 3 / 5: 7992 / 5468 iterations; CFL 7 and 10
// never settle on 128^2 (the march oscillates), 10 does on 64^2: the margin
// shrinks with the grid, so a finer grid needs a smaller CFL. Not for Re 100:
// there the march oscillates already at CFL 3 (64^2).
inline CavityMarch pseudo_time_march() { return {1.0, 4.0, 3, 1e-5, 1}; }

// re must be 100, 400 or 1000 (the columns of Ghia's tables).
CavityResult run_cavity(int n, double re, const std::filesystem::path& data_dir, const CavityMarch& march = {});

}  // namespace bouncekit::verify
