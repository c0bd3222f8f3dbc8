// Brenner's bispherical series (paper eq 5.6) summed without overflow or
// cancellation, and the spline table the ODE right-hand side uses.
#include "bouncekit/reduced/brenner.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/gsl.hpp"

namespace bouncekit::reduced {
namespace {

// sinh(x) - x without cancellation (x >= 0, modest size).
double sinh_minus_x(double x) {
  if (x < 1.0) {
    // x^3/3! + x^5/5! + ...; at x < 1 the terms fall by x^2/((2m)(2m+1)) each.
    const double x2 = x * x;
    double term = x * x2 / 6.0, sum = 0.0;
    for (int m = 2; term > 1e-18 * sum || sum == 0.0; ++m) {
      sum += term;
      term *= x2 / double((2 * m) * (2 * m + 1));
      if (m > 30) break;
    }
    return sum;
  }
  return std::sinh(x) - x;
}

// Neumaier's compensated sum: 1e5 positive terms must not lose digits.
struct CompensatedSum {
  double sum = 0.0, c = 0.0;
  void add(double x) {
    const double t = sum + x;
    c += (std::abs(sum) >= std::abs(x)) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + c; }
};

}  // namespace

double brenner_asymptote(double gap) { return 1.0 / gap - 0.2 * std::log(gap) + 0.97128; }

double brenner_far_field(double gap) { return 1.0 + 9.0 / 8.0 / (1.0 + gap); }

double brenner_series(double gap, std::int64_t* terms_out) {
  // cosh(alpha) = 1 + gap, formed so that small gaps keep their digits:
  // sinh(alpha) = sqrt(gap (2 + gap)), alpha = log1p(gap + sinh(alpha)).
  const double sh = std::sqrt(gap * (2.0 + gap));
  const double alpha = std::log1p(gap + sh);
  const double sh2 = 2.0 * sh * (1.0 + gap);  // sinh(2 alpha)
  const double sh_sq = sh * sh;

  // With k = 2n+1 the bracket of eq 5.6 is N/D - 1 = (N - D)/D, where
  //   N - D = 2 (1 - e^{-k alpha}) + k sinh(2 alpha) + k^2 sinh^2(alpha)   (all terms >= 0)
  //   D     = 4 sinh^2(k alpha/2) - k^2 sinh^2(alpha) = P Q,
  //   P = 2 sinh(k alpha/2) - k sinh(alpha),  Q = 2 sinh(k alpha/2) + k sinh(alpha).
  // P cancels at small alpha, so it is formed as 2 f(k alpha/2) - k f(alpha),
  // f(x) = sinh x - x. Where k alpha is large, numerator and denominator are
  // scaled by e^{-k alpha} so nothing overflows.
  const double f_alpha = sinh_minus_x(alpha);
  CompensatedSum sum;
  std::int64_t n = 1;
  const double decay = std::exp(-2.0 * alpha);  // ratio of successive terms once k alpha >> 1
  for (;; ++n) {
    const double k = double(2 * n + 1);
    const double ka = k * alpha;
    double bracket;
    if (ka < 40.0) {
      const double em = -std::expm1(-ka);  // 1 - e^{-k alpha}
      const double num = 2.0 * em + k * sh2 + k * k * sh_sq;
      const double P = 2.0 * sinh_minus_x(0.5 * ka) - k * f_alpha;
      const double Q = 2.0 * std::sinh(0.5 * ka) + k * sh;
      bracket = num / (P * Q);
    } else {
      const double e = std::exp(-ka), eh = std::exp(-0.5 * ka);
      const double num = 2.0 * (1.0 - e) * e + (k * sh2 + k * k * sh_sq) * e;
      const double P = (1.0 - e) - k * sh * eh;
      const double Q = (1.0 - e) + k * sh * eh;
      bracket = num / (P * Q);
    }
    const double nn = double(n);
    const double term = nn * (nn + 1.0) / ((2.0 * nn - 1.0) * (2.0 * nn + 3.0)) * bracket;
    sum.add(term);
    // Past k alpha ~ 2 the terms fall geometrically (ratio -> e^{-2 alpha});
    // stop when the geometric tail bound is below 1e-17 of the sum.
    if (ka > 2.0 && term < 1e-17 * sum.value() * (1.0 - decay)) break;
    if (n > 400'000'000) throw NumericalError("Brenner series did not converge at gap/a = " + fmt_g(gap));
  }
  if (terms_out) *terms_out = n;
  return 4.0 / 3.0 * sh * sum.value();
}

BrennerValue brenner(double gap) {
  if (!std::isfinite(gap) || gap < kMinGap)
    throw InputError("gap/a = " + fmt_g(gap) + " outside accepted range [1e-14, inf)");
  const double asym = brenner_asymptote(gap);
  if (gap < kAsymptoteBelow) return {asym, asym, 0};
  std::int64_t terms = 0;
  const double lam = brenner_series(gap, &terms);
  return {lam, asym, terms};
}

// ---------------------------------------------------------------------------
// Table: q(s) = lambda * gap / (1 + gap) against s = ln gap, a GSL natural
// cubic spline on a uniform grid in s that extends two decades beyond
// [kLowest, kHighest], so the natural end conditions stay away from the range
// in use. Its accuracy is measured in tests/unit/test_brenner.cpp.

struct BrennerTable::Impl {
  gsl::Spline q;
};

namespace {
gsl::Spline build_q_spline(int nodes_per_decade) {
  const double lo = std::log(BrennerTable::kLowest) - 2.0 * std::log(10.0);
  const double hi = std::log(BrennerTable::kHighest) + 2.0 * std::log(10.0);
  const int n = int(std::ceil((hi - lo) / std::log(10.0) * nodes_per_decade)) + 1;
  std::vector<double> s(n), q(n);
  for (int i = 0; i < n; ++i) {
    s[i] = lo + (hi - lo) * double(i) / double(n - 1);
    const double g = std::exp(s[i]);
    q[i] = brenner(g).lambda * g / (1.0 + g);
  }
  return gsl::Spline(s, q);
}
}  // namespace

BrennerTable::BrennerTable(int nodes_per_decade) : impl_(new Impl{build_q_spline(nodes_per_decade)}) {}

BrennerTable::~BrennerTable() = default;

const BrennerTable& BrennerTable::instance() {
  static const BrennerTable table;
  return table;
}

void BrennerTable::lambda_and_slope(double gap, double& lam, double& dlam) const {
  if (!(gap >= kLowest && gap <= kHighest)) {
    // Outside the table: exact and cheap there (asymptote below, few terms above).
    const double dg = 1e-6 * gap;
    lam = brenner(gap).lambda;
    dlam = (brenner(gap + dg).lambda - brenner(gap - dg).lambda) / (2.0 * dg);
    return;
  }
  const double s = std::log(gap);
  const double q = impl_->q(s), dq_ds = impl_->q.derivative(s);
  // lambda = q (1 + g)/g;  d lambda/dg = (q'(s) (1 + g) - q) / g^2.
  const double inv_g = 1.0 / gap;
  lam = q * (1.0 + gap) * inv_g;
  dlam = (dq_ds * (1.0 + gap) - q) * inv_g * inv_g;
}

double BrennerTable::lambda(double gap) const {
  double l, dl;
  lambda_and_slope(gap, l, dl);
  return l;
}

}  // namespace bouncekit::reduced
