#pragma once
// History (Basset) force of an isolated sphere in unsteady Stokes flow, as an
// optional term of the reduced model (paper eq 5.5, F_h):
//
//   F_h = -6 a^2 sqrt(pi mu rho_f) ∫_0^t (dU/dtau) (t - tau)^(-1/2) dtau.
//
// Nondimensionalisation (units a, V_t, a/V_t; U = V_t U*, t = (a/V_t) t*).
// The integral becomes V_t^(3/2) a^(-1/2) I*, I* = ∫ dU*/dtau* (t* - tau*)^(-1/2) dtau*,
// and dividing by the Stokes drag scale 6 pi mu a V_t:
//   F_h / (6 pi mu a V_t) = -sqrt(rho_f a V_t / (pi mu)) I*.
// With St_t = 2 rho_p a V_t/(9 mu) and R = rho_p/rho_f, rho_f a V_t/mu = 9 St_t/(2R), so
//   B = 3 sqrt(St_t / (2 pi R))                                              (history_coefficient)
// and the model reads
//   St_t (1 + C_M/R) dU/dt = -(gravity + lambda U) [- gradient term] - B ∫_0^t U'(tau) (t - tau)^(-1/2) dtau.
//
// Kernel. t^(-1/2) ≈ Σ_i w_i exp(-t/tau_i) with tau_i log-spaced over
// [t_min/10, 30 t_max] and w_i from a linear least-squares fit of the relative
// error on [t_min, t_max] (truncated SVD, gsl_multifit_linear_tsvd), with one
// constraint row that gives the lags below t_min their exact weight
// ∫_0^t_min t^(-1/2) dt = 2 sqrt(t_min) (else that deficit acts as a spurious
// added mass of order B sqrt(t_min) and dominates the error), started
// from the positive weights of the trapezoidal rule for
// t^(-1/2) = pi^(-1/2) ∫ exp(x/2 - e^x t) dx (Beylkin & Monzón 2010). Each
// exponential is one ODE state, z_i(t) = ∫_0^t U'(tau) exp(-(t - tau)/tau_i) dtau:
//   dz_i/dt = dU/dt - z_i/tau_i,   history integral ≈ Σ w_i z_i.
// z_i(0) = 0 says the sphere moved steadily for all t < 0 (the reduced model
// starts at its local terminal velocity, or at rest).
//
// Velocity jump at contact. The dry collision changes U by ΔU = U+ - U- in an
// instant: an impulsive acceleration ΔU delta(t - t_c). Integrating
// dz_i/dt = U' - z_i/tau_i across it gives z_i(t_c+) = z_i(t_c-) + ΔU for
// every i, i.e. the history integral gains ΔU K(t - t_c), the Basset response
// to an impulsive start. This keeps the memory of the approach (resetting the
// z_i would erase it) and is the same rule the exact kernel obeys. The force
// right after the jump is B ΔU Σ w_i (finite because the fitted kernel is
// finite at t = 0; the exact one is integrably singular); it acts after t_c+,
// so eps = U(t_c+)/V_inf is unaffected by it and only the rebound is.
//
// Wall correction: unknown (paper §5.3; Ardekani & Rangel 2006 show it is
// larger for two spheres). This is the isolated-sphere kernel; every output
// that uses it says so.
//
// Closed form for verification (unbounded fluid, lambda = 1, C_M = 1/2,
// M = St_t (1 + 1/(2R)), beta = B sqrt(pi)). A sphere that moved steadily at
// U0 until t = 0, when its driving force is removed, has in Laplace space
//   U^(s) = U0 (M + beta s^(-1/2)) / (M s + beta s^(1/2) + 1),
// with no poles on the principal sheet; wrapping the Bromwich contour round
// the branch cut s = -u^2 gives
//   U(t)/U0 = Phi(t) = (2 beta/pi) ∫_0^∞ exp(-u^2 t) du / ((1 - M u^2)^2 + beta^2 u^2),
// Phi(0) = 1, Phi ~ beta/sqrt(pi t) for large t (the infinite momentum of the
// steady Stokes flow decays slowly). By linearity a sphere released from rest
// under gravity has U(t) = -gravity (1 - Phi(t)).
#include <vector>

namespace bouncekit::reduced {

// B = 3 sqrt(St_t/(2 pi R)).
double history_coefficient(double St_t, double rho_ratio);

struct HistoryKernel {
  std::vector<double> tau, w;  // K(t) = Σ w_i exp(-t/tau_i)
  double t_min = 0, t_max = 0;  // range of the fit
  double operator()(double t) const;
  // max over log-spaced t in [lo, hi] of |K(t) sqrt(t) - 1|.
  double max_rel_error(double lo, double hi, int samples = 2000) const;
  double at_zero() const;  // K(0) = Σ w_i
  // (∫_0^t_min K dt) / (2 sqrt(t_min)) - 1: the short lags the fit cannot resolve.
  double short_lag_weight_error() const;
};

// Fits t^(-1/2) on [t_min, t_max] (0 < t_min < t_max); nodes_per_decade in [1, 10].
HistoryKernel fit_history_kernel(double t_min, double t_max, double nodes_per_decade = 3.0);

// Phi(t) of the closed form above (t >= 0), by GSL QAGIU to 1e-12.
double basset_release_closed_form(double t, double M, double B);

}  // namespace bouncekit::reduced
