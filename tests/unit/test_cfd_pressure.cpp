// The p' solver backends (cfd/pressure.hpp): "ldlt" and "cg" solve the same
// pinned p' system on a stretched planar grid, an axisymmetric one and (ldlt)
// a periodic channel; "separable" (and "auto") agree with "ldlt" to within
// the bound their two measured residuals set, by the DCT on a uniform axis
// and by dense eigenvectors on a stretched one; unknown backend names are
// input errors.
#define BOOST_TEST_MODULE cfd_pressure
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/pressure.hpp"
#include "bouncekit/error.hpp"

using namespace bouncekit::cfd;

namespace {

constexpr double rho = 998.0;

struct System {
  Grid grid;
  PoissonCoefficients c;
};

System planar_stretched() {
  Grid g(make_axis(0.0, {{1.0, 24, 1.08}, {0.5, 10, 1.0}}), make_refined_axis(-1.0, 1.0, 0.2, 0.2, 0.01, 0.2, 1.15),
         Geometry::planar);
  return {g, poisson_coefficients(g, Boundary::cavity(0.0), rho)};
}

System axisymmetric() {
  Grid g(make_axis(0.0, {{2.0, 30, 1.0}}), make_refined_axis(0.0, 1.0, 0.0, 0.05, 0.005, 0.1, 1.12),
         Geometry::axisymmetric);
  Boundary bc = Boundary::cavity(0.0);
  bc[Side::south].kind = BcKind::symmetry_axis;
  return {g, poisson_coefficients(g, bc, rho)};
}

System cavity_uniform() {
  Grid g(make_axis(0.0, {{1.0, 32, 1.0}}), make_axis(0.0, {{0.75, 24, 1.0}}), Geometry::planar);
  return {g, poisson_coefficients(g, Boundary::cavity(0.0), rho)};
}

// Stretched along x, uniform along y: the DCT runs along axis 2.
System planar_uniform_y() {
  Grid g(make_refined_axis(-1.0, 1.0, 0.2, 0.2, 0.01, 0.2, 1.15), make_axis(0.0, {{0.5, 20, 1.0}}), Geometry::planar);
  return {g, poisson_coefficients(g, Boundary::cavity(0.0), rho)};
}

System periodic_channel() {
  Grid g(make_axis(0.0, {{2.0, 20, 1.0}}), make_axis(0.0, {{1.0, 16, 1.1}}), Geometry::planar);
  Boundary bc = Boundary::cavity(0.0);
  bc[Side::west].kind = bc[Side::east].kind = BcKind::periodic;
  return {g, poisson_coefficients(g, bc, rho)};
}

// A mass imbalance like SIMPLE's: random, summing to zero over the closed domain.
CellField random_rhs(const Grid& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CellField b(g);
  double sum = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) sum += b(i, j) = g.cell_volume(i, j) * u(rng);
  for (double& x : b.data()) x -= sum / double(g.cells());
  return b;
}

// The residual r = b - A x of the pinned system (written out here from the
// header's definition, independently of the library's assembly), and the
// norms needed for the relative residual and the backward error.
struct Residual {
  double r2 = 0, b2 = 0, x_inf = 0, a_inf = 0;  // ||r||_2, ||b||_2, ||x||_inf, ||A||_inf (max row sum)
  double r_inf = 0, b_inf = 0;
};
Residual residual(const System& s, const CellField& b, const CellField& x) {
  const Grid& g = s.grid;
  const int nx = g.nx(), ny = g.ny();
  Residual out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double bi = b(i, j), ax = 0, row = 0;
      if (i == 0 && j == 0) {
        bi = 0.0, ax = x(0, 0), row = 1.0;
      } else {
        auto link = [&](double cf, int i2, int j2) {
          if (cf == 0) return;
          i2 = (i2 + nx) % nx;
          ax += cf * x(i, j);
          row += cf;
          if (i2 != 0 || j2 != 0) ax -= cf * x(i2, j2), row += cf;
        };
        link(s.c.cx(i, j), i - 1, j);
        link(s.c.cx(i + 1, j), i + 1, j);
        link(s.c.cy(i, j), i, j - 1);
        link(s.c.cy(i, j + 1), i, j + 1);
      }
      const double r = bi - ax;
      out.r2 += r * r;
      out.b2 += bi * bi;
      out.r_inf = std::max(out.r_inf, std::abs(r));
      out.b_inf = std::max(out.b_inf, std::abs(bi));
      out.x_inf = std::max(out.x_inf, std::abs(x(i, j)));
      out.a_inf = std::max(out.a_inf, row);
    }
  out.r2 = std::sqrt(out.r2);
  out.b2 = std::sqrt(out.b2);
  return out;
}

