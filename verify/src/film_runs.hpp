#pragma once
// A bounce case run with a chosen film model (cfd/film.hpp) and measured the
// way the experiments measure it: the per-bounce measures of
// reduced/bounce_measures.hpp from the run's trajectory and its contacts.
// Shared by the experiment checks (check_experiments.cpp) and the film checks
// (check_film.cpp).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bouncekit/cfd/film.hpp"
#include "bouncekit/reduced/bounce_measures.hpp"
#include "bouncekit/verify/assess.hpp"

namespace bouncekit::verify {

struct FilmRunSpec {
  std::filesystem::path file;  // a case file of verify/cases/
  cfd::FilmModel model = cfd::FilmModel::lubrication;
  // The grid and step relative to the file's (0.5: twice as fine), scaled
  // through its refined axes' fine (the file's fine0) and its dt (dt0).
  double scale = 1;
  double fine0 = 0, dt0 = 0;
  // Stop once the first rebound's apex is passed (e_out needs no more).
  bool first_rebound_only = true;
  // For "ehd": the particle and wall materials (data/materials.csv).
  std::string particle_material = "steel", wall_material = "glass";
};

struct FilmRun {
  FilmRunSpec spec;
  double a = 0, rho_p = 0, rho_f = 0, mu = 0, h_min = 0, e_dc = 0, seconds = 0;
  int per_d = 0;                        // d / (the wall cell)
  std::vector<double> t, gap, u;        // the sphere's gap and velocity d gap/dt (> 0 away from the wall)
  reduced::BounceAnalysis bounces;
  // The first bounce's measures (throws NumericalError when the run has none).
  const reduced::BounceMeasures& first() const;
  double St_star() const;    // (rho_p + rho_f / 2) V_inf d / (9 mu), eq 5.2, of the first bounce
  double e_out_over_e_dry() const;
  std::string label() const;  // "lubrication, d/h 16"
};

// Runs the case under dir (dir/case.toml, dir/run) and measures it.
FilmRun run_film_case(const FilmRunSpec& spec, const std::filesystem::path& dir);

// Legendre's correlation and its band: bouncekit/verify/assess.hpp.

}  // namespace bouncekit::verify
