// Check `cfd-bounce-roughness` (issue 4, case d; paper §5.3, Fig. 13 and the
// St 301 Reynolds comparison): the effective restitution eps = V(t_c + 1 ms)
// / V(t_c^-) of a sphere released from rest, its centre 0.6 cm above a wall
// (d = 0.3 cm, rho_f = 0.935, axisymmetric, e_dc = 0.97), against the
// roughness height h_min = 0.302, 1.2, 4.8, 19.2 and 77 um, for
//   St 58:  rho_p 7.8, mu 0.1 P (steel in oil; approach Re 62.7);
//   St 301: rho_p 15.635, mu 0.045665 P (Re 162), and at h_min = 77 um
//           rho_p 72.369, mu 0.228 P (Re 35).
// The paper gives neither rho_p nor mu for St 301: these keep the geometry
// and the release and set rho_p / rho_f = 9 St / Re, then mu so that the
// approach Re is the paper's (calibrated on the d/h = 16 grid of
// sphere-wall-bounce.toml: Re 162.1 / 34.96, St 301.2 / 300.6).
// The case file verify/cases/bounce-roughness.toml has the paper's near-wall
// grid (0.0003 x 0.001 cm at the contact, d/h 32 around the path; --full);
// the quick grid has 0.0006 x 0.002 cm and d/h 16, dt doubled. Each
// parameter set runs its approach once, stopped at a gap of 0.025 cm, and
// every h_min branches from it (RunOptions::branch_from: bit-identical to a
// run from the start, unit.cfd_collision).
// Items: every contact caught within 1% of h_min; the approach Re and St of
// each set within 5% of the paper's (the reading of printed values); and the
// paper's three findings:
//   - eps rises with h_min (Fig. 13): at St 58, eps(77 um) - eps(0.302 um)
//     exceeds the largest fall of eps between neighbouring h_min in the
//     sweeps (their scatter); at St 301 the rise is within the scatter
//     (--full: -0.004), so it is reported;
//   - eps is larger at St 301 than at St 58, at every h_min (Fig. 13);
//   - Re has a smaller effect than St: |eps(Re 35)/eps(Re 162) - 1| at St 301
//     is below eps(St 301)/eps(St 58) - 1, both at 77 um (the paper: 4.5%).
// Reported: each eps, against the paper's ~0.5 at 0.302 um, the reduced
// model's e_dt(1 ms) (eq 5.5 at the same parameters; Re << 1, so it
// over-predicts the approach speed here) and Legendre's e_dc exp(-35/St*).
// Not the paper's method: St 58 at 0.302 um once more with the film below
// two wall cells added ([collision] lubrication_cutoff, cfd collision.hpp).
// Checked: the approach speed and the eps it takes are its impulse J over
// M_eff and over M_eff V- (the approach's part cancels from eps). Reported:
// the speed lost in the first ms after the jump, dry, with the film, by the
// quasi-steady Stokes drag over the same path, and what the paper's 0.5 needs.
// Measured (quick / --full): eps(1 ms) 0.835 / 0.825 dry, 0.788 / 0.788 with
// the film (grid-independent once the film is there); lost in the first ms
// 2.9 dry and 3.7 with the film against 2.3 (Stokes) and 10.1 (for 0.5) cm/s:
// no film of a rigid sphere takes the paper's 0.5 out of this rebound.
// Nor the reading of the paper's cells: "0.0003 x 0.001" as r x z (3 um
// along the wall, 10 um across the film) gives eps(1 ms) 0.8223 against
// 0.8220 with this file's z x r (2026-12-20, bounce-roughness.toml).
// The other reading of the jump (cfd collision.hpp, [collision] jump =
// "free"): St 58 at 0.302 um once more, the sphere's velocity set to -e_dc V-
// at t_c and the fluid's reaction then taken out of it (reported). Measured
// (2026-12-20, quick / --full): eps(1 ms) 0.622 / 0.633 (0.603 with the
// sub-grid film too, by hand) against 0.833 / 0.822 held; 7.3 cm/s lost in
// the first ms (--full) against 3.2 held and the 10.1 the paper's 0.5 needs. The same reading in every bounce (by
// hand, quick): St 301 0.80 (held 0.907); Re 35 against Re 162 +10.4% (the
// paper +4.5%); beta fitted to eps(St) 12.6 / 10.1 at 0.302 / 77 um (held
// 9.2 / 4.7; Legendre's 35): it is not Legendre's correlation either.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "bounce_sweep.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kEpsPaper = 0.5, kHminPaper = 3.02e-5;  // Fig. 13, St 58
constexpr double kReEffectPaper = 0.045;                 // eps(Re 35) / eps(Re 162) - 1 at St 301, 77 um
constexpr double kLubCells = 2;                          // the sub-grid film's cutoff, in wall cells

