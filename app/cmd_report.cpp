// `bouncekit report --out DIR`: the validation report, every check with its
// figures, the sweep figures and the versions (index.md and index.html).
#include <cstdio>
#include <string>
#include <memory>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/report.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {

Runner add_report(CLI::App& app) {
  auto o = std::make_shared<verify::ReportOptions>();
  o->jobs = default_jobs();
  auto* cmd = app.add_subcommand("report", "validation report: every check, the sweep figures, versions (index.md/html)");
  cmd->add_option("--out", o->out, "output directory")->required()->check(non_empty_path());
  cmd->add_flag("--full", o->full, "paper-resolution sweeps (slower)");
  cmd->add_option("--jobs", o->jobs, "worker threads")->check(integer_in(1, 256));
  return [o] {
    check_output_dir(o->out, "--out");
    const verify::Tally t = verify::write_report(*o);
    const bool ok = t.ok();
    std::printf("report: %s/index.html and index.md written. %s\n", o->out.c_str(), t.sentence().c_str());
    return ok ? 0 : 1;
  };
}

}  // namespace bouncekit::app
