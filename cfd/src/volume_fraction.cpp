#include "bouncekit/cfd/volume_fraction.hpp"

#include <algorithm>
#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::cfd {

namespace {

// sqrt(1 - u^2) for |u| <= 1, factored so that it stays accurate near |u| = 1.
double unit_chord(double u) { return std::sqrt(std::max(0.0, (1.0 - u) * (1.0 + u))); }

// ∫_a^b sqrt(1 - u^2) du for -1 <= a <= b <= 1 (see the header for the formula).
double chord_integral(double a, double b) {
  const double sa = unit_chord(a), sb = unit_chord(b);
  // sin(delta) = b sa - a sb: rewritten when a, b have one sign (else two non-negative terms).
  const double sin_d = (a > 0 || b < 0) ? (b - a) * (b + a) / (b * sa + a * sb) : b * sa - a * sb;
  const double cos_d = sa * sb + a * b;
  const double cos_sum = sa * sb - a * b;  // cos(theta_a + theta_b)
  return 0.5 * (std::atan2(sin_d, cos_d) + sin_d * cos_sum);
}

// Insertion sort of at most 6 breakpoints.
void sort_small(double* v, int n) {
  for (int i = 1; i < n; ++i)
    for (int k = i; k > 0 && v[k] < v[k - 1]; --k) std::swap(v[k], v[k - 1]);
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

double disc_rectangle_area(double cx, double cy, double R, double x0, double x1, double y0, double y1) {
  if (!(finite(cx) && finite(cy) && finite(R) && finite(x0) && finite(x1) && finite(y0) && finite(y1)) ||
      !(R > 0) || x0 > x1 || y0 > y1)
    throw InputError("disc-rectangle area: need a radius > 0 and a rectangle with x0 <= x1, y0 <= y1 (R = " +
                     fmt_g(R) + ", x in [" + fmt_g(x0) + ", " + fmt_g(x1) + "], y in [" + fmt_g(y0) + ", " +
                     fmt_g(y1) + "])");
  // Unit disc at the origin.
  const double X0 = std::max((x0 - cx) / R, -1.0), X1 = std::min((x1 - cx) / R, 1.0);
  const double Y0 = (y0 - cy) / R, Y1 = (y1 - cy) / R;
  if (!(X1 > X0) || !(Y1 > Y0) || Y0 >= 1.0 || Y1 <= -1.0) return 0.0;

  // Breakpoints: where the boundary y = ±s(x) crosses y = Y0 or y = Y1.
  double pts[6];
  int n = 0;
  pts[n++] = X0;
  for (double Y : {Y0, Y1}) {
    if (!(std::abs(Y) < 1.0)) continue;
    const double t = unit_chord(Y);
    if (t > X0 && t < X1) pts[n++] = t;
    if (-t > X0 && -t < X1) pts[n++] = -t;
  }
  pts[n++] = X1;
  sort_small(pts, n);

  // The rectangle's own sides, from the unscaled coordinates, where a piece
  // spans them whole: a control volume inside the disc then gets its own area
  // to an ulp or two (differences of the scaled coordinates lose ~ eps |y - cy| / h).
  const double dY = (y1 - y0) / R;
  const bool whole_x = (x0 - cx) / R == X0 && (x1 - cx) / R == X1;
  const double dX = (x1 - x0) / R;

  double area = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double a = pts[k], b = pts[k + 1];
    if (!(b > a)) continue;
    // Which branch of clip(+s) and clip(-s) holds on this piece: decided at its midpoint.
    // Strict tests: at a tangency (Y1 = 1 with the midpoint at the top) s is the branch.
    const double s = unit_chord(0.5 * (a + b));
    const int up = s > Y1 ? 1 : (s < Y0 ? 0 : -1);    // clip(+s): Y1, Y0, or s (-1)
    const int lo = -s < Y0 ? 0 : (-s > Y1 ? 1 : -1);  // clip(-s): Y0, Y1, or -s (-1)
    const int n_s = (up < 0) + (lo < 0);              // how many times s(x) appears in the integrand
    double c = 0.0;                                   // its constant part
    if (up == 1 && lo == 0) c = dY;
    else if (up >= 0 && lo >= 0) c = 0.0;  // both clipped to the same side: empty
    else if (up >= 0) c = up ? Y1 : Y0;
    else if (lo >= 0) c = lo ? -Y1 : -Y0;
    const double w = (whole_x && n == 2) ? dX : b - a;
    area += (n_s ? n_s * chord_integral(a, b) : 0.0) + c * w;
  }
  return std::max(0.0, area) * R * R;
}

double sphere_annulus_volume(double zc, double R, double z0, double z1, double r0, double r1) {
  if (!(finite(zc) && finite(R) && finite(z0) && finite(z1) && finite(r0) && finite(r1)) || !(R > 0) || z0 > z1 ||
      !(r0 >= 0) || r0 > r1)
    throw InputError("sphere-annulus volume: need a radius > 0, z0 <= z1 and 0 <= r0 <= r1 (R = " + fmt_g(R) +
                     ", z in [" + fmt_g(z0) + ", " + fmt_g(z1) + "], r in [" + fmt_g(r0) + ", " + fmt_g(r1) + "])");
  const double Z0 = std::max((z0 - zc) / R, -1.0), Z1 = std::min((z1 - zc) / R, 1.0);
  const double p0 = r0 / R, p1 = r1 / R;
  if (!(Z1 > Z0) || !(p1 > p0) || p0 >= 1.0) return 0.0;

  double pts[6];
  int n = 0;
  pts[n++] = Z0;
  for (double p : {p0, p1}) {
    if (!(p < 1.0)) continue;
    const double t = unit_chord(p);  // s(Z) = p at Z = ±t
    if (t > Z0 && t < Z1) pts[n++] = t;
    if (-t > Z0 && -t < Z1) pts[n++] = -t;
  }
  pts[n++] = Z1;
  sort_small(pts, n);

  // As in the planar case: the cell's own sides where a piece spans them whole.
  const double dp = (r1 - r0) / R, sp = (r1 + r0) / R;
  const bool whole_z = (z0 - zc) / R == Z0 && (z1 - zc) / R == Z1;
  const double dZ = (z1 - z0) / R;

  double vol = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double a = pts[k], b = pts[k + 1];
    if (!(b > a)) continue;
    const double m = 0.5 * (a + b), s2 = (1.0 - m) * (1.0 + m);
    if (s2 <= p0 * p0) continue;  // the sphere ends below r0 here
    if (s2 > p1 * p1) vol += 0.5 * dp * sp * ((whole_z && n == 2) ? dZ : b - a);  // whole annulus
    else vol += 0.5 * (b - a) * ((1.0 - p0) * (1.0 + p0) - (a * a + a * b + b * b) / 3.0);  // r0 .. s(z)
  }
  return std::max(0.0, vol) * R * R * R;
}

