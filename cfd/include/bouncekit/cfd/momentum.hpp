#pragma once
// The momentum predictor (eqs 3.1-3.2): finite volume on the MAC grid,
// Crank-Nicolson in time, convection by deferred-correction QUICK.
//
// Time: rho V (u^{n+1} - u^n)/dt = theta L^{n+1} u^{n+1} + (1 - theta) L^n u^n - grad p V + F V,
// theta = 1/2 (Crank-Nicolson) unless a steady run asks for 1 (MomentumSettings),
// where L = -convection + diffusion. The explicit half L^n u^n is built once
// per time step (explicit_part); the implicit half is linearised about the
// latest SIMPLE iterate (volume fluxes from it), the pressure and the
// rigidity force F are taken at the new level (they are Lagrange multipliers).
//
// Convection (the choice the issue asks to document): deferred-correction
// QUICK. The implicit operator uses first-order upwind (an M-matrix:
// diagonally dominant, so the line solver converges and the iterate stays
// bounded), and the difference QUICK - upwind of the face values is added
// explicitly from the latest iterate. At convergence of the outer loop the
// scheme is QUICK (third-order face interpolation, second-order overall),
// not upwind. QUICK here is the quadratic through the two upstream nodes and
// the downstream one, evaluated at the actual face position, so it stays
// exact for quadratics on stretched grids. Where the second upstream node does
// not exist (the first face next to a boundary-normal row), the face value is
// linear (central) instead. Walls and inflow enter as nodes located on the
// side; on an outflow side the tangential component's boundary node is its
// neighbour's value (zero gradient: no diffusion, upwind convection through
// the side), and the boundary-normal velocity (a fixed node of the systems
// here) is set by apply_outflow_velocity between the predictor and the p' solve.
//
// Linear systems: alternating-direction line Gauss-Seidel (TDMA along x rows
// then y columns), a few sweeps per outer iteration: SIMPLE needs only a
// loose inner solve, and a sweep costs O(cells) without assembling a matrix.
// Each line is LU-factored once per solve (the matrix is fixed across its
// sweeps: 2.7 sweeps per solve on the §5.1 case); the QUICK weights and the
// conductances are built once per run (MomentumPredictor, below).
#include <memory>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/state.hpp"

namespace bouncekit::cfd {

struct MomentumSettings {
  double alpha_u = 0.8;      // velocity under-relaxation in (0, 1]
  int max_sweeps = 6;        // ADI line sweeps per outer iteration
  double sweep_reduction = 1e-2;  // stop sweeping when the residual dropped by this factor
  // Implicit weight of convection and diffusion: 0.5 is Crank-Nicolson (the
  // paper's scheme, second order in time); 1 is backward Euler, for marching
  // to a steady state: CN with dt >> h^2/nu damps the finest modes by a
  // factor near -1 per step (measured: a Stokes sphere in a tube still
  // drifting after 400 steps of dt = 100 h^2/nu), backward Euler by ~0.
  double theta = 0.5;
};

// The explicit half of Crank-Nicolson at time level n, plus rho V u^n / dt.
// With Material::rho_convect > 0 the inertia is split as rho_c V u^n +
// (rho - rho_c) V u_b^n: `body` (if given) holds the velocity the excess
// density carries, the bodies' rigid velocities on their covers (a face the
// body has just covered holds the fluid's u^n, which is not the body's).
struct MomentumExplicit {
  XFaceField ru;
  YFaceField rv;
  MomentumExplicit() = default;
  explicit MomentumExplicit(const Grid& g) : ru(g), rv(g) {}
};

// Diagonals of the (under-relaxed) momentum systems: what SIMPLE's velocity
// correction d = A / a_P needs.
struct MomentumResult {
  XFaceField ap_u;
  YFaceField ap_v;
  XFaceField nb_u;  // sum of the neighbour coefficients (SIMPLEC's a_P - sum a_nb)
  YFaceField nb_v;
  int sweeps_u = 0, sweeps_v = 0;
  MomentumResult() = default;
  explicit MomentumResult(const Grid& g) : ap_u(g), ap_v(g), nb_u(g), nb_v(g) {}
};

// The momentum predictor of one run. What depends on the grid only (the
// QUICK weights, the diffusive conductances, the hoop-stress sink) is built
// once, and the systems' and line factors' storage is kept between outer
// iterations. Measured with bench-cfd, alternating the binaries (min of 4,
// 2026-12-17), together with the blocked line factorisation and the
// unzeroed Faces4 of momentum.cpp: 0.474 -> 0.352 us per cell per outer
// iteration on the Re 1000 cavity (128^2), 0.463 -> 0.386 on the paper's
// §5.1 case; every output bit-identical.
// Every call must pass the grid and viscosity it was built for, and a
// boundary of the same kinds (its velocities may change); std::logic_error
// otherwise.
class MomentumPredictor {
 public:
  MomentumPredictor(const Grid& g, const Boundary& bc, double mu);
  ~MomentumPredictor();
  MomentumPredictor(MomentumPredictor&&) noexcept;
  MomentumPredictor& operator=(MomentumPredictor&&) noexcept;

  // The explicit half into ex (built for g: MomentumExplicit(g)); only its interior nodes are written.
  void explicit_part(const Grid& g, const Boundary& bc, const Material& m, const FlowState& s, double dt, double theta,
                     const FlowState* body, MomentumExplicit& ex) const;
  // One predictor solve: overwrites s.u, s.v (interior faces) with u*, v*
  // solving the linearised CN momentum equations with the current pressure s.p.
  // res (built for g: MomentumResult(g)) receives the diagonals; only its
  // interior nodes are written, so the storage is kept from call to call.
  void predict(const Grid& g, const Boundary& bc, const Material& m, const MomentumExplicit& ex, double dt,
               const MomentumSettings& set, FlowState& s, MomentumResult& res);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bouncekit::cfd
