// The momentum predictor's line solver (cfd/src/line_solver.hpp). Its sweeps
// stop on a residual gathered during the column pass (sum (aE dx_E)^2: only
// the east links change after a column is solved) instead of a separate
// pass; these tests hold that residual to the full one, sweep by sweep, and
// check that a periodic (cyclic) system converges to its solution.
#define BOOST_TEST_MODULE cfd_line_solver
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "line_solver.hpp"

using bouncekit::cfd::detail::adi;
using bouncekit::cfd::detail::residual_l2;
using bouncekit::cfd::detail::System;

namespace {

// A diagonally dominant 5-point system like the predictor's: random links,
// a_P = (sum of links) * (1 + margin), a fixed (identity) row here and there.
System random_system(int ni, int nj, bool cyclic, unsigned seed) {
  System s(ni, nj);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> link(0.1, 1.0), rhs(-1.0, 1.0);
  s.cyclic = cyclic;
  s.np = cyclic ? ni - 1 : ni;  // cyclic: column ni-1 is a copy of column 0
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const std::size_t k = std::size_t(j) * ni + i;
      s.b[k] = rhs(rng);
      if (!cyclic && (i == 0 || (i + j) % 11 == 5)) continue;  // fixed node: aP 1, no links
      if (i >= s.np) continue;                                  // the copy column
      double sum = 0;
      if (i > 0) sum += s.aW[k] = link(rng);
      if (i + 1 < s.np) sum += s.aE[k] = link(rng);
      if (j > 0) sum += s.aS[k] = link(rng);
      if (j + 1 < nj) sum += s.aN[k] = link(rng);
      if (cyclic && i == 0) sum += s.wW[k] = link(rng);
      if (cyclic && i == s.np - 1) sum += s.wE[k] = link(rng);
      s.aP[k] = 1.3 * sum;
    }
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_fused_residual_is_the_full_residual_after_every_sweep) {
  const System s = random_system(17, 11, false, 7);
  const std::vector<double> x0(s.aP.size(), 0.0);
  const double r0 = residual_l2(s, x0);
  std::vector<double> fused, x = x0;
  const int n = adi(s, x, 6, 0.0, &fused);  // reduction 0: all 6 sweeps
  BOOST_TEST(n == 6);
  BOOST_TEST(fused.size() == 6u);
  for (int k = 1; k <= 6; ++k) {
    std::vector<double> xk = x0;
    adi(s, xk, k, 0.0);  // the same first k sweeps
    const double full = residual_l2(s, xk);
    // Both are the l2 norm of the same residual vector, summed in another
    // order: they agree to round-off of |b| ~ 1, far below r0 * 1e-6 (the
    // residual after six sweeps, measured ~1e-4 r0).
    BOOST_TEST(std::abs(fused[k - 1] - full) <= 1e-12 * r0, "sweep " << k << ": fused " << fused[k - 1]
                                                                      << ", full " << full);
    BOOST_TEST(full < r0);  // and the sweeps converge
  }
}

BOOST_AUTO_TEST_CASE(the_sweeps_stop_at_the_first_residual_below_the_reduction) {
  const System s = random_system(17, 11, false, 11);
  std::vector<double> x(s.aP.size(), 0.0), res;
  const double r0 = residual_l2(s, x);
  const int n = adi(s, x, 50, 1e-3, &res);
  BOOST_REQUIRE(n >= 2);
  BOOST_TEST(res.back() <= 1e-3 * r0);
  BOOST_TEST(res[res.size() - 2] > 1e-3 * r0);
  BOOST_TEST(residual_l2(s, x) <= 1e-3 * r0 * (1 + 1e-9));  // the full residual agrees
}

BOOST_AUTO_TEST_CASE(a_cyclic_system_converges_and_keeps_its_copy_column) {
  const System s = random_system(13, 9, true, 3);
  std::vector<double> x(s.aP.size(), 0.0);
  const double r0 = residual_l2(s, x);
  adi(s, x, 200, 1e-13);
  // Converged to 1e-13 of r0 (dominance 1.3: ~0.3 per sweep, far within 200).
  BOOST_TEST(residual_l2(s, x) <= 1e-13 * r0);
  for (int j = 0; j < s.nj; ++j)  // the copy column equals column 0 exactly
    BOOST_TEST(x[std::size_t(j) * s.ni + s.np] == x[std::size_t(j) * s.ni]);
}
