// Brenner's bispherical series (paper eq 5.6) summed without overflow or
// cancellation, and the spline table the ODE right-hand side uses.
#include "bouncekit/reduced/brenner.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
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
      // (A faster form from one exponential changed lambda in its last bits, and
      // with it the end state of the round-off-sensitive exp-tencate-e3: kept as it was.)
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

// One interval of the spline: q = y + d (b + d (c + d e)), d = s - s_lo, as GSL's
// cspline_eval forms it (coeff_calc: b = dy/dx - dx (c_hi + 2 c)/3, e = (c_hi - c)/(3 dx)).
struct Piece {
  double s_lo, y, b, c, e;
};

struct BrennerTable::Impl {
  std::vector<double> s;  // the nodes, as GSL holds them
  std::vector<Piece> pieces;
  double s0 = 0, inv_ds = 0;

  explicit Impl(int nodes_per_decade);
  // The interval GSL's binary search picks: s[i] <= x < s[i+1] (the last one up to its end).
  std::size_t interval(double x) const {
    const std::size_t last = pieces.size() - 1;
    const double f = (x - s0) * inv_ds;
    std::size_t i = f <= 0.0 ? 0 : std::min(last, std::size_t(f));
    while (i > 0 && s[i] > x) --i;
    while (i < last && s[i + 1] <= x) ++i;
    return i;
  }
};

BrennerTable::Impl::Impl(int nodes_per_decade) {
  const double lo = std::log(kLowest) - 2.0 * std::log(10.0);
  const double hi = std::log(kHighest) + 2.0 * std::log(10.0);
  const int n = int(std::ceil((hi - lo) / std::log(10.0) * nodes_per_decade)) + 1;
  std::vector<double> s(n), q(n);
  for (int i = 0; i < n; ++i) s[i] = lo + (hi - lo) * double(i) / double(n - 1);
  // The series dominates a short run's cost (0.3 s on one core: 1e5 terms at
  // the smallest gaps), so the nodes are shared out between the cores, every
  // T-th to each thread (the cost falls with the gap). Each node is the same
  // computation whichever thread does it.
  const int T = int(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  std::vector<std::exception_ptr> failed(T);
  auto nodes = [&](int first) {
    try {
      for (int i = first; i < n; i += T) {
        const double g = std::exp(s[i]);
        q[i] = brenner(g).lambda * g / (1.0 + g);
      }
    } catch (...) {
      failed[first] = std::current_exception();
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int k = 1; k < T; ++k) pool.emplace_back(nodes, k);
    nodes(0);
  }
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
  const gsl::Spline spline(s, q);
  // GSL's c_i (half the second derivative at node i; 0 at both ends of a natural spline).
  std::vector<double> c(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) c[i] = 0.5 * spline.second_derivative(s[i]);
  pieces.resize(n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    const double dx = s[i + 1] - s[i], dy = q[i + 1] - q[i];
    pieces[i] = {s[i], q[i], (dy / dx) - dx * (c[i + 1] + 2.0 * c[i]) / 3.0, c[i], (c[i + 1] - c[i]) / (3.0 * dx)};
  }
  s0 = s[0];
  inv_ds = double(n - 1) / (s[n - 1] - s[0]);
  this->s = std::move(s);
}

BrennerTable::BrennerTable(int nodes_per_decade) : impl_(new Impl(nodes_per_decade)) {}

BrennerTable::~BrennerTable() = default;

const BrennerTable& BrennerTable::instance() {
  static const BrennerTable table;
  return table;
}

void BrennerTable::lambda_and_slope(double gap, double& lam, double& dlam) const {
  if (!(gap >= kLowest && gap <= kHighest)) return lambda_and_slope(gap, NAN, lam, dlam);
  lambda_and_slope(gap, std::log(gap), lam, dlam);
}

void BrennerTable::lambda_and_slope(double gap, double s, double& lam, double& dlam) const {
  if (!(gap >= kLowest && gap <= kHighest)) {
    // Outside the table: exact and cheap there (asymptote below, few terms above).
    const double dg = 1e-6 * gap;
    lam = brenner(gap).lambda;
    dlam = (brenner(gap + dg).lambda - brenner(gap - dg).lambda) / (2.0 * dg);
    return;
  }
  const Piece& p = impl_->pieces[impl_->interval(s)];
  const double d = s - p.s_lo;
  const double q = p.y + d * (p.b + d * (p.c + d * p.e)), dq_ds = p.b + d * (2.0 * p.c + 3.0 * p.e * d);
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
