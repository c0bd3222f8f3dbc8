#pragma once
// Reduced Re << 1 model of a sphere settling onto a plane wall and bouncing
// (paper §5.3, eqs 5.1-5.6).
//
//   (m_p + C_M(h) m_f) dU/dt = -(m_p - m_f) g - 6 pi mu a lambda(h) U      (eq 5.5, no history force)
//
// h is the gap between sphere surface and wall and U = dh/dt. Lengths are in
// units of a, velocities in the Stokes terminal velocity V_t = 2 (rho_p - rho_f) g a^2/(9 mu)
// and time in a/V_t. With St_t = rho_p V_t 2a/(9 mu):
//
//   dh/dt = U,   dU/dt = -(1 + lambda(h) U) / (St_t (1 + C_M(h) rho_f/rho_p)).
//
// Options (both off by default, i.e. eq 5.5 as the paper writes it):
//  * added_mass_gradient: the Lagrangian L = 1/2 (m_p + m_f C_M(h)) U^2 - V(h)
//    gives d/dt[(m_p + m_f C_M) U] - 1/2 m_f C_M'(h) U^2 = F, i.e.
//      (m_p + m_f C_M) dU/dt = F - 1/2 m_f C_M'(h) U^2,
//    which eq 5.5 leaves out. Dividing by 6 pi mu a V_t (m_p V_t/(6 pi mu a^2) = St_t):
//      St_t (1 + C_M/R) dU/dt = -(gravity + lambda U) - (St_t/(2R)) C_M'(h) U^2.
//    C_M' < 0, so the term pushes away from the wall whichever way the sphere
//    moves: it conserves 1/2 M(h) U^2, slowing the approach and speeding the rebound.
//  * history: the isolated-sphere Basset force, -B ∫ U'(tau)(t - tau)^(-1/2) dtau
//    with B = 3 sqrt(St_t/(2 pi R)), as K extra states (history.hpp). Its wall
//    correction is unknown.
//
// lambda is Brenner's series (eq 5.6) and C_M one of the added-mass forms.
// Contact is the root h = h_min; there U+ = -e_dc U- (the dry restitution of
// the roughness asperities) and the integration restarts.
//
// Per approach: V_inf = max |U| (located exactly, as a root of dU/dt),
// V_impact = |U(t_c-)|, eps = U(t_c+)/V_inf (Legendre's global coefficient,
// eq 5.1), St = rho_p V_inf d/(9 mu) = St_t V_inf and St* = (rho_p + rho_f/2)
// V_inf d/(9 mu) (eq 5.2). A particle whose rebound apex stays within h_min of
// the contact height cannot clear its own roughness: it rests at h_min, eps = 0.
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/reduced/history.hpp"

namespace bouncekit::reduced {

// Smallest accepted roughness height h_min/a. Below it the quasi-static
// drainage velocity (~ h_min V_t) is lost in the round-off of 1 + lambda U;
// physically 1e-10 a is already sub-atomic for any sphere in these studies.
inline constexpr double kMinContactGap = 1e-10;

struct HistoryOptions {
  bool enabled = false;
  // Range of lags over which the kernel t^(-1/2) is fitted (units a/V_t).
  // NaN: t_min = 0.1 h_min (the drainage time scale of the last gap), and
  // t_max = t_end if given, else 4 (h0/max(|U0|, 0.05) + bounces (St_t (1 + 1/(2R)) + 10)),
  // which covers the approach and the rebound to the apex.
  double t_min = std::numeric_limits<double>::quiet_NaN();
  double t_max = std::numeric_limits<double>::quiet_NaN();
  double nodes_per_decade = 3.0;
};

inline constexpr const char* kHistoryWallNote =
    "history force: isolated-sphere Basset kernel; its wall correction is unknown (paper §5.3), so near the wall "
    "this term is a model assumption, not a result";

struct SphereWallParams {
  double St_t = 0.0;       // terminal-velocity Stokes number, > 0
  double rho_ratio = 0.0;  // rho_p / rho_f, > 1 (the sphere sinks)
  double h_min = 0.0;      // contact gap / a, in [kMinContactGap, h0)
  double e_dc = 0.0;       // dry coefficient of restitution, [0, 1]
  double h0 = 20.0;        // initial gap / a
  std::optional<double> U0;  // initial dh/dt / V_t; default -1/lambda(h0), the local terminal velocity
  AddedMass added_mass{};
  int bounces = 1;
  // Camera interval (units of a/V_t) for e_dt = U(t_c + dt)/|U(t_c - dt)|; NaN: not computed.
  double camera_dt = std::numeric_limits<double>::quiet_NaN();
  double rtol = 1e-10;
  bool record_trajectory = false;
  // Model switches for verification against closed forms: wall_drag = false
  // replaces lambda(h) by 1 (unbounded Stokes drag); gravity scales the
  // buoyancy-corrected weight (1: eq 5.5, 0: none).
  bool wall_drag = true;
  double gravity = 1.0;
  bool added_mass_gradient = false;  // the -1/2 m_f C_M' U^2 term (see above)
  HistoryOptions history;
  // Stop at this time (closed-form checks). The run may then end before any contact.
  std::optional<double> t_end;

