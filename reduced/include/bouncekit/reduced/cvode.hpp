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

  enum class Status { step, root, stop_time };

  // Direct solvers for the dense Newton matrix: SUNDIALS' own (unblocked; right for
  // the tiny systems) or Eigen's blocked partial-pivoting LU (for n ~ 100+,
  // where SUNDIALS' factorisation dominates the run time).
  enum class DenseSolver { sundials, eigen_lu };

  // BDF with a dense direct linear solver (the problems here are tiny and stiff near contact).
  Cvode(int n, Rhs rhs, double t0, std::span<const double> y0, DenseSolver solver = DenseSolver::sundials);
  ~Cvode();
  Cvode(Cvode&&) noexcept;
  Cvode& operator=(Cvode&&) noexcept;
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  void set_tolerances(double rtol, std::span<const double> atol);
  void set_jacobian(Jacobian jac);
  // Root functions g_i(t, y); direction -1 reports only decreasing crossings, +1 increasing, 0 both.
  void set_roots(int count, Roots g, std::span<const int> directions);
  void set_max_steps(long steps);
  void set_stop_time(double t_stop);

  // One internal step toward tout (CV_ONE_STEP); the state is then at t().
  Status step(double tout);
  std::vector<int> root_info() const;  // after Status::root: +1/-1 per fired root, 0 otherwise
  void reinit(double t0, std::span<const double> y0);  // after a jump in the state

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
