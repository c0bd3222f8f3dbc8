// The tables of a CFD case file after [grid] (case.cpp's load_case reads
// them in this order, which is the order of CfdCase::parameters and so of the
// physics hash): [fluid], [boundary], [time], [simple], [output], [gravity],
// [[particle]], [dlm], [collision], the initial gaps, [frame]. Each reader
// checks its keys' ranges and names file:line:key in its errors.
#include "case_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bouncekit/cfd/moving_frame.hpp"
#include "bouncekit/cfd/wall_gaps.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::cfd::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

BcKind kind_of(const std::string& k) {
  if (k == "wall") return BcKind::wall;
  if (k == "inflow") return BcKind::inflow;
  if (k == "outflow") return BcKind::outflow;
  if (k == "periodic") return BcKind::periodic;
  return BcKind::symmetry_axis;
}

// The width of the cell holding x on an axis (the larger of two at a face).
double local_width(const Axis& a, double x) {
  const auto it = std::upper_bound(a.face.begin(), a.face.end(), x);
  const int i = std::clamp(int(it - a.face.begin()) - 1, 0, a.cells() - 1);
  return std::max(a.width(i), i > 0 && a.face[std::size_t(i)] == x ? a.width(i - 1) : 0.0);
}

}  // namespace

std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void read_fluid(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  TomlReader fluid = root.table("fluid");
  c.density = fluid.real("density", 1e-30, 1e30);
  c.viscosity = fluid.real("viscosity", 1e-30, 1e30);
  fluid.reject_unknown_keys();
  P.emplace_back("fluid.density", exact(c.density));
  P.emplace_back("fluid.viscosity", exact(c.viscosity));

}

// Returns the largest boundary speed (the default u_ref).
double read_boundaries(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  TomlReader bnd = root.table("boundary");
  const char* sides[] = {"west", "east", "south", "north"};
  double u_bc = 0;
  for (int k = 0; k < 4; ++k) {
    TomlReader s = bnd.table(sides[k]);
    SideBc& b = c.boundary.side[std::size_t(k)];
    const std::string kind = s.choice("kind", {"wall", "inflow", "outflow", "periodic", "symmetry_axis"});
    b.kind = kind_of(kind);
    b.tangential = s.real("tangential", -1e30, 1e30, 0.0);
    b.normal = s.real("normal", -1e30, 1e30, 0.0);
    s.reject_unknown_keys();
    // Boundary decides what is allowed; checked per side here so that the
    // message names the line: the kind's, or the velocity's when it was given.
    try {
      Boundary::check_kind(c.grid, Side(k), b.kind);
    } catch (const InputError& e) {
      throw InputError(s.where("kind") + ": " + e.what());
    }
    try {
      Boundary::check_velocity(Side(k), b);
    } catch (const InputError& e) {
      const char* key = s.has("normal") ? "normal" : s.has("tangential") ? "tangential" : "kind";
      throw InputError(s.where(key) + ": " + e.what());
    }
    u_bc = std::max({u_bc, std::abs(b.tangential), std::abs(b.normal)});
    const std::string pre = std::string("boundary.") + sides[k];
    P.emplace_back(pre + ".kind", kind);
    P.emplace_back(pre + ".tangential", exact(b.tangential));
    P.emplace_back(pre + ".normal", exact(b.normal));
  }
  bnd.reject_unknown_keys();
  try {
    c.boundary.validate(c.grid);
  } catch (const InputError& e) {
    throw InputError(c.file.string() + ": [boundary]: " + e.what());
  }

  return u_bc;
}

