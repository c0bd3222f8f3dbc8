#pragma once
// Exact volume fractions phi of the DLM rigidity force (paper §3, eqs 3.3-3.7,
// Fig. 1): the fraction of each p-, u- and v-control volume that a particle
// occupies, computed analytically (no sampling).
//
// Geometry. A particle is a disc of radius R centred at (c1, c2) in planar
// runs, and a sphere of radius R centred on the symmetry axis (c2 = 0) at
// z = c1 in axisymmetric runs; there its meridional section is the half disc
// r^2 + (z - c1)^2 <= R^2, r >= 0. A control volume is the axis-aligned
// rectangle [a0, a1] x [b0, b1] of the (axis-1, axis-2) plane:
//   p-cell (i, j):   [face1[i], face1[i+1]]       x [face2[j], face2[j+1]]
//   u-cell (i, j):   [centre1[i-1], centre1[i]]   x [face2[j], face2[j+1]]
//   v-cell (i, j):   [face1[i], face1[i+1]]       x [centre2[j-1], centre2[j]]
// with the staggered ranges clipped at the domain ends (centre1[-1] := face1[0],
// centre1[nx] := face1[nx], and the same on axis 2), as in grid.hpp.
//
// Planar: the area of disc ∩ rectangle is the integral of the clipped chord,
//   A = ∫_{x0}^{x1} [ clip(cy + s(x)) - clip(cy - s(x)) ] dx,
//   s(x) = sqrt(R^2 - (x - cx)^2),  clip(y) = min(max(y, y0), y1).
// [x0, x1] ∩ [cx - R, cx + R] is split where the disc's boundary crosses
// y = y0 and y = y1 (x = cx ± sqrt(R^2 - (y - cy)^2)); on each piece the
// integrand is a constant plus 0, 1 or 2 times s(x), and with u = R sin(theta)
//   ∫_a^b sqrt(R^2 - u^2) du = R^2/2 [ delta + sin(delta) cos(theta_a + theta_b) ],
//   delta = theta_b - theta_a = atan2(sin delta, cos delta),
// where R^2 sin(delta) = b s_a - a s_b is evaluated as R^2 (b^2 - a^2)/(b s_a + a s_b)
// when a and b have the same sign (no cancellation for short pieces).
//
// Axisymmetric: the volume PER RADIAN (as Grid::cell_volume: ∫∫ r dr dz;
// multiply by 2 pi for the true volume) of sphere ∩ annular cell
// [z0, z1] x [r0, r1], 0 <= r0 <= r1:
//   V = ∫_{z0}^{z1} [ (min(r1, s(z))^2 - r0^2) / 2 ]_+ dz,  s(z)^2 = R^2 - (z - zc)^2.
// [z0, z1] is split where s(z) = r0 and s(z) = r1; on each piece the integrand
// is 0, the constant (r1^2 - r0^2)/2, or the quadratic (R^2 - r0^2 - Z^2)/2
// (Z = z - zc), whose integral over [a, b] is (b - a)/2 [R^2 - r0^2 - (a^2 + ab + b^2)/3].
// A whole sphere gives 2 R^3 / 3 per radian (4/3 pi R^3 over 2 pi).
//
// Both are computed in coordinates scaled by R (no overflow for huge or tiny
// R) and are exact up to round-off, with one known loss: where the overlap is a
// thin sliver along the particle boundary (e.g. a cap of height t), the
// relative error grows (like eps R / t for a cap) because the result is a small
// difference of O(1) terms; the absolute error stays O(eps) R^2 (R^3). Measured
// against GSL qagp on 1000 random rectangles and annuli (tests/unit/
// test_volume_fraction.cpp): <= 3.5e-14 relative to max(overlap, 1e-3 cell).
//
// Fields: phi = (particle ∩ control volume) / (control volume), where the
// control volume is the exact ∫∫ m dA of its rectangle (control_volume() below).
// That equals Grid::cell_volume and Grid::u_volume, and Grid::v_volume in
// planar runs; in axisymmetric runs Grid::v_volume is r_face * dr, the usual
// second-order approximation of ∫ r dr over [centre2[j-1], centre2[j]] (it is 0
// on the axis), so phi uses the exact volume instead. Only control volumes that
// the particle's bounding box touches are visited; phi is 0 everywhere else.
// phi is clamped to [0, 1] (round-off only).
#include "bouncekit/cfd/grid.hpp"

namespace bouncekit::cfd {

// Exact area of (disc centre (cx, cy), radius R) ∩ [x0, x1] x [y0, y1].
// InputError unless R > 0 and x0 <= x1, y0 <= y1 (all finite); a degenerate rectangle gives 0.
double disc_rectangle_area(double cx, double cy, double R, double x0, double x1, double y0, double y1);

// Exact volume per radian ∫∫ r dr dz of (sphere centre (zc, 0), radius R) ∩
// [z0, z1] x [r0, r1]. InputError unless R > 0, z0 <= z1, 0 <= r0 <= r1 (finite).
double sphere_annulus_volume(double zc, double R, double z0, double z1, double r0, double r1);

// A particle: centre (c1, c2) in (axis 1, axis 2) and radius R. In
// axisymmetric runs it is a sphere on the axis: c2 must be 0.
struct Particle {
  double c1 = 0, c2 = 0, R = 0;
};

// The rectangle of one control volume (see the table above).
struct Box {
  double a0, a1, b0, b1;
};
Box control_box(const Grid& g, Location where, int i, int j);

// Exact ∫∫ m dA of a control volume's rectangle (m = 1 planar, r axisymmetric, per radian).
double control_volume(const Grid& g, Location where, int i, int j);

// The particle's share of a box, in the grid's geometry (area, or volume per radian).
double particle_overlap(const Grid& g, const Particle& p, const Box& b);

// phi for every control volume at one location (0 outside the particle's bounding box).
CellField cell_fractions(const Grid& g, const Particle& p);
XFaceField xface_fractions(const Grid& g, const Particle& p);
YFaceField yface_fractions(const Grid& g, const Particle& p);

struct VolumeFractions {
  CellField cell;    // p-cells
  XFaceField xface;  // u-cells
  YFaceField yface;  // v-cells
};
VolumeFractions volume_fractions(const Grid& g, const Particle& p);

// The particle as the grid sees it through phi at one location:
//   volume = ∑ phi dV,  m1 = ∑ phi dV x1,  m2 = ∑ phi dV x2,
// dV = control_volume(), (x1, x2) = the control volume's node (the face or
// centre it belongs to). Planar: volume -> pi R^2, m/volume -> the centre to
// O(h^2). Axisymmetric (per radian): volume -> 2 R^3 / 3, m1/volume -> zc
// (m2 is the first moment in r of the meridional section, not a centroid).
struct DiscreteMoments {
  double volume = 0, m1 = 0, m2 = 0;
};
DiscreteMoments moments(const Grid& g, const CellField& phi);
DiscreteMoments moments(const Grid& g, const XFaceField& phi);
DiscreteMoments moments(const Grid& g, const YFaceField& phi);

}  // namespace bouncekit::cfd
