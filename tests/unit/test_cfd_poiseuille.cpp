// Periodic and axisymmetric checks of the cfd/ core: fully developed
// channel and pipe flow driven by a uniform body force (gravity1 = G / rho).
//
// 1. Plane Poiseuille: x periodic, walls at y = -h, h, mu u'' = -G, so
//    u(y) = G / (2 mu) (h^2 - y^2), v = 0, p uniform.
// 2. Hagen-Poiseuille: z periodic, symmetry axis at r = 0, wall at r = R,
//    (mu / r) (r u')' = -G, so u_z(r) = G / (4 mu) (R^2 - r^2), u_r = 0.
//
// What "exact" means here. The profile is quadratic, and the interior
// central fluxes are exact for it on a uniform grid, but the wall closure of
// the solver (the wall value and the first centre, half a cell apart) is a
// one-sided difference, exact only for linear profiles: the discrete solution
// differs from the quadratic by O(h^2). So each grid is checked twice:
//   (a) the 2-D periodic SIMPLE solution (seam links in momentum and p',
//       pinned p' nullspace, axis with zero face area) must equal the 1-D
//       finite-volume solution of the same closure, solved here by the Thomas
//       algorithm, to the steady-state tolerance: this is "exact to solver
//       tolerance", with v = 0 and continuity at round-off;
//   (b) the error against the analytic profile must fall at second order
//       over 3 grids (uniform, and stretched with the ratio going to 1 as
//       q = q0^(16/n), the usual smooth-refinement family).
#define BOOST_TEST_MODULE cfd_poiseuille
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/verify/mms.hpp"

using namespace bouncekit;
using namespace bouncekit::cfd;

namespace {

// The 1-D finite-volume problem along axis 2 with the solver's closure:
// sum_f mu m_f / delta_f (u_nb - u_j) + G m_j dy_j = 0, wall value 0 on the
// north (and the south unless it is the axis, where m_f = 0).
std::vector<double> discrete_profile(const Grid& g, double mu, double G) {
  const Axis& Y = g.y();
  const int n = g.ny();
  std::vector<double> a(n), b(n), c(n), d(n);
  for (int j = 0; j < n; ++j) {
    const double cs = mu * g.metric_face(j) / Y.centre_gap(j), cn = mu * g.metric_face(j + 1) / Y.centre_gap(j + 1);
    a[j] = j > 0 ? cs : 0.0;
    c[j] = j + 1 < n ? cn : 0.0;
    b[j] = cs + cn;
    d[j] = G * g.metric_centre(j) * Y.width(j);
  }
  for (int j = 1; j < n; ++j) {
    const double w = a[j] / b[j - 1];
    b[j] -= w * c[j - 1];
    d[j] += w * d[j - 1];
  }
  std::vector<double> u(n);
  u[n - 1] = d[n - 1] / b[n - 1];
  for (int j = n - 2; j >= 0; --j) u[j] = (d[j] + c[j] * u[j + 1]) / b[j];
  return u;
}

struct Result {
  double err_exact = 0;     // max |u - analytic| at the u-nodes
  double err_discrete = 0;  // max |u - 1-D discrete solution|
  double vmax = 0, continuity = 0;
  long steps = 0;
};

Result run(const Grid& g, double mu, double G, double (*exact)(double)) {
  Boundary bc;
  bc[Side::west].kind = bc[Side::east].kind = BcKind::periodic;
  if (g.geometry() == Geometry::axisymmetric) bc[Side::south].kind = BcKind::symmetry_axis;
  SimpleSettings ss;
  // Diffusion-dominated (mu dt / (rho h^2) up to ~200): SIMPLE's tau
  // over-corrects the smooth p' modes and diverges here; SIMPLEC does not.
  ss.simplec = true;
  // A few outer iterations per step: the march is then a fixed-point
  // iteration whose fixed point is still the steady discrete solution (at
  // u^{n+1} = u^n the predictor and p' = 0 are the discrete equations).
  ss.tol_mass = 1e-13;
  ss.tol_velocity = 1e-13;
  ss.max_outer = 5;
  Material mat(g, 1.0, mu);
  mat.gravity1 = G;  // rho = 1: the body force per volume is G
  SimpleSolver solver(g, bc, mat, ss, 1.0);
  FlowState s(g);
  SteadySettings st;
  st.cfl = 10.0;
  // Steady state only: dt sets the convergence speed, not the answer; 0.02
  // (mu dt / h^2 = 0.02 .. 20) was the fastest of the values tried (0.02 .. 1).
  st.dt_max = 0.02;
  // Steady when max |du/dt| < 1e-11: the slowest mode of the march decays at
  // a rate of order 1 or more (measured: the 1-D discrete solution is met to 1e-12).
  st.tol = 1e-11;
  st.max_steps = 5000;
  const SteadyReport rep = march_to_steady(solver, s, st);
  BOOST_TEST(rep.converged);
  const std::vector<double> ud = discrete_profile(g, mu, G);
  Result r;
  r.steps = rep.steps;
  r.continuity = rep.continuity;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) {
      r.err_exact = std::max(r.err_exact, std::abs(s.u(i, j) - exact(g.y().centre[j])));
      r.err_discrete = std::max(r.err_discrete, std::abs(s.u(i, j) - ud[std::size_t(j)]));
    }
  for (double x : s.v.data()) r.vmax = std::max(r.vmax, std::abs(x));
  return r;
}

