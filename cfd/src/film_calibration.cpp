// lambda_grid of a grid (film.hpp): the drag coefficient the CFD resolves for
// a sphere approaching an axial wall slowly, measured once per grid by a
// prescribed approach at Re = 1e-3 and cached.
//
// The run copies the case's grid, walls, DLM and collision settings (which
// decide what the grid resolves near the wall: the cover, the drained first
// cell layer) and moves the sphere at a constant speed U from a gap of 1.5 a
// to h_min / 2 (or 1e-4 of the wall cell), in quasi-steady backward-Euler
// steps of a quarter of the local wall-normal cell (geometric, 20 per decade,
// inside the first cell). The force holding the body is the fluid's (no
// gravity, no acceleration): lambda_grid = |F| / (6 pi mu a U) at the gap of
// the step's geometry. The cache file names the key it was measured for; a
// missing, corrupt or foreign file is rebuilt.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <numbers>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/film_calibration.hpp"
#include "bouncekit/cfd/simple.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/hash.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::cfd {

namespace fs = std::filesystem;

namespace {

constexpr double kReynolds = 1e-3;  // rho U d / mu of the approach
constexpr double kVersion = 2;      // of the procedure: a change makes every cached table stale

// The wall the sphere approaches: the nearest axial one at its initial position.
double approach_side(const CfdCase& c, std::size_t k) {
  const ParticleSpec& p = c.particles.at(k);
  WallGaps walls(c.boundary, c.grid.geometry(), c.grid.x().lo(), c.grid.x().hi(), c.grid.y().lo(), c.grid.y().hi());
  double side = 0, gap = 0;
  walls.nearest_axial(p.c1, p.radius, side, gap);
  return side;
}

}  // namespace

void check_film_supported(const CfdCase& c) {
  const FilmSettings& f = c.simple.film;
  if (f.model == FilmModel::none) return;
  const std::string where = "[film] model = \"" + to_string(f.model) + "\"";
  if (c.grid.geometry() != Geometry::axisymmetric)
    throw InputError(where + ": supported for a sphere on the axis of an axisymmetric run and an axial wall; this "
                             "run is planar");
  if (!c.simple.collision.enabled)
    throw InputError(where + ": needs a [collision] table (the film ends at the contact at h_min)");
  if (c.particles.size() != 1)
    throw InputError(where + ": supported for one sphere and a wall; this case has " +
                     std::to_string(c.particles.size()) + " particles");
  if (approach_side(c, 0) == 0) throw InputError(where + ": the axis (z) has no wall for the sphere to approach");
  const double a = c.particles[0].radius;
  if (f.model == FilmModel::ehd && f.h_f > 0 && (f.h_f <= c.simple.collision.h_min || f.h_f > a))
    throw InputError(where + ": h_f = " + fmt_g(f.h_f) + " must lie in (h_min, a] = (" +
                     fmt_g(c.simple.collision.h_min) + ", " + fmt_g(a) + "]");
}

std::string film_table_key(const CfdCase& c, std::size_t k) {
  std::ostringstream o;
  o.precision(17);
  o << "film-table v" << kVersion << "; " << to_string(c.grid.geometry()) << "; x:";
  for (double f : c.grid.x().face) o << ' ' << f;
  o << "; y:";
  for (double f : c.grid.y().face) o << ' ' << f;
  o << "; walls:";
  for (Side s : {Side::west, Side::east, Side::south, Side::north}) o << ' ' << int(c.boundary[s].kind);
  const ParticleSpec& p = c.particles.at(k);
  const RigiditySettings& r = c.simple.rigidity;
  const CollisionSettings& col = c.simple.collision;
  o << "; radius " << p.radius << "; r " << p.c2 << "; side " << approach_side(c, k) << "; dlm " << r.relaxation << ' '
    << r.tol << ' ' << r.min_fraction << ' ' << int(r.rim) << ' ' << r.rim_resistance << ' ' << int(r.inertia)
    << "; drain " << col.drain_wall_layer << "; h_min " << col.h_min;
  return fnv1a_hex(o.str());
}

