// `campaign plan`'s estimates and `campaign slurm`'s job script (collect.hpp).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/campaign/collect.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::campaign {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // kB on Linux
}

struct Scratch {
  fs::path path;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "bouncekit-pilot-XXXXXX").string();
    if (!mkdtemp(t.data())) throw IoError("cannot create a temporary folder under " + fs::temp_directory_path().string());
    path = t;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

Estimates estimate_reduced(const Campaign& c) {
  const std::size_t n = std::min<std::size_t>(32, c.points);
  std::vector<reduced::SphereWallParams> pilot;
  for (std::size_t i = 0; i < n; ++i) pilot.push_back(c.reduced_params(c.point(i * c.points / n)));
  const auto t0 = Clock::now();
  (void)reduced::run_points(pilot, 1);
  const double per_run = std::chrono::duration<double>(Clock::now() - t0).count() / double(n);
  Estimates e;
  for (std::size_t k = 0; k < c.tasks; ++k) {
    const auto [first, last] = c.task_points(k);
    e.tasks.push_back({per_run * double(last - first), peak_rss_mb() + 1e-4 * double(last - first)});
  }
  e.basis = "pilot: " + std::to_string(n) + " grid points on one core, " + fmt_g(per_run * 1e3, 3) + " ms a run";
  return e;
}

// Steps to the case's end: t_end/dt for a fixed step, else max_steps.
double steps_of(const cfd::CfdCase& cs) {
  const double s = cs.dt && !cs.steady ? std::ceil(cs.t_end / *cs.dt - 1e-9) : double(cs.max_steps);
  return std::min(s, double(cs.max_steps));
}

Estimates estimate_cfd(const Campaign& c) {
  Scratch scratch;
  write_file_atomic(scratch.path / "case.toml", c.cfd_case_text(0));
  cfd::CfdCase pilot = cfd::load_case(scratch.path / "case.toml");
  // The median of 5 steps (the first carries set-up), and the p' factorisation once per run.
  const double full_steps = steps_of(pilot);
  pilot.max_steps = 5;
  pilot.every_vtk = pilot.every_checkpoint = 0;
  cfd::RunOptions opt;
  opt.out = scratch.path / "run";
  opt.quiet = true;
  const double rss0 = peak_rss_mb();
  const auto r = cfd::run_case(pilot, opt);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(opt.out / "summary.json"));
  const double per_step = s.value("median_step_seconds", 0.0);
  const double setup = s["timings_s"].value("pressure_factorisation", 0.0);
  const double per_cell_step = per_step / double(pilot.grid.cells());
  const double mem = std::max(peak_rss_mb() - rss0, 1.0) + 50.0;
  // Only axes of the grid or the time reach the cost; the others keep task 0's.
  bool scale = false;
  for (const Axis& a : c.axes) scale = scale || a.name.rfind("grid.", 0) == 0 || a.name.rfind("time.", 0) == 0;
  Estimates e;
  for (std::size_t k = 0; k < c.tasks; ++k) {
    double cells = double(pilot.grid.cells()), steps = full_steps;
    if (scale && k > 0) {
      write_file_atomic(scratch.path / "task.toml", c.cfd_case_text(k));
      const cfd::CfdCase t = cfd::load_case(scratch.path / "task.toml");
      cells = double(t.grid.cells());
      steps = steps_of(t);
    }
    e.tasks.push_back({setup + per_cell_step * cells * steps, mem * cells / double(pilot.grid.cells())});
  }
  e.basis = "pilot: " + std::to_string(r.steps) + " steps of task 0 (" + std::to_string(pilot.grid.cells()) +
            " cells): median " + fmt_g(per_step, 3) + " s a step x " + fmt_g(full_steps, 6) +
            " steps (t_end/dt; steps cut to catch a contact come on top) + " + fmt_g(setup, 3) + " s set-up";
  return e;
}

// Slurm's [D-]HH:MM:SS.
std::string slurm_time(double seconds) {
  const long s = long(std::ceil(seconds));
  char b[40];
  if (s >= 86400) std::snprintf(b, sizeof b, "%ld-%02ld:%02ld:%02ld", s / 86400, s % 86400 / 3600, s % 3600 / 60, s % 60);
  else std::snprintf(b, sizeof b, "%02ld:%02ld:%02ld", s / 3600, s % 3600 / 60, s % 60);
  return b;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace

Estimates estimate(const Campaign& c) { return c.kind == Kind::cfd ? estimate_cfd(c) : estimate_reduced(c); }

fs::path write_slurm_script(const Campaign& c, const SlurmOptions& o, const Estimates& e, const fs::path& exe) {
  double worst_s = 0, worst_mb = 0;
  for (const auto& t : e.tasks) worst_s = std::max(worst_s, t.seconds), worst_mb = std::max(worst_mb, t.memory_mb);
  // Margins: 3x the estimate and 5 minutes of time, 1.5x the memory (the
  // pilot's rate need not hold on the cluster's nodes).
  const std::string time = o.time.empty() ? slurm_time(3.0 * worst_s / o.cpus + 300.0) : o.time;
  const std::string mem = o.mem.empty() ? std::to_string(long(std::ceil(1.5 * worst_mb))) + "M" : o.mem;
  const fs::path dir = c.out / "slurm";
  ensure_directory(dir);
  const fs::path script = dir / (c.name + ".sbatch");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# bouncekit " << version_string() << ": campaign " << fs::absolute(c.file).string() << ", " << c.tasks
    << " task(s), one per array element.\n"
    << "# Estimates (" << e.basis << "): at most " << fmt_g(worst_s, 3) << " s and " << fmt_g(worst_mb, 3)
    << " MB a task.\n"
    << "# A completed task is skipped when run again, a killed one resumes: resubmit this script, or only the\n"
    << "# missing tasks (bouncekit campaign collect lists them) with sbatch --array=LIST.\n"
    << "#SBATCH --job-name=bk-" << c.name << "\n"
    << "#SBATCH --array=0-" << c.tasks - 1;
  if (o.max_running > 0) s << '%' << o.max_running;
  s << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << o.cpus << "\n"
    << "#SBATCH --time=" << time << "\n"
    << "#SBATCH --mem=" << mem << "\n"
    << "#SBATCH --output=" << fs::absolute(dir).string() << "/task-%a-job%A.out\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  s << "exec " << shell_quote(fs::absolute(exe).string()) << " campaign run "
    << shell_quote(fs::absolute(c.file).string()) << " --task \"$SLURM_ARRAY_TASK_ID\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  write_file_atomic(script, s.str());
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return script;
}

}  // namespace bouncekit::campaign