  void validate() const;  // throws InputError naming the parameter and its accepted range
  double initial_velocity() const;
};

struct Bounce {
  double V_inf = 0.0, V_impact = 0.0, V_rebound = 0.0;
  double eps = 0.0, eps_over_edc = 0.0;
  double St = 0.0, St_star = 0.0;
  double t_contact = 0.0;
  double t_apex = NAN, h_apex = NAN;  // rebound apex (gap / a); NaN if not reached
  double e_camera = NAN;              // U(t_c + dt)/|U(t_c - dt)|, NaN if not computed
  bool rebound = true;                // false: the particle rests at h_min
};

struct TrajectoryPoint {
  double t, h, U, dUdt;
};

// Every event the root finder reported, in order (for bookkeeping checks).
struct Event {
  enum class Kind { contact, apex, peak } kind;
  double t, h, U;
};

struct HistoryInfo {
  bool used = false;
  int terms = 0;                 // exponentials (extra ODE states)
  double coefficient = NAN;      // B = 3 sqrt(St_t/(2 pi R))
  double t_min = NAN, t_max = NAN;
  double kernel_error_fit = NAN;  // max |K sqrt(t) - 1| over [t_min, t_max]
  double kernel_error_run = NAN;  // the same over [t_min, t_final], the lags this run used
  double kernel_at_zero = NAN;    // K(0) = Σ w_i (the exact kernel is infinite there)
};

struct SphereWallResult {
  std::vector<Bounce> bounces;
  bool at_rest = false;  // the last approach ended at rest on the roughness
  std::vector<TrajectoryPoint> trajectory;  // every internal step, if recorded
  std::vector<Event> events;
  long steps = 0, rhs_evals = 0;
  double t_final = 0.0;
  HistoryInfo history;
};

// The model's right-hand side, shared with the tests: returns dU/dt, given
// the history integral (Σ w_i z_i; 0 without the history force).
double sphere_wall_acceleration(const SphereWallParams& p, double h, double U, double history_integral = 0.0);

// The kernel simulate() fits for these parameters (history.t_min/t_max resolved).
HistoryKernel history_kernel_for(const SphereWallParams& p);

SphereWallResult simulate(const SphereWallParams& p);

// simulate() for many runs in a row (a sweep's worker thread): the CVODE
// memory of one run is re-initialised for the next (CVodeReInit) where the
// state size and method match, not created again. The results are those of
// simulate(), bit for bit (unit.sweep). One thread at a time.
class SphereWallSolver {
 public:
  SphereWallSolver();
  ~SphereWallSolver();
  SphereWallSolver(SphereWallSolver&&) noexcept;
  SphereWallSolver& operator=(SphereWallSolver&&) noexcept;
  SphereWallSolver(const SphereWallSolver&) = delete;
  SphereWallSolver& operator=(const SphereWallSolver&) = delete;

  SphereWallResult simulate(const SphereWallParams& p);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The case of basset_release_closed_form (history.hpp): a sphere released
// from rest in unbounded fluid (lambda = 1, C_M = 1/2, the wall never reached),
// with or without the history force, followed to t = 20 St_t.
SphereWallParams basset_release_case(double St_t, double rho_ratio, bool history);

}  // namespace bouncekit::reduced