// mu = 1, G = 2, h = 1: u = 1 - y^2. Pipe: mu = 1, G = 4, R = 1: u = 1 - r^2.
double channel(double y) { return 1.0 - y * y; }
double pipe(double r) { return 1.0 - r * r; }

void check_family(const char* name, Geometry geo, double q0, double G, double (*exact)(double)) {
  const int ns[3] = {8, 16, 32};
  double e[3];
  for (int k = 0; k < 3; ++k) {
    const int n = ns[k];
    const double q = std::pow(q0, 16.0 / n);
    const double lo = geo == Geometry::planar ? -1.0 : 0.0;
    const double len = geo == Geometry::planar ? 2.0 : 1.0;
    // x/z: 4 cells, unequal, so the seam joins cells of different widths.
    Grid g(make_axis(0.0, {{1.0, 4, 1.3}}), make_axis(lo, {{len, n, q}}), geo);
    const Result r = run(g, 1.0, G, exact);
    e[k] = r.err_exact;
    BOOST_TEST_MESSAGE(name << " n = " << n << " q = " << q << ": |u - exact| " << r.err_exact
                            << ", |u - 1-D discrete| " << r.err_discrete << ", max |v| " << r.vmax
                            << ", continuity " << r.continuity << ", steps " << r.steps);
    // (a) Same discrete problem: the difference is the steady-state remainder
    // (< 1e-11, see st.tol) plus round-off of O(1) values: 1e-9 leaves margin.
    BOOST_TEST(r.err_discrete < 1e-9);
    // v has no source and starts at 0; the p' correction keeps it at round-off.
    BOOST_TEST(r.vmax < 1e-12);
    // Continuity after each step is at the LDLT solve's round-off.
    BOOST_TEST(r.continuity < 1e-12);
  }
  const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
  BOOST_TEST_MESSAGE(name << ": observed order " << p1 << ", " << p2);
  // Second-order scheme (the wall closure's O(h^2) error dominates): the
  // issue's bar for spatial order is 1.9, on the finer pair. The coarse pair
  // of the stretched family (8 cells at ratio 1.21) is pre-asymptotic,
  // measured 1.87 (channel) and 1.85 (pipe): 1.8 there.
  BOOST_TEST(p1 >= (q0 == 1.0 ? 1.9 : 1.8));
  BOOST_TEST(p2 >= 1.9);
}

}  // namespace

