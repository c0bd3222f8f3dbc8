#include "bouncekit/cfd/case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bouncekit/cfd/case_grid.hpp"
#include "bouncekit/cfd/wall_gaps.hpp"
#include "bouncekit/cfd/film_calibration.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/hash.hpp"
#include "bouncekit/toml_input.hpp"
#include "case_tables.hpp"

namespace bouncekit::cfd {

using detail::exact;

constexpr double kInf = std::numeric_limits<double>::infinity();

namespace {

CfdCase load_case(const toml::table& doc, const std::filesystem::path& file);

}  // namespace

namespace {

// A solid of [film]: a material of data/materials.csv (its name in `key`), or
// `key`_E and `key`_nu given (the case's units).
ElasticSolid read_solid(TomlReader& f, const std::string& key, const std::string& units) {
  ElasticSolid s;
  if (f.has(key)) {
    if (f.has(key + "_E") || f.has(key + "_nu"))
      throw InputError(f.where(key) + ": give a material or " + key + "_E and " + key + "_nu, not both");
    if (units == "nondimensional")
      throw InputError(f.where(key) + ": a material needs dimensional units (SI or CGS); give " + key + "_E and " +
                       key + "_nu in the case's units");
    s.material = f.text(key);
    const MaterialData m = find_material(s.material, f.where(key));
    s.E = units == "CGS" ? 10.0 * m.E_Pa : m.E_Pa;  // dyn/cm^2 = 0.1 Pa
    s.nu = m.nu;
    return s;
  }
  if (!f.has(key + "_E"))
    throw InputError(f.where("model") + ": the \"ehd\" model needs " + key + " = \"<material>\" or " + key +
                     "_E and " + key + "_nu");
  // E from a gel's 1e3 Pa to diamond's 1.2e12 Pa lies well inside; nondimensional cases scale it by rho U^2.
  s.E = f.real(key + "_E", 1e-30, 1e30);
  s.nu = f.real(key + "_nu", 0.0, 0.4999999999);
  return s;
}

// Whether a film model applies to the case (check_film_supported accepts it).
bool film_applies(const CfdCase& c) {
  CfdCase probe = c;
  probe.simple.film.model = FilmModel::lubrication;
  try {
    check_film_supported(probe);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

void read_film(TomlReader& f, CfdCase& c, std::vector<std::pair<std::string, std::string>>& P) {
  FilmSettings& film = c.simple.film;
  const std::string m = f.choice("model", {"none", "lubrication", "ehd"});
  film.model = m == "none" ? FilmModel::none : m == "lubrication" ? FilmModel::lubrication : FilmModel::ehd;
  P.emplace_back("film.model", m);
  if (film.model == FilmModel::ehd) {
    film.particle = read_solid(f, "particle", c.units);
    film.wall = read_solid(f, "wall", c.units);
    double r_min = kInf;
    for (const ParticleSpec& sp : c.particles) r_min = std::min(r_min, sp.radius);
    film.h_f = f.real("h_f", 0.0, r_min, 0.0);
    // The film solver acts from h_f down to the contact at h_min: an h_f at or below h_min never acts.
    if (const double h_min = c.simple.collision.h_min; c.simple.collision.enabled && film.h_f > 0 && film.h_f <= h_min)
      throw InputError(f.where("h_f") + ": h_f = " + fmt_g(film.h_f) + " must lie in (h_min, a] = (" + fmt_g(h_min) +
                       ", " + fmt_g(r_min) + "], h_min of [collision], or be 0 (two cells at the wall)");
    P.emplace_back("film.particle_E", exact(film.particle.E));
    P.emplace_back("film.particle_nu", exact(film.particle.nu));
    P.emplace_back("film.wall_E", exact(film.wall.E));
    P.emplace_back("film.wall_nu", exact(film.wall.nu));
    P.emplace_back("film.h_f", exact(film.h_f));
  }
  f.reject_unknown_keys();
  try {
    check_film_supported(c);
  } catch (const InputError& e) {
    throw InputError(f.where("model") + ": " + e.what());
  }
}

}  // namespace

CfdCase load_case(const std::filesystem::path& file) { return load_case(load_toml_file(file), file); }

CfdCase load_case_text(const std::string& text, const std::filesystem::path& name) {
  return load_case(parse_toml_text(text, name), name);
}

namespace {
using namespace detail;

CfdCase load_case(const toml::table& doc, const std::filesystem::path& file) {
  TomlReader root(doc, file);
  const std::string units = root.choice("units", {"CGS", "SI", "nondimensional"});
  CfdCase c(read_grid(root.table("grid")));
  c.file = file;
  c.units = units;
  auto& P = c.parameters;
  P.emplace_back("units", units);
  P.emplace_back("grid.geometry", to_string(c.grid.geometry()));
  P.emplace_back("grid.cells", std::to_string(c.grid.nx()) + "x" + std::to_string(c.grid.ny()));
  // The grid enters the hash through its faces.
  {
    std::string faces;
    for (double f : c.grid.x().face) faces += exact(f) + ",";
    faces += ";";
    for (double f : c.grid.y().face) faces += exact(f) + ",";
    P.emplace_back("grid.faces_hash", fnv1a_hex(faces));
    P.emplace_back(std::string("grid.") + c.grid.name1(), exact(c.grid.x().lo()) + ".." + exact(c.grid.x().hi()));
    P.emplace_back(std::string("grid.") + c.grid.name2(), exact(c.grid.y().lo()) + ".." + exact(c.grid.y().hi()));
  }

  read_fluid(root, c);
  const double u_bc = read_boundaries(root, c);
  read_time(root, c);
  read_simple(root, u_bc, c);
  read_output(root, c);
  read_gravity(root, c);
  CaseWhere at;
  read_particles(root, c, at);
  read_dlm(root, c);
  read_collision(root, c, at);
  if (auto f = root.optional_table("film")) {
    read_film(*f, c, P);
  } else if (film_applies(c)) {
    // The default film model (film.hpp): "lubrication", the one that meets the
    // experiments of issue 24 (verify exp-*); "none" says the paper's method.
    c.simple.film.model = FilmModel::lubrication;
    P.emplace_back("film.model", "lubrication");
  }
  check_initial_gaps(c, at);
  read_frame(root, c);
  root.reject_unknown_keys();
  rehash(c);
  return c;
}
}  // namespace

void rehash(CfdCase& c) {
  // Not hashed: where the run ends (so that a run can be extended by --resume).
  auto& P = c.parameters;
  std::erase_if(P, [](const auto& kv) { return kv.first == "time.t_end" || kv.first == "time.max_steps"; });
  std::string canon;
  for (const auto& [k, v] : P) canon += k + "=" + v + "\n";
  c.physics_hash = fnv1a_hex(canon);
  std::string branch_canon;
  for (const auto& [k, v] : P)
    if (k != "collision.h_min" && k != "collision.e_dc" && k != "collision.lubrication_cutoff" && k != "collision.jump" &&
        !k.starts_with("output."))
      branch_canon += k + "=" + v + "\n";
  c.branch_hash = fnv1a_hex(branch_canon);
  P.emplace_back("time.t_end", exact(c.t_end));
  P.emplace_back("time.max_steps", std::to_string(c.max_steps));
}

void set_film(CfdCase& c, const FilmSettings& film) {
  c.simple.film = film;
  film.validate();
  auto& P = c.parameters;
  std::erase_if(P, [](const auto& kv) { return kv.first.starts_with("film."); });
  // Where read_film puts them: after the collision entries (before the frame's).
  auto at = std::find_if(P.begin(), P.end(), [](const auto& kv) { return kv.first.starts_with("frame."); });
  std::vector<std::pair<std::string, std::string>> f{{"film.model", to_string(film.model)}};
  if (film.model == FilmModel::ehd) {
    f.emplace_back("film.particle_E", exact(film.particle.E));
    f.emplace_back("film.particle_nu", exact(film.particle.nu));
    f.emplace_back("film.wall_E", exact(film.wall.E));
    f.emplace_back("film.wall_nu", exact(film.wall.nu));
    f.emplace_back("film.h_f", exact(film.h_f));
  }
  P.insert(at, f.begin(), f.end());
  check_film_supported(c);
  rehash(c);
}

}  // namespace bouncekit::cfd
