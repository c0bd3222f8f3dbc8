#pragma once
// Exact potential-flow added mass C_M(h) of a sphere (radius a) moving normal
// to a plane wall, by the method of images (Milne-Thomson 1968, §16.6x; Lamb
// §98 for two spheres on their line of centres).
//
// Image system. Reflect the sphere A (centre at distance d = a + h from the
// wall, velocity V along the normal) in the wall: sphere B, velocity -V. The
// wall is then the symmetry plane of two spheres approaching along their line
// of centres. A alone carries the doublet m_0 = -V a^3/2 (phi = m (z - z_k)/r^3,
// u = grad phi). The image of an axial doublet m at distance f from the centre
// of a rigid sphere is the axial doublet -m (a/f)^3 at the inverse point
// a^2/f (Weiss/Milne-Thomson sphere theorem; no line images for a doublet).
// B's images are the mirror images (-m_k) of A's, so A's images obey
//   s_{k+1} = a^2 / (2d - s_k),    m_{k+1} = m_k (a / (2d - s_k))^3,   s_0 = 0,
// s_k being the image's distance from A's centre toward the wall. This Möbius
// recursion solves in closed form with cosh(alpha) = d/a = 1 + h/a:
//   s_k = a sinh(k alpha)/sinh((k+1) alpha),  m_k/m_0 = (sinh alpha / sinh((k+1) alpha))^3.
//
// Added mass. T = -(rho V/2) ∮_A phi cos(theta) dS; the P1 part of phi on A is
// (3M/a^2 + V a) cos(theta) with M = Σ m_k (A's own doublets give M/a^2, and
// the boundary condition fixes the regular part from B), so
//   C_M = 3/2 Σ_{k>=0} m_k/m_0 - 1 = 1/2 + 3/2 Σ_{n>=2} (sinh alpha / sinh(n alpha))^3.
// Limits: far from the wall the first image gives 1/2 + (3/16)(a/(a+h))^3
// (the Milne-Thomson form of the paper); at contact (alpha -> 0) the terms
// become 1/n^3 and C_M(0) = 1/2 + 3/2 (zeta(3) - 1) = 0.8030853547393914.
// Near contact dC_M/dh diverges like (3/4) ln(h/a): the added mass is finite
// but its gradient is not.
//
// Convergence. The terms fall like e^{-3 n alpha}: fast far from the wall, but
// near contact (alpha ~ sqrt(2h/a)) like 1/n^3 until n ~ 1/alpha, so plain
// summation needs ~ 1/sqrt(tol) terms at contact. added_mass_exact sums the
// first 64 terms directly and the rest by Euler-Maclaurin: the tail integral is
// closed form, ∫ csch^3 u du = -(1/2) coth u csch u - (1/2) ln tanh(u/2),
// plus the f/2, f'/12 and f'''/720 end corrections; the remainder is below
// 1e-15 at every gap. added_mass_images runs the image recursion itself
// (positions and strengths, no closed form) with plain summation: the
// independent second strategy that the checks compare against.
#include <cstdint>
#include <memory>

namespace bouncekit::reduced {

inline constexpr double kZeta3 = 1.2020569031595942854;
inline constexpr double kExactAddedMassContact = 0.5 + 1.5 * (kZeta3 - 1.0);  // 0.80308535473939...

struct ExactAddedMass {
  double value;        // C_M
  double slope;        // dC_M / d(h/a); -inf at h = 0
  std::int64_t terms;  // terms summed directly before the Euler-Maclaurin tail
};

// Closed-form image series with an Euler-Maclaurin tail; gap = h/a >= 0 (InputError otherwise).
ExactAddedMass added_mass_exact(double gap);

// The image recursion summed plainly until the next image's strength is below
// tol (relative to m_0), or max_images images. Returns C_M; *images the count.
double added_mass_images(double gap, double tol, std::int64_t max_images, std::int64_t* images = nullptr);

// Potential-flow field of the truncated image system (A's and B's doublets,
// centre of A at z = 1 + gap, wall z = 0, V = 1, a = 1), for checks of the
// image construction itself: the normal velocity on A's surface at polar angle
// theta (measured from the wall normal, +z), which must equal cos(theta), and
// the added mass from the kinetic-energy surface integral by Gauss-Legendre
// quadrature over A.
struct ImageField {
  double normal_velocity_residual;  // max over theta of |u.n - cos(theta)| on A
  double C_M_energy;                // -(3/(4 pi)) ∮ phi cos(theta) dS  (a = V = 1)
  int images;
};
ImageField image_field_check(double gap, int images, int quadrature_points = 64);

// The table the ODE uses: cubic Hermite interpolation of C_M and dC_M/ds in
// s = ln(h/a) on a uniform grid (exact values and slopes at the nodes), built
// once. Outside [kLowest, kHighest] the series is evaluated directly.
class ExactAddedMassTable {
 public:
  static const ExactAddedMassTable& instance();  // built on first use, thread-safe
  explicit ExactAddedMassTable(int nodes_per_decade = 100);
  ~ExactAddedMassTable();
  ExactAddedMassTable(const ExactAddedMassTable&) = delete;
  ExactAddedMassTable& operator=(const ExactAddedMassTable&) = delete;

  double value(double gap) const;
  double slope(double gap) const;      // dC_M/d gap
  double curvature(double gap) const;  // d^2C_M/d gap^2 (of the interpolant; Jacobian use)

  static constexpr double kLowest = 1e-10;
  static constexpr double kHighest = 1e3;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bouncekit::reduced
