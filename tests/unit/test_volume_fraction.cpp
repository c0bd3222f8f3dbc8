// Exact volume fractions (cfd/volume_fraction.hpp, paper §3 eqs 3.3-3.7) and
// the staggered grid they are built on (cfd/grid.hpp): closed forms (whole
// disc and sphere, rectangle inside, half-plane cuts, caps, corners), GSL
// quadrature of the chord function for random rectangles and annuli, sums of
// phi dV over whole grids, symmetry, and the grid builders' promises.
#define BOOST_TEST_MODULE volume_fraction
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/volume_fraction.hpp"
#include "bouncekit/error.hpp"
#include "test_support.hpp"

using namespace bouncekit::cfd;
using bouncekit::InputError;
using bouncekit::test::rel_err;
using std::numbers::pi;

namespace {

constexpr double kEps = 2.220446049250313e-16;

// Circular segment beyond a chord at distance d from the centre (|d| <= R).
double segment(double R, double d) { return R * R * std::acos(d / R) - d * std::sqrt(R * R - d * d); }
// Spherical cap of height t, per radian (pi t^2 (3R - t) / 3 over 2 pi).
double cap(double R, double t) { return t * t * (3 * R - t) / 6.0; }

// Adaptive GSL quadrature (qagp: bisection + epsilon extrapolation, which also
// copes with the sqrt end singularities) of f over [a, b], to 1.2e-14 relative (GSL's floor is 50 eps).
// `kinks` are where f has a kink (the chord crossing the rectangle's sides),
// given to qagp as break points.
double quad(const std::function<double(double)>& f, double a, double b, std::vector<double> kinks,
            double* err_est = nullptr) {
  if (!(b > a)) return 0.0;
  std::vector<double> pts{a};
  std::sort(kinks.begin(), kinks.end());
  for (double k : kinks)
    if (k > pts.back() && k < b) pts.push_back(k);
  pts.push_back(b);
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(2000);
  gsl_function F;
  F.function = [](double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); };
  F.params = const_cast<std::function<double(double)>*>(&f);
  double r = 0, e = 0;
  gsl_set_error_handler_off();
  const int status = gsl_integration_qagp(&F, pts.data(), pts.size(), 0.0, 1.2e-14, 2000, w, &r, &e);
  gsl_integration_workspace_free(w);
  // Round-off may stop qagp short of 1e-14 (GSL_EROUND); its error estimate is then used.
  BOOST_REQUIRE_MESSAGE(status == GSL_SUCCESS || status == GSL_EROUND, "qagp: " << gsl_strerror(status));
  if (err_est) *err_est = e;
  return r;
}

// The clipped chord, written directly from its definition (no breakpoints).
double chord_quadrature(double cx, double cy, double R, double x0, double x1, double y0, double y1, double* e) {
  auto f = [&](double x) {
    const double u = x - cx, s = std::sqrt(std::max(0.0, R * R - u * u));
    const double hi = std::clamp(cy + s, y0, y1), lo = std::clamp(cy - s, y0, y1);
    return hi - lo;
  };
  std::vector<double> kinks;
  for (double y : {y0, y1})
    if (std::abs(y - cy) < R) {
      const double t = std::sqrt(R * R - (y - cy) * (y - cy));
      kinks.push_back(cx - t);
      kinks.push_back(cx + t);
    }
  return quad(f, std::max(x0, cx - R), std::min(x1, cx + R), kinks, e);
}

double annulus_quadrature(double zc, double R, double z0, double z1, double r0, double r1, double* e) {
  auto f = [&](double z) {
    const double u = z - zc, s = std::sqrt(std::max(0.0, R * R - u * u));
    const double top = std::min(r1, s);
    return top > r0 ? 0.5 * (top * top - r0 * r0) : 0.0;
  };
  std::vector<double> kinks;
  for (double r : {r0, r1})
    if (r < R) {
      const double t = std::sqrt(R * R - r * r);
      kinks.push_back(zc - t);
      kinks.push_back(zc + t);
    }
  return quad(f, std::max(z0, zc - R), std::min(z1, zc + R), kinks, e);
}

