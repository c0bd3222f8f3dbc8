// The viscous term of the pressure update (SimpleSettings::viscous_pressure,
// Cahouet & Chabard 1988) on one time step of a lid-driven box from rest at a
// large viscous step, nu dt / h^2 = 64 (the low-Re bounce's value):
//
// 1. The fixed point does not change: at convergence div u* = 0, so the
//    converged fields with and without the term agree to the iteration
//    tolerance.
// 2. The rate: SIMPLEC's p' inverts only (rho/dt) Lap of the Schur complement
//    rho/dt - theta mu Lap, so a p' error mode of wavenumber k decays by only
//    1/(1 + nu dt k^2) per outer iteration; the grid's finest modes need
//    ~nu dt / h^2 x 8 = 500 iterations. The term makes the inverse exact on a
//    uniform grid, away from the walls, so the outer loop converges in tens.
// Planar and axisymmetric (the term uses the cell volume with the metric).
#define BOOST_TEST_MODULE cfd_viscous_pressure
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/cfd/simple.hpp"

using namespace bouncekit;
using namespace bouncekit::cfd;

namespace {

struct Outcome {
  int outer = 0;
  bool converged = false;
  double mass_residual = 0;
  FlowState s;
};

Outcome one_step(Geometry geo, bool viscous_pressure) {
  const int n = 32;
  Grid g(make_axis(0.0, {{1.0, n, 1.0}}), make_axis(0.0, {{1.0, n, 1.0}}), geo);
  Boundary bc = Boundary::cavity(1.0);
  if (geo == Geometry::axisymmetric) bc[Side::south].kind = BcKind::symmetry_axis;
  SimpleSettings ss;
  ss.simplec = true;
  ss.momentum.alpha_u = 1.0;
  ss.momentum.max_sweeps = 50;  // the inner solve is not what is measured
  ss.momentum.sweep_reduction = 1e-6;
  ss.viscous_pressure = viscous_pressure;
  ss.tol_mass = 1e-9;
  ss.tol_velocity = 1e-9;
  ss.max_outer = 3000;
  const double mu = 1.0, h = 1.0 / n, dt = 64 * h * h / mu;
  SimpleSolver solver(g, bc, Material(g, 1.0, mu), ss, 1.0);
  Outcome o{0, false, 0.0, FlowState(g)};
  const StepReport rep = solver.step(o.s, dt);
  o.outer = rep.outer;
  o.converged = rep.converged;
  o.mass_residual = rep.mass_residual;
  return o;
}

double max_diff(const FlowState& a, const FlowState& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.u.data().size(); ++k) d = std::max(d, std::abs(a.u.data()[k] - b.u.data()[k]));
  for (std::size_t k = 0; k < a.v.data().size(); ++k) d = std::max(d, std::abs(a.v.data()[k] - b.v.data()[k]));
  return d;
}

void check(Geometry geo) {
  const Outcome plain = one_step(geo, false), cc = one_step(geo, true);
  BOOST_TEST_MESSAGE(to_string(geo) << ": with the viscous term, " << cc.outer
                                    << " outer iterations to 1e-9; SIMPLEC alone after " << plain.outer
                                    << ": mass residual " << plain.mass_residual << "; max |u_cc - u_plain| "
                                    << max_diff(plain.s, cc.s));
  // Measured 67 (planar) and 69 (axisymmetric) iterations; 100 leaves margin
  // for the rounding of a different compiler, not for a slower rate.
  BOOST_TEST(cc.converged);
  BOOST_TEST(cc.outer < 100);
  // SIMPLEC alone is still far from the tolerance after 3000 (45x more).
  BOOST_TEST(!plain.converged);
  BOOST_TEST(plain.mass_residual > 10 * 1e-9);
  // Same fixed point: the plain loop's remaining error after 3000 iterations
  // (measured 9e-8) bounds the difference; the converged loop's is 1e-9.
  BOOST_TEST(max_diff(plain.s, cc.s) < 1e-6);
}

}  // namespace

BOOST_AUTO_TEST_CASE(planar_box) { check(Geometry::planar); }
BOOST_AUTO_TEST_CASE(axisymmetric_box) { check(Geometry::axisymmetric); }
