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

// --------------------------------------------------------- axisymmetric ----

BOOST_AUTO_TEST_SUITE(axisymmetric)

BOOST_AUTO_TEST_CASE(closed_forms) {
  const double R = 0.8, zc = 0.25, whole = 2 * R * R * R / 3;  // per radian: 4/3 pi R^3 / (2 pi)
  // Tolerance 4 eps relative: a handful of roundings.
  BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, -5, 5, 0, 5), whole) <= 4 * kEps);
  BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, zc - R, zc + R, 0, R), whole) <= 4 * kEps);  // tangent cell
  BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, zc, 5, 0, 5), 0.5 * whole) <= 4 * kEps);     // hemispheres
  BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, -5, zc, 0, 5), 0.5 * whole) <= 4 * kEps);
  // An annulus inside the sphere: its own volume (z1 - z0)(r1^2 - r0^2)/2.
  BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, 0.1, 0.4, 0.2, 0.5), 0.3 * (0.25 - 0.04) / 2) <= 4 * kEps);
  // Spherical caps of height t from either end.
  for (double t : {0.001, 0.1, 0.5, 0.8, 1.2, 1.599}) {
    // 1e-14 relative, widened for thin caps (cancellation ~ eps R / t in both forms).
    const double tol = 1e-14 * std::max(1.0, R / std::min(t, 2 * R - t));
    BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, zc + R - t, 5, 0, 5), cap(R, t)) <= tol, "t = " << t);
    BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, -5, zc - R + t, 0, 5), cap(R, t)) <= tol, "t = " << t);
  }
  // The sphere outside a cylinder r0: ∫ (R^2 - Z^2 - r0^2)/2 dZ over |Z| < sqrt(R^2 - r0^2) = 2/3 (R^2 - r0^2)^(3/2).
  const double r0 = 0.3;
  BOOST_TEST(rel_err(sphere_annulus_volume(zc, R, -5, 5, r0, 5), 2.0 / 3.0 * std::pow(R * R - r0 * r0, 1.5)) <=
             1e-14);
  // Exact zeros: disjoint, tangent, degenerate.
  BOOST_TEST(sphere_annulus_volume(zc, R, zc + R, 9, 0, 1) == 0.0);
  BOOST_TEST(sphere_annulus_volume(zc, R, -9, 9, R, 2) == 0.0);
  BOOST_TEST(sphere_annulus_volume(zc, R, 0.1, 0.1, 0, 1) == 0.0);
  BOOST_CHECK_THROW(sphere_annulus_volume(zc, R, -1, 1, -0.1, 1), InputError);  // r < 0
  BOOST_CHECK_THROW(sphere_annulus_volume(zc, 0, -1, 1, 0, 1), InputError);
}

BOOST_AUTO_TEST_CASE(against_quadrature) {
  // 1000 random annular cells around a unit sphere: z corners in [-1.4, 1.4],
  // r0 in [0, 1.3], sides 1e-3 .. 2.8 (log-uniform); every fifth touches the axis.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> uz(-1.4, 1.4), ur(0, 1.3), lg(-3, std::log10(2.8));
  double worst = 0;
  int partial = 0;
  for (int k = 0; k < 1000; ++k) {
    const double wz = std::pow(10.0, lg(rng)), wr = std::pow(10.0, lg(rng));
    const double z0 = uz(rng), r0 = k % 5 == 0 ? 0.0 : ur(rng), z1 = z0 + wz, r1 = r0 + wr;
    double est = 0;
    const double q = annulus_quadrature(0, 1, z0, z1, r0, r1, &est);
    const double v = sphere_annulus_volume(0, 1, z0, z1, r0, r1), cell = wz * wr * (r0 + 0.5 * wr);
    if (v > 0 && v < cell) ++partial;
    const double scale = std::max(v, 1e-3 * cell);  // as in the planar test: slivers against the cell
    const double e = std::abs(v - q) / scale;
    BOOST_TEST_CONTEXT("cell [" << z0 << ", " << z1 << "] x [" << r0 << ", " << r1 << "]") {
      BOOST_TEST(e <= 1e-12 + est / scale);  // the brief's 1e-12, plus qagp's own error estimate
    }
    worst = std::max(worst, e);
  }
  BOOST_TEST_MESSAGE("axisymmetric vs qagp: worst error " << worst << " (relative), " << partial << " partial");
  BOOST_TEST(partial >= 300);
}

BOOST_AUTO_TEST_SUITE_END()

// ------------------------------------------------------- fields on grids ----

