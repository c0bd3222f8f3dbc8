// The JSON records of `bouncekit brenner | infer-roughness | ehd` and of
// `reduced --uncertainty`, shared by the CLI and the Python module (output.hpp),
// so that the two give the same fields and the same numbers.
#include <cmath>

#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::reduced {
using nlohmann::json;

json brenner_json(double gap) {
  const BrennerValue v = brenner(gap);
  return {{"gap", gap}, {"lambda", v.lambda}, {"asymptote", v.asymptote}, {"terms", v.terms},
          {"far_field", brenner_far_field(gap)}};
}

json roughness_json(const SphereWallParams& p, double eps_target, const RoughnessEstimate& r) {
  return {{"code_version", version_string()}, {"parameters", to_json(p)},
          {"eps_target", eps_target}, {"h_min", r.h_min}, {"eps", r.eps}, {"St_t", p.St_t},
          {"St", r.St}, {"St_star", r.St_star}, {"model_runs", r.model_runs},
          {"search_range", {r.h_lo, r.h_hi}},
          {"eps_range", {r.eps_smoothest, r.eps_roughest}},
          {"note", "h_min in units of the sphere radius a; reduced Re<<1 model without history force"}};
}

json band_json(const Band& b) {
  return {{"median", b.median}, {"lo_2.5", b.lo}, {"hi_97.5", b.hi}, {"mean", b.mean}, {"sd", b.sd},
          {"samples", b.samples}};
}

json uncertainty_json(const std::string& spec, std::uint64_t seed, const UncertaintyResult& u) {
  return {{"spec", spec}, {"seed", seed}, {"eps", band_json(u.eps)}, {"eps_over_edc", band_json(u.eps_over_edc)}};
}

json ehd_json(const EhdParams& p, const EhdResult& r) {
  return {{"model", "EHD collision, Davis, Serayssol & Hinch (1986), elastic sphere on a rigid wall"},
          {"parameters",
           {{"St", p.St}, {"epsilon", p.epsilon}, {"n", p.grid.n}, {"rho_max", p.grid.rho_max},
            {"rho_a", p.grid.resolved_rho_a(p.epsilon)}, {"rtol", p.rtol}}},
          {"e_definition", "rebound velocity when back at the initial separation x0 / approach velocity at x0"},
          {"returned", r.returned}, {"e", r.e}, {"v_rebound_max", r.v_rebound_max},
          {"x_min", r.x_min}, {"h_min", number_or_null(r.h_min)}, {"p_max", number_or_null(r.p_max)},
          {"h_min_rebound", number_or_null(r.h_min_rebound)}, {"p_min", number_or_null(r.p_min)},
          {"force_max", r.force_max}, {"t_turn", r.t_turn}, {"t_return", r.t_return},
          {"t_contact", number_or_null(r.t_contact)},
          {"energy",
           {{"kinetic_in", r.ke_in}, {"kinetic_out", r.ke_out}, {"elastic_max", r.elastic_max},
            {"elastic_end", r.elastic_end}, {"dissipated", r.dissipated}, {"balance_error", r.energy_error}}},
          {"units", "lengths x0 (radial (R x0)^1/2), time x0/V, pressure mu V R/x0^2, force 6 pi mu R^2 V/x0, "
                    "energy m V^2"},
          {"cvode", {{"steps", r.steps}, {"rhs_evals", r.rhs_evals}, {"jac_evals", r.jac_evals}}},
          {"seconds", r.seconds}};
}

}  // namespace bouncekit::reduced
