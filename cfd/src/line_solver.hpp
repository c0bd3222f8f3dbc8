#pragma once
// The momentum predictor's linear solver (momentum.cpp), internal to cfd/:
// a 5-point system on a staggered field and its alternating-direction line
// Gauss-Seidel, here so that unit.cfd_line_solver can check the residual
// the sweeps stop on against the full one.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace bouncekit::cfd::detail {

// A 5-point system on an (ni, nj) field, i fastest; fixed nodes are identity rows.
// Periodic in i (np < ni or wW/wE set): column 0 links west to column np-1
// (wW) and column np-1 east to column 0 (wE); columns np..ni-1 are copies
// of columns 0..ni-np-1 (u(nx, j) = u(0, j)). The row sweeps solve the
// seam links implicitly (cyclic tridiagonal): lagging them made the loose
// inner solve too inexact for SIMPLE (outer iterations diverged on a
// uniform periodic channel). The column sweeps take them from the latest iterate.
struct System {
  int ni = 0, nj = 0, np = 0;
  bool cyclic = false;  // periodic in i: rows are solved as cyclic tridiagonal systems
  std::vector<double> aP, aW, aE, aS, aN, wW, wE, b;
  System(int ni_, int nj_)
      : ni(ni_), nj(nj_), np(ni_), aP(std::size_t(ni) * nj, 1.0), aW(aP.size(), 0.0), aE(aP.size(), 0.0),
        aS(aP.size(), 0.0), aN(aP.size(), 0.0), wW(aP.size(), 0.0), wE(aP.size(), 0.0), b(aP.size(), 0.0) {}
  double seam(const std::vector<double>& x, std::size_t k, int i) const {
    double r = 0;
    if (i == 0) r += wW[k] * x[k + np - 1];
    if (i == np - 1) r += wE[k] * x[k - (np - 1)];
    return r;
  }
  void copy_columns(std::vector<double>& x) const {
    for (int j = 0; j < nj; ++j)
      for (int i = np; i < ni; ++i) x[std::size_t(j) * ni + i] = x[std::size_t(j) * ni + i - np];
  }
};

inline double residual_l2(const System& s, const std::vector<double>& x) {
  const int ni = s.ni, nj = s.nj;
  double r2 = 0;
  for (int j = 0; j < nj; ++j) {
    const std::size_t k0 = std::size_t(j) * ni;
    const double* xs = j > 0 ? &x[k0 - ni] : nullptr;
    const double* xn = j + 1 < nj ? &x[k0 + ni] : nullptr;
    for (int i = 0; i < s.np; ++i) {
      const std::size_t k = k0 + i;
      double r = s.b[k] - s.aP[k] * x[k] + s.seam(x, k, i);
      if (i > 0) r += s.aW[k] * x[k - 1];
      if (i + 1 < ni) r += s.aE[k] * x[k + 1];
      if (xs) r += s.aS[k] * xs[i];
      if (xn) r += s.aN[k] * xn[i];
      r2 += r * r;
    }
  }
  return std::sqrt(r2);
}

// The LU factors of every row and every column of a System: the line
// matrices do not change between sweeps, so each is factored once per solve
// and a sweep is two substitutions per line, without divisions.
// Line -lo x[m-1] + di x[m] - up x[m+1] = r: inv[m] = 1 / (di - lo c[m-1]),
// c[m] = up inv[m]; forward d[m] = (r + lo d[m-1]) inv[m]; back x[m] = d[m] + c[m] x[m+1].
// Periodic rows are cyclic tridiagonal (Sherman-Morrison, Numerical Recipes'
// cyclic): the factors are of the modified matrix, and the correction vector
// z with its denominator is also fixed.
// The storage is kept between factorisations of same-sized systems.
struct LineFactors {
  std::vector<double> row_c, row_inv, col_c, col_inv, z;
  std::vector<double> z_den, beta_over_gamma;  // per row (cyclic only)
  LineFactors() = default;
  explicit LineFactors(const System& s) { factor(s); }
  void factor(const System& s) {
    for (auto* v : {&row_c, &row_inv, &col_c, &col_inv}) v->resize(s.aP.size());
    const int ni = s.ni, nj = s.nj, n = s.cyclic ? s.np : ni;
    // Cyclic rows: the first and last diagonals of the modified matrix.
    std::vector<double> d0(nj), dn(nj), beta(nj, 0.0), gamma(nj, 0.0), alpha(nj, 0.0);
    for (int j = 0; j < nj; ++j) {
      const std::size_t k0 = std::size_t(j) * ni;
      d0[j] = s.aP[k0];
      dn[j] = s.aP[k0 + n - 1];
      if (!s.cyclic) continue;
      beta[j] = -s.wW[k0];           // matrix entry (0, n-1)
      alpha[j] = -s.wE[k0 + n - 1];  // matrix entry (n-1, 0)
      gamma[j] = -s.aP[k0];
      d0[j] -= gamma[j];
      dn[j] -= alpha[j] * beta[j] / gamma[j];
    }
    // Each line's recurrence waits on a division per node, so a block of
    // rows is eliminated together: their chains overlap in the pipeline.
    // The arithmetic of each line is unchanged (measured: 8% of a cavity
    // step in the line-by-line order).
    constexpr int kBlock = 8;
    for (int j0 = 0; j0 < nj; j0 += kBlock) {
      const int j1 = std::min(nj, j0 + kBlock);
      for (int i = 0; i < n; ++i)
        for (int j = j0; j < j1; ++j) {
          const std::size_t k = std::size_t(j) * ni + i;
          const double di = i == 0 ? d0[j] : i == n - 1 ? dn[j] : s.aP[k];
          const double den = di - (i > 0 ? s.aW[k] * row_c[k - 1] : 0.0);
          row_inv[k] = 1.0 / den;
          row_c[k] = (i + 1 < n ? s.aE[k] : 0.0) * row_inv[k];
        }
    }
    if (s.cyclic) {
      z.assign(s.aP.size(), 0.0);
      z_den.resize(nj);
      beta_over_gamma.resize(nj);
      std::vector<double> r(n);
      for (int j = 0; j < nj; ++j) {
        const std::size_t k0 = std::size_t(j) * ni;
        std::fill(r.begin(), r.end(), 0.0);
        r[0] = gamma[j];
        r[n - 1] = alpha[j];
        solve_row(s, k0, n, r.data(), &z[k0]);
        beta_over_gamma[j] = beta[j] / gamma[j];
        z_den[j] = 1.0 + z[k0] + beta_over_gamma[j] * z[k0 + n - 1];
      }
    }
    // The columns, one row of nodes at a time: contiguous and independent.
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const std::size_t k = std::size_t(j) * ni + i;
        const double den = s.aP[k] - (j > 0 ? s.aS[k] * col_c[k - ni] : 0.0);
        col_inv[k] = 1.0 / den;
        col_c[k] = (j + 1 < nj ? s.aN[k] : 0.0) * col_inv[k];
      }
  }
  // Row starting at k0, n nodes: x = M^-1 r (x may alias r).
  void solve_row(const System& s, std::size_t k0, int n, const double* r, double* x) const {
    double d = r[0] * row_inv[k0];
    x[0] = d;
    for (int i = 1; i < n; ++i) x[i] = d = (r[i] + s.aW[k0 + i] * d) * row_inv[k0 + i];
    for (int i = n - 2; i >= 0; --i) x[i] += row_c[k0 + i] * x[i + 1];
  }
};