double max_abs_diff(const CellField& a, const CellField& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.data().size(); ++k) d = std::max(d, std::abs(a.data()[k] - b.data()[k]));
  return d;
}
double max_abs(const CellField& a) {
  double d = 0;
  for (double x : a.data()) d = std::max(d, std::abs(x));
  return d;
}

// LDLT: the normwise backward error ||r||_inf / (||A||_inf ||x||_inf + ||b||_inf)
// of a Cholesky-type solve is bounded by c(n) eps with c(n) a small multiple
// of the bandwidth (Higham, Accuracy and Stability, Thm 10.4): the factors
// of this banded matrix have ~ nx entries a row, and round-off grows like
// their count, so 10 nx eps is a generous bound (a few 1e-14 here) that a
// wrong solve (any wrong sign, index or pinned row) misses by orders of magnitude.
void check_ldlt_roundoff(const System& s, const CellField& b, const CellField& x) {
  const Residual r = residual(s, b, x);
  const double eta = r.r_inf / (r.a_inf * r.x_inf + r.b_inf);
  const double bound = 10.0 * s.grid.nx() * std::numeric_limits<double>::epsilon();
  BOOST_TEST_MESSAGE("ldlt backward error " << eta << " (bound " << bound << ")");
  BOOST_TEST(eta < bound);
}

double norm2(const CellField& a) {
  double s = 0;
  for (double x : a.data()) s += x * x;
  return std::sqrt(s);
}

// ||A^-1||_2 = 1 / lambda_min by power iteration on A^-1 (the LDLT solve),
// from a vector with no pinned component (the pinned block is the identity).
double inverse_norm(PressureSolver& ldlt, const Grid& g) {
  CellField v = random_rhs(g, 99), w(g);
  double lambda = 0;
  for (int it = 0; it < 300; ++it) {
    const double n = norm2(v);
    for (double& x : v.data()) x /= n;
    ldlt.solve(v, w);
    const double next = norm2(w);
    std::swap(v, w);
    if (std::abs(next - lambda) < 1e-6 * next) return next;
    lambda = next;
  }
  return lambda;
}

