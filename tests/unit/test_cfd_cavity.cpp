// The cfd/ core on the lid-driven cavity (Ghia et al. 1982) and an exactness test.
//
// 1. Rest with a uniform body force on a stretched grid: the exact solution
//    is u = 0 with a linear pressure p = f . x, which the MAC pressure gradient
//    represents exactly on any grid; the solver must keep u at round-off.
// 2. Cavity Re 100 at 32^2: centreline deviation from Ghia, measured 3.3e-3 (u),
//    7.9e-3 (v). The 32^2 discretisation error estimated by Richardson from the
//    order test below is (4/3) * 5.4e-3 = 7.2e-3, and Ghia's own 129^2 solution
//    is ~3e-3 from spectral references: the tolerance is 1e-2.
// 3. Observed order from 16^2, 32^2, 64^2 (Richardson on the centreline samples):
//    the scheme is second order (QUICK convection, central diffusion, CN), the
//    observed order must be >= 1.7.
#define BOOST_TEST_MODULE cfd_cavity
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/cfd/probe.hpp"
#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/verify/cavity.hpp"

using namespace bouncekit;
using namespace bouncekit::cfd;

BOOST_AUTO_TEST_CASE(body_force_at_rest_is_exact_on_a_stretched_grid) {
  Grid g(make_axis(0.0, {{0.6, 10, 1.15}, {0.4, 6, 0.9}}), make_axis(0.0, {{1.0, 14, 1.2}}), Geometry::planar);
  SimpleSettings ss;  // converge each step to round-off
  ss.tol_mass = 1e-13;
  ss.tol_velocity = 1e-13;
  ss.max_outer = 2000;
  SimpleSolver solver(g, Boundary::cavity(0.0), Material(g, 1.0, 0.05), ss, 1.0);
  FlowState s(g);
  const double fx = 2.0, fy = -3.0;
  for (double& x : s.fx.data()) x = fx;
  for (double& x : s.fy.data()) x = fy;
  for (int k = 0; k < 5; ++k) solver.step(s, 0.1);
  double umax = 0;
  for (double x : s.u.data()) umax = std::max(umax, std::abs(x));
  for (double x : s.v.data()) umax = std::max(umax, std::abs(x));
  BOOST_TEST(umax < 1e-11);
  double perr = 0;  // p - (fx x + fy y) is a constant
  const double c = s.p(0, 0) - fx * g.x().centre[0] - fy * g.y().centre[0];
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      perr = std::max(perr, std::abs(s.p(i, j) - fx * g.x().centre[i] - fy * g.y().centre[j] - c));
  BOOST_TEST(perr < 1e-9);
  BOOST_TEST_MESSAGE("rest with body force: max |u| = " << umax << ", max p error " << perr);
}

BOOST_AUTO_TEST_CASE(bad_input_is_an_input_error) {
  Grid g(make_axis(0.0, {{1.0, 8, 1.0}}), make_axis(0.0, {{1.0, 8, 1.0}}), Geometry::planar);
  BOOST_CHECK_THROW(Material(g, -1.0, 0.01), InputError);
  SimpleSettings bad;
  bad.alpha_p = 1.5;
  BOOST_CHECK_THROW(SimpleSolver(g, Boundary::cavity(1.0), Material(g, 1.0, 0.01), bad, 1.0), InputError);
  Boundary b = Boundary::cavity(1.0);
  b[Side::east].kind = BcKind::inflow;  // with a zero normal velocity: nothing enters
  BOOST_CHECK_THROW(SimpleSolver(g, b, Material(g, 1.0, 0.01), SimpleSettings{}, 1.0), InputError);
}

BOOST_AUTO_TEST_CASE(cavity_re100_32_against_ghia_and_order) {
  const auto data = std::filesystem::path(BOUNCEKIT_TEST_DATA_DIR);
  const auto r16 = verify::run_cavity(16, 100, data);
  const auto r32 = verify::run_cavity(32, 100, data);
  const auto r64 = verify::run_cavity(64, 100, data);
  BOOST_TEST_MESSAGE("32^2 Re 100: dev u " << r32.dev_u << ", dev v " << r32.dev_v << ", continuity "
                                           << r32.steady.continuity);
  BOOST_TEST(r32.dev_u < 1e-2);
  BOOST_TEST(r32.dev_v < 1e-2);
  BOOST_TEST(r32.steady.continuity < 1e-12);
  // Richardson: e(h) ~ C h^p, (f16 - f32)/(f32 - f64) = 2^p, in the max norm over the samples.
  double d1 = 0, d2 = 0;
  for (std::size_t k = 0; k < r32.u.size(); ++k) {
    d1 = std::max(d1, std::abs(r16.u[k] - r32.u[k]));
    d2 = std::max(d2, std::abs(r32.u[k] - r64.u[k]));
  }
  for (std::size_t k = 0; k < r32.v.size(); ++k) {
    d1 = std::max(d1, std::abs(r16.v[k] - r32.v[k]));
    d2 = std::max(d2, std::abs(r32.v[k] - r64.v[k]));
  }
  const double p = std::log2(d1 / d2);
  BOOST_TEST_MESSAGE("observed order (16/32/64, max over centreline samples): " << p << " (d16-32 " << d1
                                                                                << ", d32-64 " << d2 << ")");
  BOOST_TEST(p >= 1.7);
}
