#pragma once
// The pressure correction of SIMPLE (Patankar 1980): the p' equation, its
// solver behind a small interface, and the velocity/pressure update.
//
// The velocity correction is u' = -(tau/rho_f) (grad p') with one scalar
// tau for the whole field (the largest rho V / a_P over the momentum
// equations: SIMPLE's d = A/a_P bounded from above, so p' never over-corrects). The p' matrix is then
// tau * M0, where M0 has the geometric coefficients A/(rho_f delta) only: it
// is factored once per run and each solve is scaled by 1/tau. The corrected
// velocity is divergence-free to the solver's round-off whatever tau is, and
// the converged solution does not depend on tau (p' -> 0 at convergence);
// tau only sets how fast the outer iterations converge.
//
// Nullspace: with Neumann boundaries all round, p' is defined up to a
// constant. Cell (0, 0) is pinned (p' = 0: its row and column replaced by the
// identity, keeping the matrix symmetric positive definite); the mass
// imbalance sums to zero over the domain (closed, or with the outflow
// balanced against the inflow by apply_outflow_velocity), so nothing is lost.
#include <memory>
#include <string>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/state.hpp"

namespace bouncekit::cfd {

// Face conductances of the p' equation (A / (rho delta)), zero on every
// boundary face: walls, inflow, outflow (whose velocity is extrapolated before
// the p' solve and held during it) and the symmetry axis (its face area is 0). Periodic in axis 1: cx(0, j) =
// cx(nx, j) is the seam face, linking cells (nx-1, j) and (0, j); with walls
// (or the axis) on the other sides p' is still defined up to a constant only,
// and pinning cell (0, 0) still removes it (the seam fluxes cancel in the sum).
struct PoissonCoefficients {
  XFaceField cx;
  YFaceField cy;
  bool periodic1 = false;
};
PoissonCoefficients poisson_coefficients(const Grid& g, const Boundary& bc, double rho);

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  virtual std::string name() const = 0;
  // Builds and factors sum_f c_f (x_P - x_nb) = rhs_P (pinned at cell (0,0)).
  virtual void factor(const Grid& g, const PoissonCoefficients& c) = 0;
  virtual void solve(const CellField& rhs, CellField& x) = 0;  // NumericalError if not factored or failed
};
// Backends: "ldlt" (Eigen SimplicialLDLT).
std::unique_ptr<PressureSolver> make_pressure_solver(const std::string& backend);

// Net outward volume flux of every cell (m^3/s per radian in axisymmetric runs).
CellField mass_imbalance(const Grid& g, const XFaceField& u, const YFaceField& v);
// Dimensionless continuity residual: max over cells |net outflow| / (U_ref * total face area of the cell).
double continuity_residual(const Grid& g, const XFaceField& u, const YFaceField& v, double u_ref);

struct PressureCorrection {
  double mass_residual = 0;  // continuity_residual of the predictor u* (before the correction)
};
// Solves for p' with the given tau, corrects u, v (interior faces) and p += alpha_p p'.
PressureCorrection correct_pressure(const Grid& g, const PoissonCoefficients& c, PressureSolver& solver, double tau,
                                    double alpha_p, double u_ref, FlowState& s);

}  // namespace bouncekit::cfd
