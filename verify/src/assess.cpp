// `bouncekit assess` (assess.hpp): a trajectory's bounces measured
// (reduced::measure_bounces) and judged against Legendre's correlation, the
// reduced model and Brenner's drag, as verify items.
//
// Items and their tolerances, fixed here before any trajectory is read:
//   validation  e_out/e_dc against Legendre et al. (2006), e/e_dry =
//               exp(-35/St*) (eq 5.3), St* = (rho_p + rho_f/2) V_inf d/(9 mu)
//               (eq 5.2): +-0.1 for St* >= 50, +-0.15 below, the scatter of
//               the experiments about the correlation (issue 24). Gondret et
//               al.'s e is the ratio of the velocities just outside the
//               contact, which is e_out. Smooth spheres only (h_min/a <= 1e-2,
//               the experiments' roughness); rougher cases are reports.
//   validation  (Re_inf < 1 only) V_inf, eps, e_dt and e_out against the
//               reduced model (eq 5.5) at the case's parameters; tolerance
//               the root sum of squares of the measure's half-interval, the
//               model's spread over its own alternatives (the history force,
//               the exact added mass; the paper leaves both open) and
//               Oseen's 3 Re/16 of the model value (the inertia eq 5.5 leaves
//               out). At Re_inf >= 1 the same numbers are reports.
//   validation  (Re < 1 at that gap only) lambda = F/(6 pi mu a U) implied
//               by the approach at h = a, a/2, a/5, against Brenner's series
//               (eq 5.6); relative tolerance the root sum of squares of the
//               measured lambda's half-interval, 3 Re/16, and the isolated
//               sphere's history force over the Stokes drag, estimated from
//               the same trajectory (its wall correction is unknown, §5.3).
//   report      (--ehd) e at the film height beside Davis, Serayssol & Hinch
//               (1986) at the trajectory's St and elasticity (assess_ehd.cpp).
//   invariant   with a velocity column: U = d gap/dt, where both are fitted
//               (a wrong column, sign or unit shows here).
//   report      every measure of every bounce with its interval.
#include <chrono>
#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "assess_ehd.hpp"
#include "bouncekit/verify/assess.hpp"