namespace {

struct Sums {
  double cell, xface, yface;
};

// Sum of phi dV at each location, with the checks every phi field must pass:
// phi in [0, 1]; phi = 0 away from the particle; phi = 1 when the control volume is inside.
Sums check_fields(const Grid& g, const Particle& p) {
  const VolumeFractions f = volume_fractions(g, p);
  auto check = [&](const auto& phi, Location where) {
    int outside_nonzero = 0, inside_not_one = 0, out_of_range = 0;
    for (int j = 0; j < phi.nj(); ++j)
      for (int i = 0; i < phi.ni(); ++i) {
        const double v = phi(i, j);
        if (!(v >= 0.0 && v <= 1.0)) ++out_of_range;
        const Box b = control_box(g, where, i, j);
        // Farthest and nearest points of the box from the centre.
        const double fx = std::max(std::abs(b.a0 - p.c1), std::abs(b.a1 - p.c1));
        const double fy = std::max(std::abs(b.b0 - p.c2), std::abs(b.b1 - p.c2));
        const double nx = std::max({0.0, b.a0 - p.c1, p.c1 - b.a1}), ny = std::max({0.0, b.b0 - p.c2, p.c2 - b.b1});
        if (nx * nx + ny * ny >= p.R * p.R && v != 0.0) ++outside_nonzero;
        // Inside: 1 to a few eps (the overlap and the volume are rounded separately).
        if (fx * fx + fy * fy < p.R * p.R && control_volume(g, where, i, j) > 0 && std::abs(v - 1.0) > 4 * kEps)
          ++inside_not_one;
      }
    BOOST_TEST(out_of_range == 0);
    BOOST_TEST(outside_nonzero == 0);
    BOOST_TEST(inside_not_one == 0);
    return moments(g, phi).volume;
  };
  return {check(f.cell, Location::cell), check(f.xface, Location::xface), check(f.yface, Location::yface)};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fields)

BOOST_AUTO_TEST_CASE(planar_sums_to_pi_r2) {
  const Particle p{0.13, -0.27, 0.7};
  const double exact = pi * p.R * p.R;
  const Grid uniform(make_axis(-2, {{4.0, 40, 1.0}}), make_axis(-1.5, {{3.0, 30, 1.0}}), Geometry::planar);
  const Grid stretched(make_refined_axis(-2, 2, 0.1, 0.6, 0.02, 0.2, 1.1),
                       make_axis(-1.5, {{1.0, 12, 0.85}, {1.0, 25, 1.0}, {1.0, 12, 1.15}}), Geometry::planar);
  for (const Grid* g : {&uniform, &stretched}) {
    const Sums s = check_fields(*g, p);
    // Round-off of ~ 1e3 terms of O(h^2): 1e-13 relative leaves margin over ~ sqrt(n) eps.
    BOOST_TEST(rel_err(s.cell, exact) <= 1e-13);
    BOOST_TEST(rel_err(s.xface, exact) <= 1e-13);
    BOOST_TEST(rel_err(s.yface, exact) <= 1e-13);
    BOOST_TEST_MESSAGE("planar grid " << g->nx() << "x" << g->ny() << ": sum phi dV - pi R^2 = "
                                      << s.cell - exact << ", " << s.xface - exact << ", " << s.yface - exact);
    // The centroid from phi at the p-cells: second order in h, so 1e-3 on these grids.
    const DiscreteMoments m = moments(*g, cell_fractions(*g, p));
    BOOST_TEST(std::abs(m.m1 / m.volume - p.c1) <= 1e-3);
    BOOST_TEST(std::abs(m.m2 / m.volume - p.c2) <= 1e-3);
  }
}

BOOST_AUTO_TEST_CASE(axisymmetric_sums_to_two_thirds_r3) {
  const Particle p{0.11, 0.0, 0.8};
  const double exact = 2 * p.R * p.R * p.R / 3;  // per radian
  const Grid uniform(make_axis(-2, {{4.0, 40, 1.0}}), make_axis(0, {{1.5, 15, 1.0}}), Geometry::axisymmetric);
  const Grid stretched(make_refined_axis(-2, 2, -0.6, 0.4, 0.01, 0.2, 1.1),
                       make_axis(0, {{0.5, 20, 1.0}, {1.0, 15, 1.12}}), Geometry::axisymmetric);
  for (const Grid* g : {&uniform, &stretched}) {
    const Sums s = check_fields(*g, p);
    BOOST_TEST(rel_err(s.cell, exact) <= 1e-13);  // round-off of ~ 1e3 terms, as in the planar case
    BOOST_TEST(rel_err(s.xface, exact) <= 1e-13);
    BOOST_TEST(rel_err(s.yface, exact) <= 1e-13);
    BOOST_TEST_MESSAGE("axisymmetric grid " << g->nx() << "x" << g->ny() << ": sum phi dV - 2R^3/3 = "
                                            << s.cell - exact << ", " << s.xface - exact << ", " << s.yface - exact);
    const DiscreteMoments m = moments(*g, cell_fractions(*g, p));
    BOOST_TEST(std::abs(m.m1 / m.volume - p.c1) <= 1e-3);  // second order in h
  }
  BOOST_CHECK_THROW(cell_fractions(uniform, Particle{0.0, 0.1, 0.5}), InputError);  // off the axis
}

BOOST_AUTO_TEST_CASE(mirror_symmetry) {
  // A disc at the centre of a grid that mirrors exactly: phi mirrors (1e-15
  // absolute: the same area computed from mirrored inputs, summed in another order).
  const Grid g(symmetric_axis(1.0, 17), symmetric_axis(1.0, 12), Geometry::planar);
  const Particle p{0.0, 0.0, 0.63};
  const VolumeFractions f = volume_fractions(g, p);
  double worst = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      worst = std::max({worst, std::abs(f.cell(i, j) - f.cell(g.nx() - 1 - i, j)),
                        std::abs(f.cell(i, j) - f.cell(i, g.ny() - 1 - j))});
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) worst = std::max(worst, std::abs(f.xface(i, j) - f.xface(g.nx() - i, j)));
  for (int j = 0; j <= g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) worst = std::max(worst, std::abs(f.yface(i, j) - f.yface(i, g.ny() - j)));
  BOOST_TEST(worst <= 1e-15);
}

