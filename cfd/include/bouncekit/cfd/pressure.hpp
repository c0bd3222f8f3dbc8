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
//
// Backend choice, by measurement (bench/bench_pressure, bench/README.md; this
// 2-core machine, shared with other jobs, so times vary by up to 2-3x between
// runs; iterative solvers to ||b - A x|| <= 1e-10 ||b||, median of 5 solves):
//
//   grid (cells)                 ldlt factor/solve   cg (Jacobi)  cg (IC)  pfmg setup/solve
//   paper §5.1 100x570 (57000)     141-427 / 4.6-5.3 ms   0.72 s     0.81 s    3 / 88-109 ms
//   stretched 300x300 (90000)      252-374 / 8.2 ms       1.0-1.6 s  1.9 s     4 / 241-284 ms
//   uniform 128x128 (16384)         16 / 0.8 ms           0.09-0.10 s 0.13 s   1 / 5 ms
//   axisymmetric 200x104 (20800)    22-31 / 1.1-1.5 ms    0.15-0.19 s 0.15 s   1 / 17-20 ms
//
// (cg IC: IncompleteCholesky, natural ordering; with Eigen's default AMD
// ordering it was 3-6x slower still.) All agree with ldlt to <= 1.5e-10
// relative (max norm); ldlt's residual is 1e-13-4e-12 relative, round-off.
// ldlt's factor costs what 2-50 pfmg solves or under one cg solve cost, and
// each of the thousands of solves of a run is then 10-50x faster than hypre
// PCG+PFMG and 100-200x faster than cg; but its solve alone was a third of a
// SIMPLE outer iteration on the §5.1 grid (17% of its instructions). Hence
// "separable" (pressure_separable.cpp): the same matrix diagonalised along one
// axis, the DCT on a uniform axis (FFTW, O(n log n) a line) or dense
// eigenvectors on a short stretched one (O(n_a^2) a line), then one
// tridiagonal solve a mode. Exact like ldlt (backward error ~1e-18 on the
// unit test's grids, as ldlt's), cheaper: 959 -> 236 million instructions for
// 30 solves on the §5.1 grid, and no factorisation (callgrind, docs/performance.md). Decision: "auto" is the
// default: separable where an axis is uniform or at most
// detail::kDenseSeparableMax cells long, ldlt otherwise (both axes stretched
// and long: the dense transform's n_a^2 loses). The two differ in round-off
// only (docs/performance.md: the outputs compared). "cg" (CG + Jacobi: with
// natural-ordering IC it needs 2.5-4.5x fewer iterations but was as fast or
// slower) is kept as a cross-check and for matrices too large to factor; it
// starts from zero, since p' -> 0 as SIMPLE converges and the previous p' is
// no better a guess. hypre is measured only (bench/, needs MPI).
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
  // Iterations of the last solve (0 for a direct solver).
  virtual int last_iterations() const { return 0; }
};
// Options of the iterative backend ("cg"); "ldlt" ignores them.
struct PressureSolverOptions {
  double tolerance = 1e-10;  // stop at ||b - A x|| <= tolerance ||b||
  int max_iterations = 0;    // 0: 2 n (n unknowns); NumericalError when reached
};
// Backends: "auto" (the default: separable or ldlt, see above), "ldlt" (Eigen
// SimplicialLDLT), "separable" (InputError from factor() unless the
// coefficients are separable) and "cg" (Eigen ConjugateGradient + Jacobi
// preconditioner); InputError for any other name.
std::unique_ptr<PressureSolver> make_pressure_solver(const std::string& backend,
                                                     const PressureSolverOptions& options = {});

// Net outward volume flux of every cell (m^3/s per radian in axisymmetric runs), into m.
void mass_imbalance(const Grid& g, const XFaceField& u, const YFaceField& v, CellField& m);
CellField mass_imbalance(const Grid& g, const XFaceField& u, const YFaceField& v);
// Dimensionless continuity residual: max over cells |net outflow| / (U_ref * total face area of the cell).
double continuity_residual(const Grid& g, const XFaceField& u, const YFaceField& v, double u_ref);
// The same from a mass imbalance m already computed (mass_imbalance).
double continuity_residual(const Grid& g, const CellField& m, double u_ref);

struct PressureCorrection {
  double mass_residual = 0;  // continuity_residual of the predictor u* (before the correction)
};
// The grid-sized storage of correct_pressure, kept for a run (no allocation per outer iteration).
struct PressureWorkspace {
  CellField rhs;  // the mass imbalance, then the p' right-hand side -m / tau
  CellField pc;   // p'
  PressureWorkspace() = default;
  explicit PressureWorkspace(const Grid& g) : rhs(g), pc(g) {}
};
// Solves for p' with the given tau, corrects u, v (interior faces) and
// p += alpha_p (p' - visc div u*). visc = 0 is SIMPLE's update; visc = theta mu
// adds the viscous part of the Schur complement's inverse (see SimpleSettings::viscous_pressure).
PressureCorrection correct_pressure(const Grid& g, const PoissonCoefficients& c, PressureSolver& solver, double tau,
                                    double alpha_p, double u_ref, FlowState& s, double visc, PressureWorkspace& w);
PressureCorrection correct_pressure(const Grid& g, const PoissonCoefficients& c, PressureSolver& solver, double tau,
                                    double alpha_p, double u_ref, FlowState& s, double visc = 0.0);

}  // namespace bouncekit::cfd