// Alternating-direction line Gauss-Seidel: rows along i, then columns along j,
// each line solved exactly with the neighbour lines from the latest iterate,
// until the residual has dropped by `reduction` or max_sweeps; returns the
// sweeps taken. `residuals`, if given, receives the residual after each sweep
// (the one the stopping test used: unit.cfd_line_solver checks it).
// `work`, if given, holds the factors' storage between calls.
inline int adi(const System& s, std::vector<double>& x, int max_sweeps, double reduction,
               std::vector<double>* residuals = nullptr, LineFactors* work = nullptr) {
  const int ni = s.ni, nj = s.nj, n = s.cyclic ? s.np : ni;
  const double r0 = residual_l2(s, x);
  if (r0 == 0) {
    s.copy_columns(x);
    return 0;
  }
  LineFactors local;
  LineFactors& lu = work ? *work : local;
  lu.factor(s);
  std::vector<double> r(std::max(ni, nj));
  int sweep = 0;
  for (; sweep < max_sweeps;) {
    ++sweep;
    for (int j = 0; j < nj; ++j) {  // rows along i
      const std::size_t k0 = std::size_t(j) * ni;
      for (int i = 0; i < n; ++i) r[i] = s.b[k0 + i];
      if (j > 0)
        for (int i = 0; i < n; ++i) r[i] += s.aS[k0 + i] * x[k0 + i - ni];
      if (j + 1 < nj)
        for (int i = 0; i < n; ++i) r[i] += s.aN[k0 + i] * x[k0 + i + ni];
      lu.solve_row(s, k0, n, r.data(), &x[k0]);
      if (!s.cyclic) continue;
      const double fact = (x[k0] + lu.beta_over_gamma[j] * x[k0 + n - 1]) / lu.z_den[j];
      for (int i = 0; i < n; ++i) x[k0 + i] -= fact * lu.z[k0 + i];
      for (int i = n; i < ni; ++i) x[k0 + i] = x[k0 + i - n];
    }
    // After the column pass only the east links of each column have changed
    // since it was solved, so (non-periodic) the residual is sum (aE dx_E)^2,
    // gathered while the east column is written: no separate residual pass.
    double r2 = 0;
    for (int i = 0; i < ni; ++i) {  // columns along j
      double d = 0;
      for (int j = 0; j < nj; ++j) {
        const std::size_t k = std::size_t(j) * ni + i;
        double rhs = s.b[k] + s.seam(x, k, i);
        if (i > 0) rhs += s.aW[k] * x[k - 1];
        if (i + 1 < ni) rhs += s.aE[k] * x[k + 1];
        d = (rhs + (j > 0 ? s.aS[k] * d : 0.0)) * lu.col_inv[k];
        r[j] = d;
      }
      for (int j = nj - 1; j >= 0; --j) {
        const std::size_t k = std::size_t(j) * ni + i;
        const double old = x[k];
        x[k] = j + 1 < nj ? r[j] + lu.col_c[k] * x[k + ni] : r[j];
        if (i > 0) {
          const double rw = s.aE[k - 1] * (x[k] - old);
          r2 += rw * rw;
        }
      }
    }
    s.copy_columns(x);
    const double res = s.cyclic ? residual_l2(s, x) : std::sqrt(r2);
    if (residuals) residuals->push_back(res);
    if (res <= reduction * r0) break;
  }
  return sweep;
}

}  // namespace bouncekit::cfd::detail
