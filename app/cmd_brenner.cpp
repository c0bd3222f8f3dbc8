// `bouncekit brenner --gap H`: Brenner's drag correction lambda(h) of a sphere
// moving normal to a wall (eq 5.6), its asymptote and far field.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/output.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {
using namespace bouncekit::reduced;

Runner add_brenner(CLI::App& app) {
  auto gap = std::make_shared<double>(NAN);
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("brenner", "drag correction lambda(h) of a sphere moving normal to a wall (eq 5.6)");
  cmd->add_option("--gap", *gap, "gap between sphere surface and wall, in units of a, [1e-14, 1e6]")
      ->required()->check(real_in(1e-14, 1e6));
  cmd->add_flag("--json", *json, "print one JSON object");
  return [gap, json] {
    const BrennerValue v = brenner(*gap);
    if (*json) {
      std::cout << brenner_json(*gap).dump(2) << "\n";
    } else {
      std::printf("gap/a       = %.10g\nlambda      = %.15g  (%s)\nasymptote   = %.15g  (a/h - ln(h/a)/5 + 0.97128)\n"
                  "far field   = %.15g  (1 + 9/8 a/(a+h))\n",
                  *gap, v.lambda, v.terms ? ("series, " + std::to_string(v.terms) + " terms").c_str() : "asymptote",
                  v.asymptote, brenner_far_field(*gap));
    }
    return 0;
  };
}

}  // namespace bouncekit::app
