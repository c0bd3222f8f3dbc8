#pragma once
// The flow state and material properties on the staggered grid.
//
// Locations: u on x-faces, v on y-faces, p at cell centres. The density is
// stored where each momentum equation lives (rho_u on x-faces, rho_v on
// y-faces): the DLM's variable density (rho_p inside particles, rho_f
// outside, through phi) fills them (particles.hpp). The momentum equations are written in the form of eq 2.14,
// rho Du/Dt = div sigma + rho g + f, i.e. density times the convective
// derivative of volumetric fluxes, not d(rho u)/dt.
//
// fx, fy: the DLM rigidity force F of eqs 3.1-3.4 (per unit volume, on x- and
// y-faces), added to the momentum source term (particles.hpp).
#include "bouncekit/cfd/grid.hpp"

namespace bouncekit::cfd {

struct Material {
  double rho_f = 1.0;  // fluid density: also the (constant) density of the p' matrix
  double mu = 0.01;    // dynamic viscosity (uniform)
  XFaceField rho_u;    // density at x-faces
  YFaceField rho_v;    // density at y-faces
  // Uniform gravity / body acceleration g of eq 2.14 (the rho g term of b in
  // eq 3.1), along axis 1 and axis 2: the momentum source is rho g V.
  double gravity1 = 0.0, gravity2 = 0.0;
  // The body force is (rho - rho_ref) g: rho_ref = rho_f takes the
  // hydrostatic pressure rho_f g.x out of p (runs with particles); 0 keeps
  // the full rho g (a body-force-driven channel).
  double rho_ref = 0.0;
  // The density of the convection term: > 0, this one (runs with particles:
  // rho_f, see RigiditySettings::inertia); 0, the face densities rho_u, rho_v.
  double rho_convect = 0.0;
  Material() = default;
  Material(const Grid& g, double rho, double mu_);  // uniform; InputError unless rho > 0, mu > 0
};

struct FlowState {
  XFaceField u;   // axis-1 velocity on x-faces
  YFaceField v;   // axis-2 velocity on y-faces
  CellField p;    // pressure at cell centres
  XFaceField fx;  // rigidity force density on x-faces (eq 3.3)
  YFaceField fy;  // rigidity force density on y-faces (eq 3.4)
  double t = 0.0;
  long step = 0;
  FlowState() = default;
  explicit FlowState(const Grid& g) : u(g), v(g), p(g), fx(g), fy(g) {}
};

}  // namespace bouncekit::cfd
