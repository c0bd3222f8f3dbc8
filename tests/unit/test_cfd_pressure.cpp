// The p' solver backends (cfd/pressure.hpp): "ldlt" and "cg" solve the same
// pinned p' system on a stretched planar grid, an axisymmetric one and (ldlt)
// a periodic channel; unknown backend names are input errors.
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

}  // namespace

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
  for (const char* name : {"ldlt", "cg"}) BOOST_CHECK_THROW(make_pressure_solver(name)->solve(b, x), bouncekit::NumericalError);
}

BOOST_AUTO_TEST_CASE(unknown_backend_is_input_error) {
  BOOST_CHECK_THROW(make_pressure_solver("pfmg"), bouncekit::InputError);
  BOOST_CHECK_THROW(make_pressure_solver("LDLT"), bouncekit::InputError);
  BOOST_CHECK_THROW(make_pressure_solver(""), bouncekit::InputError);
  PressureSolverOptions bad;
  bad.tolerance = 0;
  BOOST_CHECK_THROW(make_pressure_solver("cg", bad), bouncekit::InputError);
}
