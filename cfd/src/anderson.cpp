#include "bouncekit/cfd/anderson.hpp"

#include <algorithm>

#include "bouncekit/error.hpp"

namespace bouncekit::cfd {

AndersonMixer::AndersonMixer(int depth, double u_ref, double rho, double dt, std::vector<std::size_t> fx_faces,
                             std::vector<std::size_t> fy_faces, const FlowState& x0)
    : m_(depth), fx_faces_(std::move(fx_faces)), fy_faces_(std::move(fy_faces)) {
  if (depth < 1) throw InputError("anderson: depth must be >= 1");
  if (!(u_ref > 0 && rho > 0 && dt > 0)) throw InputError("anderson: the weights need u_ref, rho, dt > 0");
  wu_ = 1.0 / u_ref;
  wp_ = 1.0 / (rho * u_ref * u_ref);
  wf_ = dt / (rho * u_ref);
  n_u_ = x0.u.data().size();
  n_v_ = x0.v.data().size();
  n_p_ = x0.p.data().size();
  const Eigen::Index N = Eigen::Index(n_u_ + n_v_ + n_p_ + fx_faces_.size() + fy_faces_.size());
  x_.resize(N);
  g_.resize(N);
  f_.resize(N);
  g_prev_.resize(N);
  f_prev_.resize(N);
  dF_.resize(N, m_);
  dG_.resize(N, m_);
  gather(x0, x_.data());
}

void AndersonMixer::gather(const FlowState& s, double* out) const {
  out = std::copy(s.u.data().begin(), s.u.data().end(), out);
  out = std::copy(s.v.data().begin(), s.v.data().end(), out);
  out = std::copy(s.p.data().begin(), s.p.data().end(), out);
  for (std::size_t n : fx_faces_) *out++ = s.fx.data()[n];
  for (std::size_t n : fy_faces_) *out++ = s.fy.data()[n];
}

void AndersonMixer::scatter(const double* in, FlowState& s) const {
  std::copy(in, in + n_u_, s.u.data().begin());
  in += n_u_;
  std::copy(in, in + n_v_, s.v.data().begin());
  in += n_v_;
  std::copy(in, in + n_p_, s.p.data().begin());
  in += n_p_;
  for (std::size_t n : fx_faces_) s.fx.data()[n] = *in++;
  for (std::size_t n : fy_faces_) s.fy.data()[n] = *in++;
}

void AndersonMixer::mix(FlowState& s) {
  gather(s, g_.data());
  // f = W (g - x), and the new difference columns, in one pass per segment.
  const std::size_t seg[3] = {n_u_ + n_v_, n_u_ + n_v_ + n_p_, std::size_t(g_.size())};
  const double w[3] = {wu_, wp_, wf_};
  double* dF = dF_.col(next_).data();
  double* dG = dG_.col(next_).data();
  std::size_t n = 0;
  for (int k = 0; k < 3; ++k)
    for (; n < seg[k]; ++n) {
      f_[Eigen::Index(n)] = w[k] * (g_[Eigen::Index(n)] - x_[Eigen::Index(n)]);
      if (!first_) {
        dF[n] = f_[Eigen::Index(n)] - f_prev_[Eigen::Index(n)];
        dG[n] = g_[Eigen::Index(n)] - g_prev_[Eigen::Index(n)];
      }
    }
  std::swap(f_, f_prev_);  // f_prev_ now holds this iteration's residual
  std::swap(g_, g_prev_);
  if (first_) {
    first_ = false;
    x_ = g_prev_;  // plain SIMPLE: the step's first iterate has no history
    return;
  }
  next_ = (next_ + 1) % m_;
  cols_ = std::min(cols_ + 1, m_);
  // The least-squares problem by column-pivoting QR (a column that repeats
  // another gets no weight). The normal equations square dF's condition: on a
  // linear map with three rates (tests/unit/test_cfd_anderson.cpp) they left
  // 2e-7 of the error where QR leaves 1e-12, at the same cost per step here.
  const Eigen::VectorXd gamma = dF_.leftCols(cols_).colPivHouseholderQr().solve(f_prev_);
  x_.noalias() = g_prev_ - dG_.leftCols(cols_) * gamma;
  scatter(x_.data(), s);
}

}  // namespace bouncekit::cfd
