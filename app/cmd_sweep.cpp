// `bouncekit sweep`: the reduced model over a St_t x h_min grid, with the
// paper's Fig. 19/20 and Fig. 23 plots; `bouncekit bench`: its throughput.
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

namespace {
// The speed is worth nothing without the accuracy: eps of every hundredth
// run against the same run at rtol 1e-13 (the integration error; issue 28's
// limit 1e-7; the independent rk8pd implementation of tests/regression
// agrees with the default to 2e-9, the lambda table's own error).
int bench_accuracy(const std::vector<SweepRow>& rows, const SphereWallParams& base) {
  constexpr double kLimit = 1e-7;
  double worst = 0.0;
  std::size_t checked = 0;
  SphereWallSolver solver;
  for (std::size_t k = 0; k < rows.size(); k += std::max<std::size_t>(1, rows.size() / 100)) {
    SphereWallParams p = base;
    p.St_t = rows[k].St_t;
    p.h_min = rows[k].h_min;
    p.rtol = 1e-13;
    worst = std::max(worst, std::abs(solver.simulate(p).bounces.front().eps - rows[k].bounce.eps));
    ++checked;
  }
  const bool ok = worst <= kLimit;
  std::printf("bench accuracy: max |eps - eps(rtol 1e-13)| over %zu of the runs: %.2g (limit %.0e): %s\n", checked,
              worst, kLimit, ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
}  // namespace

Runner add_bench(CLI::App& app) {
  auto jobs = std::make_shared<int>(int(std::max(1u, std::thread::hardware_concurrency())));
  auto n = std::make_shared<int>(100);
  auto* cmd = app.add_subcommand(
      "bench", "benchmark: runs per second of a 10^4-run reduced-model sweep, and its eps against rtol 1e-13 (exit 1 above 1e-7)");
  cmd->add_option("--jobs", *jobs, "worker threads")->check(integer_in(1, 256))->capture_default_str();
  cmd->add_option("--n", *n, "grid is n x n runs (St_t 10..1000 x h_min 1e-5..1e-2)")
      ->check(integer_in(2, 1000))->capture_default_str();
  auto ehd = std::make_shared<bool>(false);
  cmd->add_flag("--ehd", *ehd,
                "instead: one EHD collision (St = 30, eps = 1e-4) and a 100-point e(St) curve (St 5..1000)");
  return [jobs, n, ehd] {
    if (*ehd) {
      EhdParams p;
      p.St = 30.0;
      p.epsilon = 1e-4;
      const auto t_op = std::chrono::steady_clock::now();
      const auto op = ehd_operator(p);
      const auto t0 = std::chrono::steady_clock::now();
      const EhdResult r = simulate_ehd(p, op);
      const auto t1 = std::chrono::steady_clock::now();
      std::vector<double> St(100);
      for (int k = 0; k < 100; ++k) St[k] = 5.0 * std::pow(200.0, k / 99.0);
      const auto pts = ehd_curve(p, St, *jobs);
      const auto t2 = std::chrono::steady_clock::now();
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      std::printf("bench ehd: grid n = %d (operator built in %.3f s); one collision St = 30, eps = 1e-4: %.3f s, "
                  "%ld steps, %ld Jacobians, e = %.5f\n",
                  p.grid.n, sec(t_op, t0), sec(t0, t1), r.steps, r.jac_evals, r.e);
      std::printf("bench ehd: 100-point e(St) curve, St 5..1000, %d thread(s): %.2f s (%.3f s per collision per thread)\n",
                  *jobs, sec(t1, t2), sec(t1, t2) * *jobs / 100.0);
      (void)pts;
      return 0;
    }
    SphereWallParams base;
    base.rho_ratio = 8.342;
    base.e_dc = 0.97;
    base.St_t = 1.0;
    base.h_min = 1e-3;
    const auto St = parse_range("10:1000:" + std::to_string(*n) + "log", "--St");
    const auto hmin = parse_range("1e-5:1e-2:" + std::to_string(*n) + "log", "--hmin");
    const auto t_table = std::chrono::steady_clock::now();
    (void)BrennerTable::instance();
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = run_sweep(St, hmin, base, *jobs);
    const auto t1 = std::chrono::steady_clock::now();
    long steps = 0;
    for (const auto& r : rows) steps += r.steps;
    const double secs = std::chrono::duration<double>(t1 - t0).count();
    std::printf("bench sweep: %zu runs, %d threads, %.3f s, %.0f runs/s, %.1f CVODE steps/run, %.2f us/step/thread "
                "(Brenner table built in %.3f s)\n",
                rows.size(), *jobs, secs, double(rows.size()) / secs, double(steps) / double(rows.size()),
                1e6 * secs * *jobs / double(steps), std::chrono::duration<double>(t0 - t_table).count());
    return bench_accuracy(rows, base);
    return 0;
  };
}

}  // namespace bouncekit::app
