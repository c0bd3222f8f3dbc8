// `bouncekit cfd CASE.toml --out DIR [--resume]`: a CFD run from a case file (cfd/run.hpp).
#include <iostream>
#include <memory>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/format.hpp"
#include "commands.hpp"

namespace bouncekit::app {

namespace {
struct CfdOptions {
  std::string case_file, out;
  bool resume = false, quiet = false;
};
}  // namespace

Runner add_cfd(CLI::App& app) {
  auto o = std::make_shared<CfdOptions>();
  auto* cmd = app.add_subcommand("cfd", "run a CFD case file (DLM/SIMPLE solver; flows without particles so far)");
  cmd->add_option("case", o->case_file, "case file (TOML), e.g. verify/cases/cavity-re100.toml")->required();
  cmd->add_option("--out", o->out, "output directory (created if needed)")->required();
  cmd->add_flag("--resume", o->resume, "continue from DIR/checkpoint.bkc (same case; t_end/max_steps may grow)");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  return [o] {
    const cfd::CfdCase c = cfd::load_case(o->case_file);
    cfd::RunOptions opt;
    opt.out = o->out;
    opt.resume = o->resume;
    opt.quiet = o->quiet;
    const cfd::RunResult r = cfd::run_case(c, opt);
    std::cout << "bouncekit cfd: " << r.steps << " steps, t = " << fmt_g(r.t)
              << (c.steady ? (r.converged ? ", steady state reached" : ", NOT converged to a steady state") : "")
              << ", max continuity residual " << fmt_g(r.max_continuity, 3) << "; summary in " << r.summary_file
              << "\n";
    return c.steady && !r.converged ? 1 : 0;
  };
}

}  // namespace bouncekit::app
