// Checks `film-lowre-lubrication` and `film-rigid-limit` (issue 24, item 5):
// the sphere of cfd-vs-reduced-lowre made four times heavier (rho_p/rho_f
// 720, St_t 32, Re 0.3: at St_t 8 the film stops it before the contact) at a
// roughness below a cell, h_min = 1e-4 a (1/625 of the a/h 16 cell), where
// the grid cannot resolve the film:
//   - with the "lubrication" film model its eps (eq 5.1) against the reduced
//     model's (eq 5.5, which has Brenner's lambda all the way down): within 5%
//     (the issue);
//   - with "ehd" and a sphere and wall of E = 1e13 (in the case's units:
//     eps ~ 1e-10 at the film's start, so the deformation, ~ eps^{2/5} of
//     the film's height, stays below h_min) against the "lubrication" run:
//     the same eps within 1% (the issue: E -> infinity reduces to the
//     lubrication model).
// Reported beside them: the paper's method ("none") at the same roughness.
#include <cmath>
#include <string>

#include "bouncekit/cfd/film.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/verify/check.hpp"
#include "lowre_run.hpp"

namespace bouncekit::verify {
namespace fs = std::filesystem;

namespace {
constexpr double kFilmHmin = 1e-4;  // h_min / a, below a cell
constexpr double kFilmRho = 720;    // rho_p / rho_f: St_t 32
}  // namespace

CheckResult check_film_lowre_lubrication(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("film-lowre-lubrication");
  cfd::FilmSettings lub;
  lub.model = cfd::FilmModel::lubrication;
  const LowReRun r = run_lowre({.h_min = kFilmHmin, .rho_p = kFilmRho, .film = lub}, base / "lubrication");
  const LowReRun none = run_lowre({.h_min = kFilmHmin, .rho_p = kFilmRho}, base / "none");
  CheckResult res;
  res.run_dir = (base / "lubrication" / "run").string();
  res.summary = "The heavy sphere of cfd-vs-reduced-lowre (Re " + fmt_g(r.Re, 2) + ", St_t " + fmt_g(r.St_t, 3) +
                ") at h_min = 1e-4 a, a/h = 16: the lubrication film model against the reduced model started from "
                "the CFD's state at gap 3 a.";
  res.items.push_back({.name = "eps = V(t_c+)/V_inf (eq 5.1), lubrication film, CFD against the model",
                       .kind = Kind::validation,
                       .measured = r.cfd.eps,
                       .expected = r.model.eps,
                       .tolerance = 0.05,
                       .compare = Compare::rel,
                       .source = "the reduced model (eq 5.5, Brenner's lambda down to h_min), an independent "
                                 "implementation; 5%: issue 24"});
  res.items.push_back({.name = "the same with the paper's method (film none)", .measured = none.cfd.eps,
                       .expected = none.model.eps, .note = "the film below a cell missing"});
  res.items.push_back({.name = "|gap when caught - h_min| / h_min",
                       .kind = Kind::invariant,
                       .measured = std::abs(r.gap_c - r.h_min) / r.h_min,
                       .expected = 0.01,
                       .compare = Compare::below,
                       .source = "contacts are registered only within 1% of h_min (the catch window, issue 4)"});
  return res;
}

const CheckRegistration kFilmLowreLubrication{{
    .name = "film-lowre-lubrication",
    .title = "The lubrication film model at a roughness below a cell, Re 0.3: eps against the reduced model within 5% (issue 24)",
    .run = check_film_lowre_lubrication,
    .cost_s = 15,
    .area = Area::film,
}};

CheckResult check_film_rigid_limit(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("film-rigid-limit");
  cfd::FilmSettings lub, ehd;
  lub.model = cfd::FilmModel::lubrication;
  ehd.model = cfd::FilmModel::ehd;
  ehd.particle.E = ehd.wall.E = 1e13;  // eps ~ 1e-10 at the film's start: its elastic scale is below h_min
  ehd.particle.nu = ehd.wall.nu = 0.3;
  // The lubrication run is film-lowre-lubrication's (shared within a process).
  const LowReRun r = run_lowre({.h_min = kFilmHmin, .rho_p = kFilmRho, .film = lub},
                               ctx.run_root("film-lowre-lubrication") / "lubrication");
  const LowReRun e = run_lowre({.h_min = kFilmHmin, .rho_p = kFilmRho, .film = ehd}, base / "ehd");
  CheckResult res;
  res.run_dir = (base / "ehd" / "run").string();
  res.summary = "The sphere of film-lowre-lubrication with the \"ehd\" film model and E = 1e13 (nearly rigid), against the "
                "\"lubrication\" model.";
  res.items.push_back({.name = "eps, ehd with E = 1e13, over eps with lubrication",
                       .kind = Kind::validation,
                       .measured = e.cfd.eps / r.cfd.eps,
                       .expected = 1,
                       .tolerance = 0.01,
                       .compare = Compare::rel,
                       .source = "the lubrication model (the EHD film's rigid limit by construction of F_elastic - "
                                 "F_rigid); 1%: issue 24"});
  return res;
}

const CheckRegistration kFilmRigidLimit{{
    .name = "film-rigid-limit",
    .title = "The ehd film model with E = 1e13 (nearly rigid) against the lubrication model within 1% (issue 24)",
    .run = check_film_rigid_limit,
    .cost_s = 15,
    .area = Area::film,
}};

}  // namespace bouncekit::verify