Axis symmetric_axis(double half, int n) {  // faces mirror exactly about 0
  std::vector<double> f(n + 1);
  for (int k = 0; k <= n; ++k) f[k] = half * (2.0 * k - n) / n;
  for (int k = 0; k <= n / 2; ++k) f[n - k] = -f[k];
  if (n % 2 == 0) f[n / 2] = 0.0;
  return Axis::from_faces(f);
}

}  // namespace

// ---------------------------------------------------------------- planar ----

BOOST_AUTO_TEST_SUITE(planar)

BOOST_AUTO_TEST_CASE(closed_forms) {
  const double R = 0.7, cx = 0.3, cy = -0.2;
  // Tolerance 4 eps relative: a handful of roundings (scaling, atan2, the final R^2).
  // Whole disc inside a rectangle, and inside by a tangent rectangle.
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -5, 5, -5, 5), pi * R * R) <= 4 * kEps);
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, cx - R, cx + R, cy - R, cy + R), pi * R * R) <= 4 * kEps);
  // Rectangle inside the disc: its own area.
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, 0.1, 0.5, -0.4, 0.1), 0.4 * 0.5) <= 4 * kEps);
  // Half discs through the centre, on all four sides.
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, cx, 9, -9, 9), 0.5 * pi * R * R) <= 4 * kEps);
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -9, cx, -9, 9), 0.5 * pi * R * R) <= 4 * kEps);
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -9, 9, cy, 9), 0.5 * pi * R * R) <= 4 * kEps);
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -9, 9, -9, cy), 0.5 * pi * R * R) <= 4 * kEps);
  // Quarter disc at a corner through the centre.
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, cx, 9, cy, 9), 0.25 * pi * R * R) <= 4 * kEps);
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -9, cx, -9, cy), 0.25 * pi * R * R) <= 4 * kEps);
  // Circular segments cut by a half plane at distance d, from x and from y, both sides.
  for (double d : {-0.69, -0.5, -0.1, 0.0, 0.2, 0.45, 0.65, 0.699}) {
    BOOST_TEST_CONTEXT("d = " << d) {
      const double seg = segment(R, d);
      // Tolerance 1e-14 relative: the closed form itself loses digits for thin
      // segments (a difference of O(R^2) terms, relative error ~ eps R / (R - d)).
      const double tol = 1e-14 * R / (R - std::abs(d));
      BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, cx + d, 3, -3, 3), seg) <= tol);
      BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -3, cx - d, -3, 3), seg) <= tol);
      BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -3, 3, cy + d, 3), seg) <= tol);
      BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -3, 3, -3, cy - d), seg) <= tol);
    }
  }
  // A slab between two chords: whole disc minus the two segments.
  BOOST_TEST(rel_err(disc_rectangle_area(cx, cy, R, -3, 3, cy - 0.3, cy + 0.5),
                     pi * R * R - segment(R, 0.3) - segment(R, 0.5)) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(no_overlap_tangency_degenerate) {
  // Exactly 0 (no round-off allowed): disjoint, tangent from outside, zero-width.
  BOOST_TEST(disc_rectangle_area(0, 0, 1, 1, 2, -1, 1) == 0.0);   // tangent at x = 1
  BOOST_TEST(disc_rectangle_area(0, 0, 1, -1, 1, 1, 3) == 0.0);   // tangent at y = 1
  BOOST_TEST(disc_rectangle_area(0, 0, 1, 0.8, 2, 0.8, 2) == 0.0);  // corner outside the disc (0.8^2 * 2 > 1)
  BOOST_TEST(disc_rectangle_area(0, 0, 1, 0.3, 0.3, -1, 1) == 0.0);
  BOOST_TEST(disc_rectangle_area(0, 0, 1, -1, 1, 0.2, 0.2) == 0.0);
  BOOST_TEST(disc_rectangle_area(0, 0, 1, 5, 6, 5, 6) == 0.0);
  BOOST_CHECK_THROW(disc_rectangle_area(0, 0, 0, -1, 1, -1, 1), InputError);
  BOOST_CHECK_THROW(disc_rectangle_area(0, 0, 1, 1, -1, -1, 1), InputError);
  BOOST_CHECK_THROW(disc_rectangle_area(0, 0, 1, -1, 1, 0, NAN), InputError);
}

BOOST_AUTO_TEST_CASE(scale_invariance_huge_and_tiny) {
  // A(lambda * everything) = lambda^2 A: the function works in units of R, so
  // only the scaling roundings differ (tolerance 8 eps relative).
  const double a1 = disc_rectangle_area(0.1, 0.2, 1.0, -0.3, 0.9, 0.5, 1.4);
  for (double lam : {1e-150, 1e-8, 1e8, 1e150}) {
    const double a = disc_rectangle_area(0.1 * lam, 0.2 * lam, lam, -0.3 * lam, 0.9 * lam, 0.5 * lam, 1.4 * lam);
    BOOST_TEST(rel_err(a / (lam * lam), a1) <= 8 * kEps, "lambda = " << lam);
  }
  // A cell 1e-9 of R inside the disc: its area to round-off (no cancellation).
  BOOST_TEST(rel_err(disc_rectangle_area(0, 0, 1, 0.5, 0.5 + 1e-9, 0.1, 0.1 + 1e-9), 1e-18) <= 1e-6);
  // A huge rectangle around a tiny disc.
  BOOST_TEST(rel_err(disc_rectangle_area(3, 4, 1e-6, -1e6, 1e6, -1e6, 1e6), pi * 1e-12) <= 4 * kEps);
}

BOOST_AUTO_TEST_CASE(symmetry) {
  // Mirror in x, mirror in y, swap of x and y: the same area to a few eps
  // (the pieces are summed in a different order).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const double a = disc_rectangle_area(0, 0, 1, x0, x1, y0, y1);
    const double scale = std::max(a, 1e-3 * (x1 - x0) * (y1 - y0));
    worst = std::max({worst, std::abs(disc_rectangle_area(0, 0, 1, -x1, -x0, y0, y1) - a) / scale,
                      std::abs(disc_rectangle_area(0, 0, 1, x0, x1, -y1, -y0) - a) / scale,
                      std::abs(disc_rectangle_area(0, 0, 1, y0, y1, x0, x1) - a) / scale});
  }
  BOOST_TEST_MESSAGE("planar symmetry: worst difference " << worst << " (relative)");
  BOOST_TEST(worst <= 1e-13);  // round-off of a sum of O(1) pieces, with margin
}

