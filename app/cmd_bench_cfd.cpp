// `bouncekit bench-cfd CASE.toml --steps N`: the cost of a CFD case (issue 3
// performance item; default the paper's §5.1 sedimentation at its resolution).
// Runs N steps through the same run_case as `bouncekit cfd` (so the moving
// frame and every output are included) and prints the median cost per step,
// the cost per cell per SIMPLE outer iteration, the breakdown between
// momentum, p', rigidity, Anderson mixing and I/O, and the wall time to t = 1
// extrapolated from the median step.
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {

namespace {
struct BenchOptions {
  std::string case_file, out;
};
}  // namespace

Runner add_bench_cfd(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto steps = std::make_shared<long>(50);
  o->case_file = "verify/cases/feng-sedimentation.toml";
  o->out = "bench-cfd";
  auto* cmd = app.add_subcommand("bench-cfd", "benchmark: cost per step and per cell per SIMPLE iteration of a CFD case");
  cmd->add_option("case", o->case_file, "case file (default: verify/cases/feng-sedimentation.toml, paper §5.1)");
  cmd->add_option("--steps", *steps, "time steps to run (default 50)")->check(integer_in(1, 100000000));
  cmd->add_option("--out", o->out, "output directory (default bench-cfd)")->check(non_empty_path());
  return [o, steps] {
    cfd::CfdCase c = cfd::load_case(o->case_file);
    c.max_steps = *steps;
    cfd::RunOptions opt;
    opt.out = o->out;
    opt.quiet = true;
    cfd::run_case(c, opt);
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(opt.out / "summary.json"));
    const auto& tm = j["timings_s"];
    const double total = tm["steps_total"].get<double>(), io = tm["io"].get<double>();
    const double mom = tm["momentum"].get<double>(), pre = tm["pressure"].get<double>(),
                 rig = tm.value("rigidity", 0.0), mix = tm.value("anderson", 0.0);
    const long outer = j["outer_iterations_total"].get<long>(), n = j["steps"].get<long>();
    const double med = j.value("median_step_seconds", 0.0), dt = j["last_dt"].get<double>();
    std::printf("bench-cfd %s: %ld cells, %ld steps, %.1f outer iterations per step\n", o->case_file.c_str(),
                j["cells"].get<long>(), n, double(outer) / double(n));
    std::printf("  median step %.4f s; %.3f us per cell per outer iteration; %.2f ADI sweeps per momentum solve\n", med,
                j["us_per_cell_per_outer_iteration"].get<double>(), j["momentum_sweeps_per_solve"].get<double>());
    std::printf("  breakdown of %.2f s in steps: momentum %.1f%%, p' %.1f%%, rigidity %.1f%%, Anderson %.1f%%, other %.1f%%; "
                "I/O %.2f s; p' factorisation %.3f s (once)\n",
                total, 100 * mom / total, 100 * pre / total, 100 * rig / total, 100 * mix / total,
                100 * (total - mom - pre - rig - mix) / total, io, tm["pressure_factorisation"].get<double>());
    std::printf("  wall time to t = 1 at dt = %g: %.0f s (median step x %.0f steps)\n", dt, med / dt, 1.0 / dt);
    return 0;
  };
}

}  // namespace bouncekit::app
