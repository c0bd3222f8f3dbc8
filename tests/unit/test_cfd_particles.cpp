// The DLM particles of cfd/ (paper eqs 3.3-3.8, particles.hpp).
//
// 1. Eq 3.7 as a rigid fit: a rigid velocity field U + omega x r is recovered
//    exactly (to round-off), and its rigidity residual is round-off.
// 2. Eq 3.8: for a free particle, each force increment has zero net force and
//    torque (the fit's normal equations), to round-off, whatever the field.
// 3. Density through phi (eq 2.17): sum (rho - rho_f) dV over the faces is
//    (rho_P - rho_f) times the particle's discrete volume, which converges
//    to pi R^2 at second order (the volume fractions are exact).
// 4. A sedimenting disc in a closed box, integrated: the rigidity force stays
//    zero-sum (eq 3.8 over a whole run, relative to the buoyant weight), the
//    particle falls, and x stays on the symmetry line; Anderson acceleration
//    of the outer iterations reaches the same disc in fewer of them.
// 5. A case file with a particle, run, checkpointed and resumed: bit-identical
//    to the uninterrupted run (F* and the particle state are checkpointed).
// 6. A body leaving through an open side is a named numerical error.
#define BOOST_TEST_MODULE cfd_particles
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <unistd.h>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/particles.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/cfd/simple.hpp"
#include "bouncekit/cfd/volume_fraction.hpp"
#include "bouncekit/error.hpp"

using namespace bouncekit;
using namespace bouncekit::cfd;
namespace fs = std::filesystem;

namespace {

Grid box_grid(int n, double ratio = 1.0) {
  return Grid(make_axis(0.0, {{1.0, n, ratio}}), make_axis(0.0, {{1.0, n, 1.0}}), Geometry::planar);
}

MomentumResult unit_diagonal(const Grid& g) {
  MomentumResult mr(g);
  mr.ap_u = XFaceField(g, 1.0);
  mr.ap_v = YFaceField(g, 1.0);
  return mr;
}

ParticleSpec disc(double x, double y, double R, double rho) {
  ParticleSpec p;
  p.c1 = x;
  p.c2 = y;
  p.radius = R;
  p.density = rho;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rigid_field_is_recovered_exactly) {
  const Grid g = box_grid(40, 1.02);
  ParticleSystem ps(g, Boundary::cavity(0.0), 1.0, {disc(0.43, 0.55, 0.17, 2.0)}, RigiditySettings{});
  const double U = 0.3, V = -0.2, W = 0.7, xc = 0.43, yc = 0.55;
  FlowState s(g);
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) s.u(i, j) = U - W * (g.y().centre[j] - yc);
  for (int j = 0; j <= g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) s.v(i, j) = V + W * (g.x().centre[i] - xc);
  Material m(g, 1.0, 0.01);
  ps.fill_density(g, m);
  const double res = ps.rigidify(g, unit_diagonal(g), m, 1.0, s);
  const ParticleState& p = ps.particles()[0];
  BOOST_TEST_MESSAGE("rigid fit: dU " << p.u1 - U << " dV " << p.u2 - V << " domega " << p.omega - W << " residual " << res);
  // Round-off of a 3x3 solve of sums over ~400 faces: 1e-13 is ~500 eps.
  BOOST_TEST(std::abs(p.u1 - U) < 1e-13);
  BOOST_TEST(std::abs(p.u2 - V) < 1e-13);
  BOOST_TEST(std::abs(p.omega - W) < 1e-12);
  BOOST_TEST(res < 1e-13);
}

