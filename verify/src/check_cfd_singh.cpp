// Check `cfd-singh2003` (issue 4, case c; the paper's section 5.2, Figs. 9-11):
// two discs (d = 0.2 cm, rho_p/rho_f = 1.1, mu = 0.08) settling one above the
// other, centres 0.3 cm apart on the centreline of a 2 cm channel, in a 6 cm
// domain that follows the leading disc; verify/cases/singh2003.toml, contact
// of section 4 at h_min = 0.01% d with e_dc = 0.
// Checked (the base case):
//   - Re_max = rho_f |v|max d / mu against the paper's "about 10": 10%, the
//     reading of a value printed to one significant figure;
//   - the contact: caught within 1% of h_min, never below 0.99 h_min;
//   - no rebound: over the 0.3 s after the contact the gap stays within 2% of
//     h_min (the 1% catch window plus 1%): the pair falls as one.
// Reported: the impact St = rho_p w d / (9 mu) from the relative approach
// speed w at the contact against the paper's ~0.3 (and at the fastest
// approach), and the contact force N over a disc's buoyant weight while the
// pair falls together.
// The paper's "separation distance is 0.3" is read as between the centres
// (a gap of d/2). Read as the gap (centres 0.5 apart), measured: Re_max
// 10.03, the fastest approach St 0.262, St at the contact 0.042.
// Measured (quick, 16 s): Re_max 9.79; caught at 1.0083 h_min;
// the gap stays there; impact St 0.040 against the paper's ~0.3 (the film
// below a cell brakes the approach: the pair's relative speed falls from its
// peak at a gap of ~d/4 to 0.13 cm/s at the contact); N = 0.59 W.
// The film between the discs is drained below a cell (ParticleSystem::
// drain_films); without that (tried 2026-12-20, not the method) it brakes
// more: St at the contact 0.023 here and 14.9 in cfd-dkt-glowinski (17.7).
// On the finer grid of --full (h 0.01) the film brakes more too: St at the
// contact 0.0226 (h_min 3.7% d: 0.052, caught at a wider gap).
// At mu = 0.05, the viscosity the paper says Singh et al.'s curves are for
// (2026-12-20, --full's "mu = 0.05" run, 0.6 s): Re_max 18.72 (18.93 by 1 s), the fastest approach
// St 0.311, St at the contact 0.108; with the gap read as 0.3 as well,
// 19.43 / 0.564 / 0.118. The paper's "about 0.3" matches a fastest approach
// (mu 0.05, or mu 0.08 with the gap reading: 0.262), never the contact, while
// its Glowinski "about 18" is the contact's (17.7; fastest approach 25.8).
// Measured (--full, 207 s, 2026-12-18): Re_max 9.82; the base pair separates
// at t = 2.40 s, the pair with the 0.5% d offset at 0.91 s; with h_min 3.7% d
// the contact starts 0.049 s earlier; after the separation the offset
// pair's vertical velocities, shifted by the separation time, are within
// 0.7% of the peak speed of the base pair's (1.5 s); h 0.01 with dt 0.0025
// changes the velocity before the contact by 1.0% of its peak. (Before the pair's
// carried push was removed, ParticleSystem::carry_force, the base pair was
// still in contact at t = 4 s and the offset pair separated at 1.64 s.)
// --full runs the base case to t = 4 s and adds, as the paper does,
//   - h_min = 3.7% d (Fig. 10): the contact starts earlier;
//   - the trailing disc moved right by 0.5% d (Fig. 11): the separation time
//     changes (reported), the vertical velocities after it, shifted by it,
//     do not (checked: within 3% of the peak speed over 1.5 s);
//   - the band at h = 0.01 cm (d/h 20) with dt 0.0025, to just past the
//     contact: the velocities before it should not change (the paper's
//     "independent of mesh size and time step before collision");
//   - mu = 0.05, to 0.6 s: Re_max and St at Singh et al.'s viscosity (reported).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/format.hpp"
#include "bouncekit/verify/check.hpp"
#include "pair_run.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kReRef = 10.0, kStRef = 0.3;
constexpr double kHold = 0.3;  // [s] the no-rebound window after the contact

}  // namespace

