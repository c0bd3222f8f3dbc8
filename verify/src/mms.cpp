// The manufactured Stokes solutions of mms.hpp (derivations there).
#include "bouncekit/verify/mms.hpp"

#include <cmath>
#include <numbers>

#include "bouncekit/cfd/steady.hpp"

namespace bouncekit::verify {

using namespace bouncekit::cfd;

namespace {

struct Exact {
  // Velocity and source along axis 1 (at x-faces) and axis 2 (at y-faces), pressure at centres;
  // arguments (x1, x2), values without the amplitude eps.
  double (*u)(double, double);
  double (*v)(double, double);
  double (*p)(double, double);
  double (*fx)(double, double);
  double (*fy)(double, double);
};

constexpr double k = 2 * std::numbers::pi;
constexpr double pi = std::numbers::pi;

// Planar channel, F = y^2 (1 - y)^2.
double F0(double y) { return y * y * (1 - y) * (1 - y); }
double F1(double y) { return 2 * y - 6 * y * y + 4 * y * y * y; }
double F2(double y) { return 2 - 12 * y + 12 * y * y; }
double F3(double y) { return -12 + 24 * y; }
double pl_p(double x, double y) { return std::cos(k * x) * std::cos(pi * y); }
const Exact planar{
    [](double x, double y) { return F1(y) * std::sin(k * x); },
    [](double x, double y) { return -k * F0(y) * std::cos(k * x); },
    pl_p,
    [](double x, double y) { return -(F3(y) - k * k * F1(y)) * std::sin(k * x) - k * std::sin(k * x) * std::cos(pi * y); },
    [](double x, double y) {
      return k * (F2(y) - k * k * F0(y)) * std::cos(k * x) - pi * std::cos(k * x) * std::sin(pi * y);
    },
};

// Pipe, psi = r^2 (1 - r^2)^2 sin kz.
double A(double r) { return 2 - 8 * r * r + 6 * r * r * r * r; }
double B(double r) { return -k * (r - 2 * r * r * r + r * r * r * r * r); }
const Exact axi{
    [](double z, double r) { return A(r) * std::sin(k * z); },
    [](double z, double r) { return B(r) * std::cos(k * z); },
    [](double z, double r) { return std::cos(k * z) * std::cos(pi * r); },
    [](double z, double r) {
      return -(-32 + 96 * r * r - k * k * A(r)) * std::sin(k * z) - k * std::sin(k * z) * std::cos(pi * r);
    },
    [](double z, double r) {
      return -(-k * (-16 * r + 24 * r * r * r) - k * k * B(r)) * std::cos(k * z) -
             pi * std::cos(k * z) * std::sin(pi * r);
    },
};

}  // namespace

MmsResult run_mms(MmsGeometry geo, int n, double q0) {
  const double eps = 1e-6;
  const bool is_axi = geo == MmsGeometry::axisymmetric;
  const Exact& ex = is_axi ? axi : planar;
  MmsResult res;
  res.n = n;
  res.q = std::pow(q0, 16.0 / n);
  Grid g(make_axis(0.0, {{1.0, n, 1.0}}), make_axis(0.0, {{1.0, n, res.q}}),
         is_axi ? Geometry::axisymmetric : Geometry::planar);
  Boundary bc;
  bc[Side::west].kind = bc[Side::east].kind = BcKind::periodic;
  if (is_axi) bc[Side::south].kind = BcKind::symmetry_axis;
  SimpleSettings ss;
  // Diffusion-dominated (mu dt / (rho h^2) up to ~200): SIMPLE's tau
  // over-corrects the smooth p' modes and diverges here; SIMPLEC does not.
  ss.simplec = true;
  ss.tol_mass = 1e-13;
  ss.tol_velocity = 1e-13;
  ss.max_outer = 5;
  SimpleSolver solver(g, bc, Material(g, 1.0, 1.0), ss, eps);
  FlowState s(g);
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) s.fx(i, j) = eps * ex.fx(g.x().face[i], g.y().centre[j]);
  for (int j = 0; j <= g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) s.fy(i, j) = eps * ex.fy(g.x().centre[i], g.y().face[j]);
  SteadySettings st;
  st.cfl = 10.0;
  st.dt_max = 0.02;  // as for the Poiseuille cases of test_cfd_poiseuille.cpp
  // Remaining change below 1e-8 of the amplitude per unit time: far below the discretisation error.
  st.tol = 1e-8 * eps;
  st.max_steps = 20000;
  const SteadyReport rep = march_to_steady(solver, s, st);
  res.converged = rep.converged;
  res.steps = rep.steps;
  res.continuity = rep.continuity;
  double eu = 0, vu = 0, ev = 0, vv = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {  // x-faces 0..nx-1 (face nx is face 0)
      const double d = s.u(i, j) - eps * ex.u(g.x().face[i], g.y().centre[j]);
      const double w = g.u_volume(i == 0 ? 1 : i, j);
      eu += d * d * w;
      vu += w;
    }
  for (int j = 1; j < g.ny(); ++j)  // interior y-faces (the walls / axis carry v = 0 exactly)
    for (int i = 0; i < g.nx(); ++i) {
      const double d = s.v(i, j) - eps * ex.v(g.x().centre[i], g.y().face[j]);
      ev += d * d * g.v_volume(i, j);
      vv += g.v_volume(i, j);
    }
  double pm = 0, pem = 0, vol = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double w = g.cell_volume(i, j);
      pm += s.p(i, j) * w;
      pem += eps * ex.p(g.x().centre[i], g.y().centre[j]) * w;
      vol += w;
    }
  pm /= vol;
  pem /= vol;
  double ep = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double d = (s.p(i, j) - pm) - (eps * ex.p(g.x().centre[i], g.y().centre[j]) - pem);
      ep += d * d * g.cell_volume(i, j);
    }
  res.e_u = std::sqrt(eu / vu) / eps;
  res.e_v = std::sqrt(ev / vv) / eps;
  res.e_p = std::sqrt(ep / vol) / eps;
  return res;
}

}  // namespace bouncekit::verify
