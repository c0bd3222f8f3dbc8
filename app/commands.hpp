#pragma once
// Subcommands of `bouncekit`. Each registers its flags on the CLI11 app and
// returns the function that runs it (after parsing) and yields the exit status.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace bouncekit::app {

using Runner = std::function<int()>;

// Worker threads by default: every hardware thread.
int default_jobs();

Runner add_reduced(CLI::App& app);
Runner add_brenner(CLI::App& app);
Runner add_sweep(CLI::App& app, const std::string& command_line);
Runner add_verify(CLI::App& app);
Runner add_report(CLI::App& app);
Runner add_bench(CLI::App& app);
Runner add_cfd(CLI::App& app);
Runner add_bench_cfd(CLI::App& app);
Runner add_infer_roughness(CLI::App& app);
Runner add_ehd(CLI::App& app);
Runner add_assess(CLI::App& app);
Runner add_campaign(CLI::App& app);

// Runs the whole command line; maps errors onto exit statuses:
// 0 ok, 1 a check failed / not available, 2 bad input, 3 numerical failure, 4 I/O failure.
int run(int argc, char** argv);

}  // namespace bouncekit::app