CheckResult check_cfd_singh2003(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("cfd-singh2003");
  std::vector<PairRun> runs;
  const std::string name = "singh2003";
  runs.push_back(run_pair(name, "base", CaseVariant{}.until(ctx.full ? 4.0 : 1.0), base / "base"));
  if (ctx.full) {
    runs.push_back(run_pair(name, "h_min = 3.7% d", CaseVariant{}.set("collision.h_min", 0.0074).until(4.0), base / "rough"));
    runs.push_back(run_pair(name, "offset 0.5% d", CaseVariant{}.set("particle[1].x", 1.001).until(4.0), base / "offset"));
    runs.push_back(run_pair(name, "h = 0.01, dt 0.0025",
                            CaseVariant{}.set_fine_cell(0.014, 0.01).set("time.dt", 0.0025).until(0.6), base / "fine"));
    // Singh et al.'s own curves are for mu = 0.05 (the paper, section 5.2): the St it quotes may be theirs.
    runs.push_back(run_pair(name, "mu = 0.05", CaseVariant{}.set("fluid.viscosity", 0.05).until(0.6), base / "mu005"));
  }
  const PairRun& r = runs.front();
  CheckResult res;
  res.run_dir = (base / "base" / "run").string();
  res.summary = "Two discs (d = 0.2 cm, rho_p/rho_f = 1.1, mu = 0.08) settling 0.3 cm apart on the centreline of a "
                "2 cm channel, moving domain 6 cm tall, contact at h_min = 0.01% d with e_dc = 0 (paper §5.2, Fig. 9).";
  for (const PairRun& g : runs) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " %s: h = %g cm on the band, dt %g, to t = %g s, %.1f s.", g.label.c_str(), g.h,
                  g.dt, g.t.back(), g.seconds);
    res.summary += buf;
  }
  res.items.push_back({.name = "Re_max = rho_f |v|max d / mu",
                       .kind = Kind::validation,
                       .measured = re_max(r),
                       .expected = kReRef,
                       .tolerance = 0.10,
                       .compare = Compare::rel,
                       .source = "the paper's 'about 10' (§5.2); 10%: a value given to one figure as 'about'"});
  add_contact_invariants(r.gap_c, r.min_gap, r.h_min, res.items);
  res.items.push_back({.name = "largest gap over the 0.3 s after the contact / h_min",
                       .kind = Kind::validation,
                       .measured = largest_gap_after_contact(r, kHold) / r.h_min,
                       .expected = 1.02,
                       .compare = Compare::below,
                       .source = "§5.2: no rebound, the pair falls in contact; 2%: the catch window 1% and 1% of drift"});
  res.items.push_back({.name = "impact St = rho_p w d / (9 mu), w the approach speed at contact",
                       .kind = Kind::validation,
                       .measured = impact_stokes(r),
                       .expected = kStRef,
                       .tolerance = 0.10,
                       .compare = Compare::rel,
                       .source = "the paper's 'about 0.3'; 10%: a value given as 'about'",
                       .note = "the film below a cell brakes the approach (the next item: the fastest approach's St); it "
                       "does not depend on the outer iterations (measured: contact at 0.4626 / 0.4623 s, plain 30 / "
                       "Anderson 10 per step), nor on reading the paper's separation 0.3 as the gap (centres 0.5 "
                       "apart, measured: Re_max 10.03, fastest approach St 0.262, St at the contact 0.042), nor on the "
                       "viscosity of Singh et al.'s curves (mu 0.05: Re_max 18.7 by 0.6 s, fastest approach St 0.311, "
                       "at the contact 0.108; --full reports it); "
                       "Glowinski's St 18 is the one at the contact on the paper's grid (cfd-dkt-glowinski: 17.7 "
                       "there, 25.8 at the fastest approach, 10.5 at the contact on h 0.005)"});
  res.items.push_back({.name = "largest St of the relative approach before the contact",
                       .measured = peak_approach_stokes(r),
                       .expected = kStRef,
                       .note = "the same St at the fastest approach"});
  res.items.push_back({.name = "time of the contact [s]",
                       .measured = r.t_c});
  res.items.push_back({.name = "N / buoyant weight of a disc, 0.3 s after the contact",
                       .measured = interpolate_linear(r.t, r.N, r.t_c + kHold) / r.weight,
                       .note = "eq 4.6: the trailing disc, in the wake, pushes the leading one"});
  if (ctx.full) {
    const PairRun &rough = runs[1], &offset = runs[2], &fine = runs[3], &mu005 = runs[4];
    res.items.push_back({.name = "separation time, base [s]",
                         .measured = r.t_sep,
                         .note = "NaN if still in contact at the end"});
    res.items.push_back({.name = "contact time, h_min = 3.7% d, minus the base's [s]",
                         .measured = rough.t_c - r.t_c,
                         .note = "the paper's Fig. 10: the contact starts earlier"});
    res.items.push_back({.name = "h_min = 3.7% d: |gap when caught - h_min| / h_min",
                         .kind = Kind::invariant,
                         .measured = std::abs(rough.gap_c - rough.h_min) / rough.h_min,
                         .expected = 0.01,
                         .compare = Compare::below,
                         .source = "contacts are registered only within 1% of h_min (the catch window, issue 4)"});
    res.items.push_back({.name = "separation time, offset 0.5% d [s]",
                         .measured = offset.t_sep,
                         .note = "the paper's Fig. 11: changes with the offset"});
    res.items.push_back({.name = "after the separation, shifted to its time: max |v(offset) - v(base)| / max |v|, 1.5 s",
                         .kind = Kind::validation,
                         .measured = velocity_change_shifted(offset, offset.t_sep, r, r.t_sep, 1.5),
                         .expected = 0.03,
                         .compare = Compare::below,
                         .source = "the paper's Fig. 11: the motion after the collision is unchanged, only shifted in time; "
                         "3%, the width of its plotted symbols (as for cfd-dkt-glowinski's mesh independence)"});
    res.items.push_back({.name = "before the contact: max |v2(h 0.014) - v2(h 0.01)| / max |v2|",
                         .measured = velocity_change_before_contact(fine, r),
                         .note = "the mesh and time-step dependence before the collision"});
    // The film between the discs, resolved further on the finer grid, brakes the approach more
    // (measured 2026-12-20: St 0.0226 at h 0.01 against 0.0405 at h 0.014).
    res.items.push_back({.name = "impact St at the contact, h 0.01",
                         .measured = impact_stokes(fine),
                         .expected = kStRef,
                         .note = "the film brakes the approach more as the mesh resolves it"});
    res.items.push_back({.name = "impact St at the contact, h_min = 3.7% d",
                         .measured = impact_stokes(rough),
                         .expected = kStRef,
                         .note = "the contact starts at a wider gap, before the film brakes as much"});
    res.items.push_back({.name = "Re_max, mu = 0.05",
                         .measured = re_max(mu005),
                         .expected = kReRef,
                         .note = "the viscosity of Singh et al.'s curves (the paper, section 5.2)"});
    res.items.push_back({.name = "largest St of the relative approach, mu = 0.05",
                         .measured = peak_approach_stokes(mu005),
                         .expected = kStRef,
                         .note = "the paper's 'about 0.3' read as the fastest approach at Singh et al.'s mu"});
    res.items.push_back({.name = "impact St at the contact, mu = 0.05",
                         .measured = impact_stokes(mu005),
                         .expected = kStRef,
                         .note = "the film brakes the approach at either viscosity"});
  }
  if (!ctx.report_dir.empty()) {
    std::vector<const PairRun*> rs;
    for (const PairRun& g : runs) rs.push_back(&g);
    res.figures.push_back(draw_pair_velocity_figure(
        ctx, "cfd_singh2003", "Two discs settling at Re ~ 10 (paper Figs. 9-11): vertical and horizontal velocities", rs,
        "Vertical (top) and horizontal (bottom) velocities of the two discs; the variants are the paper's Figs. 10 "
        "(roughness) and 11 (a lateral offset)."));
  }
  return res;
}

const CheckRegistration kCfdSingh2003{{
    .name = "cfd-singh2003",
    .title = "Two discs settling at Re ~ 10 (Singh et al. 2003 setup): Re_max, the contact, no rebound (§4, §5.2)",
    .run = check_cfd_singh2003,
    .cost_s = 37,
    .area = Area::collisions,
}};

}  // namespace bouncekit::verify