namespace bouncekit::verify {
namespace {

using reduced::Estimate;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string g4(double v) { return fmt_g(v, 4); }
std::string interval(const Estimate& e) {
  return std::isfinite(e.value) ? "[" + g4(e.lo) + ", " + g4(e.hi) + "]" : "not measured";
}

// An item as assess builds it (positional, for the many report items), and its verify Measurement.
struct Item {
  std::string name;
  Kind kind;
  double measured, expected = NAN, tolerance = NAN;
  Compare compare = Compare::abs;
  std::string source, note;
};
Measurement to_measurement(const Item& i) {
  return {.name = i.name, .kind = i.kind, .measured = i.measured, .expected = i.expected, .tolerance = i.tolerance,
          .compare = i.compare, .source = i.source, .note = i.note};
}

// The experiments behind Legendre's correlation used smooth spheres: roughness
// below 1 um on spheres of 0.5-6 mm radius (Gondret et al. 2002; the paper's
// Fig. 19 caption), h_min/a < 2e-3. Beyond 1e-2 a a case is not theirs.
constexpr double kLegendreRoughness = 1e-2;

double stokes(const reduced::DimensionalCase& c, double V) { return c.rho_p * V * c.d / (9 * c.mu); }
double stokes_star(const reduced::DimensionalCase& c, double V) {
  return (c.rho_p + 0.5 * c.rho_f) * V * c.d / (9 * c.mu);
}
double reynolds(const reduced::DimensionalCase& c, double V) { return c.rho_f * V * c.d / c.mu; }

struct ModelMeasures {
  double V_inf = NAN, eps = NAN, e_dt = NAN, e_out = NAN;
  bool rebound = true;  // false: the model rests on its roughness (reduced/sphere_wall.hpp)
};

// The model's measures per bounce: V_inf, eps and e_dt from the model itself
// (located as roots), e_out read from its own steps by the same function as
// the trajectory's.
std::vector<ModelMeasures> model_measures(const reduced::DimensionalCase& c, const reduced::SphereWallResult& r,
                                          const reduced::BounceMeasureSettings& s) {
  std::vector<ModelMeasures> out;
  const double T = c.time_scale(), a = c.radius(), V = c.terminal_velocity();
  std::vector<double> t, h, u;
  for (const reduced::TrajectoryPoint& q : r.trajectory) {
    if (!t.empty() && !(q.t * T > t.back())) continue;
    t.push_back(q.t * T);
    h.push_back(q.h * a);
    u.push_back(q.U * V);
  }
  std::optional<reduced::BounceAnalysis> mine;
  try {
    reduced::BounceMeasureSettings ms = s;
    ms.contacts.clear();
    for (const reduced::Bounce& b : r.bounces)
      ms.contacts.push_back({b.t_contact * T, -b.V_impact * V, b.V_rebound * V});
    mine = reduced::measure_bounces(t, h, u, ms);
  } catch (const InputError&) {
  }
  for (std::size_t k = 0; k < r.bounces.size(); ++k) {
    const reduced::Bounce& b = r.bounces[k];
    ModelMeasures m{b.V_inf * V, b.eps, b.e_camera, NAN, b.rebound};
    if (mine && k < mine->bounces.size()) m.e_out = mine->bounces[k].e_out.value;
    out.push_back(m);
  }
  return out;
}

reduced::SphereWallParams model_params(const AssessResult& r, int bounces) {
  reduced::SphereWallParams p = r.c.nondimensional();
  p.bounces = std::clamp(bounces, 1, 50);
  p.added_mass_gradient = r.options.added_mass_gradient;
  p.history.enabled = r.options.history;
  p.validate();
  return p;
}

// Isolated-sphere Basset force over the Stokes drag at sample j of a branch
// whose U is piecewise linear between the smoothed samples v:
//   F_B / F_S = a sqrt(rho_f/(pi mu)) [U(t0)/sqrt(t - t0) + Int dU/dtau (t - tau)^(-1/2) dtau] / U(t).
double history_over_stokes(const reduced::DimensionalCase& c, std::span<const double> t, const std::vector<double>& v,
                           std::size_t first, double tau, double U) {
  double I = 0;
  if (tau > t[first]) I += v[0] / std::sqrt(tau - t[first]);
  for (std::size_t i = first; i + 1 < t.size() && t[i] < tau; ++i) {
    const double b = std::min(t[i + 1], tau);
    const double slope = (v[i + 1 - first] - v[i - first]) / (t[i + 1] - t[i]);
    I += slope * 2 * (std::sqrt(tau - t[i]) - std::sqrt(tau - b));
  }
  return c.radius() * std::sqrt(c.rho_f / (M_PI * c.mu)) * I / U;
}

void brenner_items(const AssessResult& r, std::vector<Item>& items) {
  const reduced::BounceMeasures& b = r.analysis.bounces.front();
  const auto& tr = r.trajectory;
  const reduced::DimensionalCase& c = r.c;
  const std::size_t first = 0, last = b.approach_last;
  const reduced::BranchFit A(tr.t, tr.gap, tr.u, first, last, r.analysis.window, r.analysis.sigma_gap,
                             r.analysis.sigma_u, r.analysis.coverage);
  std::vector<double> v;
  for (std::size_t i = first; i <= last; ++i) v.push_back(A.velocity_quick(i));
  const double a = c.radius(), mp = c.rho_p * 4.0 / 3.0 * M_PI * a * a * a, mf = mp * c.rho_f / c.rho_p;
  reduced::AddedMass am{c.added_mass};
  for (double h_over_a : {1.0, 0.5, 0.2}) {
    const double h = h_over_a * a;
    std::size_t j = b.approach_first;
    while (j < last && !(tr.gap[j] >= h && tr.gap[j + 1] < h)) ++j;
    if (j >= last) continue;  // the approach does not pass this gap
    double lo = tr.t[j], hi = tr.t[j + 1];
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (A.gap_at(mid).value > h ? lo : hi) = mid;
    }
    const double tau = 0.5 * (lo + hi);
    const Estimate U = A.velocity_at(tau), dU = A.acceleration_at(tau);
    if (!(U.value < 0)) continue;
    // eq 5.5 solved for the drag: 6 pi mu a lambda U = -(m_p + C_M m_f) dU/dt - (m_p - m_f) g.
    const double M = mp + am.value(h_over_a) * mf, W = (mp - mf) * c.g, S = 6 * M_PI * c.mu * a;
    auto lambda = [&](double u, double du) { return -(M * du + W) / (S * u); };
    const double lam = lambda(U.value, dU.value);
    double lam_lo = lam, lam_hi = lam;
    for (double u : {U.lo, U.hi})
      for (double du : {dU.lo, dU.hi})
        if (u < 0) lam_lo = std::min(lam_lo, lambda(u, du)), lam_hi = std::max(lam_hi, lambda(u, du));
    const double lamB = reduced::brenner(h_over_a).lambda;
    const double Re = reynolds(c, -U.value);
    const double oseen = 3 * Re / 16;
    const double hist = std::abs(history_over_stokes(c, tr.t, v, first, tau, U.value));
    const double meas = 0.5 * (lam_hi - lam_lo) / lamB;
    const std::string name = "approach drag lambda at h = " + g4(h_over_a) + " a (bounce 1)";
    const std::string measured = "lambda from the trajectory " + interval({lam, lam_lo, lam_hi}) + ", Re = " + g4(Re);
    if (!(Re < 1)) {
      items.push_back({name, Kind::report, lam, lamB, NAN, Compare::abs, "",
                       measured + "; Brenner's lambda " + g4(lamB) +
                           "; Re >= 1: the drag is not Stokes drag, shown, not judged"});
      continue;
    }
    items.push_back({name, Kind::validation, lam, lamB, std::hypot(meas, oseen, hist), Compare::rel,
                     "Brenner 1961 (eq 5.6); relative tolerance: the measured lambda's half-interval " + g4(meas) +
                         " (+) Oseen 3 Re/16 = " + g4(oseen) + " (+) the isolated-sphere history force over the "
                         "Stokes drag " + g4(hist),
                     measured});
  }
}

void model_items(const AssessResult& r, const std::vector<ModelMeasures>& model,
                 const std::vector<std::vector<ModelMeasures>>& variants, std::vector<Item>& items) {
  for (std::size_t k = 0; k < r.analysis.bounces.size() && k < model.size(); ++k) {
    const reduced::BounceMeasures& b = r.analysis.bounces[k];
    if (!b.V_inf.known()) continue;
    const double Re = reynolds(r.c, b.V_inf.value);
    const bool valid = Re < 1;
    const std::string bk = "bounce " + std::to_string(k + 1) + ": ";
    if (!model[k].rebound) {
      // The model's convention: an apex within h_min of the contact is rest,
      // eps = 0; a trajectory's rebound that small is not the same measure.
      items.push_back({bk + "the reduced model (eq 5.5) rests on its roughness here", Kind::report,
                       b.eps.value, 0, NAN, Compare::abs, "",
                       "the model's rebound does not clear h_min (its eps = 0 by convention): not compared"});
      continue;
    }
    struct Q {
      const char* name;
      const Estimate& got;
      double ModelMeasures::*field;
    };
    const Q qs[] = {{"V_inf", b.V_inf, &ModelMeasures::V_inf}, {"eps", b.eps, &ModelMeasures::eps},
                    {"e_dt", b.e_dt, &ModelMeasures::e_dt}, {"e_out", b.e_out, &ModelMeasures::e_out}};
    for (const Q& q : qs) {
      const double want = model[k].*q.field;
      if (!q.got.known() || !std::isfinite(want)) continue;
      double spread = 0;
      for (const auto& v : variants)
        if (k < v.size() && std::isfinite(v[k].*q.field)) spread = std::max(spread, std::abs(v[k].*q.field - want));
      const std::string name = bk + q.name + " against the reduced model (eq 5.5)";
      if (!valid) {
        items.push_back({name, Kind::report, q.got.value, want, NAN, Compare::abs, "",
                         "the model gives " + g4(want) + "; Re_inf = " + g4(Re) +
                             " >= 1, outside eq 5.5's assumption (Re << 1): shown, not judged"});
        continue;
      }
      const double oseen = 3 * Re / 16 * std::abs(want);
      items.push_back({name, Kind::validation, q.got.value, want, std::hypot(q.got.half_width(), spread, oseen),
                       Compare::abs,
                       "bouncekit reduced --case at the case's parameters; tolerance: the measure's half-interval " +
                           g4(q.got.half_width()) + " (+) the model's spread over its alternatives (history force, "
                           "exact added mass) " + g4(spread) + " (+) Oseen 3 Re/16 of the model value " + g4(oseen),
                       "Re_inf = " + g4(Re)});
    }
  }
}

// With a velocity column: the velocity samples and the gap's derivative agree
// where both are fitted (the fastest approach and where the rebound passes
// e_out's gap, of each bounce).
void consistency_item(const AssessResult& r, std::vector<Item>& items) {
  const auto& tr = r.trajectory;
  if (tr.u.empty()) return;
  double worst = 0;
  std::string where;
  for (const reduced::BounceMeasures& b : r.analysis.bounces) {
    auto check = [&](std::size_t first, std::size_t last, double tau, const char* what) {
      if (!std::isfinite(tau) || last < first + 5) return;
      const auto& an = r.analysis;
      const reduced::BranchFit with_u(tr.t, tr.gap, tr.u, first, last, an.window, an.sigma_gap, an.sigma_u, an.coverage);
      const reduced::BranchFit gap_only(tr.t, tr.gap, {}, first, last, an.window, an.sigma_gap, 0, an.coverage);
      const Estimate a = with_u.velocity_at(tau), g = gap_only.velocity_at(tau);
      const double tol = std::hypot(a.half_width(), g.half_width()) + 1e-9 * std::abs(a.value);
      const double q = std::abs(a.value - g.value) / tol;
      if (q > worst)
        worst = q, where = "bounce " + std::to_string(b.index) + " " + what + ": U = " + g4(a.value) +
                           ", d gap/dt = " + g4(g.value);
    };
    check(b.approach_first, b.approach_last, b.t_V_inf.value, "fastest approach");
    if (b.rebound_last > b.rebound_first) check(b.rebound_first, b.rebound_last, b.t_out.value, "at e_out's gap");
  }
  items.push_back({"velocity column = d gap/dt (|difference| / both intervals)", Kind::invariant, worst, 1, NAN,
                   Compare::below,
                   "the velocity of the gap is its derivative; a larger difference means a wrong column, sign "
                   "(--scale u=-1) or unit",
                   where});
}

}  // namespace

