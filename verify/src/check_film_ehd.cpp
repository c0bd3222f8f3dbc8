// Check `film-lowre-ehd` (issue 24, item 5): the "ehd" film model in the CFD
// against the project's own Davis, Serayssol & Hinch (1986) collision
// (`bouncekit ehd`, reduced/ehd.hpp) at the same Stokes number and elasticity.
//
// Physics: the heavy sphere of film-lowre-lubrication (vs-reduced-lowre.toml
// with rho_p/rho_f = 720: St_t = rho_p V_t d / (9 mu) = 32, Re 0.3), a
// roughness below a cell (h_min = 1e-4 a), and a sphere and wall of E = 1.8e6,
// nu = 0.3 in the case's units (mu V_t / a = 5). The film solver engages at
// h_f = a / 8 (two cells of a/h 16) with the approach speed V0 there; the
// elasticity 4 theta mu V0 a^{3/2} / h_f^{5/2} (theta = sum (1 - nu^2)/(pi E))
// is then about 1e-3, where DSH's sphere turns on its film (its thinnest film
// some 0.03 h_f, 40 times h_min) and leaves with e ~ 0.55: a rebound without
// a dry contact. The material is chosen for that regime, not to hit a value.
// Measured: e = the rebound speed when the gap is back at h_f over V0.
// Reference: `bouncekit ehd --St St0 --epsilon eps0` with St0 = m V0 /
// (6 pi mu a^2) and eps0 from the run's own V0. 5%: issue 24. The CFD carries
// Brenner's drag (the grid's plus the table's) where DSH has Reynolds' a/h,
// and Re 0.3 of fluid inertia: both are part of what is being compared.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <algorithm>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {
namespace fs = std::filesystem;

namespace {
constexpr double kRho = 720;     // rho_p / rho_f (film-lowre-lubrication's)
constexpr double kHmin = 1e-4;   // h_min / a
constexpr double kHf = 0.125;    // h_f / a: two cells of a/h 16
constexpr double kE = 1.8e6;     // both bodies, the case's units
constexpr double kNu = 0.3;

struct EhdBounce {
  double V0 = NAN, e = NAN, St0 = NAN, eps0 = NAN, seconds = 0;
  double gap_min = NAN;  // over h_min, while engaged
  std::size_t contacts = 0;
};

EhdBounce run_cfd_ehd(const fs::path& dir) {
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "vs-reduced-lowre.toml";
  CaseVariant v;
  v.set("collision.h_min", as_written(kHmin, 10)).set("particle[0].density", as_written(kRho, 10));
  // V_t = 2 (rho_p - rho_f) g a^2 / (9 mu) = 1 with a = 1, mu = 5, rho_f = 1.
  v.set("gravity.z", -45.0 / (2 * (kRho - 1)));  // %.17g: exact
  cfd::CfdCase c = v.load(file, dir);
  cfd::FilmSettings film;
  film.model = cfd::FilmModel::ehd;
  film.particle = film.wall = cfd::ElasticSolid{.material = {}, .E = kE, .nu = kNu};  // given, not a table material
  const cfd::ParticleSpec& p = c.particles.at(0);
  film.h_f = kHf * p.radius;
  cfd::set_film(c, film);
  EhdBounce b;
  b.seconds = run_loaded_case(c, dir);

  auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
  const std::vector<double>&H = ts.at("p1_gap"), &U = ts.at("p1_u");
  // The film engages at the end of the first step below h_f, moving towards the wall (particles.cpp, advance_ehd).
  std::size_t k = 0;
  while (k < H.size() && !(H[k] <= film.h_f && U[k] < 0)) ++k;
  if (k == H.size()) throw NumericalError("film-lowre-ehd: the sphere never comes within h_f of the wall");
  b.V0 = -U[k];
  b.gap_min = H[k] / (kHmin * p.radius);
  std::size_t m = k;
  for (; m < H.size() && H[m] <= film.h_f; ++m) b.gap_min = std::min(b.gap_min, H[m] / (kHmin * p.radius));
  if (m == H.size()) throw NumericalError("film-lowre-ehd: the sphere does not return to h_f by the end of the run");
  // The rebound speed at h_f, linear between the steps either side.
  const double w = (film.h_f - H[m - 1]) / (H[m] - H[m - 1]);
  b.e = (U[m - 1] + w * (U[m] - U[m - 1])) / b.V0;
  b.contacts = read_first_contact(dir / "run").count;

  const double a = p.radius, mu = c.viscosity;
  const double mass = 4.0 / 3.0 * std::numbers::pi * a * a * a * p.density;
  const double theta = film.particle.compliance() + film.wall.compliance();
  b.St0 = reduced::ehd_stokes(mass, b.V0, mu, a);
  b.eps0 = reduced::ehd_elasticity(theta, mu, b.V0, a, film.h_f);
  return b;
}
}  // namespace

CheckResult check_film_lowre_ehd(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("film-lowre-ehd");
  const EhdBounce b = run_cfd_ehd(base / "ehd");
  reduced::EhdParams q;
  q.St = b.St0;
  q.epsilon = b.eps0;
  q.record_trace = false;
  const reduced::EhdResult dsh = reduced::simulate_ehd(q);
  CheckResult res;
  res.run_dir = (base / "ehd" / "run").string();
  res.summary = "The heavy sphere of film-lowre-lubrication (Re 0.3) with the \"ehd\" film model, E = 1.8e6 (St " +
                fmt_g(b.St0, 3) + ", elasticity " + fmt_g(b.eps0, 3) + " at h_f = a/8), against bouncekit ehd "
                "(Davis, Serayssol & Hinch 1986) at the same St and elasticity.";
  res.items.push_back({.name = "e = rebound speed at h_f / approach speed at h_f, CFD with the ehd film against DSH",
                       .kind = Kind::validation,
                       .measured = b.e,
                       .expected = dsh.e,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "bouncekit ehd (reduced/ehd.hpp, DSH 1986) at the run's St and elasticity; 5%: issue 24"});
  res.items.push_back({.name = "St = m V0 / (6 pi mu a^2) at the film's start", .measured = b.St0});
  res.items.push_back({.name = "elasticity 4 theta mu V0 a^1.5 / h_f^2.5 at the film's start", .measured = b.eps0});
  res.items.push_back({.name = "smallest gap / h_min (the film's rebound: no dry contact above 1)",
                       .measured = b.gap_min});
  res.items.push_back({.name = "dry contacts", .measured = double(b.contacts)});
  res.items.push_back({.name = "DSH: thinnest film / h_f", .measured = dsh.h_min});
  return res;
}

const CheckRegistration kFilmLowreEhd{{
    .name = "film-lowre-ehd",
    .title = "The ehd film model at Re 0.3 against bouncekit ehd (Davis, Serayssol & Hinch 1986) at the same St and elasticity: e within 5% (issue 24)",
    .run = check_film_lowre_ehd,
    .cost_s = 60,
    .area = Area::film,
}};

}  // namespace bouncekit::verify
