// `bouncekit verify [NAMES]`: the checks, printed or as JSON / JUnit (the report: cmd_report.cpp).
#include <cerrno>
#include <cstdio>
#include <cstdlib>  // mkdtemp (POSIX)
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/junit.hpp"
#include "bouncekit/verify/report.hpp"
#include "bouncekit/version.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {

namespace {
// A fresh directory for this process's check runs (two verify processes
// sharing one wrote into each other's runs). An unusable TMPDIR is an output error.
std::filesystem::path make_scratch_dir() {
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  const char* env = std::getenv("TMPDIR");
  if (ec)
    throw IoError("verify: the temporary directory" + (env ? " TMPDIR=" + std::string(env) : std::string()) +
                  " is unusable: " + ec.message() + "; set TMPDIR to a writable directory or give --report-dir");
  std::string tmpl = (tmp / "bouncekit-verify-XXXXXX").string();
  if (!::mkdtemp(tmpl.data()))
    throw IoError("verify: cannot create a directory like " + tmpl + ": " + std::strerror(errno) +
                  "; set TMPDIR to a writable directory or give --report-dir");
  return tmpl;
}

void print_results(const std::vector<verify::CheckResult>& results) {
  for (const auto& r : results) {
    std::printf("== %s: %s  [%s, %.2f s]\n", r.name.c_str(), r.title.c_str(), r.pass() ? "PASS" : "FAIL", r.seconds);
    for (const auto& m : r.items) {
      std::printf("   %-6s %-10s %-46s measured %-13.7g", m.verdict_text().c_str(), verify::to_string(m.kind),
                  m.name.c_str(), m.measured);
      if (m.kind != verify::Kind::report) std::printf(" expected %-13.7g %s", m.expected, m.criterion().c_str());
      std::printf("\n");
      if (!m.source.empty()) std::printf("          source: %s\n", m.source.c_str());
      if (!m.note.empty()) std::printf("          %s\n", m.note.c_str());
      if (m.accepted)
        std::printf("          accepted miss (%.6g ± %.3g): %s\n", m.accepted->value, m.accepted->band,
                    m.accepted->reason.c_str());
      if (!m.failure().empty()) std::printf("          FAILS: %s\n", m.failure().c_str());
    }
    for (const auto& n : r.notes) std::printf("   note: %s\n", n.c_str());
  }
}
}  // namespace

Runner add_verify(CLI::App& app) {
  auto names = std::make_shared<std::vector<std::string>>();
  auto json = std::make_shared<bool>(false);
  auto jobs = std::make_shared<int>(default_jobs());
  auto full = std::make_shared<bool>(false);
  auto report_dir = std::make_shared<std::string>();
  auto junit = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("verify", "cross-checks against theory and reference data (PASS/FAIL)");
  std::string known;
  for (const auto& c : verify::all_checks()) known += " " + c.name;
  cmd->add_option("names", *names, "checks to run (default all):" + known);
  cmd->add_flag("--json", *json, "print the results as JSON");
  cmd->add_option("--jobs", *jobs, "worker threads")->check(integer_in(1, 256));
  auto quick_flag = std::make_shared<bool>(false);  // the default; accepted so scripts can say so
  auto* quick = cmd->add_flag("--quick", *quick_flag, "coarse versions of the checks (the default; what CI runs)");
  cmd->add_flag("--full", *full, "paper/issue-resolution versions of the checks, e.g. the 128^2 cavity (slow)")
      ->excludes(quick);
  cmd->add_option("--report-dir", *report_dir,
                  "write the checks' figures and runs under this directory (default: runs in a new directory "
                  "bouncekit-verify-XXXXXX of the temp directory)")
      ->check(non_empty_path());
  cmd->add_option("--junit", *junit, "also write the items as JUnit XML (one test case each) for CI")
      ->check(non_empty_path());
  return [names, json, jobs, full, quick_flag, report_dir, junit] {
    verify::CheckContext ctx;
    ctx.data_dir = verify::default_data_dir();
    ctx.jobs = *jobs;
    ctx.full = *full;
    ctx.report_dir = *report_dir;
    if (!ctx.report_dir.empty()) check_output_dir(ctx.report_dir, "--report-dir");
    if (ctx.report_dir.empty()) ctx.scratch_dir = make_scratch_dir();
    const auto results = verify::run_checks(*names, ctx);
    // Kept when a check wrote runs there (they are the evidence), else removed.
    std::error_code ec;
    const bool kept = !ctx.scratch_dir.empty() && !std::filesystem::remove(ctx.scratch_dir, ec);
    if (!junit->empty()) verify::write_junit(*junit, results, "bouncekit.verify");
    const verify::Tally tally = verify::tally_results(results);
    const bool ok = tally.ok();
    if (*json) {
      nlohmann::json j{{"code_version", version_string()}, {"full", ctx.full}, {"all_pass", ok},
                       {"counts", tally.to_json()}, {"checks", nlohmann::json::array()}};
      for (const auto& r : results) j["checks"].push_back(r.to_json());
      std::cout << j.dump(2) << "\n";
    } else {
      print_results(results);
      if (kept) std::printf("the checks' runs are in %s\n", ctx.scratch_dir.c_str());
      std::printf("%s: %zu check(s). %s\n", ok ? "ALL PASS" : "SOME FAILED", results.size(), tally.sentence().c_str());
    }
    return ok ? 0 : 1;
  };
}

}  // namespace bouncekit::app
