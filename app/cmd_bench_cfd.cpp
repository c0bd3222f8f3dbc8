// `bouncekit bench-cfd`: the cost of the CFD solver.
//   bench-cfd [CASE.toml] [--steps N]   a case's cost per step and per cell per SIMPLE outer iteration
//   bench-cfd --cylinder [--json]       the fixed cylinder at Re 20 and 40 to steady state, against the
//                                       solver's own converged C_D (docs/performance.md)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {

namespace {

struct BenchOptions {
  std::string case_file = "verify/cases/feng-sedimentation.toml";
  std::string out = "bench-cfd";
  long steps = 50;
  bool cylinder = false, json = false;
};

nlohmann::json read_summary(const std::filesystem::path& dir) {
  std::ifstream f(dir / "summary.json");
  if (!f) throw IoError((dir / "summary.json").string() + ": cannot read the run's summary");
  return nlohmann::json::parse(f);
}

// Runs N steps through the same run_case as `bouncekit cfd` (so the moving
// frame and every output are included) and prints the median cost per step,
// the cost per cell per SIMPLE outer iteration, the breakdown between
// momentum, p', rigidity, Anderson mixing and I/O, and the wall time to t = 1
// extrapolated from the median step.
int bench_case(const BenchOptions& o) {
  cfd::CfdCase c = cfd::load_case(o.case_file);
  c.max_steps = o.steps;
  cfd::RunOptions opt;
  opt.out = o.out;
  opt.quiet = true;
  cfd::run_case(c, opt);
  const nlohmann::json j = read_summary(opt.out);
  const auto& tm = j["timings_s"];
  const double total = tm["steps_total"].get<double>(), io = tm["io"].get<double>();
  const double mom = tm["momentum"].get<double>(), pre = tm["pressure"].get<double>(),
               rig = tm.value("rigidity", 0.0), mix = tm.value("anderson", 0.0);
  const long outer = j["outer_iterations_total"].get<long>(), n = j["steps"].get<long>();
  const double med = j.value("median_step_seconds", 0.0), dt = j["last_dt"].get<double>();
  std::printf("bench-cfd %s: %ld cells, %ld steps, %.1f outer iterations per step\n", o.case_file.c_str(),
              j["cells"].get<long>(), n, double(outer) / double(n));
  std::printf("  median step %.4f s; %.3f us per cell per outer iteration; %.2f ADI sweeps per momentum solve\n", med,
              j["us_per_cell_per_outer_iteration"].get<double>(), j["momentum_sweeps_per_solve"].get<double>());
  std::printf("  breakdown of %.2f s in steps: momentum %.1f%%, p' %.1f%%, rigidity %.1f%%, Anderson %.1f%%, other %.1f%%; "
              "I/O %.2f s; p' factorisation %.3f s (once)\n",
              total, 100 * mom / total, 100 * pre / total, 100 * rig / total, 100 * mix / total,
              100 * (total - mom - pre - rig - mix) / total, io, tm["pressure_factorisation"].get<double>());
  std::printf("  wall time to t = 1 at dt = %g: %.0f s (median step x %.0f steps)\n", dt, med / dt, 1.0 / dt);
  return 0;
}

// The fixed cylinder's reference: the solver's own C_D extrapolated to an
// infinite domain and a zero cell width (bench/cylinder_reference.sh, the
// table and the Richardson extrapolation in docs/performance.md). NaN until
// that series is complete: the benchmark then reports its C_D and time only.
struct CylinderReference {
  int re;
  double cd, uncertainty;  // the converged C_D and its uncertainty (absolute); NaN: not yet measured
  double dennis_chang;     // Dennis & Chang 1970, J. Fluid Mech. 42, 471-489
};
constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();
constexpr CylinderReference kCylinders[] = {
    {20, kNotMeasured, kNotMeasured, 2.045},
    {40, kNotMeasured, kNotMeasured, 1.522},
};

int bench_cylinder(const BenchOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  bool within = true;
  for (const CylinderReference& ref : kCylinders) {
    const std::filesystem::path file =
        std::filesystem::path(BOUNCEKIT_BENCH_DIR) / ("cylinder-re" + std::to_string(ref.re) + ".toml");
    const cfd::CfdCase c = cfd::load_case(file);
    if (c.particles.size() != 1) throw InputError(file.string() + ": the cylinder benchmark needs one held particle");
    cfd::RunOptions opt;
    opt.out = std::filesystem::path(o.out) / ("cylinder-re" + std::to_string(ref.re));
    opt.quiet = true;
    const auto t0 = std::chrono::steady_clock::now();
    const cfd::RunResult r = cfd::run_case(c, opt);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json j = read_summary(opt.out);
    const double d = 2 * c.particles[0].radius, q = 0.5 * c.density * c.u_ref * c.u_ref * d;
    const double cd = j["particles"][0]["fx"].get<double>() / q;
    const bool known = std::isfinite(ref.cd);
    const double dev = cd / ref.cd - 1;
    // issue 28 item 3: within 0.3% of the converged reference.
    within = within && r.converged && (!known || std::abs(dev) <= 3e-3);
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    rows.push_back({{"Re", ref.re},
                    {"C_D", cd},
                    {"C_D_reference", num(ref.cd)},
                    {"C_D_reference_uncertainty", num(ref.uncertainty)},
                    {"deviation", num(dev)},
                    {"C_D_Dennis_Chang_1970", ref.dennis_chang},
                    {"seconds", seconds},
                    {"cells", j["cells"]},
                    {"steps", j["steps"]},
                    {"outer_iterations", j["outer_iterations_total"]},
                    {"converged", r.converged},
                    {"case", file.string()}});
    if (o.json) continue;
    std::printf("cylinder Re %d: %.1f s wall, %ld cells, %ld steps, %ld outer iterations; C_D %.4f", ref.re, seconds,
                j["cells"].get<long>(), j["steps"].get<long>(), j["outer_iterations_total"].get<long>(), cd);
    if (known)
      std::printf(" against the converged %.4f +- %.4f (%+.2f%%)", ref.cd, ref.uncertainty, 100 * dev);
    else
      std::printf(" (the converged reference is not yet measured: docs/performance.md)");
    std::printf("; Dennis & Chang 1970: %.3f%s\n", ref.dennis_chang, r.converged ? "" : "; NOT CONVERGED");
  }
  if (o.json) std::cout << rows.dump(2) << "\n";
  return within ? 0 : 1;
}

}  // namespace

Runner add_bench_cfd(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench-cfd", "benchmark: cost per step and per cell per SIMPLE iteration of a CFD case");
  cmd->add_option("case", o->case_file, "case file (default: verify/cases/feng-sedimentation.toml, paper §5.1)");
  cmd->add_option("--steps", o->steps, "time steps to run (default 50)")->check(integer_in(1, 100000000));
  cmd->add_option("--out", o->out, "output directory (default bench-cfd)")->check(non_empty_path());
  cmd->add_flag("--cylinder", o->cylinder,
                "the fixed cylinder at Re 20 and 40 to steady state against its converged C_D (exit 1 beyond 0.3%)");
  cmd->add_flag("--json", o->json, "with --cylinder: the results as JSON on stdout");
  return [o] {
    if (o->json && !o->cylinder) throw InputError("bench-cfd: --json goes with --cylinder");
    return o->cylinder ? bench_cylinder(*o) : bench_case(*o);
  };
}

}  // namespace bouncekit::app
