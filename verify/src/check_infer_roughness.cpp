// Check `infer-roughness`: the inverse problem of the reduced model, and its
// Monte-Carlo band, against exactly known answers.
//
// Round trip: eps is computed for known (St_t, h_min), then infer_roughness
// must return that h_min. eps(ln h_min) has slope e_dc/St (check
// roughness-log), so an eps tolerance of 1e-7 moves h_min by ~1e-7 St/e_dc
// relative; with the model's own error of ~3e-7 in eps (rtol 1e-10) the
// expected agreement is 1e-4 relative at St_t <= 300.
// Band: with only e_dc uncertain, eps = e_dc V_impact/V_inf is exactly
// proportional to e_dc (V_impact does not depend on it), so the 2.5% and
// 97.5% quantiles of eps are eps(0.97)/0.97 (0.97 -+ 1.96 s). With N = 4000
// samples the Monte-Carlo standard error of those quantiles is 0.042 s;
// the tolerance is 4 standard errors.
#include <cmath>
#include <cstdio>

#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

CheckResult check_infer_roughness(const CheckContext& ctx) {
  CheckResult res;
  res.summary = "h_min recovered from the eps it produces (Brent in ln h_min), and a Monte-Carlo band on eps "
                "against its closed form; steel in oil, e_dc = 0.97.";
  SphereWallParams base;
  base.rho_ratio = 7.8 / 0.935;
  base.e_dc = 0.97;
  const double cases[][2] = {{30, 1e-5}, {58, 3e-4}, {100, 1e-3}, {301, 1e-2}};
  for (const auto& c : cases) {
    SphereWallParams p = base;
    p.St_t = c[0];
    p.h_min = c[1];
    const double eps = simulate(p).bounces.front().eps;
    const RoughnessEstimate r = infer_roughness(p, eps);
    char name[96], note[128];
    std::snprintf(name, sizeof name, "St_t = %g: h_min/a recovered from eps = %.6f", c[0], eps);
    std::snprintf(note, sizeof note, "%d model runs; eps tolerance 1e-7 moves h_min by ~1e-7 St/e_dc", r.model_runs);
    res.items.push_back({.name = name,
                         .kind = Kind::invariant,
                         .measured = r.h_min,
                         .expected = c[1],
                         .tolerance = 1e-4,
                         .compare = Compare::rel,
                         .source = std::string("the inverse of the model's own map gives back its input; ") + note});
  }
  {
    SphereWallParams p = base;
    p.St_t = 58;
    p.h_min = 1e-4;
    const double eps = simulate(p).bounces.front().eps;
    const double s = 0.005;
    const auto band = propagate(p, parse_uncertainty("edc=0.97+-0.005"), 4000, 7, ctx.jobs);
    const double k = eps / 0.97;
    res.items.push_back({.name = "band: 2.5% quantile of eps (e_dc = 0.97 ± 0.005)",
                         .kind = Kind::validation,
                         .measured = band.eps.lo,
                         .expected = k * (0.97 - 1.96 * s),
                         .tolerance = 4 * 0.042 * s * k,
                         .source = "closed form eps/e_dc (0.97 - 1.96 s) (header); 4 Monte-Carlo standard errors"});
    res.items.push_back({.name = "band: median of eps",
                         .kind = Kind::validation,
                         .measured = band.eps.median,
                         .expected = eps,
                         .tolerance = 4 * 0.016 * s * k,
                         .source = "closed form: the median of a normal; 4 s.e. of 1.25 s/sqrt(N) = 0.02 s"});
    res.items.push_back({.name = "band: 97.5% quantile of eps",
                         .kind = Kind::validation,
                         .measured = band.eps.hi,
                         .expected = k * (0.97 + 1.96 * s),
                         .tolerance = 4 * 0.042 * s * k,
                         .source = "closed form eps/e_dc (0.97 + 1.96 s) (header); 4 Monte-Carlo standard errors"});
  }
  return res;
}

const CheckRegistration kInferRoughness{{
    .name = "infer-roughness",
    .title = "Roughness inferred from eps, and Monte-Carlo bands, against known answers",
    .run = check_infer_roughness,
    .cost_s = 8,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
