#pragma once
// Boundary conditions on the four sides of the rectangular domain.
//
// Each side has a kind and, for walls and inflow, the prescribed velocity:
// `normal` is the velocity component normal to the side (positive along the
// axis), `tangential` the one along it. Implemented in this slice: walls
// (no-slip, moving tangentially: the lid of the cavity, Couette plates);
// periodic in axis 1 (west and east both periodic: u(0, j) = u(nx, j) is one
// unknown, v and p wrap around); the symmetry axis r = 0 (south side of an
// axisymmetric grid only: v = u_r = 0 there, the face area r dz is 0 so no
// flux crosses it, and u_z is even in r: QUICK mirrors it across the axis).
// The kinds inflow and outflow are part of the structure and are rejected
// with InputError until they are implemented.
#include <array>
#include <string>

#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/state.hpp"

namespace bouncekit::cfd {

enum class Side { west = 0, east = 1, south = 2, north = 3 };  // axis-1 low/high, axis-2 low/high
enum class BcKind { wall, inflow, outflow, periodic, symmetry_axis };
std::string to_string(BcKind k);

struct SideBc {
  BcKind kind = BcKind::wall;
  double normal = 0.0;      // wall: must be 0 (walls do not move normally in this slice); inflow: given
  double tangential = 0.0;  // wall: the wall's sliding velocity; inflow: given
};

struct Boundary {
  std::array<SideBc, 4> side{};
  const SideBc& operator[](Side s) const { return side[std::size_t(s)]; }
  SideBc& operator[](Side s) { return side[std::size_t(s)]; }

  // The lid-driven cavity: walls everywhere, the north wall sliding at `lid`.
  static Boundary cavity(double lid);
  bool periodic1() const { return side[0].kind == BcKind::periodic; }  // west (and east, validated)
  bool axis_south() const { return side[2].kind == BcKind::symmetry_axis; }
  // Throws InputError for kinds not implemented yet or not allowed on this grid.
  void validate(const Grid& g) const;
};

// Sets the boundary-face velocities (normal components) of u and v from the
// boundary conditions: u on x-faces i = 0, nx; v on y-faces j = 0, ny.
// Periodic in axis 1: u(nx, j) = u(0, j) (u(0, j) is the unknown).
void apply_boundary_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v);

}  // namespace bouncekit::cfd
