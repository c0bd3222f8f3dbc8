#pragma once
// Boundary conditions on the four sides of the rectangular domain.
//
// Each side has a kind and, for walls and inflow, the prescribed velocity:
// `normal` is the velocity component normal to the side (positive along the
// axis), `tangential` the one along it. Kinds:
//  - wall: no-slip, moving tangentially (the lid of the cavity, Couette
//    plates); normal must be 0 (walls do not move normally in this slice).
//  - inflow: the velocity is prescribed, normal and tangential. It is a wall
//    moving at `tangential` for the tangential component (a Dirichlet node on
//    the side) whose boundary faces carry the normal velocity `normal`, which
//    must enter the domain (> 0 on west/south, < 0 on east/north).
//  - outflow: zero gradient. The boundary-face normal velocity is the adjacent
//    interior face's, shifted uniformly over all outflow faces so that the
//    total outflow volume flux (face areas with the metric) equals the net
//    inflow through the other sides: global mass conservation, which the
//    all-Neumann p' equation needs to be solvable. With no inflow at all the
//    net outflow is therefore zero (fluid may leave and re-enter through the
//    side, the total flux stays 0). The tangential velocity has zero normal
//    gradient (no diffusive flux through the side) and convection through the
//    side is upwind. No prescribed velocity (normal = tangential = 0).
//    Measured limitation: the outflow face follows its neighbour from one
//    outer iteration to the next, and SIMPLE (simplec = false) over-corrects
//    when diffusion dominates; together the outer iterations diverged at the
//    outlet of a pipe at mu dt / (rho h^2) ~ 3 where SIMPLEC converges (see
//    tests/unit/test_cfd_inflow_outflow.cpp). Use SIMPLEC, or a smaller dt.
//  - periodic in axis 1 (west and east both periodic: u(0, j) = u(nx, j) is
//    one unknown, v and p wrap around).
//  - symmetry_axis: r = 0, the south side of an axisymmetric grid only: v =
//    u_r = 0 there, the face area r dz is 0 so no flux crosses it, and u_z is
//    even in r (QUICK mirrors it across the axis). Inflow and outflow are
//    therefore not allowed on that side.
#include <array>
#include <string>

#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/state.hpp"

namespace bouncekit::cfd {

enum class Side { west = 0, east = 1, south = 2, north = 3 };  // axis-1 low/high, axis-2 low/high
enum class BcKind { wall, inflow, outflow, periodic, symmetry_axis };
std::string to_string(BcKind k);
std::string to_string(Side s);

struct SideBc {
  BcKind kind = BcKind::wall;
  double normal = 0.0;      // wall: must be 0; inflow: given, entering; others: 0
  double tangential = 0.0;  // wall: the wall's sliding velocity; inflow: given; others: 0
};

struct Boundary {
  std::array<SideBc, 4> side{};
  const SideBc& operator[](Side s) const { return side[std::size_t(s)]; }
  SideBc& operator[](Side s) { return side[std::size_t(s)]; }

  // The lid-driven cavity: walls everywhere, the north wall sliding at `lid`.
  static Boundary cavity(double lid);
  bool periodic1() const { return side[0].kind == BcKind::periodic; }  // west (and east, validated)
  bool axis_south() const { return side[2].kind == BcKind::symmetry_axis; }
  bool is(Side s, BcKind k) const { return (*this)[s].kind == k; }
  bool any_outflow() const;
  // Throws InputError for a kind not allowed on this side of this grid.
  static void check_kind(const Grid& g, Side s, BcKind k);
  // Throws InputError for velocities that do not fit the side's kind.
  static void check_velocity(Side s, const SideBc& b);
  // Both checks on every side, then the ones across sides (periodic pairs, the axis).
  void validate(const Grid& g) const;
};

// Sets the boundary-face velocities (normal components) of u and v from the
// boundary conditions: u on x-faces i = 0, nx; v on y-faces j = 0, ny.
// Periodic in axis 1: u(nx, j) = u(0, j) (u(0, j) is the unknown). Outflow
// sides: apply_outflow_velocity.
void apply_boundary_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v);

// Outflow sides only: the boundary-face normal velocity from the adjacent
// interior faces (zero gradient), shifted uniformly so that the total outflow
// flux balances the flux through the other boundary faces (see above).
void apply_outflow_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v);

// Net volume flux out of the domain through the faces of one side (m^3/s,
// per radian in axisymmetric runs); 0 for periodic sides.
double side_outflux(const Grid& g, const Boundary& bc, Side s, const XFaceField& u, const YFaceField& v);

}  // namespace bouncekit::cfd