Box control_box(const Grid& g, Location where, int i, int j) {
  const Axis &x = g.x(), &y = g.y();
  // Staggered range around face k of an axis, clipped at the domain ends.
  auto around = [](const Axis& a, int k, double& lo, double& hi) {
    lo = k == 0 ? a.lo() : a.centre[k - 1];
    hi = k == a.cells() ? a.hi() : a.centre[k];
  };
  Box b{};
  switch (where) {
    case Location::cell:
      b = {x.face[i], x.face[i + 1], y.face[j], y.face[j + 1]};
      break;
    case Location::xface:
      around(x, i, b.a0, b.a1);
      b.b0 = y.face[j];
      b.b1 = y.face[j + 1];
      break;
    case Location::yface:
      b.a0 = x.face[i];
      b.a1 = x.face[i + 1];
      around(y, j, b.b0, b.b1);
      break;
  }
  return b;
}

double control_volume(const Grid& g, Location where, int i, int j) {
  switch (where) {
    case Location::cell: return g.cell_volume(i, j);
    case Location::xface: return g.u_volume(i, j);
    case Location::yface: {
      const Box b = control_box(g, where, i, j);
      const double dr = b.b1 - b.b0;
      return g.geometry() == Geometry::planar ? (b.a1 - b.a0) * dr : (b.a1 - b.a0) * dr * 0.5 * (b.b0 + b.b1);
    }
  }
  return 0.0;
}

double particle_overlap(const Grid& g, const Particle& p, const Box& b) {
  if (g.geometry() == Geometry::planar) return disc_rectangle_area(p.c1, p.c2, p.R, b.a0, b.a1, b.b0, b.b1);
  return sphere_annulus_volume(p.c1, p.R, b.a0, b.a1, std::max(0.0, b.b0), b.b1);
}

