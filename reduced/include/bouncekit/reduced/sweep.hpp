#pragma once
// Parameter sweeps of the sphere–wall model over St_t x h_min, run in
// parallel threads (each run owns its CVODE memory; the Brenner table is
// shared read-only).
#include <cmath>
#include <functional>
#include <string>
#include <utility>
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

// A part of a grid: the index-th of count contiguous parts (0 <= index < count),
// so that a grid too large for one machine splits into jobs (sweep --shard, campaigns).
struct Shard {
  std::size_t index = 0, count = 1;
};
Shard parse_shard(const std::string& spec, const std::string& flag);  // "K/N"; InputError naming `flag`
// The rows [first, last) of a grid of `total` rows in this shard; the shards
// of one count tile the grid, in order, their sizes differing by one at most.
std::pair<std::size_t, std::size_t> shard_range(std::size_t total, Shard shard);

// The bound on a sweep's memory, checked before its rows are allocated: the
// rows held here, a shard's, at most max_runs (a larger grid splits with
// --shard). InputError naming --max-runs and the bytes otherwise.
void check_sweep_size(std::size_t n_St, std::size_t n_hmin, Shard shard, long long max_runs);

// Runs every point (each validated before any thread starts) on `jobs`
// threads; row k is point k's first bounce. Each run is deterministic and
// owns its solver, so the rows equal serial simulate() bit for bit.
// `on_progress(done)` is called from one reporter thread.
std::vector<SweepRow> run_points(const std::vector<SphereWallParams>& points, int jobs,
                                 const std::function<void(std::size_t)>& on_progress = {});

// Runs every (St_t, h_min) pair with the other parameters from `base`, or
// the shard's part of them. Rows are ordered St-major.
std::vector<SweepRow> run_sweep(const std::vector<double>& St_t, const std::vector<double>& h_min,
                                const SphereWallParams& base, int jobs,
                                const std::function<void(std::size_t)>& on_progress = {}, Shard shard = {});

}  // namespace bouncekit::reduced