void read_time(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  TomlReader time = root.table("time");
  if (time.has("dt") == time.has("cfl"))
    throw InputError(time.where(time.has("dt") ? "dt" : "cfl") + ": give exactly one of 'dt' or 'cfl'");
  if (time.has("dt")) {
    c.dt = time.real("dt", 1e-300, 1e30);
    P.emplace_back("time.dt", exact(*c.dt));
  } else {
    c.cfl = time.real("cfl", 1e-6, 100.0);
    c.dt_max = time.real("dt_max", 1e-300, 1e30, 1.0);
    P.emplace_back("time.cfl", exact(c.cfl));
    P.emplace_back("time.dt_max", exact(c.dt_max));
  }
  c.steady = time.boolean("steady", false);
  if (c.steady) {
    c.tol = time.real("tol", 1e-300, 1e30);
    c.t_end = time.real("t_end", 0.0, kInf, 0.0);
    P.emplace_back("time.steady", "true");
    P.emplace_back("time.tol", exact(c.tol));
  } else {
    if (time.has("tol")) throw InputError(time.where("tol") + ": 'tol' needs steady = true");
    c.t_end = time.real("t_end", 1e-300, kInf);
    P.emplace_back("time.steady", "false");
  }
  c.max_steps = long(time.integer("max_steps", 1, 1'000'000'000, 1'000'000));
  time.reject_unknown_keys();
  if (!c.steady) {  // a run that can end: at least one step, and not more than any run may take
    const double dt_nominal = c.dt ? *c.dt : c.dt_max;
    const std::string dt_key = c.dt ? "dt" : "dt_max";
    if (c.dt && *c.dt > c.t_end)
      throw InputError(time.where("dt") + ": dt = " + fmt_g(*c.dt) + " is longer than the whole run, t_end = " +
                       fmt_g(c.t_end));
    if (c.t_end <= 1e-9 * dt_nominal)
      throw InputError(time.where("t_end") + ": t_end = " + fmt_g(c.t_end) + " ends before the first step (" + dt_key +
                       " = " + fmt_g(dt_nominal) + ")");
    if (c.t_end / dt_nominal > 1e9)
      throw InputError(time.where(dt_key) + ": " + dt_key + " = " + fmt_g(dt_nominal) + " needs at least " +
                       fmt_g(c.t_end / dt_nominal, 3) + " steps to reach t_end = " + fmt_g(c.t_end) +
                       ", more than any run may take (max_steps <= 1e9)");
  }

}

void read_simple(TomlReader& root, double u_bc, CfdCase& c) {
  auto& P = c.parameters;
  if (auto s = root.optional_table("simple")) {
    SimpleSettings& ss = c.simple;
    ss.momentum.alpha_u = s->real("alpha_u", 1e-3, 1.0, ss.momentum.alpha_u);
    ss.alpha_p = s->real("alpha_p", 1e-3, 1.0, ss.alpha_p);
    ss.max_outer = int(s->integer("max_outer", 1, 10000, ss.max_outer));
    ss.momentum.max_sweeps = int(s->integer("max_sweeps", 1, 1000, ss.momentum.max_sweeps));
    ss.momentum.sweep_reduction = s->real("sweep_reduction", 1e-12, 1.0, ss.momentum.sweep_reduction);
    ss.tol_mass = s->real("tol_mass", 1e-300, 1.0, ss.tol_mass);
    ss.tol_velocity = s->real("tol_velocity", 1e-300, 1.0, ss.tol_velocity);
    ss.simplec = s->boolean("simplec", ss.simplec);
    ss.viscous_pressure = s->boolean("viscous_pressure", ss.viscous_pressure);
    ss.anderson = int(s->integer("anderson", 0, 20, ss.anderson));
    ss.pressure_backend = s->choice("pressure", {"auto", "ldlt", "separable", "cg"}, ss.pressure_backend);  // pressure.hpp
    ss.momentum.theta = s->real("theta", 0.5, 1.0, ss.momentum.theta);  // 1: backward Euler (steady runs)
    c.u_ref = s->real("u_ref", 1e-300, 1e30, u_bc > 0 ? u_bc : 1.0);
    s->reject_unknown_keys();
  } else {
    c.u_ref = u_bc > 0 ? u_bc : 1.0;
  }
  c.simple.validate();
  P.emplace_back("simple.alpha_u", exact(c.simple.momentum.alpha_u));
  P.emplace_back("simple.alpha_p", exact(c.simple.alpha_p));
  P.emplace_back("simple.max_outer", std::to_string(c.simple.max_outer));
  P.emplace_back("simple.max_sweeps", std::to_string(c.simple.momentum.max_sweeps));
  P.emplace_back("simple.sweep_reduction", exact(c.simple.momentum.sweep_reduction));
  P.emplace_back("simple.tol_mass", exact(c.simple.tol_mass));
  P.emplace_back("simple.tol_velocity", exact(c.simple.tol_velocity));
  P.emplace_back("simple.u_ref", exact(c.u_ref));
  P.emplace_back("simple.simplec", c.simple.simplec ? "true" : "false");
  P.emplace_back("simple.viscous_pressure", c.simple.viscous_pressure ? "true" : "false");
  if (c.simple.anderson > 0) P.emplace_back("simple.anderson", std::to_string(c.simple.anderson));
  if (c.simple.pressure_backend != SimpleSettings{}.pressure_backend) P.emplace_back("simple.pressure", c.simple.pressure_backend);
  P.emplace_back("simple.theta", exact(c.simple.momentum.theta));

}

void read_output(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  if (auto o = root.optional_table("output")) {
    c.every_timeseries = long(o->integer("timeseries", 1, 1'000'000'000, 1));
    c.every_vtk = long(o->integer("vtk", 0, 1'000'000'000, 0));
    c.every_checkpoint = long(o->integer("checkpoint", 0, 1'000'000'000, 0));
    o->reject_unknown_keys();
  }
  P.emplace_back("output.timeseries", std::to_string(c.every_timeseries));
  P.emplace_back("output.vtk", std::to_string(c.every_vtk));
  P.emplace_back("output.checkpoint", std::to_string(c.every_checkpoint));

}

void read_gravity(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  if (auto g = root.optional_table("gravity")) {
    c.gravity1 = g->real(c.grid.name1(), -1e30, 1e30, 0.0);
    c.gravity2 = g->real(c.grid.name2(), -1e30, 1e30, 0.0);
    g->reject_unknown_keys();
  }
  P.emplace_back(std::string("gravity.") + c.grid.name1(), exact(c.gravity1));
  P.emplace_back(std::string("gravity.") + c.grid.name2(), exact(c.gravity2));
}

void read_particles(TomlReader& root, CfdCase& c, CaseWhere& at) {
  auto& P = c.parameters;
  {
    int n = 0;
    for (TomlReader t : root.tables("particle")) {
      ++n;
      ParticleSpec sp;
      const std::string a1 = c.grid.name1(), a2 = c.grid.name2();
      const bool axi = c.grid.geometry() == Geometry::axisymmetric;
      const double L = std::max(c.grid.x().hi() - c.grid.x().lo(), c.grid.y().hi() - c.grid.y().lo());
      sp.radius = t.real("radius", 1e-300, L);
      sp.density = t.real("density", 1e-30, 1e30);
      sp.c1 = t.real(a1, c.grid.x().lo(), c.grid.x().hi());
      sp.c2 = axi ? t.real(a2, 0.0, 0.0, 0.0) : t.real(a2, c.grid.y().lo(), c.grid.y().hi());
      const std::string motion = t.choice("motion", {"free", "prescribed"}, std::string("free"));
      sp.motion = motion == "free" ? Motion::free : Motion::prescribed;
      sp.u1 = t.real("u", -1e30, 1e30, 0.0);
      sp.u2 = axi ? t.real("v", 0.0, 0.0, 0.0) : t.real("v", -1e30, 1e30, 0.0);
      sp.omega = axi ? t.real("omega", 0.0, 0.0, 0.0) : t.real("omega", -1e30, 1e30, 0.0);
      sp.moves = t.boolean("moves", true);
      if (t.has("stop_time")) {
        if (sp.motion != Motion::prescribed) throw InputError(t.where("stop_time") + ": 'stop_time' needs motion = \"prescribed\"");
        sp.stop_time = t.real("stop_time", 0.0, 1e30);
      }
      t.reject_unknown_keys();
      const double lo2 = axi ? -kInf : c.grid.y().lo();
      if (sp.c1 - sp.radius < c.grid.x().lo() || sp.c1 + sp.radius > c.grid.x().hi() || sp.c2 - sp.radius < lo2 ||
          sp.c2 + sp.radius > c.grid.y().hi())
        throw InputError(t.where("radius") + ": the particle must lie inside the domain");
      // A particle is resolved by the cells it covers (its phi): less than one cell across its radius is not.
      const double h_local = std::max(local_width(c.grid.x(), sp.c1), local_width(c.grid.y(), sp.c2));
      if (sp.radius < h_local)
        throw InputError(t.where("radius") + ": radius " + fmt_g(sp.radius) + " is " + fmt_g(sp.radius / h_local, 3) +
                         " of the cell width " + fmt_g(h_local) + " at its centre: a particle must span at least one "
                         "cell across its radius to be resolved (refine the grid there)");
      at.particle.push_back(t.where(a1));
      const std::string pre = "particle" + std::to_string(n) + ".";
      P.emplace_back(pre + "radius", exact(sp.radius));
      P.emplace_back(pre + "density", exact(sp.density));
      P.emplace_back(pre + a1, exact(sp.c1));
      P.emplace_back(pre + a2, exact(sp.c2));
      P.emplace_back(pre + "motion", motion);
      P.emplace_back(pre + "u", exact(sp.u1));
      P.emplace_back(pre + "v", exact(sp.u2));
      P.emplace_back(pre + "omega", exact(sp.omega));
      P.emplace_back(pre + "moves", sp.moves ? "true" : "false");
      if (std::isfinite(sp.stop_time)) P.emplace_back(pre + "stop_time", exact(sp.stop_time));
      c.particles.push_back(sp);
    }
  }
}

void read_dlm(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  if (auto d = root.optional_table("dlm")) {
    c.simple.rigidity.relaxation = d->real("relaxation", 1e-3, 1.999, c.simple.rigidity.relaxation);
    c.simple.rigidity.tol = d->real("tol", 1e-300, 1.0, c.simple.rigidity.tol);
    c.simple.rigidity.min_fraction = d->real("min_fraction", 0.0, 0.999, c.simple.rigidity.min_fraction);
    const bool rigid_rim = c.simple.rigidity.rim == RigiditySettings::Rim::rigid;
    c.simple.rigidity.rim = d->choice("rim", {"rigid", "blended"}, rigid_rim ? "rigid" : "blended") == "rigid"
                                ? RigiditySettings::Rim::rigid
                                : RigiditySettings::Rim::blended;
    c.simple.rigidity.rim_resistance = d->real("rim_resistance", 1e-3, 1e12, c.simple.rigidity.rim_resistance);
    const bool mixture = c.simple.rigidity.inertia == RigiditySettings::Inertia::mixture;
    c.simple.rigidity.inertia = d->choice("inertia", {"rigid", "mixture"}, mixture ? "mixture" : "rigid") == "mixture"
                                    ? RigiditySettings::Inertia::mixture
                                    : RigiditySettings::Inertia::rigid;
    d->reject_unknown_keys();
  }
  if (!c.particles.empty()) {
    P.emplace_back("dlm.relaxation", exact(c.simple.rigidity.relaxation));
    P.emplace_back("dlm.tol", exact(c.simple.rigidity.tol));
    P.emplace_back("dlm.min_fraction", exact(c.simple.rigidity.min_fraction));
    P.emplace_back("dlm.rim", c.simple.rigidity.rim == RigiditySettings::Rim::rigid ? "rigid" : "blended");
    P.emplace_back("dlm.rim_resistance", exact(c.simple.rigidity.rim_resistance));
    P.emplace_back("dlm.inertia", c.simple.rigidity.inertia == RigiditySettings::Inertia::mixture ? "mixture" : "rigid");
  }
}

void read_collision(TomlReader& root, CfdCase& c, CaseWhere& at) {
  auto& P = c.parameters;
  if (auto d = root.optional_table("collision")) {
    if (c.particles.empty()) throw InputError(d->where("h_min") + ": [collision] needs particles, and the case has none");
    CollisionSettings& col = c.simple.collision;
    col.enabled = true;
    double r_min = kInf;
    for (const ParticleSpec& sp : c.particles) r_min = std::min(r_min, sp.radius);
    col.h_min = d->real("h_min", 0.0, r_min);
    col.e_dc = d->real("e_dc", 0.0, 1.0);
    col.catch_fraction = d->real("catch_fraction", 1e-6, 0.5, col.catch_fraction);
    col.drain_wall_layer = d->boolean("drain_wall_layer", col.drain_wall_layer);
    col.jump = d->choice("jump", {"held", "free"}, std::string("held")) == "free" ? CollisionSettings::Jump::free
                                                                                : CollisionSettings::Jump::held;
    if (d->has("lubrication_cutoff")) {
      if (c.grid.geometry() != Geometry::axisymmetric)
        throw InputError(d->where("lubrication_cutoff") + ": sub-grid lubrication is for a sphere and a wall in "
                         "axisymmetric runs (the film law 6 pi mu a^2 U / h); this case is planar");
      if (!(col.h_min > 0))
        throw InputError(d->where("lubrication_cutoff") + ": needs h_min > 0 (the film law diverges at h = 0)");
      col.lubrication_cutoff = d->real("lubrication_cutoff", col.h_min * (1 + 1e-9), r_min);
    }
    d->reject_unknown_keys();
    at.h_min = d->where("h_min");
    for (std::size_t k = 0; k < c.particles.size(); ++k)
      if (c.particles[k].motion != Motion::free && c.particles.size() == 1)
        throw InputError(d->where("h_min") + ": [collision] needs a free particle (particle 1 is prescribed)");
    P.emplace_back("collision.h_min", exact(col.h_min));
    P.emplace_back("collision.e_dc", exact(col.e_dc));
    P.emplace_back("collision.catch_fraction", exact(col.catch_fraction));
    if (!col.drain_wall_layer) P.emplace_back("collision.drain_wall_layer", "false");  // the default keeps old hashes
    if (col.lubrication_cutoff > 0) P.emplace_back("collision.lubrication_cutoff", exact(col.lubrication_cutoff));
    if (col.jump == CollisionSettings::Jump::free) P.emplace_back("collision.jump", "free");  // the default keeps old hashes
  }
}

void check_initial_gaps(const CfdCase& c, const CaseWhere& at) {
  // Particles may not overlap, nor (with [collision]) start closer than h_min.
  for (std::size_t k = 0; k < c.particles.size(); ++k)
    for (std::size_t m = 0; m < k; ++m) {
      const ParticleSpec &a = c.particles[k], &b = c.particles[m];
      const double d = std::hypot(a.c1 - b.c1, a.c2 - b.c2), gap = d - a.radius - b.radius;
      const std::string who = at.particle[k] + ": particle " + std::to_string(k + 1);
      if (gap < 0)
        throw InputError(who + " overlaps particle " + std::to_string(m + 1) + " (" + at.particle[m] + "): centres " +
                         fmt_g(d) + " apart, radii " + fmt_g(a.radius + b.radius));
      if (c.simple.collision.enabled && gap < c.simple.collision.h_min)
        throw InputError(who + " starts " + fmt_g(gap) + " from particle " + std::to_string(m + 1) + ", closer than " +
                         at.h_min + " = " + fmt_g(c.simple.collision.h_min) + ": the gap must be at least h_min");
    }
  // And none may start closer than h_min to a wall (the solver's gaps, wall_gaps.hpp).
  if (c.simple.collision.enabled) {
    const Grid& g = c.grid;
    const WallGaps walls(c.boundary, g.geometry(), g.x().lo(), g.x().hi(), g.y().lo(), g.y().hi());
    for (std::size_t k = 0; k < c.particles.size(); ++k) {
      const ParticleSpec& p = c.particles[k];
      for (const WallGap& w : walls.of(p.c1, p.c2, p.radius))
        if (w.gap < c.simple.collision.h_min)
          throw InputError(at.particle[k] + ": particle " + std::to_string(k + 1) + " starts " + fmt_g(w.gap) +
                           " from the " + to_string(w.side) + " wall, closer than " + at.h_min + " = " +
                           fmt_g(c.simple.collision.h_min) + ": the gap must be at least h_min");
    }
  }
}

void read_frame(TomlReader& root, CfdCase& c) {
  auto& P = c.parameters;
  if (auto f = root.optional_table("frame")) {
    FrameSpec& fr = c.frame;
    fr.enabled = true;
    const long n_p = long(c.particles.size());
    if (n_p == 0) throw InputError(f->where("follow") + ": [frame] follows a particle, and the case has none");
    fr.follow = std::size_t(f->integer("follow", 1, n_p) - 1);
    const std::string axis = f->choice("axis", {c.grid.name1(), c.grid.name2()});
    fr.axis = axis == c.grid.name1() ? 1 : 2;
    fr.relaxation = f->real("relaxation", 1.0, 1e30, fr.relaxation);
    f->reject_unknown_keys();
    try {
      MovingFrame(fr, c.grid, c.boundary, c.particles, c.u_ref);  // the checks
    } catch (const InputError& e) {
      throw InputError(f->where("axis") + ": " + e.what());
    }
    P.emplace_back("frame.follow", std::to_string(fr.follow + 1));
    P.emplace_back("frame.axis", axis);
    P.emplace_back("frame.relaxation", exact(fr.relaxation));
  }
}

}  // namespace bouncekit::cfd::detail
