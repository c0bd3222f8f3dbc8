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

// re must be 100, 400 or 1000 (the columns of Ghia's tables).
CavityResult run_cavity(int n, double re, const std::filesystem::path& data_dir, double cfl = 1.0,
                        double steady_tol = 1e-5);

}  // namespace bouncekit::verify