// Quasi-steady Stokes drag of a sphere moving normal to a wall integrated
// over its path: int_{h0}^{h1} 6 pi mu a lambda(h) dh, the impulse the film
// takes from it, with Cox & Brenner's (1967) lambda = a/h - (1/5) ln(h/a) +
// 0.97128 (h << a; 2% from the series at h = 0.13 a).
double stokes_film_impulse(double mu, double a, double h0, double h1) {
  auto F = [](double x) { return std::log(x) - 0.2 * (x * std::log(x) - x) + 0.97128 * x; };
  return 6 * std::numbers::pi * mu * a * a * (F(h1 / a) - F(h0 / a));
}

// Re and St of each set: St 58's are results, the St 301 sets' are inputs.
void add_re_st_items(const SetRuns& s58, const SetRuns& s162, const SetRuns& s35, CheckResult& res) {
  // St 58 is the paper's steel in oil: its Re and St are results. The St 301
  // sets' rho_p and mu were calibrated to give the paper's Re and St: inputs, reported.
  res.items.push_back({.name = "St58: approach Re = rho_f V d / mu",
                       .kind = Kind::validation,
                       .measured = s58.re,
                       .expected = s58.set.re_paper,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "the paper's 62.7 (§5.3); 5%: the reading of a printed value"});
  res.items.push_back({.name = "St58: impact St = rho_p V d / (9 mu)",
                       .kind = Kind::validation,
                       .measured = s58.st,
                       .expected = s58.set.st_paper,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "the paper's 58 (§5.3); 5%: the reading of a printed value"});
  for (const SetRuns* s : {&s162, &s35}) {
    res.items.push_back({.name = s->set.tag + ": approach Re = rho_f V d / mu",
                         .measured = s->re,
                         .expected = s->set.re_paper,
                         .note = "an input: mu was calibrated to give the paper's Re"});
    res.items.push_back({.name = s->set.tag + ": impact St = rho_p V d / (9 mu)",
                         .measured = s->st,
                         .expected = s->set.st_paper,
                         .note = "an input: rho_p was calibrated to give the paper's St"});
  }
}

// eps(1 ms) at each roughness: the paper's point judged, the others reported.
void add_eps_items(const SetRuns& s58, const SetRuns& s162, CheckResult& res) {
  for (const SetRuns* s : {&s58, &s162})
    for (const BranchRun& b : s->runs) {
      char name[120];
      std::snprintf(name, sizeof name, "%s: eps(1 ms) at h_min %.3g um", s->set.tag.c_str(), b.h_min * 1e4);
      const bool paper = s == &s58 && b.h_min == kHminPaper;
      if (paper)
        res.items.push_back({.name = name,
                             .kind = Kind::validation,
                             .measured = b.eps_1ms,
                             .expected = kEpsPaper,
                             .tolerance = 0.10,
                             .compare = Compare::rel,
                             .source = "the paper's 0.5 (§5.3, Fig. 13); 10%: a value read off its figure",
                             .note = "the film below the 3 um wall cell is not resolved; with it added below the grid "
                             "(lubrication_cutoff, below) eps is 0.79, and the paper's own reduced model "
                             "(eqs 5.1-5.6) gives " + fmt_g(s->eps_model(b.h_min), 3) +
                                 "; the paper's cells read as r x z instead of z x r give the same (0.8223 "
                                 "against 0.8220); with the other reading of the jump, the fluid's reaction "
                                 "taken out of the sphere ([collision] jump = \"free\", below), it is " +
                                 fmt_g(s58.free_runs.at(0).eps_1ms, 3) +
                                 ": that reading accounts for part of the way to 0.5, not all of it"});
      else
        res.items.push_back({.name = name,
                             .measured = b.eps_1ms,
                             .note = "reduced model " + fmt_g(s->eps_model(b.h_min), 3) + " (Re << 1)"});
    }
}

