// Check `roughness-log`: §5.3's claim that for St > 30 the slope of eps
// against ln h_min is inversely proportional to St.
//
// Physics: in the lubrication region lambda ~ a/h, so eq 5.5 gives
//   St_t (1 + C_M rho_f/rho_p) dU = -(a/h) dh   =>   Delta U = ln(h_1/h_min) / (St_t (1 + C_M(0)/R)),
// and with eps = e_dc (V_inf - Delta U)/V_inf:
//   d eps / d ln h_min = e_dc / (St (1 + C_M(0) rho_f/rho_p)),   St = St_t V_inf.
// Expected: eps linear in ln h_min (R^2 > 0.99), and slope * St the same for
// every St, equal to e_dc/(1 + C_M(0)/R) = 0.9086 for steel in oil with the
// fit eq 5.4. The neglected pieces (gravity during the short lubrication
// phase, C_M varying over the gap where the velocity is lost, the O(ln h)
// terms of lambda) are O(1/St) and O(h) corrections: observed 0.1%; the
// tolerance is 0.5%.
#include <cmath>
#include <cstdio>
#include <map>

#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/gsl.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

namespace {
constexpr double kRhoRatio = 7.8 / 0.935;  // steel in oil, §5.3
constexpr double kEdc = 0.97;
const std::vector<double> kStokes = {30, 58, 100, 301, 1000};
}  // namespace

CheckResult check_roughness_log(const CheckContext& ctx) {
  CheckResult res;
  SphereWallParams base;
  base.rho_ratio = kRhoRatio;
  base.e_dc = kEdc;
  base.St_t = 1.0;
  base.h_min = 1e-3;
  const auto hmin = parse_range("1e-5:1e-2:13log", "hmin");
  const auto rows = run_sweep(kStokes, hmin, base, ctx.jobs);
  const double theory = kEdc / (1.0 + base.added_mass.value(0.0) / kRhoRatio);
  res.summary = "Reduced model, rho_p/rho_f = 8.342, e_dc = 0.97, 13 roughness heights 1e-5 <= h_min/a <= 1e-2 "
                "per St_t; eps fitted against ln(h_min/a) with gsl_fit_linear.";

  std::string dat = "# bouncekit: eps against ln(h_min/a) with the linear fit, per St_t\n"
                    "# columns: h_min/a, eps, fit; one block per St_t\n";
  std::vector<double> products;
  for (std::size_t i = 0; i < kStokes.size(); ++i) {
    std::vector<double> x, y;
    double St = 0;
    for (std::size_t j = 0; j < hmin.size(); ++j) {
      const auto& r = rows[i * hmin.size() + j];
      x.push_back(std::log(r.h_min));
      y.push_back(r.bounce.eps);
      St = r.bounce.St;  // V_inf does not depend on h_min (it is reached far from the wall)
    }
    const auto fit = gsl::fit_linear(x, y);
    char name[96];
    std::snprintf(name, sizeof name, "St_t = %g: R^2 of eps vs ln h_min", kStokes[i]);
    res.items.push_back({.name = name,
                         .kind = Kind::validation,
                         .measured = fit.r_squared,
                         .expected = 0.99,
                         .compare = Compare::above,
                         .source = "§5.3 and Sundararajakumar & Koch 1996: eps is linear in ln h_min (R^2 > 0.99)"});
    std::snprintf(name, sizeof name, "St_t = %g: slope", kStokes[i]);
    char note[96];
    std::snprintf(note, sizeof note, "± %.2g (standard error); impact St = %.4g", std::sqrt(fit.cov11), St);
    res.items.push_back({.name = name, .measured = fit.slope, .note = note});
    std::snprintf(name, sizeof name, "St_t = %g: slope * St", kStokes[i]);
    res.items.push_back({.name = name,
                         .kind = Kind::validation,
                         .measured = fit.slope * St,
                         .expected = theory,
                         .tolerance = 5e-3,
                         .compare = Compare::rel,
                         .source = "lubrication theory e_dc/(1 + C_M(0)/R) (the header); its neglected O(1/St), O(h) "
                                   "terms bound the difference by 0.5%"});
    products.push_back(fit.slope * St);
    for (std::size_t j = 0; j < x.size(); ++j) {
      char line[96];
      std::snprintf(line, sizeof line, "%.8g,%.10g,%.10g\n", hmin[j], y[j], fit.intercept + fit.slope * x[j]);
      dat += line;
    }
    dat += "\n\n";
  }
  double lo = products.front(), hi = products.front(), mean = 0;
  for (double p : products) lo = std::min(lo, p), hi = std::max(hi, p), mean += p / double(products.size());
  res.items.push_back({.name = "spread of slope * St over St (max-min)/mean",
                       .kind = Kind::validation,
                       .measured = (hi - lo) / mean,
                       .expected = 0.0,
                       .tolerance = 5e-3,
                       .source = "§5.3: the slope goes as 1/St; constant within the 0.5% the theory neglects"});

  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "eps against ln h_min: reduced model and linear fits (cf. paper Fig. 23)";
    f.xlabel = "h_min / a";
    f.ylabel = "eps";
    f.logx = true;
    f.key = "bottom right";
    for (std::size_t i = 0; i < kStokes.size(); ++i) {
      char t[32];
      std::snprintf(t, sizeof t, "St_t = %g", kStokes[i]);
      f.series.push_back({"roughness_log.dat", "1:2", t, "points pt 7 ps 0.8", "index " + std::to_string(i)});
      f.series.push_back({"roughness_log.dat", "1:3", "", "lines lw 1 lc rgb 'gray'", "index " + std::to_string(i)});
    }
    res.figures.push_back(draw_figure(ctx, "roughness_log.dat", dat, "roughness_log.png", f,
                                      "eps is linear in ln h_min, with slope * St constant."));
  }
  return res;
}

const CheckRegistration kRoughnessLog{{
    .name = "roughness-log",
    .title = "Slope of eps against ln h_min is inversely proportional to St (§5.3)",
    .run = check_roughness_log,
    .cost_s = 1,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
