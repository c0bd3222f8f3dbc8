// The p' equation solved by separation of variables (matrix diagonalisation,
// Lynch, Rice & Thomas 1964): an exact direct solver for the p' matrix of
// pressure.hpp. On a tensor-product grid with one density its coefficients
// are products of one-dimensional factors,
//   cx(i, j) = W2_j k1_i,  W2_j = xface_area(j),  k1_i = 1 / (rho centre_gap1(i)),
//   cy(i, j) = W1_i k2_j,  W1_i = width1(i),      k2_j = metric_face(j) / (rho centre_gap2(j)),
// so M p = W2 (L1 p) + W1 (L2 p), L the 1-D Neumann (axis 1: or periodic)
// second differences with the face factors k. Along the transform axis "a"
// the generalised eigenproblem La v = lambda Wa v (V^T Wa V = I) splits M
// into one tridiagonal system along the other axis "b" per mode k:
//   (lambda_k Wb + Lb) p^_k = (V^T r)_k,   p = V p^.
// On a uniform axis V is the DCT-II basis (FFTW's REDFT10 / REDFT01:
// O(n log n) per line); on a stretched one it is dense (Eigen's symmetric
// eigensolver once per run, then O(n_a^2) per line). Mode 0 (the constant)
// is singular: its node 0 is fixed, and the result shifted so that
// p'(0, 0) = 0, the LDLT backend's pin.
#include <fftw3.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <utility>
#include <vector>

#include "bouncekit/error.hpp"
#include "pressure_backends.hpp"

namespace bouncekit::cfd::detail {
namespace {

// One FFTW r2r plan, move-only. FFTW_ESTIMATE: the plan, and so the
// round-off of every solve, does not depend on timings (a resumed run stays
// bit-identical). The planner is not thread-safe: plans are made under a lock.
class R2rPlan {
 public:
  R2rPlan() = default;
  R2rPlan(int n, int howmany, int stride, int dist, double* data, fftw_r2r_kind kind) {
    static std::mutex planner;
    const std::lock_guard<std::mutex> lock(planner);
    plan_ = fftw_plan_many_r2r(1, &n, howmany, data, nullptr, stride, dist, data, nullptr, stride, dist, &kind,
                               FFTW_ESTIMATE);
    if (!plan_) throw NumericalError("pressure: FFTW could not plan " + std::to_string(howmany) + " DCTs of " +
                                     std::to_string(n) + " points");
  }
  R2rPlan(R2rPlan&& o) noexcept : plan_(std::exchange(o.plan_, nullptr)) {}
  R2rPlan& operator=(R2rPlan&& o) noexcept {
    std::swap(plan_, o.plan_);
    return *this;
  }
  R2rPlan(const R2rPlan&) = delete;
  R2rPlan& operator=(const R2rPlan&) = delete;
  ~R2rPlan() {
    if (plan_) fftw_destroy_plan(plan_);
  }
  void run() const { fftw_execute(plan_); }

 private:
  fftw_plan plan_ = nullptr;
};

// fftw_malloc'd (SIMD-aligned) storage, move-only.
class FftwBuffer {
 public:
  FftwBuffer() = default;
  explicit FftwBuffer(std::size_t n) : p_(fftw_alloc_real(n)) {
    if (!p_) throw NumericalError("pressure: FFTW could not allocate " + std::to_string(n) + " values");
  }
  FftwBuffer(FftwBuffer&& o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
  FftwBuffer& operator=(FftwBuffer&& o) noexcept {
    std::swap(p_, o.p_);
    return *this;
  }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  ~FftwBuffer() {
    if (p_) fftw_free(p_);
  }
  double* data() const { return p_; }

 private:
  double* p_ = nullptr;
};

// One axis' factors: the mass W per cell and the face factors k (k[0], k[n]:
// the boundary faces, 0 unless periodic, then both the seam's).
struct AxisFactors {
  std::vector<double> W, k;
  int n() const { return int(W.size()); }
};

bool uniform(const std::vector<double>& w) {
  return std::all_of(w.begin(), w.end(), [&](double x) { return std::abs(x - w[0]) <= 1e-12 * w[0]; });
}

class SeparableSolver final : public PressureSolver {
 public:
  std::string name() const override {
    return std::string("separable: ") + (dct_ ? "DCT" : "dense eigenvectors") + " along axis " +
           std::to_string(a_ + 1) + ", tridiagonal along axis " + std::to_string(2 - a_);
  }
  void factor(const Grid& g, const PoissonCoefficients& c) override;
  void solve(const CellField& rhs, CellField& x) override;

