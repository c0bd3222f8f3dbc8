// `bouncekit bench`: the throughput of the reduced model, a 10^4-run sweep
// (runs per second, CVODE steps per run), or with --ehd one EHD collision and
// a 100-point e(St) curve; the sweep's eps against rtol 1e-13 beside its speed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {
using namespace bouncekit::reduced;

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
  auto* cmd = app.add_subcommand("bench", "benchmark: runs per second of a 10^4-run reduced-model sweep, and its eps against rtol 1e-13 (exit 1 above 1e-7)");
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
  };
}

}  // namespace bouncekit::app