BOOST_DATA_TEST_CASE(force_increment_has_zero_net_force_and_torque, boost::unit_test::data::make({0.0, 0.5}),
                     min_fraction) {
  // min_fraction 0.5: the rim faces with phi < 1/2 are left unforced; the
  // increments must still sum to zero, and no force may land on those faces.
  const Grid g = box_grid(48, 1.015);
  RigiditySettings rs;
  rs.min_fraction = min_fraction;
  ParticleSystem ps(g, Boundary::cavity(0.0), 1.0, {disc(0.5, 0.45, 0.2, 1.5)}, rs);
  FlowState s(g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  for (double& x : s.u.data()) x = d(rng);
  for (double& x : s.v.data()) x = d(rng);
  Material m(g, 1.0, 0.01);
  ps.fill_density(g, m);
  ps.rigidify(g, unit_diagonal(g), m, 1.0, s);
  // The force on the fluid inside the particle (per unit length): sum f dV and sum r x f dV.
  double F1 = 0, F2 = 0, T = 0, scale = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 1; i < g.nx(); ++i) {
      const double f = s.fx(i, j) * g.u_volume(i, j);
      F1 += f;
      T -= (g.y().centre[j] - 0.45) * f;
      scale += std::abs(f);
    }
  for (int j = 1; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double f = s.fy(i, j) * g.v_volume(i, j);
      F2 += f;
      T += (g.x().centre[i] - 0.5) * f;
      scale += std::abs(f);
    }
  BOOST_TEST_MESSAGE("eq 3.8: net force " << F1 / scale << ", " << F2 / scale << ", torque " << T / scale
                                          << " (relative to sum |f| dV = " << scale << ")");
  // Exact in exact arithmetic (normal equations of the fit); sums of ~900
  // terms of random sign: round-off ~ sqrt(900) eps, 1e-13 leaves margin.
  BOOST_TEST(std::abs(F1) / scale < 1e-13);
  BOOST_TEST(std::abs(F2) / scale < 1e-13);
  BOOST_TEST(std::abs(T) / scale < 1e-13);
  const XFaceField phi = xface_fractions(g, Particle{0.5, 0.45, 0.2});
  double stray = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i)
      if (phi(i, j) < min_fraction || phi(i, j) == 0) stray = std::max(stray, std::abs(s.fx(i, j)));
  BOOST_TEST(stray == 0.0);  // exactly: those faces are never written
}

BOOST_AUTO_TEST_CASE(density_follows_phi_at_second_order) {
  double prev = 0;
  for (int n : {32, 64, 128}) {
    const Grid g = box_grid(n);
    ParticleSystem ps(g, Boundary::cavity(0.0), 1.0, {disc(0.5123, 0.4871, 0.2, 3.0)}, RigiditySettings{});
    Material m(g, 1.0, 0.01);
    ps.fill_density(g, m);
    double mass = 0;
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i <= g.nx(); ++i) mass += (m.rho_u(i, j) - 1.0) * g.u_volume(i, j);
    const double err = std::abs(mass / 2.0 - std::numbers::pi * 0.04) / (std::numbers::pi * 0.04);
    BOOST_TEST_MESSAGE("n " << n << ": discrete mass error " << err);
    // phi is exact per control volume; the only error is the staggered
    // volumes at the boundary cells (the u-cells tile the domain except the
    // half cells at the ends): the total is exact up to round-off here since
    // the disc is far from the walls. 1e-12: round-off of n^2 terms.
    BOOST_TEST(err < 1e-12);
    prev = err;
  }
  (void)prev;
}

