// The EHD film driven along a given path (ehd.hpp, EhdFilm).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/quadrature.hpp"
#include "bouncekit/reduced/cvode.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "ehd_system.hpp"

namespace bouncekit::reduced {

EhdFilm::EhdFilm(double epsilon, EhdGrid grid, double rtol) : eps_(epsilon), rtol_(rtol) {
  if (!(epsilon >= 0 && epsilon <= 1)) throw InputError("EHD film: epsilon must be in [0, 1]");
  EhdParams p;
  p.epsilon = epsilon;
  p.grid = grid;
  p.St = 1;
  op_ = ehd_operator(p);
}

void EhdFilm::start(double X, double Xdot) {
  const auto& op = op_->impl();
  P_.assign(std::size_t(op.N), 0.0);
  if (eps_ > 0) {
    Eigen::VectorXd Pv;
    if (!quasi_steady_elastic(op, eps_, X, Xdot, Pv))
      throw NumericalError("EHD film: the quasi-steady deformation at the film's start did not converge");
    for (int i = 0; i < op.N; ++i) P_[std::size_t(i)] = Pv[i];
  }
  X_ = X;
  h_min_ = X;
  started_ = true;
}


EhdFilm::Step EhdFilm::advance(double X1, double dT) const {
  if (!started_) throw NumericalError("EHD film: advance before start");
  if (!(dT > 0) || !std::isfinite(X1)) throw NumericalError("EHD film: a step needs dT > 0 and a finite gap");
  const auto& op = op_->impl();
  const int N = op.N;
  const double V = (X1 - X_) / dT;
  Step out;
  out.X1 = X1;
  // The rigid film on the same path: Int rigid_force(X, V) dT = Int phi(X) dX with
  // phi(X) = rigid_force(X, 1), ~ 1/X: Gauss in ln X when X1 > 0 (the rigid film
  // closes at X = 0: that step is the caller's to avoid).
  if (X1 != X_) {
    if (!(X1 > 0)) throw NumericalError("EHD film: the rigid gap reached 0");
    const double l0 = std::log(X_), l1 = std::log(X1), half = 0.5 * (l1 - l0), mid = 0.5 * (l0 + l1);
    for (std::size_t q = 0; q < kGauss8X.size(); ++q) {
      const double x = std::exp(mid + half * kGauss8X[q]);
      out.rigid_impulse += kGauss8W[q] * op_->rigid_force(x, 1.0) * x;
    }
    out.rigid_impulse *= half;
  }
  EhdSystem sys(op, 1.0, eps_);
  sys.driven = true;
  const int n = sys.size();
  const bool rigid = sys.rigid();
  const int iX = rigid ? 0 : N, iV = iX + 1, iI = iX + 3;
  std::vector<double> y0(std::size_t(n), 0.0);
  for (int i = 0; i < (rigid ? 0 : N); ++i) y0[std::size_t(i)] = P_[std::size_t(i)];
  y0[std::size_t(iX)] = X_;
  y0[std::size_t(iV)] = V;
  Cvode cv(n, [&sys](double, const double* y, double* f) { return sys.rhs(y, f); }, 0.0, y0,
           rigid ? Cvode::DenseSolver::sundials : Cvode::DenseSolver::eigen_lu);
  std::vector<double> atol(std::size_t(n), rtol_ * 1e-3);
  atol[std::size_t(iX)] = rtol_ * 1e-5 * std::max(1e-6, std::min(X_, X1));
  cv.set_tolerances(rtol_, atol);
  if (!rigid)
    cv.set_jacobian([&sys](double, const double* y, const double*, double* J) { return sys.jacobian(y, J); });
  cv.set_max_steps(100000);
  cv.set_stop_time(dT);
  out.h_min = INFINITY;
  for (;;) {
    const auto status = cv.step(dT);
    const auto y = cv.y();
    if (!sys.film(y.data())) throw NumericalError("EHD film: the film closed (h <= 0)");
    for (int i = 0; i <= N; ++i) out.h_min = std::min(out.h_min, sys.H[std::size_t(i)]);
    if (status == Cvode::Status::stop_time || cv.t() >= dT) break;
  }
  const auto y = cv.y();
  out.impulse = y[std::size_t(iI)];
  out.P.assign(y.begin(), y.begin() + (rigid ? 0 : N));
  return out;
}

std::vector<double> EhdFilm::state() const {
  std::vector<double> s{X_, h_min_};
  s.insert(s.end(), P_.begin(), P_.end());
  return s;
}

void EhdFilm::restore(std::span<const double> s) {
  const std::size_t n = std::size_t(op_->impl().N);
  if (s.size() != 2 + n) throw InputError("EHD film: a saved state of " + std::to_string(s.size()) + " numbers, not " +
                                          std::to_string(2 + n));
  X_ = s[0];
  h_min_ = s[1];
  P_.assign(s.begin() + 2, s.end());
  started_ = true;
}

void EhdFilm::accept(const Step& s) {
  if (eps_ > 0) P_ = s.P;
  X_ = s.X1;
  h_min_ = s.h_min;
}

}  // namespace bouncekit::reduced