// The paper's statements about the trends: rougher, heavier and more viscous.
void add_trend_items(const SetRuns& s58, const SetRuns& s162, const SetRuns& s35, const std::vector<double>& sweep,
                     double h_re, CheckResult& res) {
  // The scatter of eps between neighbouring roughness heights where it falls:
  // the noise beside the rises judged below (reported).
  double reversal = 0;
  for (const SetRuns* s : {&s58, &s162})
    for (std::size_t k = 1; k < s->runs.size(); ++k)
      reversal = std::max(reversal, s->runs[k - 1].eps_1ms - s->runs[k].eps_1ms);
  res.items.push_back({.name = "largest fall of eps from one h_min to the next (the scatter)",
                       .measured = reversal,
                       .note = "the noise of eps in h_min on this grid"});
  for (const SetRuns* s : {&s58, &s162})
    res.items.push_back({.name = s->set.tag + ": eps(77 um) - eps(0.302 um)",
                         .kind = Kind::validation,
                         .measured = s->at(h_re).eps_1ms - s->at(kHminPaper).eps_1ms,
                         .expected = 0,
                         .compare = Compare::above,
                         .source = "§5.3, Fig. 13: rougher spheres rebound more (the paper's statement: a rise)",
                         .note = "the scatter of eps in h_min on this grid is the item above"});
  double worst_st = INFINITY;
  for (double h : sweep) worst_st = std::min(worst_st, s162.at(h).eps_1ms - s58.at(h).eps_1ms);
  res.items.push_back({.name = "smallest eps(St 301) - eps(St 58) over h_min",
                       .kind = Kind::validation,
                       .measured = worst_st,
                       .expected = 0,
                       .compare = Compare::above,
                       .source = "Fig. 13: more inertia, more rebound, at every roughness"});
  const double re_effect = s35.at(h_re).eps_1ms / s162.at(h_re).eps_1ms - 1;
  const double st_effect = s162.at(h_re).eps_1ms / s58.at(h_re).eps_1ms - 1;
  res.items.push_back({.name = "St 301, 77 um: eps(Re 35) / eps(Re 162) - 1",
                       .kind = Kind::validation,
                       .measured = re_effect,
                       .expected = kReEffectPaper,
                       .tolerance = 0.01,
                       .source = "the paper's +4.5% (§5.3); 0.01: the numerical uncertainty of a ratio of two eps "
                                 "(eps at St 301, 77 um changes 0.3% from the quick grid to the paper's)"});
  res.items.push_back({.name = "77 um: |Re effect| - St effect (eps(St 301) / eps(St 58) - 1 = " + fmt_g(st_effect, 3) + ")",
                       .kind = Kind::validation,
                       .measured = std::abs(re_effect) - st_effect,
                       .expected = 0,
                       .compare = Compare::below,
                       .source = "§5.3: Re has a smaller effect on eps than St (the paper's statement)"});
}

// The speed a rebound lost in the first ms after the jump: e_dc V- - V(t_c + 1 ms).
double speed_lost(const BranchRun& b) { return kBounceEdc * b.v_c - b.eps_1ms * b.v_c; }

