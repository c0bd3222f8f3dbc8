#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <iostream>
#include <thread>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/gsl.hpp"
#include "bouncekit/version.hpp"
#include "commands.hpp"

namespace bouncekit::app {

int default_jobs() { return int(std::max(1u, std::thread::hardware_concurrency())); }

int run(int argc, char** argv) {
  gsl::init();
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app("bouncekit: particles colliding with walls in a viscous fluid — reduced models, CFD, verification");
  app.set_version_flag("--version", std::string("bouncekit ") + version_string());
  app.require_subcommand(1);
  std::vector<std::pair<std::string, Runner>> runners{
      {"reduced", add_reduced(app)}, {"brenner", add_brenner(app)},
      {"sweep", add_sweep(app, command_line)}, {"verify", add_verify(app)},
      {"report", add_report(app)}, {"bench", add_bench(app)}, {"cfd", add_cfd(app)}, {"bench-cfd", add_bench_cfd(app)},
      {"infer-roughness", add_infer_roughness(app)}, {"ehd", add_ehd(app)}, {"assess", add_assess(app)},
      {"campaign", add_campaign(app)}};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (app.get_subcommands().empty()) {  // no known subcommand: say which there are
      std::string names;
      for (const auto& [name, runner] : runners) names += (names.empty() ? "" : ", ") + name;
      const bool named = argc > 1 && argv[1][0] != '-';
      what = (named ? "unknown subcommand '" + std::string(argv[1]) + "'" : std::string("a subcommand is required")) +
             "; one of: " + names;
    }
    std::cerr << "bouncekit: error: " << what << "\n(run 'bouncekit --help' or 'bouncekit SUBCOMMAND --help')\n";
    return 2;
  }
  try {
    for (auto& [name, runner] : runners)
      if (app.got_subcommand(name)) return runner();
  } catch (const InputError& e) {
    std::cerr << "bouncekit: error: " << e.what() << "\n";
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << "bouncekit: numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const IoError& e) {
    std::cerr << "bouncekit: output error: " << e.what() << "\n";
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {  // a file-system call without its own check
    std::cerr << "bouncekit: output error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "bouncekit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}

}  // namespace bouncekit::app