BOOST_AUTO_TEST_CASE(against_quadrature) {
  // 1000 random rectangles around a unit disc: corners in [-1.4, 1.4], sides
  // from 1e-3 to 2.8 (log-uniform), so every kind of partial overlap occurs.
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1.4, 1.4), lg(-3, std::log10(2.8));
  double worst = 0;
  int partial = 0;
  for (int k = 0; k < 1000; ++k) {
    const double wx = std::pow(10.0, lg(rng)), wy = std::pow(10.0, lg(rng));
    const double x0 = u(rng), y0 = u(rng), x1 = x0 + wx, y1 = y0 + wy;
    double est = 0;
    const double q = chord_quadrature(0, 0, 1, x0, x1, y0, y1, &est);
    const double a = disc_rectangle_area(0, 0, 1, x0, x1, y0, y1);
    if (a > 0 && a < wx * wy) ++partial;
    // Error measured relative to the overlap or, for slivers whose own digits
    // are lost to cancellation (see the header), to 1e-3 of the rectangle.
    const double scale = std::max(a, 1e-3 * wx * wy);
    const double e = std::abs(a - q) / scale;
    BOOST_TEST_CONTEXT("rectangle [" << x0 << ", " << x1 << "] x [" << y0 << ", " << y1 << "]") {
      // 1e-12: the brief's target; qagp' own error estimate is added so that a
      // quadrature that stopped short cannot fail the exact value.
      BOOST_TEST(e <= 1e-12 + est / scale);
    }
    worst = std::max(worst, e);
  }
  BOOST_TEST_MESSAGE("planar vs qagp: worst error " << worst << " (relative), " << partial << " partial overlaps");
  BOOST_TEST(partial >= 300);  // the sample really exercises the cut cases
}

BOOST_AUTO_TEST_SUITE_END()