// St 58 at 0.302 um with the sub-grid film and with the free jump: how far
// each goes toward the paper's 0.5 (neither is the method here).
void add_film_and_jump_items(const SetRuns& s58, CheckResult& res) {
  const auto lost = speed_lost;
  // Sub-grid lubrication (St 58, 0.302 um). eps is V(t_c + 1 ms) / V(t_c-), so the film's
  // impulse J on the approach cancels from it and only the rebound's stays:
  // eps falls by J / (M_eff V-), M_eff = M + C_m rho_f V (C_m 1/2).
  {
    const BranchRun &dry = s58.at(kHminPaper), &wet = s58.lub_runs.at(0);
    const double a = 0.5 * kBounceD, vol = std::numbers::pi * kBounceD * kBounceD * kBounceD / 6;
    const double m_eff = (s58.set.rho_p + kLegendreCm * kBounceRhoF) * vol, hc = s58.lub_cutoff, h = kHminPaper;
    const double J = 6 * std::numbers::pi * s58.set.mu * a * a * (std::log(hc / h) - (1 - h / hc));
    const std::string cut = fmt_g(kLubCells) + " wall cells (" + fmt_g(hc * 1e4, 3) + " um)";
    res.items.push_back({.name = "St58, 0.302 um, sub-grid film below " + cut + ": eps(1 ms)",
                         .measured = wet.eps_1ms,
                         .expected = kEpsPaper,
                         .note = "not the paper's method; the paper's ~0.5"});
    // 10%: unit.cfd_collision finds the impulse 4.8% short at this case's 20
    // SIMPLE iterations (3.0% at 80): the loop's convergence; measured here
    // 5.5% (quick), the resolved flow's response to the slower sphere on top.
    res.items.push_back({.name = "St58, 0.302 um: approach speed the sub-grid film took / (J / M_eff)",
                         .kind = Kind::validation,
                         .measured = (dry.v_c - wet.v_c) / (J / m_eff),
                         .expected = 1.0,
                         .tolerance = 0.10,
                         .compare = Compare::rel,
                         .source = "lubrication theory: the film's impulse J = 6 pi mu a^2 [ln(h_c/h_min) - (1 - "
                                   "h_min/h_c)]; 10%: the SIMPLE loop's convergence at 20 iterations (unit.cfd_collision: "
                                   "4.8%) and the resolved flow's response"});
    res.items.push_back({.name = "St58, 0.302 um: eps the sub-grid film took / (J / (M_eff V-))",
                         .kind = Kind::validation,
                         .measured = (dry.eps_1ms - wet.eps_1ms) / (J / (m_eff * wet.v_c)),
                         .expected = 1.0,
                         .tolerance = 0.15,
                         .compare = Compare::rel,
                         .source = "lubrication theory: only the rebound's film counts in eps, J / (M_eff V-); 15%: "
                                   "the 10% above on a difference of two eps"});
    // The speed lost in the first ms after the jump, against what the paper's 0.5 needs.
    double h1 = h;  // the gap 1 ms after the contact
    for (std::size_t k = 1; k < wet.t.size(); ++k)
      if (wet.t[k] > wet.t_c && wet.t[k - 1] < wet.t_c + 1e-3)
        h1 += 0.5 * (wet.v[k] + wet.v[k - 1]) * (std::min(wet.t[k], wet.t_c + 1e-3) - std::max(wet.t[k - 1], wet.t_c));
    const double stokes = stokes_film_impulse(s58.set.mu, a, h, h1) / m_eff;
    res.items.push_back({.name = "St58, 0.302 um: speed lost in the first ms after the jump, CFD [cm/s]",
                         .measured = lost(dry),
                         .note = "0.97 V- - V(t_c + 1 ms)"});
    res.items.push_back({.name = "the same with the sub-grid film [cm/s]",
                         .measured = lost(wet)});
    res.items.push_back({.name = "the same, quasi-steady Stokes drag (Brenner) from h_min to h(t_c + 1 ms) = " +
                             fmt_g(h1 * 1e4, 3) + " um [cm/s]",
                         .measured = stokes,
                         .note = "int 6 pi mu a lambda dh / M_eff"});
    res.items.push_back({.name = "the same, needed for the paper's eps 0.5 [cm/s]",
                         .measured = (kBounceEdc - kEpsPaper) * dry.v_c,
                         .note = "(0.97 - 0.5) V-"});
  }
  // The other reading of the jump (St 58, 0.302 um): the sphere leaves at -e_dc V-, and the
  // fluid's reaction to the jump is then taken out of it instead of out of the contact.
  {
    const BranchRun &held = s58.at(kHminPaper), &freed = s58.free_runs.at(0);
    res.items.push_back({.name = "St58, 0.302 um, free jump: eps(1 ms)",
                         .measured = freed.eps_1ms,
                         .expected = kEpsPaper,
                         .note = "[collision] jump = \"free\" (cfd collision.hpp); the paper's ~0.5"});
    res.items.push_back({.name = "St58, 0.302 um, free jump: speed lost in the first ms after the jump [cm/s]",
                         .measured = lost(freed),
                         .note = "against " + fmt_g(lost(held), 3) +
                             " with the held jump (the method here)"});
  }
}

