#pragma once
// Manufactured Stokes solutions for the order of accuracy of the cfd/ core
// (issue 3, verification item 1), shared by tests/unit/test_cfd_poiseuille.cpp
// and the verify checks cfd-mms-planar and cfd-mms-axi.
//
// Both flows come from a stream function, so they are divergence-free, and
// are periodic (period 1, k = 2 pi) along axis 1; the amplitude is eps = 1e-6
// with rho = mu = 1, so the convective terms, which the source leaves out, are
// O(eps^2), 1e-6 of the viscous ones, far below the discretisation error of
// the grids (>= 1e-4 relative). The momentum source put in s.fx / s.fy is
// f = -mu lap u + grad p (steady Stokes, 0 = -grad p + mu lap u + f).
//
// Planar: channel periodic in x, no-slip walls at y = 0, 1,
//   psi = F(y) sin kx,  F = y^2 (1 - y)^2 = y^2 - 2 y^3 + y^4,
//   u = F'(y) sin kx,      F'  = 2 y - 6 y^2 + 4 y^3  (0 at both walls),
//   v = -k F(y) cos kx,    (0 at both walls),
//   lap u = [F''' - k^2 F'] sin kx,       F''' = -12 + 24 y,
//   lap v = -k [F'' - k^2 F] cos kx,      F''  = 2 - 12 y + 12 y^2,
//   p = cos kx cos(pi y):  dp/dx = -k sin kx cos(pi y), dp/dy = -pi cos kx sin(pi y).
//
// Axisymmetric: pipe R = 1 periodic in z, symmetry axis at r = 0,
//   psi = r^2 (1 - r^2)^2 sin kz,
//   u_z = (1/r) dpsi/dr = A(r) sin kz,   A = 2 (1 - r^2)(1 - 3 r^2) = 2 - 8 r^2 + 6 r^4,
//   u_r = -(1/r) dpsi/dz = B(r) cos kz,  B = -k r (1 - r^2)^2 = -k (r - 2 r^3 + r^5),
//   zero on the wall r = 1, u_r = 0 and u_z even on the axis,
//   lap u_z = [A'' + A'/r - k^2 A] sin kz = [-32 + 96 r^2 - k^2 A] sin kz,
//   lap u_r = [B'' + B'/r - B/r^2 - k^2 B] cos kz = [-k (-16 r + 24 r^3) - k^2 B] cos kz,
//   both finite at r = 0 (the 1/r and 1/r^2 parts cancel: this is why psi
//   starts at r^2 and u_r at r). The hoop part -B/r^2 = k (1/r - 2 r + r^3) is
//   O(1/r) near the axis: with the stress-form -2 mu u_r / r^2 put into this
//   Laplacian-form operator instead, the measured L2 errors stall at 4-5 %
//   (order -0.1 .. -0.4) where the correct term gives order 2.
//   p = cos kz cos(pi r): dp/dz = -k sin kz cos(pi r), dp/dr = -pi cos kz sin(pi r)
//   (0 on the axis, as symmetry requires).
//
// Errors: L2, volume-weighted (the u-, v- and p-control volumes, r dr in the
// axisymmetric case), divided by eps. The pressure is determined only up to a
// constant (the pinned p' nullspace), so it is compared after removing the
// volume-weighted mean of both the computed and the exact field.
namespace bouncekit::verify {

enum class MmsGeometry { planar, axisymmetric };

struct MmsResult {
  int n = 0;           // n x n cells
  double q = 1;        // axis-2 stretching ratio used
  double e_u = 0;      // L2 |u - exact| / eps (axis 1: u_x or u_z)
  double e_v = 0;      // L2 |v - exact| / eps (axis 2: u_y or u_r)
  double e_p = 0;      // L2 |(p - mean) - (p_exact - mean)| / eps
  bool converged = false;
  long steps = 0;
  double continuity = 0;  // continuity residual after the last step
};

// Runs the manufactured case on n x n cells, uniform along axis 1, axis 2
// stretched with ratio q = q0^(16/n) (q0 = 1: uniform), to steady state.
MmsResult run_mms(MmsGeometry geo, int n, double q0 = 1.0);

}  // namespace bouncekit::verify
