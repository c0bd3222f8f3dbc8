#pragma once
// Elastohydrodynamic (EHD) collision of an elastic sphere with a rigid wall
// through a thin viscous film: Davis, Serayssol & Hinch (1986), "The
// elastohydrodynamic collision of two spheres", J. Fluid Mech. 163:479-497.
//
// Model (dimensional; x is the central gap, positive away from the wall):
//
//   dh/dt = (1/(12 mu r)) d/dr (r h^3 dp/dr)                 Reynolds, 0 < r < r_max
//   h(r,t) = x(t) + r^2/(2R) + w(r,t)                        film thickness
//   w(r,t) = theta Int p(r',t) / |r - r'| dA'                Boussinesq (half-space), theta = (1-nu^2)/(pi E)
//          = 4 theta Int_0^inf p(r') r'/(r + r') K(k) dr',   k = 2 sqrt(r r')/(r + r'),  K complete elliptic
//   m d^2x/dt^2 = + 2 pi Int_0^inf p r dr                    the film pushes the sphere away
//
// (the issue writes m x'' = -2 pi Int p r dr with the opposite sign convention for x).
// Assumptions: Re << 1 and thin film (lubrication), small deformation
// (linear elasticity of a half-space, the sphere's inertia is rigid-body
// only, no elastic waves), no cavitation (p may go negative on rebound),
// rigid wall (theta is the sphere's compliance alone), no gravity.
// Boundary conditions: dp/dr = 0 at r = 0, p = 0 at r = r_max (tested).
//
// Nondimensionalisation (Davis et al.): x, h, w by the initial gap x0, r by
// (R x0)^{1/2}, t by x0/V, p by mu V R/x0^2, V the approach speed at x0. Then
//
//   dH/dT = (1/(12 rho)) d/drho (rho H^3 dP/drho),     H = X + rho^2/2 + W,
//   W(rho) = eps Int_0^inf P(s) s/(rho + s) K(2 sqrt(rho s)/(rho + s)) ds,
//   St d^2X/dT^2 = (1/3) Int_0^inf P rho drho,
//   St = m V/(6 pi mu R^2),   eps = 4 theta mu V R^{3/2}/x0^{5/2}.
//
// Rigid check: the quasi-steady film gives P = 3|X'|/H^2 and
// (1/3) Int P rho drho = |X'|/X, i.e. the lubrication force 6 pi mu R^2 V/x.
//
// Numerics: method of lines on nodes rho_i = rho_a sinh(i S/N), i = 0..N
// (stretched toward the axis, rho_N = rho_max), finite volumes for the
// Reynolds flux, P piecewise linear for the Boussinesq integral. The log
// singularity of K at s = rho is split off (K(k) + ln k' is smooth, k' the
// complementary modulus) and ln|rho - s| times the hat function is integrated
// analytically on the panels next to rho; far panels use Gauss-Legendre. The
// matrix A K (A the control-volume areas) is symmetrised, which keeps the
// discrete energy identity exact:
//   d/dT [ X'^2/2 + E_el ] = -Phi,  E_el = (1/(3 St)) (1/2) sum A_i P_i W_i,
//   Phi = (1/(3 St)) sum_faces rho H^3/12 (dP/drho)^2 (viscous dissipation),
// energies in units of m V^2. The state is (P_0..P_{N-1}, X, X', D) with D
// the dissipated energy; CVODE BDF integrates dP/dT = (eps K)^{-1} (dH/dT - X')
// with an analytic dense Jacobian. eps = 0 is the rigid sphere: P is then
// the quasi-steady solution of the tridiagonal Reynolds operator.
//
// Restitution: e = X'(T_r) with T_r the time the sphere is back at X = 1
// (rebound velocity when the sphere returns to its initial separation x0,
// over the approach velocity V at x0). A sphere that cannot return to x0
// (its rebound momentum is absorbed by the film) has e = 0. The start is the
// quasi-steady film (pressure and deformation) at X = 1, X' = -1.
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