// eps(1 ms) against h_min (cf. the paper's Fig. 13), with the model and Legendre's correlation.
FigureRef roughness_figure(const CheckContext& ctx, const std::vector<SetRuns>& series, const SetRuns& s58,
                           const SetRuns& s162) {
  std::string dat = "# bouncekit verify cfd-bounce-roughness: h_min [um], eps = V(t_c + 1 ms)/V(t_c-); blocks: CFD "
                    "St 58, CFD St 301 Re 162, CFD St 301 Re 35, model St 58, model St 301, the paper's point, CFD St 58 "
                    "with the sub-grid film, CFD St 58 with the free jump\n";
  char buf[120];
  for (const SetRuns& s : series) {
    for (const BranchRun& b : s.runs) {
      std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", b.h_min * 1e4, b.eps_1ms);
      dat += buf;
    }
    dat += "\n\n";
  }
  for (const SetRuns* s : {&s58, &s162}) {
    for (double lh = std::log(2e-5); lh <= std::log(1.2e-2); lh += 0.25) {
      std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", std::exp(lh) * 1e4, s->eps_model(std::exp(lh)));
      dat += buf;
    }
    dat += "\n\n";
  }
  std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", kHminPaper * 1e4, kEpsPaper);
  dat += buf;
  dat += "\n\n";
  for (const auto* rs : {&s58.lub_runs, &s58.free_runs}) {
    for (const BranchRun& b : *rs) {
      std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", b.h_min * 1e4, b.eps_1ms);
      dat += buf;
    }
    dat += "\n\n";
  }
  Figure f;
  f.title = "Effective restitution against roughness (cf. paper Fig. 13)";
  f.xlabel = "h_min [um]";
  f.ylabel = "eps = V(t_c + 1 ms) / V(t_c-)";
  f.logx = true;
  f.key = "bottom right";
  f.yrange = "[0.3:1]";
  std::snprintf(buf, sizeof buf, "%.4g", kBounceEdc * std::exp(-kLegendreBeta / s58.st_star));
  const std::string leg58 = buf;
  std::snprintf(buf, sizeof buf, "%.4g", kBounceEdc * std::exp(-kLegendreBeta / s162.st_star));
  f.series = {{"cfd_bounce_roughness.dat", "1:2", "CFD, St 58 (Re 63)", "linespoints lw 2 pt 7", "index 0"},
              {"cfd_bounce_roughness.dat", "1:2", "CFD, St 301 (Re 162)", "linespoints lw 2 pt 5", "index 1"},
              {"cfd_bounce_roughness.dat", "1:2", "CFD, St 301 (Re 35)", "points pt 9 ps 2", "index 2"},
              {"cfd_bounce_roughness.dat", "1:2", "reduced model, St 58 parameters", "lines dt 2 lw 2", "index 3"},
              {"cfd_bounce_roughness.dat", "1:2", "reduced model, St 301 parameters", "lines dt 2 lw 2", "index 4"},
              {"cfd_bounce_roughness.dat", "1:2", "the paper, St 58", "points pt 3 ps 2", "index 5"},
              {"cfd_bounce_roughness.dat", "1:2", "CFD, St 58, sub-grid film below 2 wall cells", "points pt 11 ps 2",
               "index 6"},
              {"cfd_bounce_roughness.dat", "1:2", "CFD, St 58, free jump ([collision] jump = free)", "points pt 13 ps 2",
               "index 7"},
              {"", leg58, "Legendre et al. 2006, St 58", "lines dt 3 lw 1", ""},
              {"", buf, "Legendre et al. 2006, St 301", "lines dt 3 lw 1", ""}};
  return draw_figure(ctx, "cfd_bounce_roughness.dat", dat, "cfd_bounce_roughness.png", f,
                     "eps(1 ms) against h_min: CFD at St 58 and St 301 (Re 162 and Re 35), the "
                     "reduced model at the same parameters, Legendre's correlation and the "
                     "paper's 0.5 at 0.302 um (Fig. 13); at 0.302 um also the CFD with a sub-grid "
                     "film and with the free jump (neither the method here).");
}

}  // namespace

