// Brenner's drag correction lambda(gap) (reduced/brenner.hpp, paper eq 5.6):
// the double-precision series against printed and 40-digit references, its
// two limits, its domain, and the spline table the ODE right-hand side uses.
#define BOOST_TEST_MODULE brenner
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "test_support.hpp"

namespace bdata = boost::unit_test::data;
using namespace bouncekit::reduced;
using bouncekit::test::logspace;
using bouncekit::test::rel_err;

namespace {
const std::string kData = BOUNCEKIT_TEST_DATA_DIR;

// Half a unit of the last of `digits` significant digits of v: the rounding
// error of a value printed that way.
double half_unit(double v, int digits) { return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(v))) - digits + 1); }
}  // namespace

// Values quoted in the issue, to half a unit of their last printed digit.
BOOST_DATA_TEST_CASE(printed_values, bdata::make({1.0, 0.01, 1e-4}) ^ bdata::make({2.12554, 101.896, 10002.81}) ^
                                         bdata::make({5e-6, 5e-4, 5e-3}),
                     gap, printed, half_digit) {
  const BrennerValue v = brenner(gap);
  BOOST_TEST(v.terms > 0);  // these gaps are summed, not approximated
  // Tolerance: half a unit of the last printed digit (rounding of the quoted value).
  BOOST_TEST(std::abs(v.lambda - printed) <= half_digit);
}

// data/brenner1961_lambda_table.csv: a 6-significant-digit table of the
// series and of the Cox-Brenner asymptote, computed independently.
BOOST_AUTO_TEST_CASE(printed_reference_table) {
  const auto csv = bouncekit::test::read_csv(kData + "/brenner1961_lambda_table.csv");
  BOOST_REQUIRE_EQUAL(csv.header.size(), 4u);
  BOOST_REQUIRE_GE(csv.rows.size(), 10u);
  for (const auto& row : csv.rows) {
    const double gap = std::stod(row[0]), lam = std::stod(row[2]), cox = std::stod(row[3]);
    BOOST_TEST_CONTEXT("gap/a = " << row[0]) {
      // The gap itself is printed to 6 digits (rounded by < 5e-6 relative): allow
      // the change of each function over that much on top of its own half unit.
      const double up = gap * (1 + 5e-6);
      const double dl = std::abs(brenner(up).lambda - brenner(gap).lambda);
      const double da = std::abs(brenner_asymptote(up) - brenner_asymptote(gap));
      BOOST_TEST(std::abs(brenner(gap).lambda - lam) <= half_unit(lam, 6) + dl);
      BOOST_TEST(std::abs(brenner(gap).asymptote - cox) <= half_unit(cox, 6) + da);
    }
  }
}

// data/brenner1961_lambda_mp40.csv: the series summed in 40-digit arithmetic.
// Issue requirement: relative error <= 1e-10 over 1e-8 <= gap <= 1e3.
BOOST_AUTO_TEST_CASE(mp40_reference_1e_minus_10) {
  const auto csv = bouncekit::test::read_csv(kData + "/brenner1961_lambda_mp40.csv");
  BOOST_REQUIRE(csv.header == (std::vector<std::string>{"gap_over_a", "lambda", "terms"}));
  BOOST_REQUIRE_GE(csv.rows.size(), 15u);
  double worst = 0.0, worst_gap = 0.0;
  int checked = 0;
  for (const auto& row : csv.rows) {
    const double gap = std::stod(row[0]), ref = std::stod(row[1]);  // ref: 20 exact digits, rounded to double
    if (gap < 1e-8 || gap > 1e3) continue;
    ++checked;
    const double e = rel_err(brenner(gap).lambda, ref);
    BOOST_TEST_CONTEXT("gap/a = " << row[0]) {
      BOOST_TEST(e <= 1e-10);  // the accuracy requirement
      // brenner_series is what brenner() calls for these gaps: the same value.
      BOOST_TEST(brenner_series(gap) == brenner(gap).lambda);
    }
    if (e > worst) worst = e, worst_gap = gap;
  }
  BOOST_TEST(checked >= 15);
  // Both ends of the required range are in the reference file.
  BOOST_TEST(std::stod(csv.rows.front()[0]) == 1e-8);
  BOOST_TEST(std::stod(csv.rows.back()[0]) == 1e3);
  BOOST_TEST_MESSAGE("Brenner series vs 40-digit reference: max relative error " << worst << " at gap/a " << worst_gap);
}