double legendre_correlation(double St_star) { return std::exp(-35.0 / St_star); }
double legendre_band(double St_star) { return St_star >= 50 ? 0.1 : 0.15; }

namespace {

reduced::BounceMeasureSettings measure_settings(const AssessResult& r) {
  const AssessOptions& o = r.options;
  reduced::BounceMeasureSettings s;
  s.radius = r.c.radius();
  s.h_min = r.c.h_min;
  s.e_dc = r.c.e_dc > 0 ? r.c.e_dc : 1;
  s.out_gap = std::max(0.1 * s.radius, o.film_height.value_or(0));
  if (!(s.out_gap > s.h_min)) s.out_gap = s.h_min + 0.1 * s.radius;  // a roughness above 0.1 a: 0.1 a beyond the contact
  s.camera_dt = r.c.camera_dt;
  s.window = o.window;
  s.coverage = o.coverage;
  s.max_bounces = o.bounces;
  s.contacts = r.trajectory.jumps;
  return s;
}

// The reduced model at the case's parameters, and its alternatives (the
// exact added mass, the history force) for the spread where it is a
// reference (Re < 1).
void run_model(AssessResult& r, const reduced::BounceMeasureSettings& s, std::vector<ModelMeasures>& model,
               std::vector<std::vector<ModelMeasures>>& variants) {
  try {
    const reduced::SphereWallParams p = model_params(r, int(r.analysis.bounces.size()));
    r.model = reduced::simulate(p);
    model = model_measures(r.c, *r.model, s);
    bool judged = false;
    for (const auto& b : r.analysis.bounces) judged = judged || (b.V_inf.known() && reynolds(r.c, b.V_inf.value) < 1);
    if (judged && r.c.added_mass != reduced::AddedMassModel::exact) {
      reduced::SphereWallParams q = p;
      q.added_mass.model = reduced::AddedMassModel::exact;
      variants.push_back(model_measures(r.c, reduced::simulate(q), s));
    }
    if (judged && !p.history.enabled) {
      reduced::SphereWallParams q = p;
      q.history.enabled = true;
      variants.push_back(model_measures(r.c, reduced::simulate(q), s));
    }
  } catch (const NumericalError& e) {
    r.check.notes.push_back(std::string("the reduced model did not run: ") + e.what());
  }
}

// A bounce's measures as reports, and e_out against Legendre's correlation.
void bounce_items(AssessResult& r, const reduced::BounceMeasures& b, std::vector<Item>& items) {
  const std::string bk = "bounce " + std::to_string(b.index) + ": ";
  const std::string k = " (k = " + g4(r.options.coverage) + ")";
  auto report = [&](const std::string& name, const Estimate& e, const std::string& note) {
    items.push_back({bk + name, Kind::report, e.value, NAN, NAN, Compare::abs, "",
                     interval(e) + k + (note.empty() ? "" : "; " + note)});
  };
  report("t_c [s]", b.t_contact, b.contact_known ? "given" : b.contact_sampled ? "a sample in contact" : "where the branches meet");
  report("V_inf", b.V_inf, b.V_inf_at_record_start ? "at the record's start: the approach may be faster before it" : "");
  report("V_impact = |U(t_c-)|", b.V_impact, "");
  report("eps = U(t_c+)/V_inf (eq 5.1)", b.eps, "");
  report("e_dt = U(t_c+dt)/|U(t_c-dt)|, dt = " + g4(r.c.camera_dt) + " s", b.e_dt, "");
  report("e_out (gap past " + g4(r.analysis.out_gap) + ")", b.e_out, "");
  report("rebound apex gap", b.h_apex, "at t = " + g4(b.t_apex.value) + " s");
  if (!b.note.empty()) r.check.notes.push_back(bk + b.note);
  if (!b.V_inf.known()) return;
  const double St = stokes(r.c, b.V_inf.value), Sts = stokes_star(r.c, b.V_inf.value);
  const Estimate St_star{Sts, stokes_star(r.c, b.V_inf.lo), stokes_star(r.c, b.V_inf.hi)};
  items.push_back({bk + "St = rho_p V_inf d/(9 mu)", Kind::report, St, NAN, NAN, Compare::abs, "", ""});
  items.push_back({bk + "St* = (rho_p + rho_f/2) V_inf d/(9 mu) (eq 5.2)", Kind::report, Sts, NAN, NAN, Compare::abs,
                   "", interval(St_star)});
  items.push_back({bk + "Re = rho_f V_inf d/mu", Kind::report, reynolds(r.c, b.V_inf.value), NAN, NAN, Compare::abs,
                   "", ""});
  if (!b.e_out.known() || !(r.c.e_dc > 0)) return;
  const double corr = legendre_correlation(Sts);
  const std::string name = bk + "e_out/e_dc against Legendre's exp(-35/St*)";
  const std::string note = "e_out/e_dc " + interval({0, b.e_out.lo / r.c.e_dc, b.e_out.hi / r.c.e_dc}) +
                           "; the correlation over St*'s interval " +
                           interval({0, legendre_correlation(St_star.lo), legendre_correlation(St_star.hi)});
  if (r.c.h_min / r.c.radius() <= kLegendreRoughness)
    items.push_back({name, Kind::validation, b.e_out.value / r.c.e_dc, corr, legendre_band(Sts), Compare::abs,
                     "Legendre et al. 2006 (eq 5.3, beta 35; data/legendre2006_correlation.csv); +-" +
                         g4(legendre_band(Sts)) + ": the experiments' scatter about it (issue 24)",
                     note});
  else
    items.push_back({name, Kind::report, b.e_out.value / r.c.e_dc, corr, NAN, Compare::abs, "",
                     note + "; h_min/a = " + g4(r.c.h_min / r.c.radius()) +
                         " is outside the correlation's experiments (smooth spheres, h_min/a < 1e-2): not judged"});
  for (const auto& [what, e] : {std::pair<const char*, const Estimate*>{"eps/e_dc", &b.eps}, {"e_dt/e_dc", &b.e_dt}})
    if (e->known())
      items.push_back({bk + what + " beside Legendre's exp(-35/St*) = " + g4(corr), Kind::report, e->value / r.c.e_dc,
                       NAN, NAN, Compare::abs, "",
                       "the correlation is of the experiments' e, which is e_out; shown for comparison"});
}

std::string summary(const AssessResult& r) {
  const auto& tr = r.trajectory;
  return r.options.trajectory.string() + ": " + std::to_string(tr.t.size()) + " samples of t [" + tr.column_t +
         "], gap [" + tr.column_gap + "]" + (tr.u.empty() ? "" : ", U [" + tr.column_u + "]") + " in " + tr.units +
         "; case " + r.options.case_file.string() + " (" + (r.c.units == reduced::Units::CGS ? "CGS" : "SI") +
         ": d = " + g4(r.c.d) + ", rho_p = " + g4(r.c.rho_p) + ", rho_f = " + g4(r.c.rho_f) + ", mu = " + g4(r.c.mu) +
         ", h_min = " + g4(r.c.h_min) + ", e_dc = " + g4(r.c.e_dc) + "); " + std::to_string(r.analysis.bounces.size()) +
         " bounce(s).";
}

}  // namespace

