// Check `cfd-dkt-glowinski` (issue 4, case a; the paper's section 5.2,
// Figs. 4-8, after Glowinski et al. 1999): two discs (d = 0.25 cm,
// rho_p/rho_f = 1.5, mu = 0.01) released on the centreline of a 2 cm channel
// at y = 1.5 and 2.0 of a 5 cm domain that follows the leading disc; the
// trailing one drafts, kisses (contact of section 4, h_min = 0.01% d,
// e_dc = 0) and the pair tumbles. verify/cases/dkt-glowinski.toml: the
// paper's h = 0.01 cm on the band the discs occupy, dt 0.001.
// Checked:
//   - Re_max = rho_f |v|max d / mu against the paper's 470: 5%, the reading
//     of a printed value (as for cfd-sphere-wall-bounce);
//   - the impact St = rho_p w d / (9 mu), w the approach speed at the contact,
//     against the paper's "about 18": 10% (a value given as "about");
//   - the contact: caught within 1% of h_min, never below 0.99 h_min.
// Reported: the contact's start and end, the largest N over a disc's buoyant
// weight; N(t) is drawn (the paper's Fig. 8).
// --full adds, as the paper's Figs. 4, 5 and 7 do,
//   - dt 0.0005, and h = 0.0066 with dt 0.00033: the velocities before the
//     collision, max |v2 - v2(base)| / max |v2|, within 3% (the paper: the
//     motion before the collision is independent of mesh and time step; 3%
//     is about the width of its plotted symbols);
//   - h_min = 2.6% d (Fig. 7): the contact starts earlier (checked), the
//     motion after it is almost unchanged (reported).
//   - the kiss with Anderson-accelerated outer iterations (anderson = 3, to
//     0.3 s): its pair speed and N at t = 0.25 s beside the base's (reported).
// Measured (quick, 2026-12-17, after the carried force in contact lost its
// torque, collision tests): Re_max 493.14 (+4.9%: the trailing disc's
// drafting peak just before the kiss; the leading disc's largest is Re 481,
// during the kiss), impact St 17.7, caught at 1.0059 h_min, contact from
// t = 0.175 s to 0.393 s, N_max 16.4 buoyant weights. Before that fix the
// whole run's Re_max was 493.5, from the kiss, and the contact ended at
// 0.436 s. The check stays open (check.cpp): it passes by a hair, and the
// converged kiss (Anderson, below) falls faster than the drafting peak.
// Measured (--full, 453 s): before the contact v2 changes by 0.39% with dt
// 0.0005 and by 2.3% with h 0.0066, and Re_max before it is 492.4 and 497.0
// (the base 493.5): it is converged, 5-6% above the paper's 470. Nor is it
// the domain's length (quick grid to t = 0.19 s, 2026-12-17): 7.5 cm tall
// with the discs 16 d above the inflow (the case file: 6 d) gives 493.3, with
// 22 d of outflow above them (12 d) 493.1, against 493.14. After the
// kiss the pair falls joined and faster until it tumbles (Re 537-564 at
// t = 0.3 s in the runs that have not yet tumbled; chaotic, not checked).
// h_min 2.6% d: the contact starts 1.4 ms earlier.
// Measured (quick grid to t = 0.26 s, 2026-12-17), the outer iterations per
// step: 8 (the case file), 20 and 40 give Re_max before the contact 493.14,
// 493.04, 493.05, but during the kiss, at t = 0.25 s, the joined pair's speed
// 18.94, 19.51, 19.92 cm/s and N 1.45, 1.55, 1.62 buoyant weights, and a
// lateral drift of 1.1e-3, 8.6e-5, 8.9e-5 cm: the kiss (and so N(t), Fig. 8,
// and the tumbling's onset) is not converged in the outer iterations, a
// consequence of the blended rim's slow outer convergence (particles.hpp).
// The paper's rigid rim diverges in the kiss at t = 0.19 s with 8 and 20,
// and the blended rim with rim_resistance 1 (faster outer convergence) at the
// contact (t = 0.173 s with 20; with 8 a disc is blown out of the domain).
// The blended rim's Brinkman term implicit in the predictor (tried, not kept:
// particles.hpp) gives a faster kiss that slows with more iterations: 28.2 / 26.7 /
// 25.8 cm/s, N 4.0 / 3.0 / 2.8 at 8 / 20 / 40.
// Anderson acceleration of the outer iterations (SimpleSettings::anderson,
// 2026-12-17) converges the kiss: at t = 0.25 s 20.03 / 20.09 cm/s and N 1.65
// / 1.66 with depth 3 at 8 / 20 iterations, 20.067 / 20.063 with depth 5 at
// 20 / 40. So the plain kiss is 5.6% slow and its N 13% low at 8 iterations,
// and the converged pair falls faster than the drafting peak: run to 0.6 s
// with depth 3, Re_max is 514 (the kiss, t = 0.31 s) and the contact ends at 0.504 s
// (0.436 plain; 0.377 and 0.396 plain with 9 and 12 iterations: the kiss's
// end is not converged either). That run later diverged in a side-wall
// contact on the 0.04 cm cells (t = 0.517 s), from a defect since fixed (the
// force carried in contact kept a torque: collision tests); after the fix it
// runs to 0.6 s, Re_max 514.4 at t = 0.318 s, the kiss ending at 0.409 s. The
// base run stays plain until its recorded values are re-measured with it.
// Measured (--full, 2026-12-17, 917 s on a slow hour, the Anderson run 61.5
// s of it): Re_max before the contact 493.14 / 492.03 / 496.80 (base / dt
// 0.0005 / h 0.0066), v2 before it within 0.38% / 2.2%; at the last sample
// before t = 0.25 s the base pair fell at 18.92 cm/s with N 1.45 buoyant
// weights, the Anderson run at 20.01 cm/s with N 1.64 (the items now
// interpolate to 0.25 s: 18.94 / 20.03 cm/s in the runs to 0.25 s).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bouncekit/format.hpp"
#include "bouncekit/verify/check.hpp"
#include "pair_run.hpp"