namespace {
struct Sediment {
  double v = 0, y = 0, worst_hold = 0, worst_x = 0;
  int unconverged = 0;
  long outer_per_step = 0;
};

// A disc (rho_P = 1.5) released in a closed 1 x 2 box, mu = 0.1, g = -10:
// Re ~ 1; 40 steps.
Sediment sediment(RigiditySettings::Rim rim, int max_outer, int anderson = 0) {
  const Grid g(make_axis(0.0, {{1.0, 32, 1.0}}), make_axis(0.0, {{2.0, 64, 1.0}}), Geometry::planar);
  Material m(g, 1.0, 0.1);
  m.gravity2 = -10.0;
  SimpleSettings set;
  set.simplec = true;
  set.max_outer = max_outer;
  set.rigidity.relaxation = 1.0;
  set.rigidity.rim = rim;
  set.anderson = anderson;
  SimpleSolver solver(g, Boundary::cavity(0.0), m, set, 0.1, {disc(0.5, 1.4, 0.125, 1.5)});
  FlowState s(g);
  const double weight = (1.5 - 1.0) * std::numbers::pi * 0.125 * 0.125 * 10.0;
  Sediment r;
  long outer = 0;
  for (int k = 0; k < 40; ++k) {
    const StepReport sr = solver.step(s, 0.005);
    if (!sr.converged) ++r.unconverged;
    outer += sr.outer;
    const ParticleState& p = solver.particles().particles()[0];
    r.worst_hold = std::max({r.worst_hold, std::abs(p.hold1) / weight, std::abs(p.hold2) / weight});
    r.worst_x = std::max(r.worst_x, std::abs(p.c1 - 0.5));
  }
  const ParticleState& p = solver.particles().particles()[0];
  r.v = p.u2;
  r.y = p.c2;
  r.outer_per_step = outer / 40;
  BOOST_TEST_MESSAGE("sedimenting disc (" << (rim == RigiditySettings::Rim::rigid ? "rigid" : "blended")
                     << " rim, max_outer " << max_outer << ", anderson " << anderson << "): v = " << r.v << ", y = " << r.y
                     << ", max |sum F| / weight = " << r.worst_hold << ", max |x - 0.5| = " << r.worst_x
                     << ", unconverged steps " << r.unconverged << ", outer iterations per step " << r.outer_per_step);
  return r;
}
}  // namespace

BOOST_AUTO_TEST_CASE(sedimenting_disc_keeps_eq_3_8_and_symmetry) {
  const Sediment rigid = sediment(RigiditySettings::Rim::rigid, 50);
  const Sediment fast = sediment(RigiditySettings::Rim::blended, 50);
  for (const Sediment& r : {rigid, fast}) {
    // Eq 3.8 holds per increment to round-off (previous test); over 40 steps
    // of ~10-50 increments the sum stays at round-off relative to the weight.
    BOOST_TEST(r.worst_hold < 1e-10);
    // The box and the release are mirror-symmetric about x = 0.5; the
    // solver's line sweeps are not, so x drifts at the outer tolerance level
    // (measured 3.5e-6 rigid, 1.7e-8 blended).
    BOOST_TEST(r.worst_x < 1e-5);
    BOOST_TEST(r.v < 0.0);  // it falls
    BOOST_TEST(r.y < 1.4);
  }
  // The rigid rim at relaxation 1: every step converges (measured 38 outer
  // iterations per step; the phi-weighted increment of eq 3.3 as written
  // crawled at ~0.98 per iteration on the rim faces, 6% off in v after 50).
  BOOST_TEST(rigid.unconverged == 0);
  // The blended rim's outer iteration has a slow mode (measured: 377
  // iterations per step to the 1e-6 tolerance) that does not move the disc:
  // v after 50 iterations per step agrees with the converged one to 2e-6
  // (measured); 1e-5 relative leaves room for round-off in the sweeps.
  const Sediment tight = sediment(RigiditySettings::Rim::blended, 400);
  BOOST_TEST(std::abs(fast.v - tight.v) < 1e-5 * std::abs(tight.v));
  // Anderson acceleration (depth 3, anderson.hpp) of the same iteration: 3 of
  // 40 steps stop at 400 iterations against the plain iteration's 33, and the
  // steps take 129 iterations against 377 (measured). The counts move with
  // the mix's round-off (0-3 steps and 110-129 iterations over variants of
  // its least squares that agree to 1e-12), so the bounds are a quarter and
  // a half of the plain counts. Mixing keeps eq 3.8 (the weights sum to 1) to
  // round-off, measured 2.9e-12 of the weight, and reaches the same fixed point.
  const Sediment mixed = sediment(RigiditySettings::Rim::blended, 400, 3);
  BOOST_TEST(4 * mixed.unconverged < tight.unconverged);
  BOOST_TEST(mixed.outer_per_step < tight.outer_per_step / 2);
  BOOST_TEST(mixed.worst_hold < 1e-10);
  BOOST_TEST(std::abs(mixed.v - tight.v) < 1e-5 * std::abs(tight.v));
}

