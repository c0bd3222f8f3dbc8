#include "bouncekit/cfd/boundary.hpp"

#include <cmath>

#include "bouncekit/error.hpp"

namespace bouncekit::cfd {

std::string to_string(BcKind k) {
  switch (k) {
    case BcKind::wall: return "wall";
    case BcKind::inflow: return "inflow";
    case BcKind::outflow: return "outflow";
    case BcKind::periodic: return "periodic";
    case BcKind::symmetry_axis: return "symmetry_axis";
  }
  return "?";
}

Boundary Boundary::cavity(double lid) {
  Boundary b;
  b[Side::north].tangential = lid;
  return b;
}

void Boundary::validate(const Grid& g) const {
  static const char* names[] = {"west", "east", "south", "north"};
  for (int k = 0; k < 4; ++k) {
    const SideBc& s = side[std::size_t(k)];
    if (!std::isfinite(s.normal) || !std::isfinite(s.tangential))
      throw InputError(std::string("boundary ") + names[k] + ": velocities must be finite");
    if (s.kind == BcKind::inflow || s.kind == BcKind::outflow)
      throw InputError(std::string("boundary ") + names[k] + ": kind '" + to_string(s.kind) +
                       "' is not implemented yet (wall, periodic, symmetry_axis)");
    if (s.kind == BcKind::periodic && k >= 2)
      throw InputError(std::string("boundary ") + names[k] + ": periodic only in axis 1 (west/east)");
    if (s.kind == BcKind::symmetry_axis && (k != 2 || g.geometry() != Geometry::axisymmetric))
      throw InputError(std::string("boundary ") + names[k] +
                       ": symmetry_axis only on the south side (r = 0) of an axisymmetric grid");
    if (s.kind != BcKind::wall && (s.normal != 0.0 || s.tangential != 0.0))
      throw InputError(std::string("boundary ") + names[k] + ": a " + to_string(s.kind) +
                       " side takes no prescribed velocity");
    if (s.normal != 0.0)
      throw InputError(std::string("boundary ") + names[k] + ": a wall's normal velocity must be 0");
  }
  if ((side[0].kind == BcKind::periodic) != (side[1].kind == BcKind::periodic))
    throw InputError("boundary: west and east must both be periodic or neither");
  if (g.geometry() == Geometry::axisymmetric && side[2].kind != BcKind::symmetry_axis)
    throw InputError("boundary: an axisymmetric grid needs the symmetry_axis kind on the south side (r = 0)");
  if (side[0].kind == BcKind::periodic && g.nx() < 3)
    throw InputError("boundary: periodic in axis 1 needs at least 3 cells");
}

void apply_boundary_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v) {
  const int nx = g.nx(), ny = g.ny();
  for (int j = 0; j < ny; ++j) {
    if (bc.periodic1()) {
      u(nx, j) = u(0, j);
    } else {
      u(0, j) = bc[Side::west].normal;
      u(nx, j) = bc[Side::east].normal;
    }
  }
  for (int i = 0; i < nx; ++i) {
    v(i, 0) = bc[Side::south].normal;
    v(i, ny) = bc[Side::north].normal;
  }
}

}  // namespace bouncekit::cfd
