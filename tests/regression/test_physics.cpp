// Whole-model behaviour of the reduced sphere-wall model (paper §5.3): the
// trends the paper reports, the definitions of St and St*, and how much the
// default integration tolerance affects eps.
#define BOOST_TEST_MODULE physics
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "test_support.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace bouncekit::reduced;
using bouncekit::test::logspace;
using bouncekit::test::rel_err;

// Boost.Test prints data-test samples: name the model.
namespace bouncekit::reduced {
inline std::ostream& operator<<(std::ostream& o, AddedMassModel m) { return o << to_string(m); }
}  // namespace bouncekit::reduced

namespace {
SphereWallParams params(double St_t, double h_min, double R = 8.342, double e_dc = 0.97) {
  SphereWallParams p;
  p.St_t = St_t;
  p.rho_ratio = R;
  p.h_min = h_min;
  p.e_dc = e_dc;
  return p;
}
Bounce first(const SphereWallParams& p) { return simulate(p).bounces.at(0); }
}  // namespace

// More inertia, more rebound: eps rises with St_t at fixed roughness (Fig. 19).
// Where the sphere rests (eps = 0) the sequence may stay at 0; once it
// rebounds it must rise strictly. The step between neighbours is >= 1e-3
// here, far above the integration error (~1e-10, see tolerance_independence).
BOOST_DATA_TEST_CASE(eps_rises_with_stokes, bdata::make({1e-5, 1e-4, 1e-3, 1e-2}), h_min) {
  double previous = -1.0;
  int rebounds = 0;
  for (double St : logspace(10.0, 1000.0, 9)) {
    BOOST_TEST_CONTEXT("St_t " << St << ", h_min " << h_min) {
      const Bounce b = first(params(St, h_min));
      if (previous > 0.0) BOOST_TEST(b.eps > previous);
      else BOOST_TEST(b.eps >= previous);
      BOOST_TEST(b.eps <= 0.97);  // V_rebound = e_dc V_impact and V_impact <= V_inf
      rebounds += b.rebound;
      previous = b.eps;
    }
  }
  BOOST_TEST(rebounds >= 7);  // most of the range rebounds (St_t >= 30 at every h_min)
  BOOST_TEST(previous > 0.9);  // and at St_t 1000 the film costs less than 10% of e_dc
}

// Roughness raises rebound (§5.3, Fig. 13): eps rises with h_min at fixed St_t.
BOOST_DATA_TEST_CASE(eps_rises_with_roughness, bdata::make({20.0, 58.0, 301.0}), St) {
  double previous = -1.0;
  for (double h_min : logspace(1e-5, 1e-2, 7)) {
    BOOST_TEST_CONTEXT("St_t " << St << ", h_min " << h_min) {
      const Bounce b = first(params(St, h_min));
      if (previous > 0.0) BOOST_TEST(b.eps > previous);
      else BOOST_TEST(b.eps >= previous);
      previous = b.eps;
    }
  }
  BOOST_TEST(previous > 0.0);
}

// eps <= e_dc for every e_dc, density ratio and added-mass form.
BOOST_DATA_TEST_CASE(eps_bounded_by_dry_restitution,
                     bdata::make({0.3, 0.97, 1.0}) * bdata::make({1.5, 8.342}) *
                         bdata::make({AddedMassModel::fit, AddedMassModel::milne_thomson, AddedMassModel::constant}),
                     e_dc, R, am) {
  for (double St : {10.0, 100.0, 1000.0}) {
    SphereWallParams p = params(St, 1e-3, R, e_dc);
    p.added_mass.model = am;
    const Bounce b = first(p);
    BOOST_TEST_CONTEXT("St_t " << St) {
      BOOST_TEST(b.eps >= 0.0);
      BOOST_TEST(b.eps < e_dc);  // strict: the film always takes something (V_impact < V_inf)
      BOOST_TEST(b.eps_over_edc < 1.0);
    }
  }
}

// St = St_t V_inf and St* = St (1 + C_M_inf/R), C_M_inf = 1/2 (eq 5.2), for every run:
// both are single products, so round-off only (1e-15).
BOOST_DATA_TEST_CASE(stokes_number_identities,
                     bdata::make({10.0, 58.0, 1000.0}) * bdata::make({1e-5, 1e-3}) * bdata::make({1.5, 8.342}),
                     St, h_min, R) {
  const SphereWallParams p = params(St, h_min, R);
  const Bounce b = first(p);
  BOOST_TEST(b.St == St * b.V_inf, tt::tolerance(1e-15));
  BOOST_TEST(b.St_star == b.St * (1.0 + 0.5 / R), tt::tolerance(1e-15));
  // Released at the local terminal velocity, |U| only falls: V_inf = 1/lambda(h0).
  // Tolerance: the spline table's error (<= 2e-9, test_brenner) can lift |U| by less than 1e-8.
  BOOST_TEST(rel_err(b.V_inf, 1.0 / brenner(p.h0).lambda) <= 1e-8);
}

// Tolerance independence: eps at the default rtol 1e-10 against rtol 1e-12.
// The difference documents the default's accuracy (measured <= 4.2e-11).
BOOST_DATA_TEST_CASE(tolerance_independence,
                     bdata::make({10.0, 30.0, 58.0, 300.0, 1000.0}) * bdata::make({1e-5, 1e-3, 1e-2}), St, h_min) {
  SphereWallParams p = params(St, h_min);
  const SphereWallResult a = simulate(p);
  p.rtol = 1e-12;
  const SphereWallResult b = simulate(p);
  BOOST_TEST(a.at_rest == b.at_rest);
  const Bounce &x = a.bounces.at(0), &y = b.bounces.at(0);
  BOOST_TEST_MESSAGE("St_t " << St << " h_min " << h_min << ": eps " << x.eps << ", rtol 1e-10 vs 1e-12 "
                             << (y.eps > 0 ? rel_err(x.eps, y.eps) : 0.0) << " relative; V_impact "
                             << rel_err(x.V_impact, y.V_impact));
  // The figure: the default tolerance gives eps to 1e-6 relative.
  if (y.eps > 0) BOOST_TEST(rel_err(x.eps, y.eps) <= 1e-6);
  else BOOST_TEST(x.eps == 0.0);
  BOOST_TEST(rel_err(x.V_impact, y.V_impact) <= 1e-6);
  // A tighter tolerance takes more steps: the setting reaches the integrator.
  BOOST_TEST(b.steps > a.steps);
}