 private:
  void tridiagonal(double* t) const;
  int nx_ = 0, ny_ = 0;
  int a_ = 0;         // 0: transform along axis 1 (i), tridiagonal along axis 2 (j); 1: the other way
  bool dct_ = false;  // the transform axis is uniform: the DCT by FFTW
  int na_ = 0, nb_ = 0;
  std::size_t sk_ = 1, sm_ = 1;   // strides of mode k and of node m along b in the grid's layout
  std::vector<double> kb_;        // Lb's face factors
  std::vector<double> inv_, up_;  // per (k, m): the Thomas factors of mode k's system
  double scale_ = 1;              // the DCT pair's normalisation, folded into the right-hand side
  FftwBuffer buf_;                // DCT: the field being transformed (the grid's layout)
  R2rPlan forward_, backward_;
  Eigen::MatrixXd V_, work_, hat_;  // dense: the eigenvectors (columns), the field and its transform
};

void SeparableSolver::factor(const Grid& g, const PoissonCoefficients& c) {
  nx_ = g.nx(), ny_ = g.ny();
  const Axis &X = g.x(), &Y = g.y();
  // rho from the coefficients (poisson_coefficients: cx = W2 / (rho gap)).
  const double rho = nx_ > 1    ? g.xface_area(0) / (c.cx(1, 0) * X.centre_gap(1))
                     : ny_ > 1  ? g.yface_area(0, 1) / (c.cy(0, 1) * Y.centre_gap(1))
                                : 1.0;
  if (!(rho > 0) || !std::isfinite(rho)) throw InputError("pressure: separable backend: no density in the p' matrix");
  AxisFactors f1, f2;
  f1.W.resize(nx_), f1.k.assign(nx_ + 1, 0.0);
  f2.W.resize(ny_), f2.k.assign(ny_ + 1, 0.0);
  for (int i = 0; i < nx_; ++i) f1.W[i] = X.width(i);
  for (int i = 1; i < nx_; ++i) f1.k[i] = 1.0 / (rho * X.centre_gap(i));
  if (c.periodic1) f1.k[0] = f1.k[nx_] = 1.0 / (rho * 0.5 * (X.width(nx_ - 1) + X.width(0)));
  for (int j = 0; j < ny_; ++j) f2.W[j] = g.xface_area(j);
  for (int j = 1; j < ny_; ++j) f2.k[j] = g.metric_face(j) / (rho * Y.centre_gap(j));
  // Checked, not assumed: the coefficients are these products (one density, a tensor grid).
  auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); };
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i <= nx_; ++i)
      if (!close(c.cx(i, j), f2.W[j] * f1.k[i]))
        throw InputError("pressure: separable backend: the p' coefficients are not separable (x-face " +
                         std::to_string(i) + "," + std::to_string(j) + ")");
  for (int j = 0; j <= ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      if (!close(c.cy(i, j), f1.W[i] * f2.k[j]))
        throw InputError("pressure: separable backend: the p' coefficients are not separable (y-face " +
                         std::to_string(i) + "," + std::to_string(j) + ")");
  // The transform axis: a uniform one (the DCT; axis 2 only when planar, its
  // metric being 1), else the shorter; along axis 1 if it is periodic (the
  // tridiagonal solves are not cyclic).
  const bool dct1 = uniform(f1.W) && !c.periodic1;
  const bool dct2 = uniform(f2.W) && uniform(std::vector<double>(f2.k.begin() + 1, f2.k.end() - 1));
  a_ = c.periodic1 ? 0 : dct1 != dct2 ? (dct1 ? 0 : 1) : (nx_ <= ny_ ? 0 : 1);
  dct_ = a_ == 0 ? dct1 : dct2;
  const AxisFactors& fa = a_ == 0 ? f1 : f2;
  const AxisFactors& fb = a_ == 0 ? f2 : f1;
  na_ = fa.n(), nb_ = fb.n();
  sk_ = a_ == 0 ? 1 : std::size_t(nx_);
  sm_ = a_ == 0 ? std::size_t(nx_) : 1;
  kb_ = fb.k;
  std::vector<double> lambda(std::size_t(na_), 0.0);  // La v = lambda Wa v
  if (dct_) {
    // Uniform: La = k T (T the Neumann second difference), Wa = h; T's
    // eigenvalues 4 sin^2(pi k / 2n) on cos(pi k (m + 1/2) / n). REDFT01 of
    // REDFT10 is 2n times the identity, the cosines' norms folded in: 1 / (2 n h).
    const double h = fa.W[0], k = na_ > 1 ? fa.k[1] : 0.0;
    for (int m = 0; m < na_; ++m) {
      const double s = std::sin(std::numbers::pi * m / (2.0 * na_));
      lambda[m] = 4 * s * s * k / h;
    }
    scale_ = 1.0 / (2.0 * na_ * h);
    buf_ = FftwBuffer(std::size_t(nx_) * ny_);
    const int stride = int(sk_), dist = int(sm_);
    forward_ = R2rPlan(na_, nb_, stride, dist, buf_.data(), FFTW_REDFT10);
    backward_ = R2rPlan(na_, nb_, stride, dist, buf_.data(), FFTW_REDFT01);
  } else {
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(na_, na_);  // Wa^-1/2 La Wa^-1/2
    for (int m = 0; m < na_; ++m) {
      const int w = m == 0 ? na_ - 1 : m - 1, e = m + 1 == na_ ? 0 : m + 1;
      S(m, m) += (fa.k[m] + fa.k[m + 1]) / fa.W[m];
      if (fa.k[m] != 0) S(m, w) -= fa.k[m] / std::sqrt(fa.W[m] * fa.W[w]);
      if (fa.k[m + 1] != 0) S(m, e) -= fa.k[m + 1] / std::sqrt(fa.W[m] * fa.W[e]);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
    if (es.info() != Eigen::Success) throw NumericalError("pressure: separable backend: the eigensolver failed");
    V_ = es.eigenvectors();
    for (int m = 0; m < na_; ++m) V_.row(m) /= std::sqrt(fa.W[m]);
    for (int m = 0; m < na_; ++m) lambda[m] = es.eigenvalues()[m];
    lambda[0] = 0;  // the constant (no open boundary): exactly, not round-off of either sign
    scale_ = 1.0;
    work_.resize(nx_, ny_);  // the grid's layout: column j is row j of the grid
    hat_.resize(nx_, ny_);
  }
  // Thomas factors: row m of mode k is -kb[m] p_{m-1} + d p_m - kb[m+1] p_{m+1}.
  inv_.assign(std::size_t(na_) * nb_, 0.0);
  up_.assign(inv_.size(), 0.0);
  for (int k = 0; k < na_; ++k) {
    double c_prev = 0;
    for (int m = 0; m < nb_; ++m) {
      const std::size_t q = std::size_t(k) * sk_ + std::size_t(m) * sm_;
      if (k == 0 && m == 0) continue;  // mode 0's node 0 is fixed (inv = up = 0: p^ = 0 there)
      const double den = lambda[k] * fb.W[m] + fb.k[m] + fb.k[m + 1] - fb.k[m] * c_prev;
      if (!(den > 0)) throw NumericalError("pressure: separable backend: mode " + std::to_string(k) + " is singular");
      inv_[q] = 1.0 / den;
      up_[q] = (m + 1 < nb_ ? fb.k[m + 1] : 0.0) * inv_[q];
      c_prev = up_[q];
    }
  }
}

// Solves every mode's system in place (t in the grid's layout, mode k in place of node k along a).
void SeparableSolver::tridiagonal(double* t) const {
  // Forward: d_m = (t_m + kb[m] d_{m-1}) inv_m; back: p_m = d_m + up_m p_{m+1}.
  // Axis 1 transformed: the modes are contiguous, so the inner loop runs over them.
  if (a_ == 0) {
    for (int m = 0; m < nb_; ++m) {
      double* row = t + std::size_t(m) * sm_;
      const double* inv = inv_.data() + std::size_t(m) * sm_;
      const double lo = kb_[m];
      if (m == 0)
        for (int k = 0; k < na_; ++k) row[k] = row[k] * scale_ * inv[k];
      else
        for (int k = 0; k < na_; ++k) row[k] = (row[k] * scale_ + lo * row[k - std::ptrdiff_t(sm_)]) * inv[k];
    }
    for (int m = nb_ - 2; m >= 0; --m) {
      double* row = t + std::size_t(m) * sm_;
      const double* up = up_.data() + std::size_t(m) * sm_;
      for (int k = 0; k < na_; ++k) row[k] += up[k] * row[k + std::ptrdiff_t(sm_)];
    }
    return;
  }
  for (int k = 0; k < na_; ++k) {
    double* line = t + std::size_t(k) * sk_;
    const double* inv = inv_.data() + std::size_t(k) * sk_;
    const double* up = up_.data() + std::size_t(k) * sk_;
    double d = line[0] * scale_ * inv[0];
    line[0] = d;
    for (int m = 1; m < nb_; ++m) line[m] = d = (line[m] * scale_ + kb_[m] * d) * inv[m];
    for (int m = nb_ - 2; m >= 0; --m) line[m] += up[m] * line[m + 1];
  }
}

void SeparableSolver::solve(const CellField& rhs, CellField& x) {
  if (nx_ == 0) throw NumericalError("pressure: solve before factor");
  const std::size_t n = std::size_t(nx_) * ny_;
  double* out = x.data().data();
  if (dct_) {
    std::copy(rhs.data().begin(), rhs.data().end(), buf_.data());
    forward_.run();
    tridiagonal(buf_.data());
    backward_.run();
    const double p0 = buf_.data()[0];
    for (std::size_t q = 0; q < n; ++q) out[q] = buf_.data()[q] - p0;
    return;
  }
  const Eigen::Map<const Eigen::MatrixXd> r(rhs.data().data(), nx_, ny_);  // column j: row j of the grid
  if (a_ == 0)
    hat_.noalias() = V_.transpose() * r;
  else
    hat_.noalias() = r * V_;
  tridiagonal(hat_.data());
  if (a_ == 0)
    work_.noalias() = V_ * hat_;
  else
    work_.noalias() = hat_ * V_.transpose();
  const double p0 = work_(0, 0);
  for (std::size_t q = 0; q < n; ++q) out[q] = work_.data()[q] - p0;
}

}  // namespace

std::unique_ptr<PressureSolver> make_separable_solver() { return std::make_unique<SeparableSolver>(); }

bool separable_is_cheaper(const Grid& g, const PoissonCoefficients& c) {
  auto uniform_axis = [](const Axis& a) {
    for (int i = 1; i < a.cells(); ++i)
      if (std::abs(a.width(i) - a.width(0)) > 1e-12 * a.width(0)) return false;
    return true;
  };
  if ((uniform_axis(g.x()) && !c.periodic1) || (uniform_axis(g.y()) && g.geometry() == Geometry::planar)) return true;
  return std::min(g.nx(), g.ny()) <= kDenseSeparableMax;
}

}  // namespace bouncekit::cfd::detail
