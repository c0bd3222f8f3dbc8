// Check `cfd-bounce-stokes` (issue 4, case d; paper §5.3, Figs. 19-21): the
// effective restitution eps = V(t_c + 1 ms) / V(t_c^-) of the sphere of
// verify/cases/bounce-roughness.toml (d = 0.3 cm, rho_p 7.8, rho_f 0.935,
// released from rest with its centre 0.6 cm above the wall, e_dc 0.97)
// against the impact Stokes number, swept with the viscosity at fixed
// geometry, for three roughness heights (0.302, 4.8, 77 um): rho_p 7.8 with
// mu for St 15, 30 and 120 calibrated on the d/h = 16 grid of
// sphere-wall-bounce.toml (approach Re 16.2, 32.4, 129.6); St 58 is the
// paper's steel in oil (mu 0.1); St 301 is cfd-bounce-roughness's Re 162 set
// (rho_p 15.635, mu 0.045665). At rho_p 7.8, St 301 is Re 324, and on the
// --full grid its dt 5e-5 diverged 1.2 ms after the contact (measured): the
// refilling gap's flow is too fast for the 3 um cells. Each St runs its approach once and the
// three roughness heights branch from it (bounce_sweep.hpp).
// Items: every contact caught within 1% of h_min (invariant); each St
// beside its target (reported: the swept input, calibrated on another
// grid); and validation against the paper's findings (§5.3):
//   - eps rises with St at every roughness (Fig. 19; Fig. 21 per roughness);
//   - the rougher sphere rebounds more (Fig. 21): eps(77 um) > eps(0.302 um)
//     at every St, with St x the rise beside it (Fig. 23b: the rise goes as 1/St);
//   - beta of eps/e_dc = exp(-beta/St*) (eqs 5.2-5.3) fitted to each
//     roughness against Legendre's 35 (Fig. 20), within the experiments'
//     scatter about the correlation (kBetaTol).
// Quick: St 15, 58 and 301 at 0.302 and 77 um; --full: all five St at
// all three heights. Reported: the reduced model's eps at the same
// parameters (Re << 1, so it over-predicts the approach speed).
// The film below a wall cell is not resolved (the note), so eps is well
// above the correlation at small St: the figures show by how much.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "bounce_sweep.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

// The experiments' scatter about Legendre's correlation, +-0.1 in e at St* >=
// 50 (issue 24), as a band on beta at St* 60: exp(-beta/60) = 0.558 +- 0.1
// gives beta 25.1 to 46.8, i.e. 35 within 28% (the narrower side).
constexpr double kBetaTol = 0.28;

// beta minimising sum (ln y + beta / x)^2: ln(eps/e_dc) = -beta/St* (eq 5.3).
double fit_beta(const std::vector<double>& st_star, const std::vector<double>& eps_over_edc) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < st_star.size(); ++k) {
    num += std::log(eps_over_edc[k]) / st_star[k];
    den += 1 / (st_star[k] * st_star[k]);
  }
  return -num / den;
}

}  // namespace