BOOST_AUTO_TEST_CASE(plane_poiseuille_periodic_uniform) { check_family("channel uniform", Geometry::planar, 1.0, 2.0, channel); }
BOOST_AUTO_TEST_CASE(plane_poiseuille_periodic_stretched) {
  check_family("channel stretched", Geometry::planar, 1.1, 2.0, channel);
}
BOOST_AUTO_TEST_CASE(hagen_poiseuille_uniform) { check_family("pipe uniform", Geometry::axisymmetric, 1.0, 4.0, pipe); }
BOOST_AUTO_TEST_CASE(hagen_poiseuille_stretched) {
  check_family("pipe stretched", Geometry::axisymmetric, 0.9, 4.0, pipe);
}

BOOST_AUTO_TEST_CASE(bad_periodic_and_axis_input) {
  Grid g(make_axis(0.0, {{1.0, 8, 1.0}}), make_axis(0.0, {{1.0, 8, 1.0}}), Geometry::planar);
  Boundary b;
  b[Side::west].kind = BcKind::periodic;  // east still a wall
  BOOST_CHECK_THROW(b.validate(g), InputError);
  Boundary a;
  a[Side::south].kind = BcKind::symmetry_axis;  // planar grid
  BOOST_CHECK_THROW(a.validate(g), InputError);
  Grid ga(make_axis(0.0, {{1.0, 8, 1.0}}), make_axis(0.0, {{1.0, 8, 1.0}}), Geometry::axisymmetric);
  BOOST_CHECK_THROW(Boundary{}.validate(ga), InputError);  // no axis on the south side
}

// 3. The hoop term and the radial momentum equation: the manufactured
//    axisymmetric Stokes flow in a pipe (R = 1) periodic in z of
//    verify/include/bouncekit/verify/mms.hpp (psi = r^2 (1 - r^2)^2 sin 2 pi z,
//    p = cos 2 pi z cos pi r; the source and why the hoop term matters are
//    derived there), shared with the verify check cfd-mms-axi.
//    Check: the L2 (volume-weighted) errors of u_z and u_r fall at order >= 1.9
//    on 3 grids (the bar), uniform in z and r, and with r stretched
//    (ratio q = 0.9^(16/n), finer at the wall) to exercise the exact v-cell
//    volumes and faces.
namespace {
verify::MmsResult run_axi_mms(int n, double q0) {
  const verify::MmsResult e = verify::run_mms(verify::MmsGeometry::axisymmetric, n, q0);
  BOOST_TEST(e.converged);
  BOOST_TEST(e.continuity < 1e-12);  // LDLT round-off, relative to eps
  BOOST_TEST_MESSAGE("axi MMS n = " << n << " q = " << e.q << ": L2 |u_z - exact| / eps " << e.e_u
                                    << ", L2 |u_r - exact| / eps " << e.e_v << ", L2 |p - exact| / eps " << e.e_p
                                    << ", steps " << e.steps << ", continuity " << e.continuity);
  return e;
}
}  // namespace

void check_mms(double q0) {
  const verify::MmsResult e8 = run_axi_mms(8, q0), e16 = run_axi_mms(16, q0), e32 = run_axi_mms(32, q0);
  const double pz1 = std::log2(e8.e_u / e16.e_u), pz2 = std::log2(e16.e_u / e32.e_u);
  const double pr1 = std::log2(e8.e_v / e16.e_v), pr2 = std::log2(e16.e_v / e32.e_v);
  BOOST_TEST_MESSAGE("axi MMS observed order: u_z " << pz1 << ", " << pz2 << "; u_r " << pr1 << ", " << pr2);
  BOOST_TEST(pz2 >= 1.9);  // the bar for spatial order, finest pair
  BOOST_TEST(pr2 >= 1.9);
}

BOOST_AUTO_TEST_CASE(axisymmetric_mms_hoop_term_order_uniform) { check_mms(1.0); }
BOOST_AUTO_TEST_CASE(axisymmetric_mms_hoop_term_order_stretched) { check_mms(0.9); }
