// The grid-convergence table every observed order in verify/ comes from
// (verify/include/bouncekit/verify/convergence.hpp), on sequences whose
// order is known exactly: v(n) = v0 + C n^-p.
#define BOOST_TEST_MODULE verify_convergence
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/verify/convergence.hpp"

using namespace bouncekit::verify;

namespace {
ConvergenceTable sequence(const std::vector<double>& ns, double v0, double C, double p) {
  ConvergenceTable t;
  for (double n : ns) t.add(n, v0 + C * std::pow(n, -p));
  return t;
}
}  // namespace

BOOST_AUTO_TEST_CASE(order_against_the_exact_answer) {
  ConvergenceTable t = sequence({8, 16, 32}, 1.0, 3.0, 2.0);
  t.set_exact(1.0);
  // 1e-12: round-off of the differences 3 n^-2 against 1.
  BOOST_TEST(std::abs(t.order(1) - 2.0) < 1e-12);
  BOOST_TEST(std::abs(t.order(2) - 2.0) < 1e-12);
  BOOST_TEST(std::abs(t.error(2) - 3.0 / 1024) < 1e-15);
  const Measurement m = t.require_order("order", 2, 1.9, "a bar");
  BOOST_TEST(m.meets());
  BOOST_TEST(!t.require_order("order", 2, 2.1, "a bar").meets());
  // Error norms as the values (no exact answer): the same order.
  ConvergenceTable e;
  for (double n : {10.0, 20.0}) e.add(n, 0.5 * std::pow(n, -1.5));
  BOOST_TEST(std::abs(e.order(1) - 1.5) < 1e-12);
}

BOOST_AUTO_TEST_CASE(order_from_three_grids_with_any_ratio_and_nan_when_oscillating) {
  // Constant ratio 2 (closed form) and ratios 2, 1.5 (bisection to 2^-100 of [0.1, 6]).
  BOOST_TEST(std::abs(sequence({20, 40, 80}, 5.0, -2.0, 1.46).order_from_three(2) - 1.46) < 1e-12);
  BOOST_TEST(std::abs(sequence({8, 16, 24}, 500.0, -900.0, 1.0).order_from_three(2) - 1.0) < 1e-9);
  ConvergenceTable osc;
  osc.add(1, 1.0);
  osc.add(2, 1.5);
  osc.add(4, 1.25);
  BOOST_TEST(std::isnan(osc.order_from_three(2)));
}

BOOST_AUTO_TEST_CASE(richardson_removes_the_leading_error_term) {
  // Exact for a pure power law of the assumed order: round-off only.
  BOOST_TEST(std::abs(sequence({8, 16, 24}, 500.0, -900.0, 1.0).richardson(1.0) - 500.0) < 1e-10);
  BOOST_TEST(std::abs(sequence({10, 20}, 2.0, 4.0, 2.0).richardson(2.0) - 2.0) < 1e-12);
  ConvergenceTable t;
  t.add(2, 1.0);
  BOOST_CHECK_THROW(t.add(1, 1.0), std::logic_error);  // coarse to fine only
  BOOST_CHECK_THROW(t.richardson(1.0), std::logic_error);
}
