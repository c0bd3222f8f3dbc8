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
    if (s.kind != BcKind::wall)
      throw InputError(std::string("boundary ") + names[k] + ": kind '" + to_string(s.kind) +
                       "' is not implemented yet (walls only in this version)");
    if (s.normal != 0.0)
      throw InputError(std::string("boundary ") + names[k] + ": a wall's normal velocity must be 0");
  }
  if (g.geometry() == Geometry::axisymmetric)
    throw InputError("momentum: axisymmetric geometry (hoop stress, axis condition) is not implemented yet");
}

void apply_boundary_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v) {
  const int nx = g.nx(), ny = g.ny();
  for (int j = 0; j < ny; ++j) {
    u(0, j) = bc[Side::west].normal;
    u(nx, j) = bc[Side::east].normal;
  }
  for (int i = 0; i < nx; ++i) {
    v(i, 0) = bc[Side::south].normal;
    v(i, ny) = bc[Side::north].normal;
  }
}

}  // namespace bouncekit::cfd