CheckResult check_cfd_bounce_stokes(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-bounce-stokes");
  const std::vector<double> rough = ctx.full ? std::vector<double>{3.02e-5, 4.8e-4, 7.7e-3}
                                             : std::vector<double>{3.02e-5, 7.7e-3};
  std::vector<ParameterSet> sets{{"St15", 7.8, 0.328223, 16.2, 15, rough, {}, 0, {}},
                                 {"St30", 7.8, 0.181061, 32.4, 30, rough, {}, 0, {}},
                                 {"St58", 7.8, 0.1, 62.7, 58, rough, {}, 0, {}},
                                 {"St120", 7.8, 0.0506764, 129.6, 120, rough, {}, 0, {}},
                                 {"St301", 15.635, 0.045665, 162, 301, rough, {}, 0, {}}};
  if (!ctx.full) sets = {sets[0], sets[2], sets[4]};
  std::vector<SetRuns> series;
  for (const ParameterSet& p : sets) series.push_back(run_bounce_set(p, ctx.full, base / p.tag));

  CheckResult res;
  res.run_dir = base.string();
  res.summary = std::string("Sphere (d = 0.3 cm) released from rest 0.6 cm above a wall (centre), rho_f "
                            "0.935, e_dc 0.97, axisymmetric; mu swept for St 15-120 at rho_p 7.8, St 301 at rho_p "
                            "15.635 (Re 162); eps = V(t_c + 1 ms)/V(t_c-) "
                            "(paper §5.3, Figs. 19-21). Grid: ") +
                bounce_grid_text(ctx.full) + ".";
  add_contact_items(series, res);
  for (const SetRuns& s : series)
    res.items.push_back({.name = s.set.tag + ": impact St = rho_p V d / (9 mu)",
                         .measured = s.st,
                         .expected = s.set.st_paper,
                         .note = "the swept input: mu was calibrated on the d/h 16 grid of sphere-wall-bounce.toml to "
                                 "give this St"});
  for (double h : rough) {
    double worst = INFINITY;
    for (std::size_t k = 1; k < series.size(); ++k)
      worst = std::min(worst, series[k].at(h).eps_1ms - series[k - 1].at(h).eps_1ms);
    res.items.push_back({.name = "h_min " + fmt_g(h * 1e4, 3) + " um: smallest rise of eps from one St to the next",
                         .kind = Kind::validation,
                         .measured = worst,
                         .expected = 0,
                         .compare = Compare::above,
                         .source = "§5.3, Figs. 19, 21: more inertia, more rebound (the paper's statement)"});
  }
  for (const SetRuns& s : series) {
    const double rise = s.at(rough.back()).eps_1ms - s.at(rough.front()).eps_1ms;
    res.items.push_back({.name = s.set.tag + ": eps(77 um) - eps(0.302 um)",
                         .kind = Kind::validation,
                         .measured = rise,
                         .expected = 0,
                         .compare = Compare::above,
                         .source = "§5.3, Fig. 21: rougher spheres rebound more, at every St (the paper's statement)",
                         .note = "St x the rise " + fmt_g(s.st * rise, 3) + " (Fig. 23b: the rise goes as 1/St)"});
  }
  for (const SetRuns& s : series)
    for (const BranchRun& b : s.runs)
      res.items.push_back({.name = s.set.tag + ", h_min " + fmt_g(b.h_min * 1e4, 3) + " um: eps(1 ms)",
                           .measured = b.eps_1ms,
                           .note = "reduced model " + fmt_g(s.eps_model(b.h_min), 3) + " (Re << 1)"});
  std::vector<double> betas;
  for (double h : rough) {
    std::vector<double> x, y;
    for (const SetRuns& s : series) {
      x.push_back(s.st_star);
      y.push_back(s.legendre_eps(h));
    }
    betas.push_back(fit_beta(x, y));
    res.items.push_back({.name = "h_min " + fmt_g(h * 1e4, 3) + " um: beta fitted to eps/e_dc = exp(-beta/St*)",
                         .kind = Kind::validation,
                         .measured = betas.back(),
                         .expected = kLegendreBeta,
                         .tolerance = kBetaTol,
                         .compare = Compare::rel,
                         .source = "Legendre et al. 2006 (eq 5.3): beta = 35; 28%: the experiments' scatter about the "
                                   "correlation, +-0.1 in e at St* >= 50 (issue 24), is beta 25-47 at St* 60",
                         .note = "eps = V(t_c + 1 ms)/V_max here, V_max for V_inf"});
  }
  res.notes.push_back(bounce_film_note());
  if (!ctx.report_dir.empty()) {
    // eps against St per roughness (Figs. 19, 21), with the model at the same parameters.
    std::string dat = "# bouncekit verify cfd-bounce-stokes: St, eps = V(t_c + 1 ms)/V(t_c-); blocks: CFD at h_min "
                      "0.302, 4.8, 77 um, then the reduced model at the same\n";
    char buf[160];
    for (int model = 0; model < 2; ++model)
      for (double h : rough) {
        for (const SetRuns& s : series) {
          std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", s.st, model ? s.eps_model(h) : s.at(h).eps_1ms);
          dat += buf;
        }
        dat += "\n\n";
      }
    Figure f;
    f.title = "Effective restitution against the impact Stokes number (cf. paper Figs. 19, 21)";
    f.xlabel = "St = rho_p V d / (9 mu)";
    f.ylabel = "eps = V(t_c + 1 ms) / V(t_c-)";
    f.logx = true;
    f.key = "bottom right";
    f.yrange = "[0:1]";
    for (std::size_t k = 0; k < rough.size(); ++k) {
      const std::string hh = fmt_g(rough[k] * 1e4, 3) + " um";
      const std::string lc = " lc " + std::to_string(k + 1);  // the CFD and the model of one roughness alike
      f.series.push_back({"cfd_bounce_stokes.dat", "1:2", "CFD, h_min " + hh,
                          "linespoints lw 2 pt " + std::to_string(5 + 2 * k) + lc, "index " + std::to_string(k)});
      f.series.push_back({"cfd_bounce_stokes.dat", "1:2", "reduced model, h_min " + hh, "lines dt 2 lw 2" + lc,
                          "index " + std::to_string(rough.size() + k)});
    }
    res.figures.push_back(draw_figure(ctx, "cfd_bounce_stokes.dat", dat, "cfd_bounce_stokes.png", f,
                                      "eps(1 ms) against St for three roughness heights: CFD (mu swept at fixed "
                                      "geometry) and the reduced model at the same parameters (Figs. 19, 21)."));
    // eps/e_dc against St* with Legendre's correlation and its tabulated data (Fig. 20).
    std::string dl = "# bouncekit verify cfd-bounce-stokes: St*, eps/e_dc = V(t_c + 1 ms)/(V_max e_dc); blocks: CFD "
                     "at h_min 0.302, 4.8, 77 um, then data/legendre2006_correlation.csv\n";
    for (double h : rough) {
      for (const SetRuns& s : series) {
        std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", s.st_star,
                      s.legendre_eps(h));
        dl += buf;
      }
      dl += "\n\n";
    }
    const auto leg = read_csv_columns(default_data_dir() / "legendre2006_correlation.csv");
    for (std::size_t k = 0; k < leg.at("St_star").size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", leg.at("St_star")[k], leg.at("e_over_edry")[k]);
      dl += buf;
    }
    std::string beta_list;
    for (std::size_t k = 0; k < rough.size(); ++k)
      beta_list += (k ? ", " : "") + fmt_g(betas[k], 3) + " at " + fmt_g(rough[k] * 1e4, 3) + " um";
    Figure g;
    g.title = "eps / e_dc against St* with the correlation of Legendre et al. 2006 (cf. paper Fig. 20)";
    g.xlabel = "St* = (rho_p + 0.5 rho_f) V d / (9 mu)";
    g.ylabel = "eps / e_dc";
    g.logx = true;
    g.key = "bottom right";
    g.xrange = "[5:1000]";
    g.yrange = "[0:1.05]";
    for (std::size_t k = 0; k < rough.size(); ++k)
      g.series.push_back({"cfd_bounce_stokes_legendre.dat", "1:2", "CFD, h_min " + fmt_g(rough[k] * 1e4, 3) + " um",
                          "linespoints lw 2 pt " + std::to_string(5 + 2 * k), "index " + std::to_string(k)});
    g.series.push_back({"cfd_bounce_stokes_legendre.dat", "1:2", "Legendre et al. 2006, tabulated", "points pt 6 ps 1.5",
                        "index " + std::to_string(rough.size())});
    g.series.push_back({"", "exp(-35/x)", "exp(-35/St*)", "lines dt 2 lw 1", ""});
    res.figures.push_back(draw_figure(ctx, "cfd_bounce_stokes_legendre.dat", dl, "cfd_bounce_stokes_legendre.png", g,
                                      "eps/e_dc against St* (V_max for V_inf) with Legendre's correlation (Fig. 20); "
                                      "fitted beta: " + beta_list + "."));
  }
  return res;
}

const CheckRegistration kCfdBounceStokes{{
    .name = "cfd-bounce-stokes",
    .title = "Sphere bouncing on a wall, St 15-301 (viscosity swept) at three roughness heights: eps(1 ms) against St, beta against Legendre's 35 (§5.3, Figs. 19-21)",
    .run = check_cfd_bounce_stokes,
    .cost_s = 19,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
