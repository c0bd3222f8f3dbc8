#pragma once
// Boundary conditions on the four sides of the rectangular domain.
//
// Each side has a kind and, for walls and inflow, the prescribed velocity:
// `normal` is the velocity component normal to the side (positive along the
// axis), `tangential` the one along it. Implemented in this slice: walls
// (no-slip, moving tangentially: the lid of the cavity, Couette plates).
// The kinds inflow, outflow, periodic and symmetry_axis are part of the
// structure (momentum and pressure correction switch on the kind per side)
// and are rejected with InputError until they are implemented.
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
  // Throws InputError for kinds not implemented yet or not allowed on this grid.
  void validate(const Grid& g) const;
};

// Sets the boundary-face velocities (normal components) of u and v from the
// boundary conditions: u on x-faces i = 0, nx; v on y-faces j = 0, ny.
void apply_boundary_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v);

}  // namespace bouncekit::cfd