namespace {

void check_particle(const Grid& g, const Particle& p) {
  if (!(std::isfinite(p.c1) && std::isfinite(p.c2) && std::isfinite(p.R)) || !(p.R > 0))
    throw InputError("particle: need a finite centre and a radius > 0 (R = " + fmt_g(p.R) + ")");
  if (g.geometry() == Geometry::axisymmetric && p.c2 != 0.0)
    throw InputError("axisymmetric particle: the sphere's centre must be on the axis (r = " + fmt_g(p.c2) + ")");
}

// Control volumes k (0 <= k < count) whose range [bound(k), bound(k + 1)] meets [lo, hi].
// bound() increases with k, so binary search gives the first and last.
template <class Bound>
void index_range(int count, Bound bound, double lo, double hi, int& first, int& last) {
  int a = 0, b = count;  // first k with bound(k + 1) > lo
  while (a < b) {
    const int m = (a + b) / 2;
    if (bound(m + 1) > lo) b = m;
    else a = m + 1;
  }
  first = a;
  a = first, b = count;  // first k with bound(k) >= hi
  while (a < b) {
    const int m = (a + b) / 2;
    if (bound(m) >= hi) b = m;
    else a = m + 1;
  }
  last = a - 1;
}

// Bounds of the control volumes at a location along one axis.
double cell_bound(const Axis& a, int k) { return a.face[k]; }
double face_bound(const Axis& a, int k) {  // around faces: lo, centre[0], ..., centre[n-1], hi
  if (k == 0) return a.lo();
  if (k > a.cells()) return a.hi();
  return a.centre[k - 1];
}

template <Location L>
Field<L> fractions(const Grid& g, const Particle& p) {
  check_particle(g, p);
  Field<L> phi(g, 0.0);
  const Axis &x = g.x(), &y = g.y();
  const bool stag1 = L == Location::xface, stag2 = L == Location::yface;
  int i0, i1, j0, j1;
  index_range(
      phi.ni(), [&](int k) { return stag1 ? face_bound(x, k) : cell_bound(x, k); }, p.c1 - p.R, p.c1 + p.R, i0, i1);
  index_range(
      phi.nj(), [&](int k) { return stag2 ? face_bound(y, k) : cell_bound(y, k); }, p.c2 - p.R, p.c2 + p.R, j0, j1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double dv = control_volume(g, L, i, j);
      if (!(dv > 0)) continue;
      phi(i, j) = std::clamp(particle_overlap(g, p, control_box(g, L, i, j)) / dv, 0.0, 1.0);
    }
  return phi;
}

template <Location L>
DiscreteMoments moments_at(const Grid& g, const Field<L>& phi) {
  if (phi.ni() != g.nx() + (L == Location::xface) || phi.nj() != g.ny() + (L == Location::yface))
    throw InputError("volume-fraction moments: the field does not match the grid");
  DiscreteMoments m;
  const Axis &x = g.x(), &y = g.y();
  for (int j = 0; j < phi.nj(); ++j)
    for (int i = 0; i < phi.ni(); ++i) {
      if (phi(i, j) == 0.0) continue;
      const double w = phi(i, j) * control_volume(g, L, i, j);
      const double x1 = L == Location::xface ? x.face[i] : x.centre[i];
      const double x2 = L == Location::yface ? y.face[j] : y.centre[j];
      m.volume += w;
      m.m1 += w * x1;
      m.m2 += w * x2;
    }
  return m;
}

}  // namespace

CellField cell_fractions(const Grid& g, const Particle& p) { return fractions<Location::cell>(g, p); }
XFaceField xface_fractions(const Grid& g, const Particle& p) { return fractions<Location::xface>(g, p); }
YFaceField yface_fractions(const Grid& g, const Particle& p) { return fractions<Location::yface>(g, p); }

VolumeFractions volume_fractions(const Grid& g, const Particle& p) {
  return {cell_fractions(g, p), xface_fractions(g, p), yface_fractions(g, p)};
}

DiscreteMoments moments(const Grid& g, const CellField& phi) { return moments_at(g, phi); }
DiscreteMoments moments(const Grid& g, const XFaceField& phi) { return moments_at(g, phi); }
DiscreteMoments moments(const Grid& g, const YFaceField& phi) { return moments_at(g, phi); }

}  // namespace bouncekit::cfd