// Agreement, justified by CG's stopping test ||r_cg||_2 <= tol ||b||_2: with
// e = x_cg - x_ldlt = A^-1 (r_cg - r_ldlt) (r = b - A x of each),
//   ||e||_2 <= ||A^-1||_2 (tol ||b||_2 + ||r_ldlt||_2),
// ||A^-1||_2 measured by power iteration (it converges from below: a factor
// 1.1 covers its last digits). A wrong matrix (coefficient, sign, pinned
// link) in either backend makes e O(||x||), far above this bound.
void check_agree(const System& s, unsigned seed) {
  const double tol = 1e-10;
  auto ldlt = make_pressure_solver("ldlt");
  auto cg = make_pressure_solver("cg", {tol, 0});
  ldlt->factor(s.grid, s.c);
  cg->factor(s.grid, s.c);
  const CellField b = random_rhs(s.grid, seed);
  CellField x1(s.grid), x2(s.grid);
  ldlt->solve(b, x1);
  cg->solve(b, x2);
  check_ldlt_roundoff(s, b, x1);
  const Residual r1 = residual(s, b, x1), r2 = residual(s, b, x2);
  BOOST_TEST(r2.r2 <= tol * r2.b2 * (1 + 1e-3));  // CG's criterion, checked with the independent residual
  BOOST_TEST(cg->last_iterations() > 0);
  CellField e(s.grid);
  for (std::size_t k = 0; k < e.data().size(); ++k) e.data()[k] = x2.data()[k] - x1.data()[k];
  const double inv = inverse_norm(*ldlt, s.grid);
  const double bound = 1.1 * std::max(1.0, inv) * (tol * r1.b2 + r1.r2);
  BOOST_TEST_MESSAGE("cg: " << cg->last_iterations() << " iterations; ||x_cg - x_ldlt||_2 = " << norm2(e)
                            << " <= bound " << bound << " (||A^-1|| = " << inv << ", ||x|| = " << norm2(x1) << ")");
  BOOST_TEST(norm2(e) <= bound);
  BOOST_TEST(bound < 1e-6 * norm2(x1));  // the bound itself is tight enough to mean something
  BOOST_TEST(x1(0, 0) == 0.0);           // the pinned cell
  BOOST_TEST(std::abs(x2(0, 0)) <= bound);
}

// Separable against LDLT. Both are direct; with x_s, x_l their solutions and
// r = b - A x their residuals (measured with the independent residual()),
// e = x_s - x_l = A^-1 (r_l - r_s), so ||e||_2 <= ||A^-1||_2 (||r_s||_2 +
// ||r_l||_2): 1.1 covers the power iteration's last digits. The separable
// solve's own backward error is bounded as LDLT's (10 n eps, n the longer
// axis: its transforms and tridiagonal solves sum O(n) terms a node) times
// the condition of its eigenvector basis, sqrt(max W / min W) with W the
// transform axis' mass factor (V = W^-1/2 Q, Q orthogonal).
void check_separable(const System& s, const std::string& name, unsigned seed, const std::string& expect) {
  auto ldlt = make_pressure_solver("ldlt");
  auto sep = make_pressure_solver(name);
  ldlt->factor(s.grid, s.c);
  sep->factor(s.grid, s.c);
  BOOST_TEST_MESSAGE(name << ": " << sep->name());
  BOOST_TEST(sep->name().find(expect) != std::string::npos);
  const CellField b = random_rhs(s.grid, seed);
  CellField xl(s.grid), xs(s.grid);
  ldlt->solve(b, xl);
  sep->solve(b, xs);
  const Residual rl = residual(s, b, xl), rs = residual(s, b, xs);
  double wmax = 0, wmin = 1e300;
  const bool along1 = sep->name().find("along axis 1") != std::string::npos;
  const int n = along1 ? s.grid.nx() : s.grid.ny();
  for (int m = 0; m < n; ++m) {
    const double w = along1 ? s.grid.x().width(m) : s.grid.xface_area(m);
    wmax = std::max(wmax, w), wmin = std::min(wmin, w);
  }
  const double eta = rs.r_inf / (rs.a_inf * rs.x_inf + rs.b_inf);
  const double eta_bound = 10.0 * std::max(s.grid.nx(), s.grid.ny()) * std::numeric_limits<double>::epsilon() *
                           std::sqrt(wmax / wmin);
  const double inv = inverse_norm(*ldlt, s.grid);
  const double bound = 1.1 * inv * (rs.r2 + rl.r2);
  CellField e(s.grid);
  for (std::size_t k = 0; k < e.data().size(); ++k) e.data()[k] = xs.data()[k] - xl.data()[k];
  BOOST_TEST_MESSAGE("  backward error " << eta << " (bound " << eta_bound << "); ||x_s - x_l||_2 = " << norm2(e)
                                         << " <= " << bound << " (||x|| = " << norm2(xl) << ")");
  BOOST_TEST(eta < eta_bound);
  BOOST_TEST(norm2(e) <= bound);
  BOOST_TEST(bound < 1e-9 * norm2(xl));  // the bound itself is tight enough to mean something
  BOOST_TEST(xs(0, 0) == 0.0);           // the same pin as LDLT's
}

}  // namespace