namespace bouncekit::verify {

CheckResult check_cfd_dkt_glowinski(const CheckContext& ctx) {
  namespace fs = std::filesystem;
  constexpr double kReRef = 470.0, kStRef = 18.0;
  const fs::path base = ctx.run_root("cfd-dkt-glowinski");
  const std::string name = "dkt-glowinski";
  std::vector<PairRun> runs;
  // --full to t = 0.7 s: by 0.8 s the pair has tumbled and a disc leaves the
  // 5 cm window that follows the leading one (measured).
  runs.push_back(run_pair(name, "h 0.01, dt 0.001", {{}, ctx.full ? 0.7 : 0.6}, base / "base"));
  if (ctx.full) {
    runs.push_back(run_pair(name, "h 0.01, dt 0.0005", {{{"\ndt = 0.001\n", "\ndt = 0.0005\n"}}, 0.3}, base / "dt"));
    runs.push_back(run_pair(name, "h 0.0066, dt 0.00033",
                            {{{"fine = 0.01,", "fine = 0.0066,"},
                              {"fine = 0.01,", "fine = 0.0066,"},
                              {"\ndt = 0.001\n", "\ndt = 0.00033\n"}},
                             0.3},
                            base / "mesh"));
    runs.push_back(
        run_pair(name, "h_min 2.6% d", {{{"\nh_min = 2.5e-5\n", "\nh_min = 0.0065\n"}}, 0.7}, base / "rough"));
    // The kiss with its outer iterations converged (SimpleSettings::anderson), to 0.3 s: the
    // tumbling after it is chaotic (see the header).
    runs.push_back(run_pair(name, "Anderson 3", {{{"\nmax_outer = 8\n", "\nmax_outer = 8\nanderson = 3\n"}}, 0.3},
                            base / "anderson"));
  }
  const PairRun& r = runs.front();
  CheckResult res;
  res.run_dir = (base / "base" / "run").string();
  res.summary = "Two discs (d = 0.25 cm, rho_p/rho_f = 1.5, mu = 0.01) settling from y = 1.5 and 2.0 on the "
                "centreline of a 2 cm channel, moving domain 5 cm tall, contact at h_min = 0.01% d with e_dc = 0 "
                "(paper §5.2, Glowinski et al. 1999).";
  for (const PairRun& g : runs)
    res.summary += " " + g.label + ": h = " + fmt_g(g.h) + " cm on the band, to t = " + fmt_g(g.t.back()) + " s, " +
                   fmt_g(std::round(g.seconds * 10) / 10) + " s.";
  res.items.push_back({"Re_max = rho_f |v|max d / mu", re_max(r), kReRef, 0.05, Compare::rel,
                       "the paper's 470; 5%: the reading of a printed value"});
  for (int k = 0; k < 2; ++k) {
    double v = 0;
    for (double x : k == 0 ? r.v1 : r.v2) v = std::max(v, std::abs(x));
    res.items.push_back({std::string(k == 0 ? "leading" : "trailing") + " disc's Re_max", r.rho_f * v * r.d / r.mu,
                         NAN, NAN, Compare::report, "which disc sets Re_max"});
  }
  res.items.push_back({"impact St = rho_p w d / (9 mu), w the approach speed at the contact", impact_stokes(r), kStRef,
                       0.10, Compare::rel, "the paper's 'about 18'"});
  res.items.push_back({"contact: |gap when caught - h_min| / h_min", std::abs(r.gap_c - r.h_min) / r.h_min, 0.01, 0,
                       Compare::below, "the catch window: within 1% of h_min (issue 4)"});
  res.items.push_back({"smallest gap / h_min", r.min_gap / r.h_min, 0.99, 0, Compare::above, "no overlap"});
  res.items.push_back({"time of the contact [s]", r.t_c, NAN, NAN, Compare::report, ""});
  res.items.push_back({"end of the contact (N <= 0) [s]", r.t_sep, NAN, NAN, Compare::report,
                       "then the pair tumbles (chaotic: the paper, §5.2)"});
  res.items.push_back({"largest N / buoyant weight of a disc", *std::max_element(r.N.begin(), r.N.end()) / r.weight,
                       NAN, NAN, Compare::report, "eq 4.6; the paper's Fig. 8"});
  if (ctx.full) {
    const PairRun &dt = runs[1], &mesh = runs[2], &rough = runs[3];
    res.items.push_back({"before the contact: max |v2(dt 0.0005) - v2| / max |v2|",
                         velocity_change_before_contact(dt, r), 0.03, 0, Compare::below,
                         "time-step independence before the collision (the paper's Fig. 4)"});
    res.items.push_back({"before the contact: max |v2(h 0.0066) - v2| / max |v2|",
                         velocity_change_before_contact(mesh, r), 0.03, 0, Compare::below,
                         "mesh independence before the collision (the paper's Fig. 5)"});
    res.items.push_back({"contact time with h_min 2.6% d minus the base's [s]", rough.t_c - r.t_c, 0, 0,
                         Compare::below, "the paper's Fig. 7: the rougher discs touch earlier"});
    res.items.push_back({"time of the contact, dt 0.0005 [s]", dt.t_c, NAN, NAN, Compare::report, ""});
    res.items.push_back({"time of the contact, h 0.0066 [s]", mesh.t_c, NAN, NAN, Compare::report, ""});
    // Before the contact: the runs differ in length, and after the kiss the
    // joined pair falls faster until it tumbles (chaotic).
    for (const PairRun* q : {&r, &dt, &mesh})
      res.items.push_back({"Re_max before the contact, " + q->label, re_max(*q, q->t_c), kReRef, NAN, Compare::report,
                           "the grid and step dependence of Re_max"});
    // The kiss at t = 0.25 s: plain SIMPLE's 8 outer iterations per step against Anderson's.
    const PairRun& aa = runs[4];
    for (const PairRun* q : {&r, &aa}) {
      res.items.push_back({"the kiss at t = 0.25 s, pair speed [cm/s], " + q->label,
                           std::abs(interpolate_linear(q->t, q->v2, 0.25)), NAN, NAN, Compare::report,
                           "the outer iterations' convergence during a contact"});
      res.items.push_back({"the kiss at t = 0.25 s, N / buoyant weight, " + q->label,
                           interpolate_linear(q->t, q->N, 0.25) / q->weight, NAN, NAN, Compare::report,
                           "the paper's Fig. 8"});
    }
  }
  if (!ctx.report_dir.empty()) {
    std::vector<const PairRun*> rs;
    for (const PairRun& g : runs) rs.push_back(&g);
    res.figures.push_back(draw_pair_velocity_figure(
        ctx, "cfd_dkt_glowinski", "Drafting, kissing and tumbling on a moving domain (paper Figs. 4-7)", rs,
        "Vertical (top) and horizontal (bottom) velocities of the two discs: the base run, and in --full the time "
        "step, mesh and roughness variants."));
    res.figures.push_back(draw_normal_force_figure(ctx, "cfd_dkt_glowinski_N",
                                                   "Drafting, kissing and tumbling: the normal force on the discs", r.t,
                                                   r.N, r.weight, r.label));
  }
  return res;
}

}  // namespace bouncekit::verify