AssessResult assess(const AssessOptions& o) {
  AssessResult r;
  r.options = o;
  if (o.ehd && !o.film_height)
    throw InputError("assess: --ehd needs --film-height, the gap x0 where the film model starts (in the case's units)");
  r.c = reduced::load_case(o.case_file);
  if (o.camera_dt) r.c.camera_dt = *o.camera_dt;
  if (o.added_mass) r.c.added_mass = reduced::parse_added_mass(*o.added_mass);
  if (o.ehd) (void)ehd_theta(*o.ehd, r.c.units);  // an unknown material before the work, not after it
  auto t0 = Clock::now();
  r.trajectory = read_trajectory(o.trajectory, o.format, r.c.units);
  r.seconds_read = since(t0);

  const reduced::BounceMeasureSettings s = measure_settings(r);
  t0 = Clock::now();
  try {
    r.analysis = reduced::measure_bounces(r.trajectory.t, r.trajectory.gap, r.trajectory.u, s);
  } catch (const InputError& e) {
    throw InputError(o.trajectory.string() + ": " + e.what());
  }
  r.seconds_measure = since(t0);

  t0 = Clock::now();
  std::vector<ModelMeasures> model;
  std::vector<std::vector<ModelMeasures>> variants;
  run_model(r, s, model, variants);
  r.seconds_model = since(t0);

  std::vector<Item> items;
  for (const reduced::BounceMeasures& b : r.analysis.bounces) bounce_items(r, b, items);
  if (r.model) model_items(r, model, variants, items);
  if (!r.analysis.bounces.empty()) brenner_items(r, items);
  consistency_item(r, items);
  for (const Item& i : items) r.check.items.push_back(to_measurement(i));
  if (o.ehd) ehd_items(r, r.check.items, r.check.notes);

  r.check.name = "assess";
  r.check.title = "Restitution of " + o.trajectory.filename().string();
  r.check.summary = summary(r);
  r.check.notes.insert(r.check.notes.begin(), "measures: " + r.analysis.method + "; sample scatter " +
                                                  g4(r.analysis.sigma_gap) + " (gap)" +
                                                  (r.trajectory.u.empty() ? "" : ", " + g4(r.analysis.sigma_u) + " (U)"));
  if (r.c.e_dc <= 0) r.check.notes.push_back("e_dc = 0 in the case: the contact bracket uses 1");
  if (s.out_gap > std::max(0.1 * s.radius, o.film_height.value_or(0)))
    r.check.notes.push_back("h_min exceeds 0.1 a: e_out is read once the gap has grown 0.1 a past h_min, at " +
                            g4(s.out_gap));
  r.check.seconds = r.seconds_read + r.seconds_measure + r.seconds_model;
  return r;
}

}  // namespace bouncekit::verify