FilmTable measure_film_table(const CfdCase& c, std::size_t k, const std::string& key) {
  const ParticleSpec& spec = c.particles.at(k);
  const double a = spec.radius, side = approach_side(c, k);
  const double mu = c.viscosity, rho = c.density;
  const double U = kReynolds * mu / (rho * 2 * a);
  const Axis& z = c.grid.x();
  const double wall = side > 0 ? z.lo() : z.hi();
  // The wall-normal width of the cell at the wall, and of the cell at distance h from it.
  auto cell_at = [&](double h) {
    const double x = wall + side * h;
    for (int i = 0; i < z.cells(); ++i)
      if (x >= z.face[i] && x <= z.face[i + 1]) return z.width(i);
    return side > 0 ? z.width(0) : z.width(z.cells() - 1);
  };
  const double wall_cell = cell_at(0.0);
  const double h_stop = c.simple.collision.h_min > 0 ? 0.5 * c.simple.collision.h_min : 1e-4 * wall_cell;
  const double h_start = std::min(1.5 * a, 0.5 * (z.hi() - z.lo()) - 2 * a);

  ParticleSpec body = spec;
  body.motion = Motion::prescribed;
  body.moves = true;
  body.c1 = wall + side * (h_start + a);
  body.u1 = -side * U;
  body.u2 = body.omega = 0;
  Material mat(c.grid, rho, mu);
  SimpleSettings set = c.simple;
  set.film = {};
  set.momentum.theta = 1.0;  // quasi-steady: backward Euler (CN does not damp the large-dt modes)
  // The steady Stokes settings of cfd-sphere-wall-drag (dt >> h^2/nu): SIMPLEC
  // (SIMPLE over-corrects when diffusion dominates a_P, simple.hpp), alpha_u
  // 0.8, no viscous pressure term (with alpha_u 1 it diverges here: measured).
  set.simplec = true;
  set.momentum.alpha_u = 0.8;
  set.viscous_pressure = false;
  set.anderson = 0;
  set.max_outer = 60;
  SimpleSolver solver(c.grid, c.boundary, mat, set, U, {body});
  FlowState s(c.grid);
  solver.particles().impose_rigid_velocity(c.grid, s);

  std::vector<double> hs, ls;
  const double scale = 6 * std::numbers::pi * mu * a * U;
  double h = h_start;
  for (int n = 0; n < 100000 && h > h_stop; ++n) {
    // The next gap: a quarter cell, or 20 steps a decade inside the wall cell.
    const double next = h > wall_cell ? std::max(h - 0.25 * cell_at(h - 1e-12 * a), wall_cell)
                                      : std::max(h * std::pow(10.0, -1.0 / 20.0), h_stop);
    const double dt = (h - next) / U;
    solver.step(s, dt);
    // The step's flow is that of the geometry at its start (the cover moves in end_step).
    const double F = std::abs(solver.particles().particles()[0].hold1);
    if (h <= a * (1 + 1e-9)) {
      hs.push_back(h);
      ls.push_back(F / scale);
    }
    h = next;
  }
  std::reverse(hs.begin(), hs.end());
  std::reverse(ls.begin(), ls.end());
  return FilmTable(key, a, std::move(hs), std::move(ls));
}

fs::path default_film_cache() {
  if (const char* d = std::getenv("BOUNCEKIT_FILM_CACHE"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "bouncekit" / "film";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "bouncekit" / "film";
  return fs::temp_directory_path() / "bouncekit-film-cache";
}

FilmTable film_table_for(const CfdCase& c, std::size_t k, const fs::path& cache, double* seconds) {
  const std::string key = film_table_key(c, k);
  const fs::path file = cache / ("lambda_grid-" + key + ".csv");
  if (seconds) *seconds = 0;
  std::error_code ec;
  // A table has at most one row per step of the measurement (100000, ~4 MB): a larger file is not one.
  constexpr std::uintmax_t kMaxCacheBytes = 8u << 20;
  if (fs::is_regular_file(file, ec) && fs::file_size(file, ec) <= kMaxCacheBytes && !ec) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    FilmTable t = FilmTable::from_csv(text.str(), key);
    if (!t.empty()) return t;
  }
  const auto t0 = std::chrono::steady_clock::now();
  FilmTable t = measure_film_table(c, k, key);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    ensure_directory(cache);
    write_file_atomic(file, t.to_csv(std::string("# bouncekit ") + version_string() +
                                     ": lambda_grid of a sphere approaching a wall at Re 1e-3 (cfd film_calibration.cpp)\n"
                                     "# case: " + c.file.string() + "\n"));
  } catch (const std::exception&) {
    // An unwritable cache costs a rebuild next time, nothing else.
  }
  return t;
}

}  // namespace bouncekit::cfd
