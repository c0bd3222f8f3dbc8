#pragma once
// The one RAII wrapper over SUNDIALS CVODE (6.4): context, vector, dense
// matrix, dense linear solver and integrator memory, owned together and
// move-only. Every call is checked; a failure throws NumericalError naming the
// call, the flag and CVODE's own message, and the time it happened.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace bouncekit::reduced {

class Cvode {
 public:
  // Return 0 on success, > 0 for a recoverable failure, < 0 for a fatal one.
  using Rhs = std::function<int(double t, const double* y, double* ydot)>;
  // J is dense column-major: J[i + n*j] = d f_i / d y_j.
  using Jacobian = std::function<int(double t, const double* y, const double* fy, double* J)>;
  using Roots = std::function<int(double t, const double* y, double* g)>;
  // Error weights w_i (> 0) for the state y, in place of rtol/atol (CVodeWFtolerances).
  using Weights = std::function<int(const double* y, double* w)>;

  enum class Status { step, root, stop_time };

  // Direct solvers for the dense Newton matrix: SUNDIALS' own (unblocked; right for
  // the tiny systems) or Eigen's blocked partial-pivoting LU (for n ~ 100+,
  // where SUNDIALS' factorisation dominates the run time).
  enum class DenseSolver { sundials, eigen_lu };

  // The linear multistep family: BDF (orders 1-5, for stiff problems) or
  // Adams-Moulton (orders 1-12: fewer steps on smooth, mildly stiff ones).
  // Both iterate with Newton's method on the dense direct linear solver.
  enum class Method { bdf, adams };

  Cvode(int n, Rhs rhs, double t0, std::span<const double> y0, DenseSolver solver = DenseSolver::sundials,
        Method method = Method::bdf);
  ~Cvode();
  Cvode(Cvode&&) noexcept;
  Cvode& operator=(Cvode&&) noexcept;
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  void set_rhs(Rhs rhs);  // another right-hand side of the same size (before a reinit)
  void set_tolerances(double rtol, std::span<const double> atol);
  // The local error test then asks for ||e_i w_i||_rms <= 1 (the rtol of
  // the weights is the caller's); kept across reinit.
  void set_error_weights(Weights w);
  void set_jacobian(Jacobian jac);
  // Root functions g_i(t, y); direction -1 reports only decreasing crossings, +1 increasing, 0 both.
  // May be called again (after a reinit, say) with other functions; count 0 ends root finding.
  void set_roots(int count, Roots g, std::span<const int> directions);
  void set_max_steps(long steps);
  void set_stop_time(double t_stop);

  // One internal step toward tout (CV_ONE_STEP); the state is then at t().
  Status step(double tout);
  std::vector<int> root_info() const;  // after Status::root: +1/-1 per fired root, 0 otherwise
  void reinit(double t0, std::span<const double> y0);  // after a jump in the state

  int size() const;
  Method method() const;
  double t() const;
  std::span<const double> y() const;
  void dky(double t, int k, std::span<double> out) const;  // k-th derivative of the interpolant at t

  long num_steps() const;
  long num_rhs_evals() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bouncekit::reduced
