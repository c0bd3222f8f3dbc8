// Check `legendre`: Legendre et al.'s correlation eps/e_dc = exp(-beta/St*)
// (paper eq 5.3, beta = 35) fitted to the reduced model.
//
// Physics: St* = (rho_p + rho_f/2) V_inf d/(9 mu) (eq 5.2). Legendre et al.
// (2006) found beta = 35 across experiments with solid spheres and drops.
// Expected:
//   - the fit recovers beta = 35 from the correlation table in data/: a guard
//     on the fitting itself (the table is exp(-35/St*)), not a validation;
//     table values carry 5 decimals, which moves beta by < 2e-3; tolerance 0.01;
//   - for the reduced model beta depends on the roughness: a smoother sphere
//     dissipates more in the film, so beta must fall monotonically as h_min
//     grows (the paper's Fig. 21, qualitatively);
//   - the h_min at which the model gives beta = 35 is reported. It lies far
//     below the paper's 0.7 um: the model's film dissipates too little at
//     sub-micron roughness. The isolated-sphere history force does not close
//     that gap (check history-roughness: it raises eps).
// No experimental points (Gondret et al. 2002) are in data/: only the
// correlation is fitted beside the model.
#include <cmath>
#include <cstdio>

#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/gsl.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/reference_data.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

namespace {
constexpr double kRhoRatio = 7.8 / 0.935;  // steel in oil, §5.3
constexpr double kEdc = 0.97;

double legendre(double St_star, std::span<const double> p) { return std::exp(-p[0] / St_star); }

struct BetaFit {
  double beta, se, rms;
  std::size_t points;
};

// beta for one roughness height over St_t 5..2000; runs that do not rebound are left out.
BetaFit fit_model(double h_min, int jobs, std::vector<SweepRow>* keep = nullptr) {
  SphereWallParams base;
  base.rho_ratio = kRhoRatio;
  base.e_dc = kEdc;
  base.St_t = 1.0;
  base.h_min = h_min;
  const auto rows = run_sweep(parse_range("5:2000:40log", "St"), {h_min}, base, jobs);
  std::vector<double> x, y;
  for (const auto& r : rows)
    if (r.bounce.rebound) x.push_back(r.bounce.St_star), y.push_back(r.bounce.eps_over_edc);
  const auto f = gsl::fit_nonlinear(x, y, legendre, {35.0});
  if (keep) keep->insert(keep->end(), rows.begin(), rows.end());
  return {f.params[0], f.std_errors[0], f.rms, x.size()};
}
}  // namespace

CheckResult check_legendre(const CheckContext& ctx) {
  CheckResult res;
  res.summary = "beta fitted with gsl_multifit_nlinear (trust region; standard error from the covariance scaled "
                "by chi^2/(n-p)) to the reduced model over 5 <= St_t <= 2000 for each h_min, steel in oil, e_dc = 0.97.";
  {
    const Table t = read_table(ctx.data_dir / "legendre2006_correlation.csv");
    const auto f = gsl::fit_nonlinear(t.column("St_star"), t.column("e_over_edry"), legendre, {20.0});
    res.items.push_back({.name = "beta fitted to the correlation table",
                         .kind = Kind::invariant,
                         .measured = f.params[0],
                         .expected = 35.0,
                         .tolerance = 0.01,
                         .source = "the table is exp(-35/St*): the fit must give it back (its 5 decimals move beta "
                                   "by < 2e-3)"});
  }
  const std::vector<double> hmins = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
  std::vector<SweepRow> rows;
  std::vector<BetaFit> fits;
  for (double h : hmins) fits.push_back(fit_model(h, ctx.jobs, &rows));
  std::string dat = "# bouncekit: beta of eps/e_dc = exp(-beta/St*) fitted to the reduced model\n"
                    "# columns: h_min/a, beta, std_error, rms residual, points\n";
  bool monotone = true;
  for (std::size_t i = 0; i < hmins.size(); ++i) {
    char name[64], note[128], line[128];
    std::snprintf(name, sizeof name, "beta at h_min/a = %g", hmins[i]);
    std::snprintf(note, sizeof note, "± %.2g (std. error), rms residual %.3f over %zu rebounding runs", fits[i].se,
                  fits[i].rms, fits[i].points);
    res.items.push_back({.name = name, .measured = fits[i].beta, .expected = 35.0, .note = note});
    std::snprintf(line, sizeof line, "%.6g,%.8g,%.4g,%.4g,%zu\n", hmins[i], fits[i].beta, fits[i].se, fits[i].rms,
                  fits[i].points);
    dat += line;
    if (i > 0 && !(fits[i].beta < fits[i - 1].beta)) monotone = false;
  }
  res.items.push_back({.name = "beta falls monotonically as h_min grows",
                       .kind = Kind::validation,
                       .measured = monotone ? 1.0 : 0.0,
                       .expected = 1.0,
                       .source = "§5.3, Fig. 21: smoother spheres lose more in the film (qualitative: exact)"});

  // h_min with beta = 35: Brent in ln h_min over the model's whole range of roughness.
  auto h_of = [](double lnh) { return std::max(kMinContactGap, std::min(1e-6, std::exp(lnh))); };
  const double beta_smoothest = fit_model(kMinContactGap, ctx.jobs).beta;
  res.items.push_back({.name = "beta at the smoothest accepted h_min/a = 1e-10",
                       .measured = beta_smoothest,
                       .expected = 35.0,
                       .note = "the model's largest beta"});
  double h35 = NAN;
  if (beta_smoothest >= 35.0) {
    const double s = gsl::find_root([&](double lnh) { return fit_model(h_of(lnh), ctx.jobs).beta - 35.0; },
                                    std::log(kMinContactGap), std::log(1e-6), 1e-3, 0.0, "beta(h_min) = 35");
    h35 = h_of(s);
  } else {
    res.notes.push_back("No roughness height h_min/a >= 1e-10 gives beta = 35: the reduced model's film loses too "
                        "little momentum, so it overestimates eps at every St (the isolated-sphere history force "
                        "raises eps further: check history-roughness).");
  }
  char note[200] = "—";
  if (std::isfinite(h35))
    std::snprintf(note, sizeof note,
                  "for a = 1.5 mm (steel sphere of §5.3) that is %.3g nm, far below the 0.7 um with which the "
                  "paper's CFD follows the correlation (Fig. 20): the reduced model overestimates eps",
                  h35 * 1.5e-3 * 1e9);
  res.items.push_back({.name = "h_min/a at which the model gives beta = 35", .measured = h35, .note = note});

  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "Legendre's beta fitted to the reduced model against roughness";
    f.xlabel = "h_min / a";
    f.ylabel = "beta";
    f.logx = true;
    f.key = "top right";
    f.series = {{"legendre_beta.dat", "1:2:3", "reduced model (± std. error)", "yerrorlines lw 2 pt 7", ""},
                {"", "35", "published beta = 35", "lines lw 2 dt 2 lc rgb 'black'", ""}};
    res.figures.push_back(draw_figure(ctx, "legendre_beta.dat", dat, "legendre_beta.png", f,
                                      "beta of the exp(-beta/St*) correlation that best fits the model, per "
                                      "roughness height."));
  }
  return res;
}

const CheckRegistration kLegendre{{
    .name = "legendre",
    .title = "Legendre's correlation eps/e_dc = exp(-beta/St*) fitted to the model (eq 5.3)",
    .run = check_legendre,
    .cost_s = 1,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
