// Check `cfd-dkt-glowinski` (issue 4, case a; the paper's section 5.2,
// Figs. 4-8, after Glowinski et al. 1999): two discs (d = 0.25 cm,
// rho_p/rho_f = 1.5, mu = 0.01) released on the centreline of a 2 cm channel
// at y = 1.5 and 2.0 of a 5 cm domain that follows the leading disc; the
// trailing one drafts, kisses (contact of section 4, h_min = 0.01% d,
// e_dc = 0) and the pair tumbles. verify/cases/dkt-glowinski.toml: the
// paper's h = 0.01 cm on the band the discs occupy, dt 0.001.
// Checked:
//   - Re_max = rho_f |v|max d / mu against the paper's 470: 5%, the reading
//     of a printed value (as for cfd-sphere-wall-bounce): missed, see below;
//   - the impact St = rho_p w d / (9 mu), w the approach speed at the contact,
//     against the paper's "about 18": 10% (a value given as "about"), judged
//     on the finest grid of --full (h 0.0066), reported in the quick mode;
//   - the contact: caught within 1% of h_min, never below 0.99 h_min.
// Reported: the contact's start and end, the largest N over a disc's buoyant
// weight; N(t) is drawn (the paper's Fig. 8).
// --full adds, as the paper's Figs. 4, 5 and 7 do,
//   - dt 0.0005, and h = 0.0066 with dt 0.00033: the velocities before the
//     collision, max |v2 - v2(base)| / max |v2|, within 3% (the paper: the
//     motion before the collision is independent of mesh and time step; 3%
//     is about the width of its plotted symbols);
//   - h_min = 2.6% d (Fig. 7): the contact starts earlier, and in contact
//     the velocities, shifted to its start, stay within 3% of the base's
//     (checked; measured 1.3% over 0.2 s); after the separation they differ
//     by 7.6% (reported: the tumbling is chaotic);
//   - the kiss at t = 0.25 s: the joined pair's speed changes by less than
//     3% with h 0.0066 (checked, as before the collision), and its speed and
//     N in each run and with 20 Anderson-mixed iterations per step (reported).
//
// Measured (2026-12-18, after the pair's push was no longer carried from
// step to step, ParticleSystem::carry_force):
//   quick (34 s): Re_max 530.2, set by the joined pair before it tumbles;
//     impact St 17.73; caught at 1.0059 h_min; contact 0.1750-0.3870 s;
//     N_max 16.9 buoyant weights.
//   The impact St at the contact: 17.73 / 17.32 plain with 8 / 20 outer
//     iterations per step, 16.97 / 16.93 Anderson-mixed with 20 / 40; 13.66
//     and 10.50 at h 0.0066 and 0.005 (mixed, 20): the film between the
//     discs brakes the approach more as the mesh resolves it (the fastest
//     approach, at a gap of ~d/3, is St 25.8). The paper's "about 18" on
//     the same grid as ours is a property of that grid.
//   Runs to 0.26 s (Anderson-mixed, 20 per step): before the contact Re_max 493.05 / 496.78 / 502.70 at
//     h 0.01 / 0.0066 / 0.005 (dt 0.001 / 0.00033 / 0.00025); the kiss at
//     t = 0.25 s 20.571 / 20.966 / 21.240 cm/s, N 1.745 / 1.743 / 1.712
//     buoyant weights: it converges in the mesh (differences 0.40, 0.27).
//     The whole run's Re_max, which the kiss sets, rises with it (519.6 /
//     530.7 / 537.6 by t = 0.26 s).
//   Outer iterations: the kiss at 0.25 s is 20.571 cm/s with 8 or 20 plain
//     and with 20 or 40 Anderson-mixed per step.
//   Not the domain's length (2026-12-17: 493.3 with 16 d of inflow, 493.1
//     with 22 d of outflow, against 6 d and 12 d here).
//   The aligned pair is unstable, and how long it survives sets the whole
//     run's Re_max (2026-12-20, quick grid): the trailing disc 0 / 0.1 / 0.5
//     / 1 / 2% d off the centreline, the kiss ends at 0.387 / 0.301 / 0.284 /
//     0.289 / 0.260 s and Re_max is 530.2 / 511.9 / 501.3 / 504.7 / 489.7
//     (the last the drafting peak, at t = 0.164 s); the drafting peak is
//     493.1 up to 1% d. --full runs the 0.5% d pair (reported).
//   The drafting peak on h 0.004 (dt 0.0002, 8 plain iterations, to 0.178 s):
//     499.0, against 502.7 on h 0.005: about 500 (+-1%) from h 0.005 on.
//   Before the fix the pair kept a push of -2.5 / +7.7 dyn (h 0.01 / 0.0066)
//     through the contact: the kiss at 0.25 s was 20.10 / 22.46 / 19.07 cm/s
//     and moved with the outer iterations (20.02-21.36 cm/s), Re_max 516.1.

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
  runs.push_back(run_pair(name, "h 0.01, dt 0.001", CaseVariant{}.until(ctx.full ? 0.7 : 0.6), base / "base"));
  if (ctx.full) {
    runs.push_back(run_pair(name, "h 0.01, dt 0.0005", CaseVariant{}.set("time.dt", 0.0005).until(0.3), base / "dt"));
    runs.push_back(run_pair(name, "h 0.0066, dt 0.00033",
                            CaseVariant{}.set_fine_cell(0.01, 0.0066).set("time.dt", 0.00033).until(0.3),
                            base / "mesh"));
    runs.push_back(run_pair(name, "h_min 2.6% d", CaseVariant{}.set("collision.h_min", 0.0065).until(0.7), base / "rough"));
    // The kiss with 20 Anderson-mixed outer iterations per step, to 0.3 s: how far the case's 8
    // plain ones leave it from converged (the tumbling after it is chaotic, see the header).
    runs.push_back(run_pair(name, "Anderson 3, 20 per step",
                            CaseVariant{}.set("simple.max_outer", 20).add("simple.anderson", 3).until(0.3),
                            base / "mixed"));
    // The trailing disc 0.5% d off the centreline (the perturbation of the paper's Fig. 11): the
    // aligned pair is unstable, and how long it survives sets the whole run's Re_max.
    runs.push_back(run_pair(name, "trailing disc 0.5% d off the centreline",
                            CaseVariant{}.set("particle[1].x", 1.00125).until(0.7), base / "offset"));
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
  res.items.push_back({.name = "Re_max = rho_f |v|max d / mu",
                       .kind = Kind::validation,
                       .measured = re_max(r),
                       .expected = kReRef,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "the paper's 470 (§5.2); 5%: the reading of a printed value",
                       .note = "a disagreement, not a convergence question: the joined pair that sets it converges in the "
                       "mesh (t = 0.25 s: 20.57 / 20.97 / 21.24 cm/s at h 0.01 / 0.0066 / 0.005) and Re_max rises "
                       "with it (by 0.26 s: 519.6 / 530.7 / 537.6). The whole run's value is set by how long the "
                       "aligned pair survives: with the trailing disc 0.1 / 0.5 / 2% d off the centreline the kiss "
                       "ends at 0.301 / 0.284 / 0.260 s instead of 0.387 s, and Re_max is 511.9 / 501.3 / 489.7 (the "
                       "last the drafting peak). The drafting peak before the contact, 493.1 / 496.8 / 502.7 / 499.0 "
                       "at h 0.01 / 0.0066 / 0.005 / 0.004, is about 500, 6% above 470; the same solver gives a "
                       "single disc Glowinski et al.'s Re_max at d/h 24 (495.2 against 494-503, "
                       "cfd-settling-cylinder). The paper's 470 is 18.8 cm/s"});
  for (int k = 0; k < 2; ++k) {
    double v = 0;
    for (double x : k == 0 ? r.v1 : r.v2) v = std::max(v, std::abs(x));
    res.items.push_back({.name = std::string(k == 0 ? "leading" : "trailing") + " disc's Re_max",
                         .measured = r.rho_f * v * r.d / r.mu,
                         .note = "which disc sets Re_max"});
  }
  // The impact St is judged on the finest grid of --full (h 0.0066): the film
  // between the discs brakes the approach more as the mesh resolves it.
  res.items.push_back({.name = "impact St = rho_p w d / (9 mu), w the approach speed at the contact, " + r.label,
                       .measured = impact_stokes(r),
                       .expected = kStRef,
                       .note = "judged in --full on the finest grid (h 0.0066): St falls as the mesh resolves the film"});
  add_contact_invariants(r.gap_c, r.min_gap, r.h_min, res.items);
  res.items.push_back({.name = "time of the contact [s]",
                       .measured = r.t_c});
  res.items.push_back({.name = "end of the contact (N <= 0) [s]",
                       .measured = r.t_sep,
                       .note = "then the pair tumbles (chaotic: the paper, §5.2)"});
  res.items.push_back({.name = "largest N / buoyant weight of a disc",
                       .measured = *std::max_element(r.N.begin(), r.N.end()) / r.weight,
                       .note = "eq 4.6; the paper's Fig. 8"});
  if (ctx.full) {
    const PairRun &dt = runs[1], &mesh = runs[2], &rough = runs[3];
    res.items.push_back({.name = "before the contact: max |v2(dt 0.0005) - v2| / max |v2|",
                         .kind = Kind::validation,
                         .measured = velocity_change_before_contact(dt, r),
                         .expected = 0.03,
                         .compare = Compare::below,
                         .source = "§5.2, Fig. 4: the motion before the collision is independent of the time step; "
                                   "3%: about the width of its plotted symbols"});
    res.items.push_back({.name = "before the contact: max |v2(h 0.0066) - v2| / max |v2|",
                         .kind = Kind::validation,
                         .measured = velocity_change_before_contact(mesh, r),
                         .expected = 0.03,
                         .compare = Compare::below,
                         .source = "§5.2, Fig. 5: the motion before the collision is independent of the mesh; 3%: "
                                   "about the width of its plotted symbols"});
    res.items.push_back({.name = "contact time with h_min 2.6% d minus the base's [s]",
                         .kind = Kind::validation,
                         .measured = rough.t_c - r.t_c,
                         .expected = 0,
                         .compare = Compare::below,
                         .source = "§5.2, Fig. 7: the rougher discs touch earlier (the paper's statement)"});
    res.items.push_back({.name = "in contact, shifted to its start: max |v(h_min 2.6% d) - v| / max |v|, 0.2 s",
                         .kind = Kind::validation,
                         .measured = velocity_change_shifted(rough, rough.t_c, r, r.t_c, 0.2),
                         .expected = 0.03,
                         .compare = Compare::below,
                         .source = "the paper's Fig. 7: the motion after the collision almost unchanged; 3% as for the "
                         "mesh independence (the tumbling after the separation is chaotic: reported only)"});
    res.items.push_back({.name = "after the separation, shifted to it: max |v(h_min 2.6% d) - v| / max |v|, 0.2 s",
                         .measured = velocity_change_shifted(rough, rough.t_sep, r, r.t_sep, 0.2),
                         .note = "the tumbling: chaotic (the paper, §5.2)"});
    res.items.push_back({.name = "time of the contact, dt 0.0005 [s]",
                         .measured = dt.t_c});
    res.items.push_back({.name = "time of the contact, h 0.0066 [s]",
                         .measured = mesh.t_c});
    // Before the contact: the runs differ in length, and after the kiss the
    // joined pair falls faster until it tumbles (chaotic).
    for (const PairRun* q : {&r, &dt, &mesh})
      res.items.push_back({.name = "Re_max before the contact, " + q->label,
                           .measured = re_max(*q, q->t_c),
                           .expected = kReRef,
                           .note = "the grid and step dependence of Re_max"});
    // The kiss at t = 0.25 s: the base, dt and mesh variants and 20 mixed outer iterations per
    // step: how far the kiss is converged.
    const PairRun& mixed = runs[4];
    const PairRun& offset = runs[5];
    res.items.push_back({.name = "Re_max, " + offset.label,
                         .measured = re_max(offset),
                         .expected = kReRef,
                         .note = "the whole run's Re_max is set by how long the aligned pair survives"});
    res.items.push_back({.name = "end of the contact, " + offset.label + " [s]",
                         .measured = offset.t_sep,
                         .note = "the aligned pair tumbles sooner"});
    const double kiss = std::abs(interpolate_linear(r.t, r.v2, 0.25));
    res.items.push_back({.name = "the kiss at t = 0.25 s: |v(h 0.0066) - v| / v",
                         .kind = Kind::validation,
                         .measured = std::abs(std::abs(interpolate_linear(mesh.t, mesh.v2, 0.25)) - kiss) / kiss,
                         .expected = 0.03,
                         .compare = Compare::below,
                         .source = "§5.2: the post-collision motion is almost unchanged by the mesh, only shifted; 3% "
                                   "as before the contact"});
    // The approach speed at the contact is braked by the film between the discs, which the
    // finer meshes resolve better: the impact St is a property of the grid (measured 16.9 / 13.7 /
    // 10.5 at h 0.01 / 0.0066 / 0.005 with converged iterations).
    res.items.push_back({.name = "impact St = rho_p w d / (9 mu), w the approach speed at the contact, " + mesh.label,
                         .kind = Kind::validation,
                         .measured = impact_stokes(mesh),
                         .expected = kStRef,
                         .tolerance = 0.10,
                         .compare = Compare::rel,
                         .source = "the paper's 'about 18' (§5.2); 10%: a value given as 'about'; the finest grid",
                         .note = "the film between the discs brakes the approach more as the mesh resolves it"});
    for (const PairRun* q : {&dt, &mixed})
      res.items.push_back({.name = "impact St, " + q->label,
                           .measured = impact_stokes(*q),
                           .expected = kStRef,
                           .note = "the film between the discs brakes the approach"});
    for (const PairRun* q : {&r, &dt, &mesh, &mixed}) {
      res.items.push_back({.name = "the kiss at t = 0.25 s, pair speed [cm/s], " + q->label,
                           .measured = std::abs(interpolate_linear(q->t, q->v2, 0.25)),
                           .note = "the kiss's convergence in step, mesh and outer iterations"});
      res.items.push_back({.name = "the kiss at t = 0.25 s, N / buoyant weight, " + q->label,
                           .measured = interpolate_linear(q->t, q->N, 0.25) / q->weight,
                           .note = "the paper's Fig. 8"});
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

const CheckRegistration kCfdDktGlowinski{{
    .name = "cfd-dkt-glowinski",
    .title = "Two discs drafting, kissing and tumbling on a moving domain: Re_max 470, impact St 18, the contact (§4, §5.2, Figs. 4-8)",
    .run = check_cfd_dkt_glowinski,
    .cost_s = 45,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
