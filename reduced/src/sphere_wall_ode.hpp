#pragma once
// Eq 5.5 (sphere_wall.hpp) as CVODE integrates it, in one of two independent
// variables.
//
// In time: y = (h, U, z_1..z_K),
//   dh/dt = U,  dU/dt = a,  dz_i/dt = a - z_i/tau_i,   a = (F(h, U) - B Σ w_i z_i) / m(h).
//
// In the gap: x = sigma ln h with sigma = sign U, so that x increases along
// the motion (sigma = -1 approaching, +1 receding), and Y = (t, q = ln|U|, z_1..z_K):
//   dt/dx = r,  dq/dx = r a / U,  dz_i/dx = r (a - z_i/tau_i),   r = h/|U| = e^{sigma x - q}.
//
// Why the gap: near the wall time is a poorly scaled variable. The inertial
// approach at |U| ~ 1 changes h by its own size in a time h, and U varies
// as ln h, so steps in t shrink with h (about 20 per halving of h at rtol
// 1e-10), and the rebound is the same in reverse; in the quasi-static
// drainage U ~ -h decays exponentially in t. In x, U of the inertial approach
// and rebound is nearly linear, ln|U| of the drainage is too, and the
// contact is the end point x = -ln h_min, reached exactly (a stop "time",
// not a root). The form needs U bounded away from zero: simulate() enters it
// where the drag lambda |U| carries kGapEnterDrag of the weight and leaves it
// below kGapLeaveDrag, and integrates the apex of a rebound and a start from
// rest in time. Both fractions were chosen on the bench grid (mean steps per
// run: 364 for 0.5/0.5, 341 for 0.75/0.75, 339 for 0.9/0.8; 0.9 stays clear of
// the start, where the drag is the weight to round-off, released at the
// local terminal velocity).
//
// Tolerances. In time: h to rtol |h| + rtol h_min, U and z to rtol |.| + rtol
// min(1e-3, h_min) (the smallest velocity that matters: 1e-3 V_t near the rebound
// threshold, or the drainage velocity ~ h_min V_t). In the gap: ln|U| to rtol
// absolute, i.e. U to rtol relative, as in time where |U| is well above its
// floor (it is, in this form); t to rtol |t| + rtol (a/V_t); z as in time.
#include <limits>
#include <vector>

#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/history.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"

namespace bouncekit::reduced::detail {

// Fractions of the weight (the gravity factor; 1e-3 of a unit weight where
// gravity is switched off, so that a sphere coasting to rest in a
// closed-form check is integrated in time).
inline constexpr double kGapEnterDrag = 0.9, kGapLeaveDrag = 0.8;
// The stiffness (regime()) above which simulate() integrates with BDF, and
// below which it returns to Adams. Chosen on the bench grid and on h_min
// 1e-10, 1e-8, 1e-6 over St_t 5..2000 (mean steps per run 364 / 606 for
// 20 / 5, 352 / 589 for 50 / 10, 340 / 575 for 500 / 100, 341 / 600 for 3000 /
// 500; Adams alone 339 / 38 763).
inline constexpr double kStiffEnter = 500.0, kStiffLeave = 100.0;

enum class Variable { time, gap };


// Force and "mass" of the model at (h, U): m dU/dt = F - B (history integral).
struct Terms {
  double F = 0, dF_dh = 0, dF_dU = 0, m = 0, dm_dh = 0;
  double lambda = 1;  // the wall correction of the drag in F
};
// ln_h: ln(h) where the caller has it (the gap variable), NaN otherwise.
Terms terms_at(const SphereWallParams& p, const BrennerTable& table, double h, double U, bool derivatives,
               double ln_h = std::numeric_limits<double>::quiet_NaN());

class SphereWallOde {
 public:
  SphereWallOde(const SphereWallParams& p, const HistoryKernel& kernel);

  int size() const { return 2 + nz_; }
  void set_phase(Variable v, double sigma) { var_ = v, sigma_ = sigma; }
  Variable variable() const { return var_; }
  double sigma() const { return sigma_; }

  // The physical state (t; h, U, z) <-> the integration variables (x; Y) of the phase.
  void to_integration(double t, const double* phys, double& x, double* Y) const;
  void to_physical(double x, const double* Y, double& t, double* phys) const;

  // CVODE's callbacks in the current phase: > 0 is a recoverable failure.
  int rhs(double x, const double* Y, double* F) const;
  int jacobian(double x, const double* Y, double* J) const;  // dense, column-major
  int weights(const double* Y, double* w) const;

  // dU/dt; ln_h: as for terms_at.
  double acceleration(double h, double U, const double* z, double ln_h = std::numeric_limits<double>::quiet_NaN()) const;
  // What decides a phase's variable and method at (h, U): the drag lambda |U|
  // (|U| without wall drag), and the stiffness, the film's relaxation rate
  // lambda/St_t (at most; the added mass slows it) against the rate |U|/h at
  // which the gap changes (infinite at rest). ln_h as for terms_at.
  struct Regime {
    double drag, stiffness;
  };
  Regime regime(double h, double U, double ln_h = std::numeric_limits<double>::quiet_NaN()) const;
  double weight() const { return weight_; }  // the scale of the drag thresholds above

 private:
  const SphereWallParams& p_;
  const BrennerTable& table_;
  const HistoryKernel& kernel_;
  int nz_ = 0;
  double B_ = 0, inv_R_ = 0, weight_ = 0;
  double atol_h_ = 0, atol_U_ = 0;
  Variable var_ = Variable::time;
  double sigma_ = -1.0;

  double history_integral(const double* z) const;
  int rhs_time(const double* y, double* f) const;
  int rhs_gap(double x, const double* Y, double* F) const;
  int jacobian_time(const double* y, double* J) const;
  int jacobian_gap(double x, const double* Y, double* J) const;
};

}  // namespace bouncekit::reduced::detail
