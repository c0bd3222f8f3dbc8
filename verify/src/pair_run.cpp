#include "pair_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/gnuplot.hpp"

namespace bouncekit::verify {

PairRun run_pair(const std::string& name, const std::string& label, const CaseVariant& variant,
                 const std::filesystem::path& dir) {
  PairRun r;
  r.label = label;
  r.seconds = run_case_variant(std::filesystem::path(BOUNCEKIT_CASES_DIR) / (name + ".toml"), variant, dir);
  const cfd::CfdCase c = cfd::load_case(dir / "case.toml");
  const auto& p = c.particles.at(0);
  r.h = c.grid.x().min_width();
  r.dt = *c.dt;
  r.h_min = c.simple.collision.h_min;
  r.d = 2 * p.radius;
  r.rho_p = p.density;
  r.rho_f = c.density;
  r.mu = c.viscosity;
  r.weight = (p.density - c.density) * std::numbers::pi * p.radius * p.radius * std::abs(c.gravity2);
  auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
  r.t = ts.at("t");
  r.y1 = ts.at("p1_y");
  r.y2 = ts.at("p2_y");
  r.v1 = ts.at("p1_v");
  r.v2 = ts.at("p2_v");
  r.u1 = ts.at("p1_u");
  r.u2 = ts.at("p2_u");
  r.gap = ts.at("p1_gap");
  r.N = ts.at("p1_N");
  r.min_gap = *std::min_element(r.gap.begin(), r.gap.end());
  const FirstContact fc = read_first_contact(dir / "run");
  if (fc.count > 0) {
    r.t_c = fc.t_start;
    r.t_sep = fc.t_end;
    r.gap_c = fc.gap;
    r.w_c = std::abs(fc.w_pre);
  }
  return r;
}

double re_max(const PairRun& r, double before) {
  double v = 0;
  for (std::size_t k = 0; k < r.t.size() && r.t[k] < before; ++k) v = std::max({v, std::abs(r.v1[k]), std::abs(r.v2[k])});
  return r.rho_f * v * r.d / r.mu;
}

double impact_stokes(const PairRun& r) { return r.rho_p * r.w_c * r.d / (9 * r.mu); }

double peak_approach_stokes(const PairRun& r) {
  double w = 0;  // disc 2 (above) approaches disc 1 while v1 - v2 > 0
  for (std::size_t k = 0; k < r.t.size() && r.t[k] < r.t_c; ++k) w = std::max(w, r.v1[k] - r.v2[k]);
  return r.rho_p * w * r.d / (9 * r.mu);
}

void add_contact_invariants(double gap_caught, double min_gap, double h_min, std::vector<Measurement>& items) {
  if (!std::isnan(gap_caught))
    items.push_back({.name = "contact: |gap when caught - h_min| / h_min",
                     .kind = Kind::invariant,
                     .measured = std::abs(gap_caught - h_min) / h_min,
                     .expected = 0.01,
                     .compare = Compare::below,
                     .source = "contacts are registered only within 1% of h_min (the catch window, issue 4)"});
  items.push_back({.name = "smallest gap / h_min",
                   .kind = Kind::invariant,
                   .measured = min_gap / h_min,
                   .expected = 0.99,
                   .compare = Compare::above,
                   .source = "the contact holds the gap at h_min: never below the catch window"});
}

double largest_gap_after_contact(const PairRun& r, double window) {
  double g = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= r.t_c && r.t[k] <= r.t_c + window) g = std::max(g, r.gap[k]);
  return g;
}

double velocity_change_before_contact(const PairRun& run, const PairRun& ref) {
  double dv = 0, vmax = 0;
  for (std::size_t k = 0; k < ref.t.size() && ref.t[k] < std::min(ref.t_c, run.t_c); ++k) {
    dv = std::max(dv, std::abs(interpolate_linear(run.t, run.v2, ref.t[k]) - ref.v2[k]));
    vmax = std::max(vmax, std::abs(ref.v2[k]));
  }
  return dv / vmax;
}

double velocity_change_shifted(const PairRun& run, double run_t0, const PairRun& ref, double ref_t0, double window) {
  if (!std::isfinite(run_t0) || !std::isfinite(ref_t0)) return NAN;
  window = std::min({window, ref.t.back() - ref_t0, run.t.back() - run_t0});
  double dv = 0, vmax = 0;
  for (std::size_t k = 0; k < ref.t.size(); ++k) {
    vmax = std::max({vmax, std::abs(ref.v1[k]), std::abs(ref.v2[k])});
    const double tau = ref.t[k] - ref_t0;
    if (tau < 0 || tau > window) continue;
    dv = std::max({dv, std::abs(interpolate_linear(run.t, run.v1, run_t0 + tau) - ref.v1[k]),
                   std::abs(interpolate_linear(run.t, run.v2, run_t0 + tau) - ref.v2[k])});
  }
  return dv / vmax;
}

