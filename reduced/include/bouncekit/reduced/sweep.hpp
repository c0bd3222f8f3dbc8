#pragma once
// Parameter sweeps of the sphere–wall model over St_t x h_min, run in
// parallel threads (each run owns its CVODE memory; the Brenner table is
// shared read-only).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "bouncekit/reduced/sphere_wall.hpp"

namespace bouncekit::reduced {

// "10:1000:20log" (20 values, log-spaced, ends included), "0.1:0.9:5lin",
// "1,2,5" or "58". Throws InputError naming `flag` on bad syntax.
std::vector<double> parse_range(const std::string& spec, const std::string& flag);

struct SweepRow {
  double St_t = 0, h_min = 0;
  Bounce bounce;  // the first bounce
  bool at_rest = false;
  long steps = 0;
  // Monte-Carlo band on eps/e_dc (2.5%, 50%, 97.5%) when the sweep has --uncertainty; NaN otherwise.
  double band_lo = NAN, band_median = NAN, band_hi = NAN;
};

// Runs every (St_t, h_min) pair with the other parameters from `base`.
// Rows are ordered St-major. `on_progress(done)` is called from one reporter thread.
std::vector<SweepRow> run_sweep(const std::vector<double>& St_t, const std::vector<double>& h_min,
                                const SphereWallParams& base, int jobs,
                                const std::function<void(std::size_t)>& on_progress = {});

}  // namespace bouncekit::reduced
