#include "film_runs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {

namespace fs = std::filesystem;

const reduced::BounceMeasures& FilmRun::first() const {
  if (bounces.bounces.empty()) throw NumericalError(spec.file.string() + " (" + label() + "): no bounce in the run");
  return bounces.bounces.front();
}

double FilmRun::St_star() const { return (rho_p + 0.5 * rho_f) * first().V_inf.value * 2 * a / (9 * mu); }

double FilmRun::e_out_over_e_dry() const { return first().e_out.value / e_dc; }

std::string FilmRun::label() const { return cfd::to_string(spec.model) + ", d/h " + std::to_string(per_d); }

FilmRun run_film_case(const FilmRunSpec& spec, const fs::path& dir) {
  CaseVariant v;
  if (spec.scale != 1) v.scale_grid_and_step(spec.fine0, spec.dt0, spec.scale);
  cfd::CfdCase c = v.load(spec.file, dir);
  cfd::FilmSettings film;
  film.model = spec.model;
  if (spec.model == cfd::FilmModel::ehd) {
    const double unit = c.units == "CGS" ? 10.0 : 1.0;  // dyn/cm^2 per Pa
    const cfd::MaterialData p = cfd::find_material(spec.particle_material, "verify film run");
    const cfd::MaterialData w = cfd::find_material(spec.wall_material, "verify film run");
    film.particle = {p.name, unit * p.E_Pa, p.nu};
    film.wall = {w.name, unit * w.E_Pa, w.nu};
  }
  cfd::set_film(c, film);
  FilmRun r;
  r.spec = spec;
  const cfd::ParticleSpec& p = c.particles.at(0);
  r.a = p.radius;
  r.rho_p = p.density;
  r.rho_f = c.density;
  r.mu = c.viscosity;
  r.h_min = c.simple.collision.h_min;
  r.e_dc = c.simple.collision.e_dc;
  r.per_d = int(std::lround(2 * r.a / c.grid.x().width(0)));
  // Stop after the first rebound's apex: the gap rose above 0.1 a and falls again.
  cfd::RunOptions opt;
  opt.out = dir / "run";
  opt.quiet = true;
  bool contacted = false, risen = false;
  double prev = INFINITY;
  if (spec.first_rebound_only)
    opt.stop_after = [&](const cfd::StepView& s) {
      const double g = s.particles.at(0).gap;
      contacted = contacted || !s.particles.at(0).spec.moves || g <= 1.02 * r.h_min;
      risen = risen || (contacted && g > std::max(0.1 * r.a, 4 * r.h_min));
      const bool done = risen && g < prev;
      prev = g;
      return done;
    };
  fs::remove_all(opt.out);
  const auto t0 = std::chrono::steady_clock::now();
  cfd::run_case(c, opt);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto ts = read_csv_columns(opt.out / "timeseries.csv");
  r.t = ts.at("t");
  r.gap = ts.at("p1_gap");
  r.u = ts.at("p1_u");  // the axial velocity: d gap/dt for the wall below (z = 0)
  reduced::BounceMeasureSettings set;
  set.radius = r.a;
  set.h_min = r.h_min;
  set.e_dc = r.e_dc > 0 ? r.e_dc : 1.0;
  set.camera_dt = 1e-3;  // the paper's 1 ms (§5.3): the cases are in seconds
  const auto cont = read_csv_columns(opt.out / "contacts.csv");
  for (std::size_t k = 0; k < cont.at("t_start").size(); ++k)
    set.contacts.push_back({cont.at("t_start")[k], cont.at("w_pre")[k], cont.at("w_jump")[k]});  // w = d gap/dt
  r.bounces = reduced::measure_bounces(r.t, r.gap, r.u, set);
  return r;
}

}  // namespace bouncekit::verify