FigureRef draw_pair_velocity_figure(const CheckContext& ctx, const std::string& stem, const std::string& title,
                                    const std::vector<const PairRun*>& runs, const std::string& caption) {
  std::string dat = "# bouncekit verify " + stem + ": t [s], v1, v2, u1, u2 [cm/s] (1 leading, 2 trailing), gap [cm]; "
                    "one block per run\n";
  char buf[200];
  for (const PairRun* r : runs) {
    for (std::size_t k = 0; k < r->t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n", r->t[k], r->v1[k], r->v2[k], r->u1[k],
                    r->u2[k], r->gap[k]);
      dat += buf;
    }
    dat += "\n\n";
  }
  Figure f;
  f.title = title;
  f.xlabel = "t [s]";
  f.ylabel = "v [cm/s]";
  f.ylabel2 = "u [cm/s]";
  f.multiplot_two_rows = true;
  f.size = "900,900";
  f.key = "below font \",9\"";  // under each panel: up to ten curves cross the whole plot
  f.preamble = {"set datafile separator ','"};
  for (int panel = 0; panel < 2; ++panel)
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string idx = "index " + std::to_string(k);
      const std::string lc = " lc " + std::to_string(k + 1);  // one colour per run: leading solid, trailing dashed
      f.series.push_back(
          {stem + ".dat", panel == 0 ? "1:2" : "1:4", "leading, " + runs[k]->label, "lines lw 2" + lc, idx});
      f.series.push_back(
          {stem + ".dat", panel == 0 ? "1:3" : "1:5", "trailing, " + runs[k]->label, "lines lw 2 dt 2" + lc, idx});
      f.panel_of.insert(f.panel_of.end(), {panel, panel});
    }
  return draw_figure(ctx, stem + ".dat", dat, stem + ".png", f, caption);
}

FigureRef draw_normal_force_figure(const CheckContext& ctx, const std::string& stem, const std::string& title,
                                   const std::vector<double>& t, const std::vector<double>& N, double weight,
                                   const std::string& label) {
  std::string dat = "# bouncekit verify " + stem + ": t [s], N [dyn] (eq 4.6), " + label + "\n";
  char buf[80];
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.8g,%.8g\n", t[k], std::isnan(N[k]) ? 0.0 : N[k]);
    dat += buf;
  }
  Figure f;
  f.title = title;
  f.xlabel = "t [s]";
  f.ylabel = "N [dyn]";
  f.key = "top right";
  f.preamble = {"set datafile separator ','"};
  f.series.push_back({stem + ".dat", "1:2", "CFD, " + label, "lines lw 2", ""});
  char w[64];
  std::snprintf(w, sizeof w, "%.4g", weight);
  std::string caption = "The normal force N between the discs (eq 4.6, from the sums of the rigidity force), as in the "
                        "paper's Fig. 8; a disc's buoyant weight is " + std::string(w) + " dyn.";
  // A short catch step makes the jump step's N thousands of dyn
  // (cfd-dkt-uhlmann --full: 8700 against ~40 held). When it would flatten
  // the held force the scale is set by the other steps.
  const NormalForceScale sc = normal_force_scale(t, N);
  if (sc.jumps_off_scale()) {
    char r[120];
    std::snprintf(r, sizeof r, "[%.4g:%.4g]", std::min(1.3 * sc.lo, -0.05 * sc.held), 1.5 * sc.held);
    f.yrange = r;
    char c[240];
    std::snprintf(c, sizeof c,
                  " The first step of each contact carries the jump's impulse, N dt = J, and runs off this scale "
                  "(the largest: N %.4g dyn, J %.4g dyn s, at t = %.4g s).",
                  sc.jump_N, sc.jump_J, sc.jump_t);
    caption += c;
  }
  return draw_figure(ctx, stem + ".dat", dat, stem + ".png", f, caption);
}

NormalForceScale normal_force_scale(const std::vector<double>& t, const std::vector<double>& N) {
  NormalForceScale s;
  for (std::size_t k = 0; k < t.size() && k < N.size(); ++k) {
    if (!(N[k] > 0)) {  // out of contact (0), pulling at its last step (< 0), or NaN
      if (std::isfinite(N[k])) s.lo = std::min(s.lo, N[k]);
      continue;
    }
    if (k > 0 && !(N[k - 1] > 0)) {
      if (N[k] > s.jump_N) {
        s.jump_N = N[k];
        s.jump_J = N[k] * (t[k] - t[k - 1]);
        s.jump_t = t[k];
      }
    } else {
      s.held = std::max(s.held, N[k]);
    }
  }
  return s;
}

}  // namespace bouncekit::verify
