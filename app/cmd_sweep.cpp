// `bouncekit sweep`: the reduced model over a St_t x h_min grid, with the
// paper's Fig. 19/20 and Fig. 23 plots (its throughput: cmd_bench.cpp).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/progress.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/verify/figures.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {
using namespace bouncekit::reduced;

namespace {
struct SweepOptions {
  std::string St = "10:1000:20log", hmin = "1e-5:1e-2:7log", csv, plot_dir, added_mass = "fit", uncertainty, shard;
  int samples = 200;
  long long max_runs = 1'000'000;
  double rho_ratio = NAN, edc = NAN, h0 = 20.0, rtol = 1e-10;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  bool gradient = false, history = false;
};

SphereWallParams base_params(const SweepOptions& o) {
  SphereWallParams p;
  p.St_t = 1.0;  // replaced per run
  p.h_min = 1e-3;
  p.rho_ratio = o.rho_ratio;
  p.e_dc = o.edc;
  p.h0 = o.h0;
  p.added_mass.model = parse_added_mass(o.added_mass);
  p.rtol = o.rtol;
  p.added_mass_gradient = o.gradient;
  p.history.enabled = o.history;
  return p;
}
// Monte-Carlo band at every grid point; St and h_min spreads follow the grid value.
void add_bands(std::vector<SweepRow>& rows, const SphereWallParams& base, const std::string& spec, int samples,
               int jobs) {
  const auto inputs = parse_uncertainty(spec);
  Progress progress("uncertainty bands", rows.size());
  std::size_t done = 0;
  for (auto& r : rows) {
    SphereWallParams p = base;
    p.St_t = r.St_t;
    p.h_min = r.h_min;
    std::vector<Uncertain> local = inputs;
    for (auto& u : local) {
      if (u.name == "St") u = u.recentred(r.St_t);
      if (u.name == "hmin") u = u.recentred(r.h_min);
    }
    const UncertaintyResult b = propagate(p, local, samples, 1 + done, jobs);
    r.band_lo = b.eps_over_edc.lo;
    r.band_median = b.eps_over_edc.median;
    r.band_hi = b.eps_over_edc.hi;
    progress.update(++done);
  }
  progress.finish();
}
}  // namespace

Runner add_sweep(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "run the reduced model over a St_t x h_min grid (CSV + Fig. 19/20/23 plots)");
  cmd->add_option("--St", o->St, "St_t values: lo:hi:Nlog | lo:hi:Nlin | a,b,c")->capture_default_str();
  cmd->add_option("--hmin", o->hmin, "h_min/a values, same forms")->capture_default_str();
  cmd->add_option("--rho-ratio", o->rho_ratio, "density ratio rho_p/rho_f, > 1")->required()->check(real_number());
  cmd->add_option("--edc", o->edc, "dry coefficient of restitution, [0, 1]")->required()->check(real_number());
  cmd->add_option("--h0", o->h0, "initial gap / a, (0, 1e6]")->check(real_in(0, 1e6, true))->capture_default_str();
  cmd->add_option("--added-mass", o->added_mass, "fit | milne-thomson | constant | exact")
      ->check(CLI::IsMember(added_mass_names()))->capture_default_str();
  cmd->add_flag("--added-mass-gradient", o->gradient, "include the -1/2 m_f C_M'(h) U^2 force");
  cmd->add_flag("--history", o->history, "include the isolated-sphere Basset force (wall correction unknown)");
  cmd->add_option("--csv", o->csv, "output CSV, one row per run")->required()->check(non_empty_path());
  cmd->add_option("--plot-dir", o->plot_dir, "write the figures (PNG + .dat + .gp) here")->check(non_empty_path());
  cmd->add_option("--max-runs", o->max_runs, "refuse a grid of more runs than this (each is a row in memory)")
      ->check(integer_in(1, 1'000'000'000))->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads")->check(integer_in(1, 256))->capture_default_str();
  cmd->add_option("--rtol", o->rtol, "CVODE relative tolerance (1e-10: eps to ~3e-7; 1e-8: ~1e-5, 2x faster)")
      ->check(real_in(1e-14, 1e-3))->capture_default_str();
  cmd->add_option("--uncertainty", o->uncertainty,
                  "Monte-Carlo band on eps/e_dc at every grid point (as `reduced --uncertainty`; St and hmin "
                  "spreads are relative, applied around each grid value)");
  cmd->add_option("--samples", o->samples, "Monte-Carlo samples per grid point")
      ->check(integer_in(10, 100000))->capture_default_str();
  cmd->add_option("--shard", o->shard,
                  "K/N: only the K-th of N contiguous parts of the St-major grid (0 <= K < N), for jobs on "
                  "several machines; the parts' CSV rows, concatenated in K order, are the whole sweep's");
  return [o, command_line] {
    check_output_file(o->csv, "--csv");  // before the runs, not after them
    if (!o->plot_dir.empty()) check_output_dir(o->plot_dir, "--plot-dir");
    const auto St = parse_range(o->St, "--St");
    const auto hmin = parse_range(o->hmin, "--hmin");
    const Shard shard = o->shard.empty() ? Shard{} : parse_shard(o->shard, "--shard");
    check_sweep_size(St.size(), hmin.size(), shard, o->max_runs);
    const auto [first, last] = shard_range(St.size() * hmin.size(), shard);
    const SphereWallParams base = base_params(*o);
    Progress progress("sweep", last - first);
    const auto t0 = std::chrono::steady_clock::now();
    auto rows = run_sweep(St, hmin, base, o->jobs, [&](std::size_t d) { progress.update(d); }, shard);
    progress.finish();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!o->uncertainty.empty()) add_bands(rows, base, o->uncertainty, o->samples, o->jobs);
    write_sweep_csv(o->csv, rows, base, command_line);
    if (base.history.enabled) std::fprintf(stderr, "sweep: note: %s\n", kHistoryWallNote);
    std::fprintf(stderr, "sweep: %zu runs in %.2f s (%.0f runs/s, %d threads) -> %s\n", rows.size(), secs,
                 double(rows.size()) / secs, o->jobs, o->csv.c_str());
    if (shard.count > 1)
      std::fprintf(stderr, "sweep: shard %zu/%zu: rows %zu to %zu of %zu\n", shard.index, shard.count, first, last,
                   St.size() * hmin.size());
    if (!o->plot_dir.empty()) {
      for (const auto& fig : verify::sweep_figures(rows, base, o->plot_dir))
        std::fprintf(stderr, "sweep: %s %s\n", fig.png.c_str(), fig.made ? "" : ("(" + fig.message + ")").c_str());
    }
    return 0;
  };
}

}  // namespace bouncekit::app