BOOST_AUTO_TEST_CASE(separable_dense_planar_stretched) { check_separable(planar_stretched(), "separable", 5, "dense"); }
BOOST_AUTO_TEST_CASE(separable_dct_axisymmetric) { check_separable(axisymmetric(), "separable", 6, "DCT along axis 1"); }
BOOST_AUTO_TEST_CASE(separable_dct_cavity) { check_separable(cavity_uniform(), "auto", 7, "DCT along axis 2"); }
BOOST_AUTO_TEST_CASE(separable_dct_along_axis_2) { check_separable(planar_uniform_y(), "separable", 8, "DCT along axis 2"); }
BOOST_AUTO_TEST_CASE(separable_dense_periodic) { check_separable(periodic_channel(), "separable", 9, "dense eigenvectors along axis 1"); }

BOOST_AUTO_TEST_CASE(separable_refuses_a_non_separable_matrix) {
  System s = planar_stretched();
  s.c.cx(5, 3) *= 1.5;  // a face of another density
  auto sep = make_pressure_solver("separable");
  BOOST_CHECK_THROW(sep->factor(s.grid, s.c), bouncekit::InputError);
}

BOOST_AUTO_TEST_CASE(backends_agree_planar_stretched) { check_agree(planar_stretched(), 1); }

BOOST_AUTO_TEST_CASE(backends_agree_axisymmetric) { check_agree(axisymmetric(), 2); }

BOOST_AUTO_TEST_CASE(ldlt_periodic_at_roundoff) {
  const System s = periodic_channel();
  BOOST_REQUIRE(s.c.periodic1);
  auto ldlt = make_pressure_solver("ldlt");
  ldlt->factor(s.grid, s.c);
  const CellField b = random_rhs(s.grid, 3);
  CellField x(s.grid);
  ldlt->solve(b, x);
  check_ldlt_roundoff(s, b, x);
  // cg solves the periodic system too (the seam links keep it symmetric positive definite).
  auto cg = make_pressure_solver("cg");
  cg->factor(s.grid, s.c);
  CellField x2(s.grid);
  cg->solve(b, x2);
  BOOST_TEST(max_abs_diff(x, x2) / max_abs(x) < 1e-6);  // loose: the bound of check_agree applies here too
}

BOOST_AUTO_TEST_CASE(cg_reports_non_convergence) {
  const System s = planar_stretched();
  PressureSolverOptions opt;
  opt.max_iterations = 2;
  auto cg = make_pressure_solver("cg", opt);
  cg->factor(s.grid, s.c);
  CellField x(s.grid);
  BOOST_CHECK_EXCEPTION(cg->solve(random_rhs(s.grid, 4), x), bouncekit::NumericalError,
                        [](const bouncekit::NumericalError& e) {
                          return std::string(e.what()).find("did not converge") != std::string::npos;
                        });
}

BOOST_AUTO_TEST_CASE(solve_before_factor_is_numerical_error) {
  const System s = planar_stretched();
  CellField b(s.grid), x(s.grid);
  for (const char* name : {"ldlt", "cg", "separable", "auto"})
    BOOST_CHECK_THROW(make_pressure_solver(name)->solve(b, x), bouncekit::NumericalError);
}

BOOST_AUTO_TEST_CASE(unknown_backend_is_input_error) {
  BOOST_CHECK_THROW(make_pressure_solver("pfmg"), bouncekit::InputError);
  BOOST_CHECK_THROW(make_pressure_solver("LDLT"), bouncekit::InputError);
  BOOST_CHECK_THROW(make_pressure_solver(""), bouncekit::InputError);
  PressureSolverOptions bad;
  bad.tolerance = 0;
  BOOST_CHECK_THROW(make_pressure_solver("cg", bad), bouncekit::InputError);
}