BOOST_AUTO_TEST_CASE(only_the_bounding_box_is_visited) {
  // A particle partly outside the domain: phi sums to its part inside (the
  // half disc beyond x = 0 is cut off), and a particle wholly outside gives 0.
  const Grid g(make_axis(0, {{2.0, 20, 1.0}}), make_axis(0, {{2.0, 20, 1.0}}), Geometry::planar);
  const double half = 0.5 * pi * 0.3 * 0.3;
  BOOST_TEST(rel_err(moments(g, cell_fractions(g, Particle{0.0, 1.0, 0.3})).volume, half) <= 1e-13);
  BOOST_TEST(moments(g, cell_fractions(g, Particle{5.0, 5.0, 0.3})).volume == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------- grid ----

BOOST_AUTO_TEST_SUITE(grid)

BOOST_AUTO_TEST_CASE(make_axis_segments) {
  const Axis a = make_axis(0.3, {{1.0, 7, 1.0}, {2.5, 11, 1.1}, {0.7, 5, 0.8}});
  BOOST_REQUIRE_EQUAL(a.cells(), 23);
  // Segment ends exactly where they were asked for (bitwise: the builder sets them).
  BOOST_TEST(a.face[0] == 0.3);
  BOOST_TEST(a.face[7] == 0.3 + 1.0);
  BOOST_TEST(a.face[18] == (0.3 + 1.0) + 2.5);
  BOOST_TEST(a.face[23] == ((0.3 + 1.0) + 2.5) + 0.7);
  // Uniform and stretched: ratios of widths to 1e-12 (differences of faces O(1) apart, widths O(0.1)).
  for (int i = 1; i < 7; ++i) BOOST_TEST(std::abs(a.width(i) / a.width(i - 1) - 1.0) <= 1e-12);
  for (int i = 8; i < 18; ++i) BOOST_TEST(std::abs(a.width(i) / a.width(i - 1) - 1.1) <= 1e-12);
  for (int i = 19; i < 23; ++i) BOOST_TEST(std::abs(a.width(i) / a.width(i - 1) - 0.8) <= 1e-12);
  BOOST_CHECK_THROW(make_axis(0, {{1.0, 0, 1.0}}), InputError);
  BOOST_CHECK_THROW(make_axis(0, {{-1.0, 3, 1.0}}), InputError);
}

BOOST_AUTO_TEST_CASE(make_refined_axis_band_and_growth) {
  struct Case {
    double lo, hi, focus, band, fine, coarse, growth;
    double worst = 0;  // the best neighbour ratio achievable when it must exceed growth
  };
  for (const Case c : {Case{0, 10, 3.0, 1.0, 0.01, 0.5, 1.1}, Case{-1, 1, 0.0, 0.2, 0.005, 0.05, 1.05},
                       Case{0, 1, 0.95, 0.08, 0.004, 0.1, 1.2}, Case{0, 1, 0.0, 0.1, 0.01, 0.1, 1.15},
                       Case{0, 2, 1.0, 0.0, 0.01, 0.2, 1.1},
                       // A side of 0.006 next to 0.004 band cells cannot obey growth 1.2: one cell
                       // (ratio 1.5) or two (0.003 each, ratio 4/3); the least bad must be chosen.
                       Case{0, 1, 0.95, 0.088, 0.004, 0.1, 1.2, 4.0 / 3.0},
                       // the paper's sphere-wall grid along the axis: 0.001 cells at the contact, 4 long
                       Case{0, 4, 0.0, 0.01, 0.001, 0.04, 1.05}}) {
    BOOST_TEST_CONTEXT("focus " << c.focus << " band " << c.band << " in [" << c.lo << ", " << c.hi << "]") {
      const Axis a = make_refined_axis(c.lo, c.hi, c.focus, c.band, c.fine, c.coarse, c.growth);
      BOOST_TEST(a.face.front() == c.lo);  // exact
      BOOST_TEST(a.face.back() == c.hi);
      // Cells of width `fine` in the band (these bands are whole multiples of fine): 1e-9 relative
      // (round-off of faces O(1) apart).
      int in_band = 0;
      for (int i = 0; i < a.cells(); ++i)
        if (a.face[i] >= c.focus - 0.5 * c.band - 1e-12 && a.face[i + 1] <= c.focus + 0.5 * c.band + 1e-12) {
          ++in_band;
          BOOST_TEST(std::abs(a.width(i) / c.fine - 1.0) <= 1e-9);
        }
      const double band_in = std::min(c.hi, c.focus + 0.5 * c.band) - std::max(c.lo, c.focus - 0.5 * c.band);
      BOOST_TEST(in_band == int(std::lround(band_in / c.fine)));
      // Neighbours grow by at most `growth` (1e-9: round-off of the final rescale).
      BOOST_TEST(a.max_ratio() <= std::max(c.growth, c.worst) * (1 + 1e-9));
      BOOST_TEST(a.max_ratio() > 1.0);  // the stretching is really there
      for (int i = 0; i < a.cells(); ++i) BOOST_TEST(a.width(i) <= c.coarse * (1 + 1e-9));
    }
  }
}

BOOST_AUTO_TEST_CASE(volumes) {
  const Axis z = make_refined_axis(-1, 2, 0.5, 0.2, 0.01, 0.1, 1.1), r = make_axis(0, {{0.4, 10, 1.0}, {0.8, 12, 1.1}});
  const Grid planar(z, r, Geometry::planar), axi(z, r, Geometry::axisymmetric);
  const double L = 3.0, H = r.hi();
  // Sums to round-off of ~ 1e3 positive terms: 1e-13 relative.
  for (const Grid* g : {&planar, &axi}) {
    const bool is_axi = g == &axi;
    const double total = is_axi ? 0.5 * H * H * L : H * L;  // per radian in axisymmetric runs
    double sc = 0, su = 0, sv_exact = 0;
    for (int j = 0; j < g->ny(); ++j) {
      double row = 0, row_u = 0;
      for (int i = 0; i < g->nx(); ++i) row += g->cell_volume(i, j);
      for (int i = 0; i <= g->nx(); ++i) row_u += g->u_volume(i, j);
      BOOST_TEST(rel_err(row_u, row) <= 1e-13);  // the u-cells tile each row
      sc += row;
      su += row_u;
    }
    for (int j = 0; j <= g->ny(); ++j)
      for (int i = 0; i < g->nx(); ++i) {
        sv_exact += control_volume(*g, Location::yface, i, j);
        // Grid::v_volume is the exact integral of m(r) dr dz over the v-cell, in both geometries.
        BOOST_TEST(rel_err(g->v_volume(i, j), control_volume(*g, Location::yface, i, j)) <= 4 * kEps);
      }
    BOOST_TEST(rel_err(sc, total) <= 1e-13);
    BOOST_TEST(rel_err(su, total) <= 1e-13);
    BOOST_TEST(rel_err(sv_exact, total) <= 1e-13);
  }
  BOOST_CHECK_THROW(Grid(z, make_axis(0.1, {{1.0, 10, 1.0}}), Geometry::axisymmetric), InputError);
  BOOST_CHECK_NO_THROW(Grid(z, make_axis(0.1, {{1.0, 10, 1.0}}), Geometry::planar));
}

BOOST_AUTO_TEST_SUITE_END()
