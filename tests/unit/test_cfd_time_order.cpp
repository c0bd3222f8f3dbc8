// Temporal order of the CFD time stepping (Crank-Nicolson, paper §3) at a
// fixed grid: issue 3 asks for >= 1.9.
//
// Case: unsteady Stokes decay in a channel periodic in x with walls at
// y = 0, 1: u(y, t) = sin(pi y) exp(-nu pi^2 t), v = 0, p = 0. It is an exact
// Navier-Stokes solution (u depends on y only, so convection vanishes).
// On a fixed grid the spatial error is the same for every dt, so the
// differences between runs with dt, dt/2, dt/4, dt/8 isolate the temporal
// error: |u_dt - u_dt/2| / |u_dt/2 - u_dt/4| -> 2^p.
#define BOOST_TEST_MODULE cfd_time_order
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/simple.hpp"

using namespace bouncekit::cfd;

namespace {
constexpr double kNu = 0.1, kT = 0.5;

std::vector<double> run(const Grid& g, int steps) {
  Boundary bc;
  bc[Side::west].kind = bc[Side::east].kind = BcKind::periodic;
  SimpleSettings ss;
  ss.simplec = true;  // diffusion-dominated: see test_cfd_poiseuille.cpp
  // Converge every step tightly, so only the time discretisation differs between runs.
  ss.tol_mass = 1e-13;
  ss.tol_velocity = 1e-13;
  ss.max_outer = 200;
  ss.momentum.sweep_reduction = 1e-12;
  Material mat(g, 1.0, kNu);
  SimpleSolver solver(g, bc, mat, ss, 1.0);
  FlowState s(g);
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) s.u(i, j) = std::sin(std::numbers::pi * g.y().centre[j]);
  const double dt = kT / steps;
  for (int n = 0; n < steps; ++n) solver.step(s, dt);
  std::vector<double> u;
  for (int j = 0; j < g.ny(); ++j) u.push_back(s.u(0, j));
  return u;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}
}  // namespace

BOOST_AUTO_TEST_CASE(crank_nicolson_is_second_order) {
  const Grid g(make_axis(0.0, {{1.0, 4}}), make_axis(0.0, {{1.0, 32}}), Geometry::planar);
  const std::vector<int> steps{5, 10, 20, 40};
  std::vector<std::vector<double>> u;
  for (int n : steps) u.push_back(run(g, n));
  const double d1 = max_diff(u[0], u[1]), d2 = max_diff(u[1], u[2]), d3 = max_diff(u[2], u[3]);
  const double p1 = std::log2(d1 / d2), p2 = std::log2(d2 / d3);
  BOOST_TEST_MESSAGE("time-step differences " << d1 << " " << d2 << " " << d3 << ": orders " << p1 << " " << p2);
  BOOST_TEST(p2 >= 1.9);  // issue 3: temporal order >= 1.9 at a fixed grid (finest pair)
  BOOST_TEST(p2 <= 2.2);  // and not spuriously high: CN is second order, no more
  // The decay itself: the finest run against exp(-nu pi^2 T) sin(pi y) at the
  // channel centre, within the O(h^2) spatial error of 32 cells (~1e-3 relative).
  const double exact = std::exp(-kNu * std::numbers::pi * std::numbers::pi * kT);
  const double centre = 0.5 * (u[3][15] + u[3][16]) / std::sin(std::numbers::pi * 0.5 * (g.y().centre[15] + g.y().centre[16]));
  BOOST_TEST(std::abs(centre - exact) <= 2e-3 * exact);
}