// Cox & Brenner lubrication limit a/h - ln(h/a)/5 + 0.97128: the difference
// to the series is O(h ln h), so it shrinks by ~10 ln h / ln(h/10) (5..10) per decade.
BOOST_AUTO_TEST_CASE(asymptote_small_gap_limit) {
  double previous = NAN;
  for (double h : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    BOOST_TEST_CONTEXT("gap/a = " << h) {
      const double d = std::abs(brenner_series(h) - brenner_asymptote(h));
      BOOST_TEST(brenner(h).asymptote == brenner_asymptote(h));
      // Observed d/(h |ln h|) falls from 0.12 to 0.055 over this range; a
      // bound of 0.15 fails if the difference were O(h^0) or O(ln h).
      BOOST_TEST(d <= 0.15 * h * std::abs(std::log(h)));
      if (!std::isnan(previous)) {
        // Per-decade shrink factor: O(h ln h) gives 5..10 here (observed 7.1..9.4);
        // [5, 12] leaves room for the O(h) term, and fails for O(h^2) (100) or O(1) (1).
        BOOST_TEST(previous / d >= 5.0);
        BOOST_TEST(previous / d <= 12.0);
      }
      previous = d;
    }
  }
}

// At the switch to the asymptote (gap < kAsymptoteBelow) the two must agree
// to the header's claim (1e-13 relative), so lambda has no visible jump.
BOOST_AUTO_TEST_CASE(asymptote_switch_is_continuous) {
  const double h = kAsymptoteBelow;
  const BrennerValue above = brenner(h), below = brenner(std::nextafter(h, 0.0));
  BOOST_TEST(above.terms > 0);
  BOOST_TEST(below.terms == 0);
  BOOST_TEST(below.lambda == below.asymptote);
  // Tolerance: the header's stated truncation error of the asymptote at the switch.
  BOOST_TEST(rel_err(below.lambda, above.lambda) <= 1e-13);
}

// Method of reflections: lambda = 1 + (9/8) x + (9/8 x)^2 + O(x^3), x = a/(a+gap).
// The far-field form keeps two terms, so (lambda - far)/(9x/8)^2 = 1 + O(x).
BOOST_AUTO_TEST_CASE(far_field_limit) {
  for (double h : {10.0, 30.0, 100.0, 300.0, 1000.0, 1e4}) {
    BOOST_TEST_CONTEXT("gap/a = " << h) {
      const double x = 1.0 / (1.0 + h), c = 9.0 / 8.0 * x;
      const double lam = brenner(h).lambda;
      BOOST_TEST(brenner_far_field(h) == 1.0 + c);  // the closed form itself
      const double ratio = (lam - brenner_far_field(h)) / (c * c);
      // The O(x) remainder: observed |ratio - 1| ~ 0.7 x; a bound of x fails
      // if the second-order term were missing or wrong by 10%.
      BOOST_TEST(std::abs(ratio - 1.0) <= x + 1e-16 / (c * c));  // + series round-off 1e-16 over c^2
    }
  }
}

// No NaN or inf anywhere in the accepted range, lambda > 1 and decreasing in gap.
BOOST_AUTO_TEST_CASE(finite_and_monotone_over_accepted_range) {
  const auto gaps = logspace(kMinGap, 1e6, 200);
  double previous = std::numeric_limits<double>::infinity();
  for (double g : gaps) {
    BOOST_TEST_CONTEXT("gap/a = " << g) {
      const BrennerValue v = brenner(g);
      BOOST_TEST(std::isfinite(v.lambda));
      BOOST_TEST(std::isfinite(v.asymptote));
      BOOST_TEST(v.lambda > 1.0);        // the wall always adds drag
      BOOST_TEST(v.lambda < previous);   // and less so farther away
      previous = v.lambda;
    }
  }
}

BOOST_DATA_TEST_CASE(rejects_gaps_outside_domain,
                     bdata::make({0.0, -1.0, 1e-15, 0.99e-14, std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}),
                     gap) {
  BOOST_CHECK_THROW(brenner(gap), bouncekit::InputError);
}

BOOST_AUTO_TEST_CASE(accepts_smallest_gap) {
  const BrennerValue v = brenner(kMinGap);
  // Closed form (the asymptote) to round-off: 1e14 + 0.2 ln(1e14) + 0.97128.
  BOOST_TEST(v.lambda == 1e14 + 0.2 * std::log(1e14) + 0.97128, boost::test_tools::tolerance(1e-15));
}

// ---------------------------------------------------------------------------
// The spline table. Its error is measured against the series, the reference
// already held to 1e-10 above (and in fact to ~1e-15).

