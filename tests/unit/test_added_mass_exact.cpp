// Unit tests of the exact image-series added mass (reduced/added_mass_exact.hpp)
// and of the added-mass gradient term of the reduced model.
#define BOOST_TEST_MODULE added_mass_exact
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/reduced/added_mass_exact.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"

namespace bdata = boost::unit_test::data;
using namespace bouncekit::reduced;

// At contact the image strengths are 1/n^3: C_M(0) = 1/2 + 3/2 (zeta(3) - 1).
BOOST_AUTO_TEST_CASE(contact_value_is_zeta3) {
  BOOST_TEST(kExactAddedMassContact == 0.8030853547393914, boost::test_tools::tolerance(1e-15));
  // Plain image recursion, 2e6 images: misses its tail 3/2 * 1/(2K^2) = 1.9e-13.
  const double rec = added_mass_images(0.0, 0.0, 2'000'000);
  BOOST_TEST(std::abs(rec - kExactAddedMassContact) < 5e-13);
  // Series at h = 1e-14 a: C_M(h) - C_M(0) ~ (3/4) h ln h = 2.4e-13.
  BOOST_TEST(std::abs(added_mass_exact(1e-14).value - kExactAddedMassContact) < 1e-12);
}

// The closed-form series (Euler-Maclaurin tail) against the raw image
// recursion; the recursion's plain tail at h = 1e-6 is ~ (alpha K)^-2 e^{-3 alpha K}: < 1e-13 with tol 1e-17.
BOOST_DATA_TEST_CASE(series_matches_image_recursion, bdata::make({1e-6, 1e-3, 0.1, 1.0, 10.0}), h) {
  BOOST_TEST(std::abs(added_mass_exact(h).value - added_mass_images(h, 1e-17, 2'000'000)) < 1e-12);
}

// The image construction: no-penetration on the sphere and the kinetic energy
// integral agree with the series to round-off (80 images: truncation e^{-240 alpha} ~ 1e-50).
BOOST_DATA_TEST_CASE(image_field_satisfies_boundary_condition, bdata::make({0.05, 0.5, 2.0}), h) {
  const ImageField f = image_field_check(h, 80, 64);
  BOOST_TEST(f.normal_velocity_residual < 1e-12);
  BOOST_TEST(std::abs(f.C_M_energy - added_mass_exact(h).value) < 1e-12);
}

// Far field: the first image gives 1/2 + (3/16)(a/(a+h))^3; the next term is O((a/2d)^3) relative.
BOOST_AUTO_TEST_CASE(far_field_is_milne_thomson) {
  for (double h : {20.0, 100.0}) {
    const double r = 1.0 / (1.0 + h);
    const double ratio = (added_mass_exact(h).value - 0.5) / (3.0 / 16.0 * r * r * r);
    BOOST_TEST(std::abs(ratio - 1.0) < 2.0 * std::pow(0.5 * r, 3) + 1e-9);
  }
}

// Analytic slope against a central difference (step 1e-5 h: truncation ~1e-10 relative, round-off ~1e-11/h).
BOOST_DATA_TEST_CASE(slope_matches_difference, bdata::make({1e-3, 0.1, 1.0, 5.0}), h) {
  const double dh = 1e-5 * h;
  const double fd = (added_mass_exact(h + dh).value - added_mass_exact(h - dh).value) / (2.0 * dh);
  BOOST_TEST(added_mass_exact(h).slope == fd, boost::test_tools::tolerance(1e-6));
}

// dC_M/dh ~ (3/4) ln h near contact: the change per decade tends to (3/4) ln 10 = 1.727.
BOOST_AUTO_TEST_CASE(slope_diverges_logarithmically) {
  const double per_decade = added_mass_exact(1e-7).slope - added_mass_exact(1e-8).slope;
  BOOST_TEST(per_decade == 0.75 * std::log(10.0), boost::test_tools::tolerance(1e-3));
}

// The tabulated form the ODE uses (cubic Hermite in ln h, 100 nodes/decade: error ~ ds^4/384 ~ 1e-10).
BOOST_AUTO_TEST_CASE(table_matches_series) {
  const auto& T = ExactAddedMassTable::instance();
  for (int i = 0; i <= 1300; ++i) {
    const double h = std::pow(10.0, -10.0 + 13.0 * i / 1300.0 + 0.0037);
    const ExactAddedMass e = added_mass_exact(h);
    BOOST_TEST(std::abs(T.value(h) - e.value) < 1e-9);
    BOOST_TEST(std::abs(T.slope(h) - e.slope) < 1e-4 * std::max(1.0, std::abs(e.slope)));
  }
  const AddedMass am{parse_added_mass("exact")};
  BOOST_TEST(am.value(0.3) == added_mass_exact(0.3).value, boost::test_tools::tolerance(1e-9));
}

// The fit of eq 5.4 and the leading image term are both below the exact contact value.
BOOST_AUTO_TEST_CASE(fit_and_truncation_are_low_at_contact) {
  const AddedMass fit{AddedMassModel::fit}, mt{AddedMassModel::milne_thomson};
  BOOST_TEST(std::abs(fit.value(0.0) - 0.5634) < 1e-4);
  BOOST_TEST(std::abs((kExactAddedMassContact - fit.value(0.0)) - 0.2397) < 1e-4);  // 29.8 % low
  BOOST_TEST(std::abs((kExactAddedMassContact - mt.value(0.0)) - 0.1156) < 1e-4);   // 14.4 % low
}

// The gradient term in the right-hand side: -(St/(2R)) C_M'(h) U^2 / m exactly.
BOOST_AUTO_TEST_CASE(gradient_term_in_rhs) {
  SphereWallParams p;
  p.St_t = 58;
  p.rho_ratio = 8.342;
  p.h_min = 1e-4;
  p.e_dc = 0.97;
  p.added_mass.model = AddedMassModel::exact;
  const double h = 0.01, U = -0.8;
  const double a0 = sphere_wall_acceleration(p, h, U);
  p.added_mass_gradient = true;
  const double a1 = sphere_wall_acceleration(p, h, U);
  const double m = p.St_t * (1.0 + p.added_mass.value(h) / p.rho_ratio);
  const double expected = -(p.St_t / (2.0 * p.rho_ratio)) * p.added_mass.slope(h) * U * U / m;
  BOOST_TEST(a1 - a0 == expected, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(expected > 0.0);  // C_M' < 0: it pushes away from the wall
}

// With the gradient term eps falls (the approach is slowed; the recovered speed
// comes after t_c+), and the result is converged in rtol: 1e-8 vs 1e-10 agree to 1e-5
// (the sweep's documented accuracy at rtol 1e-8).
BOOST_AUTO_TEST_CASE(gradient_term_lowers_eps_and_converges) {
  SphereWallParams p;
  p.St_t = 100;
  p.rho_ratio = 8.342;
  p.h_min = 1e-4;
  p.e_dc = 0.97;
  p.added_mass.model = AddedMassModel::exact;
  const double e0 = simulate(p).bounces.front().eps;
  p.added_mass_gradient = true;
  const double e1 = simulate(p).bounces.front().eps;
  p.rtol = 1e-8;
  const double e1_loose = simulate(p).bounces.front().eps;
  BOOST_TEST(e1 < e0);
  BOOST_TEST(std::abs(e1 - e1_loose) < 1e-5);
}

BOOST_AUTO_TEST_CASE(bad_input_is_input_error) {
  BOOST_CHECK_THROW(added_mass_exact(-1.0), bouncekit::InputError);
  BOOST_CHECK_THROW(parse_added_mass("exactly"), bouncekit::InputError);
}