namespace bouncekit::reduced {

struct EhdGrid {
  int n = 160;             // pressure unknowns (nodes 0..n-1; node n at rho_max has P = 0)
  double rho_max = 30.0;   // outer radius / (R x0)^{1/2}
  double rho_a = 0.0;      // stretching length; 0: automatic, 0.5 eps^{1/5} clamped to [0.02, 1]
  double resolved_rho_a(double epsilon) const;
};

// The grid and the discrete operators, built once per (grid, rho_a) and shared
// read-only by any number of runs (the operators do not depend on eps or St).
class EhdOperator {
 public:
  EhdOperator(int n, double rho_max, double rho_a);
  int n() const { return n_; }
  const std::vector<double>& rho() const { return rho_; }  // n + 1 nodes
  const std::vector<double>& area() const { return area_; }  // control volumes, Int rho drho over each
  double rho_a() const { return rho_a_; }
  double rho_max() const { return rho_.back(); }
  double asymmetry() const { return asymmetry_; }  // max |M - M^T| / max |M| before symmetrising
  // Quasi-steady rigid film at gap X moving at velocity Xdot: (1/3) Int P rho drho (the force in units of 6 pi mu R^2 V/x0).
  double rigid_force(double X, double Xdot) const;
  // W/eps at the n + 1 nodes for nodal pressures P (n values, P_n = 0): the discrete Boussinesq operator.
  std::vector<double> deformation(std::span<const double> P) const;
  // The same force for the exact solution on the truncated domain (p = 0 at rho_max), for grid-error checks.
  double rigid_force_exact_truncated(double X, double Xdot) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  int n_;
  double rho_a_;
  double asymmetry_ = 0;
  std::vector<double> rho_, area_;
  std::shared_ptr<const Impl> impl_;
};

struct EhdParams {
  double St = 0.0;        // m V/(6 pi mu R^2), (0, 1e6]
  double epsilon = 0.0;   // 4 theta mu V R^{3/2}/x0^{5/2}, [0, 1]; 0 = rigid
  EhdGrid grid{};
  double rtol = 1e-7;     // CVODE relative tolerance, [1e-12, 1e-3]
  double t_max = 0.0;     // 0: automatic, 200 + 20 St
  bool analytic_jacobian = true;  // false: CVODE's difference-quotient dense Jacobian (for testing)
  bool record_trace = true;
  bool record_profiles = false;  // keep p, h at every step (for snapshots)
  int snapshots = 8;             // number of profiles kept, evenly in time over the force pulse
  void validate() const;         // InputError naming the parameter and its range
};

struct EhdTracePoint {
  double t, x, v, force, h_min, p_max, elastic, dissipated;
};

struct EhdSnapshot {
  double t, x, v, force;
  std::vector<double> h, p, w;  // at the grid nodes (n + 1)
};

struct EhdResult {
  bool returned = false;   // back at X = 1 after the rebound
  double e = 0.0;          // X'(T_r) when returned, else 0
  double v_rebound_max = 0.0;  // largest X' > 0 after the turn
  double x_min = 0.0;      // smallest central gap X
  // Film extremes over r and the internal steps. During compression (up to the
  // turn X' = 0) they converge with the grid; on rebound the film is in tension
  // (p < 0, no cavitation in the model) and pinches at the rim of the dimple,
  // a feature that sharpens with the grid (reported, not converged).
  double h_min = 0.0;          // smallest film thickness up to the turn
  double p_max = 0.0;          // largest pressure up to the turn
  double h_min_rebound = 0.0;  // smallest film thickness after the turn (grid-dependent pinch)
  double p_min = 0.0;          // most negative pressure (tension) over the run
  double force_max = 0.0;  // in units of 6 pi mu R^2 V/x0
  double t_turn = 0.0, t_return = 0.0;
  double t_contact = 0.0;  // full width at half maximum of the force pulse
  // Energies in units of m V^2.
  double ke_in = 0.5, ke_out = 0.0, elastic_max = 0.0, elastic_end = 0.0, dissipated = 0.0;
  double energy_error = 0.0;  // max over steps of |KE + E_el + D - (KE + E_el)(0)| / KE(0)
  long steps = 0, rhs_evals = 0, jac_evals = 0;
  double seconds = 0.0;
  std::vector<double> rho;
  std::vector<EhdTracePoint> trace;
  std::vector<EhdSnapshot> snapshots;
};

// One collision. `op` may be shared between runs with the same grid; null builds one.
EhdResult simulate_ehd(const EhdParams& p, std::shared_ptr<const EhdOperator> op = nullptr);

// The model's two groups for a sphere of mass m and radius R that meets the
// film at the gap x0 with speed V0, in a fluid of viscosity mu; theta is the
// sum of the two solids' compliances (1 - nu^2)/(pi E):
//   St = m V0/(6 pi mu R^2),   eps = 4 theta mu V0 R^{3/2}/x0^{5/2}.
// Used by the CFD's ehd film, its check, and assess --ehd.
double ehd_stokes(double m, double V0, double mu, double R);
double ehd_elasticity(double theta, double mu, double V0, double R, double x0);

// The grid operator for these parameters (cached by (n, rho_max, rho_a)).
std::shared_ptr<const EhdOperator> ehd_operator(const EhdParams& p);

struct EhdCurvePoint {
  double St = 0;
  EhdResult r;  // without trace or profiles
};

// e(St) at fixed eps on `jobs` threads; one shared operator.
std::vector<EhdCurvePoint> ehd_curve(const EhdParams& base, std::span<const double> St, int jobs);

// Smallest St that returns to x0 (bisection on `returned`, to rel_tol in St).
double ehd_critical_stokes(const EhdParams& base, double St_lo, double St_hi, double rel_tol);

// Writes the theory curve e(St) at this eps, n log-spaced St in [St_lo, St_hi],
// as a comma-separated .dat (St, e, h_min, p_max, t_contact, returned) with a
// header naming the model and parameters. Returns the points.
std::vector<EhdCurvePoint> write_ehd_curve_dat(const std::filesystem::path& dat, double epsilon, double St_lo,
                                               double St_hi, int n, int jobs, const EhdParams& base = {});

// The film of this model driven along a given path instead of by the
// sphere's own inertia (the CFD's film model "ehd", cfd/film.hpp): over each
// step the rigid-body gap X moves linearly from its current value to X1, and
// the film returns its impulse Int F dT (F in 6 pi mu R^2 V/x0, T in x0/V) beside the impulse the rigid thin film
// would give on the same path (quasi-steady, the same truncated domain), so
// that a caller can add the elastic part alone. Nothing pushes the sphere back.
class EhdFilm {
 public:
  EhdFilm(double epsilon, EhdGrid grid = {}, double rtol = 1e-7);
  // The quasi-steady film at gap X moving at Xdot (as simulate_ehd starts).
  void start(double X, double Xdot);
  bool started() const { return started_; }
  struct Step {
    double impulse = 0;        // Int F dT of the elastic film
    double rigid_impulse = 0;  // the same for the rigid film on the same path
    double h_min = 0;          // the thinnest film over the step (units of x0)
    double X1 = 0;
    std::vector<double> P;     // the pressure at the end (kept by accept)
  };
  // The film over a step of length dT to gap X1 (the state is not changed).
  Step advance(double X1, double dT) const;
  void accept(const Step& s);
  double X() const { return X_; }
  double h_min() const { return h_min_; }  // the thinnest film now
  double epsilon() const { return eps_; }
  // The state (X, h_min, P...) for a checkpoint, and back.
  std::vector<double> state() const;
  void restore(std::span<const double> state);

 private:
  double eps_, rtol_;
  std::shared_ptr<const EhdOperator> op_;
  bool started_ = false;
  double X_ = 1, h_min_ = 1;
  std::vector<double> P_;
};

}  // namespace bouncekit::reduced