namespace {
struct Sampled {
  std::vector<double> gap, lam;
};
const Sampled& series_samples() {
  static const Sampled s = [] {
    Sampled x;
    x.gap = logspace(BrennerTable::kLowest, BrennerTable::kHighest, 2000);
    for (double g : x.gap) x.lam.push_back(brenner(g).lambda);
    return x;
  }();
  return s;
}
double max_table_error(const BrennerTable& t, double* where = nullptr) {
  const Sampled& s = series_samples();
  double worst = 0.0;
  for (std::size_t i = 0; i < s.gap.size(); ++i) {
    const double e = rel_err(t.lambda(s.gap[i]), s.lam[i]);
    if (e > worst) {
      worst = e;
      if (where) *where = s.gap[i];
    }
  }
  return worst;
}
}  // namespace

BOOST_AUTO_TEST_CASE(table_value_error) {
  const BrennerTable& t = BrennerTable::instance();
  double where = 0.0;
  const double worst = max_table_error(t, &where);
  BOOST_TEST_MESSAGE("BrennerTable (40 nodes/decade) max relative error vs series over 2000 gaps in [1e-8, 1e3]: "
                     << worst << " at gap/a " << where);
  // Measured 1.45e-9 (at gap ~0.7). The bound leaves ~40% margin; with the
  // Delta s^4 error of a cubic spline, 34 nodes/decade instead of 40 would already fail.
  BOOST_TEST(worst <= 2e-9);
  // lambda() and lambda_and_slope() give the same value.
  double l = 0, dl = 0;
  t.lambda_and_slope(0.3, l, dl);
  BOOST_TEST(l == t.lambda(0.3));
}

// Fourth-order convergence of the cubic spline: halving the node spacing
// divides the error by ~16.
BOOST_AUTO_TEST_CASE(table_converges_fourth_order) {
  const BrennerTable coarse(20);
  const double e20 = max_table_error(coarse), e40 = max_table_error(BrennerTable::instance());
  BOOST_TEST_MESSAGE("BrennerTable max relative error: 20 nodes/decade " << e20 << ", 40 nodes/decade " << e40);
  // 2^4 = 16 for a smooth function; [10, 25] allows for where the maximum moves.
  BOOST_TEST(e20 / e40 >= 10.0);
  BOOST_TEST(e20 / e40 <= 25.0);
}

// d lambda/d gap from the table against a centred difference of the series.
BOOST_AUTO_TEST_CASE(table_slope_error) {
  const BrennerTable& t = BrennerTable::instance();
  double worst = 0.0, where = 0.0;
  for (double g : logspace(BrennerTable::kLowest, BrennerTable::kHighest, 400)) {
    double l = 0, dl = 0;
    t.lambda_and_slope(g, l, dl);
    // Step 1e-4 g: truncation (1e-4)^2 lambda'''/6 ~ 1e-8 relative at most,
    // round-off 1e-15/1e-4 ~ 1e-11: both well below the bound asserted.
    const double dg = 1e-4 * g;
    const double fd = (brenner(g + dg).lambda - brenner(g - dg).lambda) / (2.0 * dg);
    const double e = rel_err(dl, fd);
    if (e > worst) worst = e, where = g;
    BOOST_TEST(dl < 0.0);  // lambda decreases with the gap everywhere
  }
  BOOST_TEST_MESSAGE("BrennerTable slope max relative error vs centred difference: " << worst << " at gap/a " << where);
  // Measured 2.3e-7: the derivative of a cubic spline converges as Delta s^3;
  // the bound is twice the measurement.
  BOOST_TEST(worst <= 5e-7);
}

// Outside [kLowest, kHighest] the table falls back to the exact function.
BOOST_DATA_TEST_CASE(table_outside_range_is_exact, bdata::make({1e-12, 1e-9, 2e3, 1e5}), g) {
  const BrennerTable& t = BrennerTable::instance();
  double l = 0, dl = 0;
  t.lambda_and_slope(g, l, dl);
  BOOST_TEST(l == brenner(g).lambda);
  // Slope against closed forms. Below the table lambda is the asymptote itself,
  // so -1/g^2 - 0.2/g is its exact slope (1e-5 allows for any finite-difference
  // scheme the code may use). Above it, the far field's slope -(9/8)/(1+g)^2
  // omits the next reflection term (81/32)/(1+g)^3: 1.1e-3 relative at g = 2e3, so 3e-3.
  const double expected = g < 1.0 ? -1.0 / (g * g) - 0.2 / g : -9.0 / 8.0 / ((1 + g) * (1 + g));
  BOOST_TEST(rel_err(dl, expected) <= (g < 1.0 ? 1e-5 : 3e-3));
}
