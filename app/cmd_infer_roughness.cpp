// `bouncekit infer-roughness`: the roughness height h_min that reproduces a
// measured coefficient of restitution, with the reduced model.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/reduced/output.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {
using namespace bouncekit::reduced;

Runner add_infer_roughness(CLI::App& app) {
  struct Options {
    std::optional<double> St, St_impact;
    double eps = NAN, rho_ratio = 7.8 / 0.935, edc = 0.97, h0 = 20.0;
    std::string added_mass = "fit";
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("infer-roughness", "the roughness height h_min that reproduces a measured eps");
  auto* st = cmd->add_option("--St", o->St, "terminal-velocity Stokes number St_t, as in `reduced`")
                 ->check(real_number());
  auto* si = cmd->add_option("--St-impact", o->St_impact,
                             "or the measured impact Stokes number St = rho_p V_inf d/(9 mu)")
                 ->check(real_number());
  st->excludes(si);
  cmd->add_option("--eps", o->eps, "measured eps = U(t_c+)/V_inf, in (0, e_dc]")->required()->check(real_number());
  cmd->add_option("--rho-ratio", o->rho_ratio, "rho_p/rho_f, > 1 (default: steel in oil, 8.342)")->check(real_number());
  cmd->add_option("--edc", o->edc, "dry coefficient of restitution, [0, 1] (default 0.97)")->check(real_number());
  cmd->add_option("--h0", o->h0, "initial gap / a, (0, 1e6] (default 20)")->check(real_in(0, 1e6, true));
  cmd->add_option("--added-mass", o->added_mass, "fit | milne-thomson | constant")
      ->check(CLI::IsMember({"fit", "milne-thomson", "constant"}));
  cmd->add_flag("--json", o->json, "print one JSON object");
  return [o] {
    if (!o->St && !o->St_impact) throw InputError("infer-roughness: give --St (St_t) or --St-impact");
    SphereWallParams p;
    p.rho_ratio = o->rho_ratio;
    p.e_dc = o->edc;
    p.h0 = o->h0;
    p.h_min = 1e-3;  // replaced by the search
    p.added_mass.model = parse_added_mass(o->added_mass);
    p.St_t = o->St ? *o->St : terminal_stokes(*o->St_impact, p.h0);
    p.validate();
    const RoughnessEstimate r = infer_roughness(p, o->eps);
    if (o->json) {
      const nlohmann::json j = roughness_json(p, o->eps, r);
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("h_min/a = %.6g   (model eps = %.8f for target %.8f; St_t = %.6g, St = %.6g, St* = %.6g; %d model runs)\n",
                  r.h_min, r.eps, o->eps, p.St_t, r.St, r.St_star, r.model_runs);
      std::printf("reachable at this St: %.6f (h_min/a = 1e-10) to %.6f (h_min/a = %.3g)\n", r.eps_smoothest,
                  r.eps_roughest, r.h_hi);
    }
    return 0;
  };
}

}  // namespace bouncekit::app
