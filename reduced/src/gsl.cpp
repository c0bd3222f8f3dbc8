#include "bouncekit/reduced/gsl.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "bouncekit/error.hpp"

namespace bouncekit::gsl {

void init() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

void check(int status, const char* call) {
  if (status != GSL_SUCCESS)
    throw NumericalError(std::string(call) + " failed: " + gsl_strerror(status) + " (GSL status " +
                         std::to_string(status) + ")");
}

Spline::Spline(std::span<const double> x, std::span<const double> y, const gsl_interp_type* type) {
  init();
  if (x.size() != y.size() || x.size() < gsl_interp_type_min_size(type))
    throw NumericalError("gsl spline: need matching x, y with at least " +
                         std::to_string(gsl_interp_type_min_size(type)) + " points");
  s_ = gsl_spline_alloc(type, x.size());
  if (!s_) throw NumericalError("gsl_spline_alloc failed");
  const int st = gsl_spline_init(s_, x.data(), y.data(), x.size());
  if (st != GSL_SUCCESS) {
    gsl_spline_free(s_);
    s_ = nullptr;
    check(st, "gsl_spline_init");
  }
}
Spline::~Spline() {
  if (s_) gsl_spline_free(s_);
}
Spline::Spline(Spline&& o) noexcept : s_(o.s_) { o.s_ = nullptr; }
Spline& Spline::operator=(Spline&& o) noexcept {
  if (this != &o) {
    if (s_) gsl_spline_free(s_);
    s_ = o.s_;
    o.s_ = nullptr;
  }
  return *this;
}
double Spline::operator()(double x) const {
  double v;
  check(gsl_spline_eval_e(s_, x, nullptr, &v), "gsl_spline_eval_e");
  return v;
}
double Spline::derivative(double x) const {
  double v;
  check(gsl_spline_eval_deriv_e(s_, x, nullptr, &v), "gsl_spline_eval_deriv_e");
  return v;
}
double Spline::second_derivative(double x) const {
  double v;
  check(gsl_spline_eval_deriv2_e(s_, x, nullptr, &v), "gsl_spline_eval_deriv2_e");
  return v;
}
double Spline::xmin() const { return s_->interp->xmin; }
double Spline::xmax() const { return s_->interp->xmax; }

LinearFit fit_linear(std::span<const double> x, std::span<const double> y) {
  init();
  if (x.size() != y.size() || x.size() < 3) throw NumericalError("gsl_fit_linear: need at least 3 matching points");
  LinearFit f{};
  check(gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &f.cov00, &f.cov01, &f.cov11,
                       &f.sumsq),
        "gsl_fit_linear");
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= double(y.size());
  double sst = 0.0;
  for (double v : y) sst += (v - mean) * (v - mean);
  f.r_squared = sst > 0.0 ? 1.0 - f.sumsq / sst : 1.0;
  return f;
}

namespace {
struct FitData {
  std::span<const double> x, y;
  const ModelFunction* f;
};
int residuals(const gsl_vector* p, void* data, gsl_vector* r) {
  const auto* d = static_cast<const FitData*>(data);
  std::span<const double> pp(p->data, p->size);
  for (std::size_t i = 0; i < d->x.size(); ++i) {
    const double v = (*d->f)(d->x[i], pp) - d->y[i];
    if (!std::isfinite(v)) return GSL_EDOM;
    gsl_vector_set(r, i, v);
  }
  return GSL_SUCCESS;
}
struct WorkspaceFree {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct MatrixFree {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
}  // namespace

NonlinearFit fit_nonlinear(std::span<const double> x, std::span<const double> y, const ModelFunction& f,
                           std::vector<double> start) {
  init();
  const std::size_t n = x.size(), p = start.size();
  if (y.size() != n || n <= p) throw NumericalError("gsl_multifit_nlinear: need more points than parameters");
  FitData data{x, y, &f};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = nullptr;  // finite-difference Jacobian
  fdf.n = n;
  fdf.p = p;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceFree> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p));
  if (!w) throw NumericalError("gsl_multifit_nlinear_alloc failed");
  gsl_vector_view p0 = gsl_vector_view_array(start.data(), p);
  check(gsl_multifit_nlinear_init(&p0.vector, &fdf, w.get()), "gsl_multifit_nlinear_init");
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w.get());
  // GSL reports a start that no step can improve (the start is the minimum
  // to working precision: no progress in the first iteration) as
  // GSL_EMAXITER with info GSL_ENOPROG after one iteration; that start is the answer.
  const bool start_is_minimum = status == GSL_EMAXITER && info == GSL_ENOPROG && gsl_multifit_nlinear_niter(w.get()) == 1;
  if (!start_is_minimum) check(status, "gsl_multifit_nlinear_driver");
  std::unique_ptr<gsl_matrix, MatrixFree> covar(gsl_matrix_alloc(p, p));
  gsl_matrix* J = gsl_multifit_nlinear_jac(w.get());
  check(gsl_multifit_nlinear_covar(J, 0.0, covar.get()), "gsl_multifit_nlinear_covar");
  const gsl_vector* r = gsl_multifit_nlinear_residual(w.get());
  double chi2 = 0.0;
  gsl_blas_ddot(r, r, &chi2);
  NonlinearFit out;
  const gsl_vector* best = gsl_multifit_nlinear_position(w.get());
  const double scale = std::sqrt(chi2 / double(n - p));  // covariance scaled by chi^2/(n-p)
  for (std::size_t i = 0; i < p; ++i) {
    out.params.push_back(gsl_vector_get(best, i));
    out.std_errors.push_back(scale * std::sqrt(gsl_matrix_get(covar.get(), i, i)));
  }
  out.chi2 = chi2;
  out.rms = std::sqrt(chi2 / double(n));
  out.iterations = int(gsl_multifit_nlinear_niter(w.get()));
  return out;
}

namespace {
struct RootSolverFree {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};
double call(double x, void* p) { return (*static_cast<const std::function<double(double)>*>(p))(x); }
}  // namespace

double find_root(const std::function<double(double)>& f, double lo, double hi, double xtol, double rtol,
                 const std::string& what) {
  init();
  const double flo = f(lo), fhi = f(hi);
  if (!(flo * fhi <= 0.0))
    throw NumericalError(what + ": no sign change in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "] (f = " + std::to_string(flo) + ", " + std::to_string(fhi) + ")");
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  std::unique_ptr<gsl_root_fsolver, RootSolverFree> s(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  gsl_function F{&call, const_cast<std::function<double(double)>*>(&f)};
  check(gsl_root_fsolver_set(s.get(), &F, lo, hi), "gsl_root_fsolver_set");
  for (int it = 0; it < 200; ++it) {
    check(gsl_root_fsolver_iterate(s.get()), "gsl_root_fsolver_iterate");
    const double a = gsl_root_fsolver_x_lower(s.get()), b = gsl_root_fsolver_x_upper(s.get());
    if (gsl_root_test_interval(a, b, xtol, rtol) == GSL_SUCCESS) return gsl_root_fsolver_root(s.get());
  }
  throw NumericalError(what + ": Brent iteration did not converge in 200 steps");
}

}  // namespace bouncekit::gsl
