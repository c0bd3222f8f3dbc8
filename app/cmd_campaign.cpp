// `bouncekit campaign plan|run|slurm|collect FILE`: many runs of the reduced
// model or of a CFD case from one TOML file (campaign/, docs/campaign.md).
#include <cstdio>
#include <memory>
#include <optional>
#include <regex>
#include <thread>

#include "bouncekit/campaign/campaign.hpp"
#include "bouncekit/campaign/collect.hpp"
#include "bouncekit/campaign/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "commands.hpp"

namespace bouncekit::app {
using namespace bouncekit::campaign;
namespace fs = std::filesystem;

namespace {

struct CampaignOptions {
  std::string file;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  std::optional<long long> task;
  bool quiet = false;
  SlurmOptions slurm;
};

fs::path self_exe() { return fs::read_symlink("/proc/self/exe"); }

std::string describe(const Campaign& c, std::size_t task) {
  const auto [first, last] = c.task_points(task);
  if (c.kind == Kind::reduced)
    return "grid points " + std::to_string(first) + " to " + std::to_string(last - 1) + " (" +
           std::to_string(last - first) + " runs)";
  std::string s;
  const auto pt = c.point(task);
  for (std::size_t i = 0; i < c.axes.size(); ++i) s += (i ? ", " : "") + c.axes[i].name + " = " + pt[i].str();
  return s;
}

int plan(const CampaignOptions& o) {
  const Campaign c = load_campaign(o.file);
  const Estimates e = estimate(c);
  std::printf("campaign %s: %s, %zu grid point(s) (%zu axes, %s), %zu task(s), output %s\n", o.file.c_str(),
              c.kind == Kind::cfd ? ("CFD runs of " + c.case_file.string()).c_str() : "the reduced model (eq 5.5)",
              c.points, c.axes.size(), c.zip ? "zipped" : "crossed", c.tasks, c.out.string().c_str());
  double total = 0;
  for (std::size_t k = 0; k < c.tasks; ++k) {
    total += e.tasks[k].seconds;
    std::printf("task %zu: %s; estimate %s s, %s MB%s\n", k, describe(c, k).c_str(), fmt_g(e.tasks[k].seconds, 3).c_str(),
                fmt_g(e.tasks[k].memory_mb, 3).c_str(), task_done(c, k) ? "; done" : "");
  }
  std::printf("estimates from the %s; in all %s s of one core\n", e.basis.c_str(), fmt_g(total, 3).c_str());
  return 0;
}

int run(const CampaignOptions& o) {
  const Campaign c = load_campaign(o.file);
  if (o.task) {
    c.check_task(*o.task);
    const TaskOutcome r = run_task(c, std::size_t(*o.task), o.jobs, o.quiet);
    const char* what[] = {"completed", "skipped: completed earlier with the same inputs", "busy", "FAILED"};
    std::printf("campaign %s: task %lld %s%s%s (%.2f s)\n", o.file.c_str(), *o.task, what[int(r.status)],
                r.message.empty() || r.status == TaskStatus::skipped ? "" : ": ", r.status == TaskStatus::skipped ? ""
                : r.message.c_str(), r.seconds);
    return r.status == TaskStatus::failed ? 3 : 0;
  }
  const RunTotals t = run_all(c, o.jobs, self_exe(), o.quiet);
  std::printf("campaign %s: %zu task(s): %zu completed, %zu skipped (done earlier), %zu busy (running elsewhere), %zu "
              "failed\n", o.file.c_str(), c.tasks, t.completed, t.skipped, t.busy, t.failed);
  for (const auto& f : t.failures) std::printf("  %s\n", f.c_str());
  return t.failed > 0 ? 3 : 0;
}

int slurm(const CampaignOptions& o) {
  if (!o.slurm.time.empty() && !std::regex_match(o.slurm.time, std::regex(R"((\d+-)?\d+(:\d\d){0,2})")))
    throw InputError("--time '" + o.slurm.time + "': Slurm's forms are MM, MM:SS, HH:MM:SS or D-HH[:MM[:SS]]");
  if (!o.slurm.mem.empty() && !std::regex_match(o.slurm.mem, std::regex(R"(\d+[KMGT]?)")))
    throw InputError("--mem '" + o.slurm.mem + "': a size such as 4000M or 8G");
  const Campaign c = load_campaign(o.file);
  const Estimates e = estimate(c);
  const fs::path script = write_slurm_script(c, o.slurm, e, self_exe());
  std::printf("campaign %s: wrote %s (%zu array element(s); estimates from the %s)\n", o.file.c_str(),
              script.string().c_str(), c.tasks, e.basis.c_str());
  std::printf("submit:  sbatch %s\nwatch:   squeue --name=bk-%s\nthen:    bouncekit campaign collect %s\n",
              script.string().c_str(), c.name.c_str(), o.file.c_str());
  return 0;
}

int collect_cmd(const CampaignOptions& o) {
  const Campaign c = load_campaign(o.file);
  const Collected r = collect(c);
  std::printf("campaign %s: %zu of %zu task(s) finished: %zu row(s) -> %s\n", o.file.c_str(), r.finished, c.tasks, r.rows,
              r.csv.string().c_str());
  std::printf("figure: %s\n", r.figure.empty() ? ("none (" + r.figure_note + ")").c_str() : r.figure.string().c_str());
  if (!r.missing.empty()) {
    std::vector<std::size_t> list;
    for (const auto& m : r.missing) {
      if (list.size() < 50) std::printf("  missing task %zu: %s\n", m.task, m.reason.c_str());
      list.push_back(m.task);
    }
    std::printf("%zu missing; run them with `bouncekit campaign run %s`, or resubmit them: sbatch --array=%s %s\n",
                list.size(), o.file.c_str(), array_list(list).c_str(),
                (c.out / "slurm" / (c.name + ".sbatch")).string().c_str());
  }
  return 0;
}

}  // namespace

Runner add_campaign(CLI::App& app) {
  auto o = std::make_shared<CampaignOptions>();
  auto* cmd = app.add_subcommand("campaign", "many runs from one TOML file: plan, run here or on Slurm, collect");
  cmd->require_subcommand(1);
  auto file = [&](CLI::App* s) { s->add_option("file", o->file, "campaign file (TOML; docs/campaign.md)")->required(); };
  auto* p = cmd->add_subcommand("plan", "print the tasks and an estimate of each one's cost; writes nothing");
  file(p);
  auto* r = cmd->add_subcommand("run", "run the tasks here (skipping finished ones, resuming killed ones), or one task");
  file(r);
  r->add_option("--jobs", o->jobs, "reduced: threads per task; cfd: tasks at a time")->check(CLI::Range(1, 256));
  r->add_option("--task", o->task, "run only task K (0-based; what a Slurm array element runs)");
  r->add_flag("--quiet", o->quiet, "no progress output");
  auto* s = cmd->add_subcommand("slurm", "write an sbatch script for a Slurm job array over the tasks");
  file(s);
  s->add_option("--partition", o->slurm.partition, "Slurm partition");
  s->add_option("--time", o->slurm.time, "time limit per task (default: 3x the estimate + 5 min)");
  s->add_option("--mem", o->slurm.mem, "memory per task, e.g. 4000M (default: 1.5x the estimate)");
  s->add_option("--max-running", o->slurm.max_running, "at most N array elements at once (%N)")->check(CLI::Range(1, 1000000));
  s->add_option("--cpus", o->slurm.cpus, "cores per array element (the reduced tasks' threads)")->check(CLI::Range(1, 256));
  auto* c = cmd->add_subcommand("collect", "merge the finished tasks into one CSV and a figure; list the missing ones");
  file(c);
  return [o, p, r, s, c] {
    if (p->parsed()) return plan(*o);
    if (r->parsed()) return run(*o);
    if (s->parsed()) return slurm(*o);
    if (c->parsed()) return collect_cmd(*o);
    return 1;
  };
}

}  // namespace bouncekit::app
