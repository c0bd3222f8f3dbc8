// `assess --ehd PARTICLE[:WALL]` (assess.hpp): each bounce's restitution at
// the film height x0 (`--film-height`) beside Davis, Serayssol & Hinch's
// (1986) elastohydrodynamic collision (`bouncekit ehd`, reduced/ehd.hpp) at
// the trajectory's own Stokes number and elasticity there.
//
//   e_x0 = U(t1) / |U(t0)|,  t0: the approach passes x0, t1: the rebound does,
//   St = m |U(t0)| / (6 pi mu a^2),  eps = 4 theta mu |U(t0)| a^{3/2} / x0^{5/2},
//   theta = sum (1 - nu^2)/(pi E) of the two materials (data/materials.csv).
//
// A report, not a validation item: DSH has neither gravity nor the drag beyond
// Reynolds' a/h (Brenner's lambda - a/h is 14% of a/h at x0 = 0.1 a), and
// those terms are not estimated from a trajectory, so no tolerance can be
// fixed for it; it shows the film model's e beside the measured one.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "assess_ehd.hpp"
#include "bouncekit/cfd/film.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/ehd.hpp"

namespace bouncekit::verify {
namespace {

using reduced::Estimate;
std::string g4(double v) { return fmt_g(v, 4); }

// The material's compliance in the case's units: E from Pa (SI) or dyn/cm^2 (CGS, 10 per Pa).
double compliance(const std::string& name, reduced::Units units) {
  const cfd::MaterialData m = cfd::find_material(name, "assess --ehd");
  const cfd::ElasticSolid s{.material = m.name, .E = m.E_Pa * (units == reduced::Units::CGS ? 10.0 : 1.0), .nu = m.nu};
  return s.compliance();
}

// Where the branch's fitted gap passes x (samples i and i + 1 bracket it), by bisection.
double crossing(const reduced::BranchFit& b, std::span<const double> t, std::size_t i, double x) {
  double lo = t[i], hi = t[i + 1];
  const double f_lo = b.gap_at(lo).value - x;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((b.gap_at(mid).value - x > 0) == (f_lo > 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Every quotient of the two intervals (b > 0).
Estimate quotient(const Estimate& a, const Estimate& b) {
  if (!(b.lo > 0)) return {a.value / b.value, -INFINITY, INFINITY};
  const double q[] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {a.value / b.value, *std::min_element(q, q + 4), *std::max_element(q, q + 4)};
}

}  // namespace

double ehd_theta(const std::string& spec, reduced::Units units) {
  const auto colon = spec.find(':');
  const std::string particle = spec.substr(0, colon), wall = colon == std::string::npos ? particle : spec.substr(colon + 1);
  return compliance(particle, units) + compliance(wall, units);
}

void ehd_items(const AssessResult& r, std::vector<Measurement>& items, std::vector<std::string>& notes) {
  const std::string& spec = *r.options.ehd;
  const auto colon = spec.find(':');
  const std::string particle = spec.substr(0, colon), wall = colon == std::string::npos ? particle : spec.substr(colon + 1);
  const double theta = ehd_theta(spec, r.c.units);
  const double x0 = *r.options.film_height, a = r.c.radius(), mu = r.c.mu;
  const double mass = 4.0 / 3.0 * std::numbers::pi * a * a * a * r.c.rho_p;
  const auto& tr = r.trajectory;
  const auto& an = r.analysis;
  for (const reduced::BounceMeasures& b : an.bounces) {
    const std::string bk = "bounce " + std::to_string(b.index) + ": ";
    std::size_t i = b.approach_last;  // the last approach sample at or above x0
    while (i > b.approach_first && tr.gap[i] < x0) --i;
    std::size_t j = b.rebound_first;  // the first rebound sample at or above x0
    while (j < b.rebound_last && tr.gap[j] < x0) ++j;
    if (tr.gap[b.approach_last] >= x0 || tr.gap[i] < x0 || b.rebound_last <= b.rebound_first || j == b.rebound_first ||
        tr.gap[j] < x0) {
      notes.push_back(bk + "--ehd: the samples do not bracket the film height " + g4(x0) +
                      " on both the approach and the rebound: no DSH comparison");
      continue;
    }
    const reduced::BranchFit A(tr.t, tr.gap, tr.u, b.approach_first, b.approach_last, an.window, an.sigma_gap,
                               an.sigma_u, an.coverage);
    const reduced::BranchFit R(tr.t, tr.gap, tr.u, b.rebound_first, b.rebound_last, an.window, an.sigma_gap,
                               an.sigma_u, an.coverage);
    const Estimate u0 = A.velocity_at(crossing(A, tr.t, i, x0));
    const Estimate V0{-u0.value, -u0.hi, -u0.lo};
    const Estimate e = quotient(R.velocity_at(crossing(R, tr.t, j - 1, x0)), V0);
    reduced::EhdParams q;
    q.St = reduced::ehd_stokes(mass, V0.value, mu, a);
    q.epsilon = std::min(1.0, reduced::ehd_elasticity(theta, mu, V0.value, a, x0));
    q.record_trace = false;
    const reduced::EhdResult dsh = reduced::simulate_ehd(q);
    items.push_back({.name = bk + "e at x0 = " + g4(x0) + " beside Davis, Serayssol & Hinch (1986), " + particle + " on " +
                             wall,
                     .kind = Kind::report,
                     .measured = e.value,
                     .expected = dsh.e,
                     .note = "measured [" + g4(e.lo) + ", " + g4(e.hi) + "]; DSH at St = " + g4(q.St) +
                             ", elasticity " + g4(q.epsilon) + " (theta " + g4(theta) + "), thinnest film " +
                             g4(dsh.h_min * x0) + (dsh.h_min * x0 < r.c.h_min ? " (below h_min: the roughness touches first)" : "") +
                             (dsh.returned ? "" : ", no return") +
                             "; DSH has no gravity and only Reynolds' a/h drag: shown, not judged"});
  }
}

}  // namespace bouncekit::verify
