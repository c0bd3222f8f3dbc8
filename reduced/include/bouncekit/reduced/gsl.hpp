#pragma once
// The one thin layer over GSL: its error handler is switched off (the default
// one aborts the process) and every status is turned into an exception that
// names the call.
#include <gsl/gsl_spline.h>

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace bouncekit::gsl {

void init();  // idempotent; gsl_set_error_handler_off()
void check(int status, const char* call);  // throws NumericalError unless GSL_SUCCESS

// Cubic spline through (x, y), x strictly increasing. Move-only. Evaluation
// needs no accelerator (binary search), so one spline serves many threads.
class Spline {
 public:
  Spline(std::span<const double> x, std::span<const double> y, const gsl_interp_type* type = gsl_interp_cspline);
  ~Spline();
  Spline(Spline&& o) noexcept;
  Spline& operator=(Spline&& o) noexcept;
  Spline(const Spline&) = delete;
  Spline& operator=(const Spline&) = delete;

  double operator()(double x) const;
  double derivative(double x) const;
  double second_derivative(double x) const;
  double xmin() const;
  double xmax() const;

 private:
  gsl_spline* s_ = nullptr;
};

struct LinearFit {
  double intercept, slope;
  double cov00, cov01, cov11;  // covariance from the residual scatter
  double sumsq;                // residual sum of squares
  double r_squared;
};
LinearFit fit_linear(std::span<const double> x, std::span<const double> y);

// Least squares for y = f(x; p) with a trust-region method
// (gsl_multifit_nlinear, Levenberg-Marquardt), standard errors from the
// covariance scaled by chi^2/(n - p).
struct NonlinearFit {
  std::vector<double> params, std_errors;
  double chi2;
  double rms;  // sqrt(chi2 / n)
  int iterations;
};
using ModelFunction = std::function<double(double x, std::span<const double> p)>;
NonlinearFit fit_nonlinear(std::span<const double> x, std::span<const double> y, const ModelFunction& f,
                           std::vector<double> start);

// A root of f in [lo, hi] by Brent's method, to |hi - lo| <= xtol + rtol |x|.
// Throws InputError-free NumericalError if f(lo), f(hi) do not bracket a root.
double find_root(const std::function<double(double)>& f, double lo, double hi, double xtol, double rtol,
                 const std::string& what);

}  // namespace bouncekit::gsl
