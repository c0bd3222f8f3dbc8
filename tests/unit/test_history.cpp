// Unit tests of the Basset history force (reduced/history.hpp) in the reduced model.
#define BOOST_TEST_MODULE history
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/history.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"

namespace bdata = boost::unit_test::data;
using namespace bouncekit::reduced;

namespace {
constexpr double kR = 8.342;
SphereWallParams released(double St, bool history) { return basset_release_case(St, kR, history); }
SphereWallParams bounce(double St, double hmin) {
  SphereWallParams p;
  p.St_t = St;
  p.rho_ratio = kR;
  p.e_dc = 0.97;
  p.h_min = hmin;
  p.history.enabled = true;
  return p;
}
}  // namespace

BOOST_AUTO_TEST_CASE(coefficient) {
  // B = sqrt(rho_f a V_t/(pi mu)) with rho_f a V_t/mu = 9 St_t/(2R).
  BOOST_TEST(history_coefficient(30.0, kR) == std::sqrt(9.0 * 30.0 / (2.0 * kR) / M_PI),
             boost::test_tools::tolerance(1e-15));
}

// The fitted kernel: relative error below 1e-4 over 9 decades of lag (observed
// 8e-6 at 3 nodes/decade), and the short-lag weight constraint to round-off.
BOOST_DATA_TEST_CASE(kernel_accuracy, bdata::make({1e-8, 1e-6, 1e-3}), t_min) {
  const HistoryKernel k = fit_history_kernel(t_min, 1e3);
  BOOST_TEST(k.max_rel_error(t_min, 1e3, 3000) < 1e-4);
  BOOST_TEST(std::abs(k.short_lag_weight_error()) < 1e-9);
  BOOST_TEST(k.at_zero() > 1.0 / std::sqrt(t_min));  // finite, but at least the exact value at t_min
}

// Closed form: Phi(0) = 1 exactly; with weak memory Phi -> exp(-t/M): the
// correction is O(beta sqrt(t)/M), 1e-4 here (beta = 1.8e-3); tolerance 1e-3.
BOOST_AUTO_TEST_CASE(closed_form_limits) {
  BOOST_TEST(basset_release_closed_form(0.0, 31.8, 2.27) == 1.0, boost::test_tools::tolerance(1e-10));
  const double M = 10.0, B = 1e-3;
  for (double t : {1.0, 10.0, 30.0})
    BOOST_TEST(std::abs(basset_release_closed_form(t, M, B) - std::exp(-t / M)) < 1e-3);
}

// Start-up from rest with the Basset force, unbounded fluid: CVODE with the
// kernel against U = -(1 - Phi(t)). Observed 1.1e-7 V_t; tolerance 1e-6.
BOOST_DATA_TEST_CASE(startup_matches_closed_form, bdata::make({1.0, 30.0}), St) {
  const SphereWallResult r = simulate(released(St, true));
  const double M = St * (1.0 + 0.5 / kR), B = history_coefficient(St, kR);
  double worst = 0.0;
  for (const auto& q : r.trajectory) worst = std::max(worst, std::abs(q.U + 1.0 - basset_release_closed_form(q.t, M, B)));
  BOOST_TEST(worst < 1e-6);
  BOOST_TEST(r.t_final == 20.0 * St, boost::test_tools::tolerance(1e-12));
}

// eps with the history force: above the value without it (the Basset force
// resists the deceleration in the film), and independent of the kernel's
// range: t_min 0.1 h_min vs 1e-3 h_min agree to 1e-6 (observed: 6 digits).
BOOST_AUTO_TEST_CASE(history_raises_eps_and_is_kernel_independent) {
  SphereWallParams p = bounce(58.0, 1e-4);
  const double e1 = simulate(p).bounces.front().eps;
  p.history.t_min = 1e-7;
  const double e1b = simulate(p).bounces.front().eps;
  p.history.enabled = false;
  const double e0 = simulate(p).bounces.front().eps;
  BOOST_TEST(e1 > e0);
  BOOST_TEST(e1 - e0 < 0.05);  // a 1% effect at St 58 (observed +0.0095)
  BOOST_TEST(std::abs(e1 - e1b) < 1e-6);
}

BOOST_AUTO_TEST_CASE(bad_options_are_input_errors) {
  SphereWallParams p = bounce(30.0, 1e-4);
  p.history.t_min = -1.0;
  BOOST_CHECK_THROW(simulate(p), bouncekit::InputError);
  p = bounce(30.0, 1e-4);
  p.rtol = 1e-12;
  BOOST_CHECK_THROW(simulate(p), bouncekit::InputError);
  BOOST_CHECK_THROW(fit_history_kernel(1.0, 0.5), bouncekit::InputError);
}
