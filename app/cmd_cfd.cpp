// `bouncekit cfd CASE.toml --out DIR [--resume | --branch-from CHECKPOINT]`: a CFD run from a case file (cfd/run.hpp).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <memory>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/format.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {

namespace {
struct CfdOptions {
  std::string case_file, out, branch_from;
  bool resume = false, quiet = false;
};
}  // namespace

Runner add_cfd(CLI::App& app) {
  auto o = std::make_shared<CfdOptions>();
  auto* cmd = app.add_subcommand("cfd", "run a CFD case file (DLM/SIMPLE solver with rigid particles)");
  cmd->add_option("case", o->case_file, "case file (TOML), e.g. verify/cases/cavity-re100.toml")
      ->required()->check(non_empty_path());
  cmd->add_option("--out", o->out, "output directory (created if needed)")->required()->check(non_empty_path());
  cmd->add_flag("--resume", o->resume, "continue from DIR/checkpoint.bkc (same case; t_end/max_steps may grow)");
  cmd->add_option("--branch-from", o->branch_from,
                  "start from another run's checkpoint taken before any contact: the same case but for "
                  "collision.h_min and collision.e_dc")
      ->excludes(cmd->get_option("--resume"))->check(non_empty_path());
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  return [o] {
    const cfd::CfdCase c = cfd::load_case(o->case_file);
    check_output_dir(o->out, "--out");
    cfd::RunOptions opt;
    opt.out = o->out;
    opt.resume = o->resume;
    opt.branch_from = o->branch_from;
    opt.quiet = o->quiet;
    const cfd::RunResult r = cfd::run_case(c, opt);
    std::cout << "bouncekit cfd: " << r.steps << " steps, t = " << fmt_g(r.t)
              << (c.steady ? (r.converged ? ", steady state reached" : ", NOT converged to a steady state") : "")
              << ", max continuity residual " << fmt_g(r.max_continuity, 3) << "; summary in " << r.summary_file
              << "\n";
    if (r.status == "stopped_at_max_steps") {
      std::cout << "bouncekit cfd: STOPPED AT max_steps = " << c.max_steps << " before t_end = " << fmt_g(c.t_end)
                << " (raise [time] max_steps and run again with --resume to go on)\n";
      return 1;
    }
    return c.steady && !r.converged ? 1 : 0;
  };
}

}  // namespace bouncekit::app