BOOST_AUTO_TEST_CASE(resume_with_a_particle_is_bit_identical) {
  const fs::path dir = fs::temp_directory_path() / ("bk-particles-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto write_case = [&](const std::string& name, double t_end) {
    std::ofstream f(dir / name);
    f << "units = \"CGS\"\n[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = 1.0, cells = 16}]\n"
         "[grid.y]\nsegments = [{length = 2.0, cells = 32}]\n[fluid]\ndensity = 1.0\nviscosity = 0.1\n"
         "[boundary.west]\nkind = \"wall\"\n[boundary.east]\nkind = \"wall\"\n[boundary.south]\nkind = \"wall\"\n"
         "[boundary.north]\nkind = \"wall\"\n[time]\ndt = 0.005\nt_end = "
      << t_end << "\n[simple]\nsimplec = true\nu_ref = 0.1\n[gravity]\ny = -10.0\n[output]\ncheckpoint = 10\n"
                  "[[particle]]\nradius = 0.15\ndensity = 1.5\nx = 0.47\ny = 1.4\n";
  };
  write_case("full.toml", 0.2);
  write_case("part.toml", 0.1);
  RunOptions o;
  o.quiet = true;
  o.out = dir / "full";
  run_case(load_case(dir / "full.toml"), o);
  o.out = dir / "part";
  run_case(load_case(dir / "part.toml"), o);
  write_case("part.toml", 0.2);
  o.resume = true;
  run_case(load_case(dir / "part.toml"), o);
  auto body = [](const fs::path& f) {  // the rows, without the comment lines (they name the case file)
    std::ifstream in(f);
    std::string line, out;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') out += line + "\n";
    return out;
  };
  const std::string a = body(dir / "full" / "timeseries.csv"), b = body(dir / "part" / "timeseries.csv");
  BOOST_TEST(!a.empty());
  // Deterministic arithmetic on restored bits (%.17g rows): identical text.
  BOOST_TEST(a == b);
  BOOST_TEST(a.find("p1_fy") != std::string::npos);
  fs::remove_all(dir);
}

// 6. A body that crosses an open side (here a prescribed disc driven through
//    the outflow on the south) stops the run with a message naming the
//    particle, the time and the domain, instead of a cover that shrinks to
//    nothing (a moving domain can leave a disc behind: cfd-dkt-glowinski).
BOOST_AUTO_TEST_CASE(a_particle_leaving_through_an_open_side_is_named) {
  const Grid g = box_grid(20);
  Boundary bc = Boundary::cavity(0.0);
  bc[Side::south].kind = BcKind::outflow;
  ParticleSpec p = disc(0.5, 0.3, 0.2, 2.0);
  p.motion = Motion::prescribed;
  p.u2 = -1.0;
  ParticleSystem ps(g, bc, 1.0, {p}, RigiditySettings{});
  Material m(g, 1.0, 0.01);
  ps.fill_density(g, m);
  const FlowState s(g);
  ps.begin_step(0.05);
  ps.end_step(g, m, s, 0.05, 0.05);  // bottom at 0.05: still inside
  try {
    ps.begin_step(0.1);
    ps.end_step(g, m, s, 0.1, 0.15);  // bottom at -0.05
    BOOST_FAIL("no error for a disc below the outflow");
  } catch (const NumericalError& e) {
    const std::string w = e.what();
    BOOST_TEST(w.find("particle 1 at t = 0.15: leaves the domain") != std::string::npos, w);
  }
}