CheckResult check_cfd_bounce_roughness(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-bounce-roughness");
  const std::vector<double> sweep{3.02e-5, 1.2e-4, 4.8e-4, 1.92e-3, 7.7e-3};
  const double h_re = 7.7e-3;  // the paper's Re comparison
  // St 58 at 0.302 um once more with the film below kLubCells wall cells added
  // (sub-grid lubrication, not the paper's method): how much of eps the
  // unresolved film can account for.
  const std::vector<ParameterSet> sets{{"St58", 7.8, 0.1, 62.7, 58, sweep, {kHminPaper}, kLubCells, {kHminPaper}},
                                       {"St301_Re162", 15.635, 0.045665, 162, 301, sweep, {}, 0, {}},
                                       {"St301_Re35", 72.369, 0.228, 35, 301, {h_re}, {}, 0, {}}};
  std::vector<SetRuns> series;
  for (const ParameterSet& p : sets) series.push_back(run_bounce_set(p, ctx.full, base / p.tag));
  const SetRuns &s58 = series[0], &s162 = series[1], &s35 = series[2];

  CheckResult res;
  res.run_dir = base.string();
  res.summary = std::string("Sphere (d = 0.3 cm) released from rest 0.6 cm above a wall (centre), rho_f 0.935, "
                            "e_dc 0.97, axisymmetric; eps = V(t_c + 1 ms)/V(t_c-) against h_min (paper §5.3, "
                            "Fig. 13). Grid: ") +
                bounce_grid_text(ctx.full) +
                "; each set's approach runs once and every h_min branches from it at a gap of 0.025 cm.";
  add_contact_items(series, res);
  add_re_st_items(s58, s162, s35, res);
  add_eps_items(s58, s162, res);
  add_trend_items(s58, s162, s35, sweep, h_re, res);
  add_film_and_jump_items(s58, res);
  res.items.push_back({.name = "St 58: Legendre e_dc exp(-35/St*) at St* " + fmt_g(s58.st_star, 3),
                       .measured = kBounceEdc * std::exp(-kLegendreBeta / s58.st_star),
                       .note = "the correlation (eq 5.3), no h_min dependence"});
  res.notes.push_back(bounce_film_note());
  if (!ctx.report_dir.empty()) res.figures.push_back(roughness_figure(ctx, series, s58, s162));
  return res;
}

const CheckRegistration kCfdBounceRoughness{{
    .name = "cfd-bounce-roughness",
    .title = "Sphere bouncing on a wall at St 58 and 301: eps(1 ms) against h_min 0.3-77 um, and Re 35 against Re 162 at St 301 (§5.3, Fig. 13)",
    .run = check_cfd_bounce_roughness,
    .cost_s = 61,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
