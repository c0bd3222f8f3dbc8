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

std::string to_string(Side s) {
  static const char* names[] = {"west", "east", "south", "north"};
  return names[int(s)];
}

namespace {

constexpr Side kSides[] = {Side::west, Side::east, Side::south, Side::north};

// +1 where the axis points out of the domain (east, north), -1 where it points in.
double outward(Side s) { return s == Side::east || s == Side::north ? 1.0 : -1.0; }

// Calls fn(boundary-face velocity, adjacent interior face velocity, face area)
// for every face of side s (the normal component: u on west/east, v on south/north).
template <class U, class V, class Fn>
void for_side_faces(const Grid& g, Side s, U& u, V& v, Fn&& fn) {
  const int nx = g.nx(), ny = g.ny();
  switch (s) {
    case Side::west:
      for (int j = 0; j < ny; ++j) fn(u(0, j), u(1, j), g.xface_area(j));
      break;
    case Side::east:
      for (int j = 0; j < ny; ++j) fn(u(nx, j), u(nx - 1, j), g.xface_area(j));
      break;
    case Side::south:
      for (int i = 0; i < nx; ++i) fn(v(i, 0), v(i, 1), g.yface_area(i, 0));
      break;
    case Side::north:
      for (int i = 0; i < nx; ++i) fn(v(i, ny), v(i, ny - 1), g.yface_area(i, ny));
      break;
  }
}

InputError side_error(Side s, const std::string& what) { return InputError("boundary " + to_string(s) + ": " + what); }

}  // namespace

Boundary Boundary::cavity(double lid) {
  Boundary b;
  b[Side::north].tangential = lid;
  return b;
}

bool Boundary::any_outflow() const {
  for (const SideBc& s : side)
    if (s.kind == BcKind::outflow) return true;
  return false;
}

void Boundary::check_kind(const Grid& g, Side s, BcKind k) {
  const bool axi = g.geometry() == Geometry::axisymmetric;
  if (k == BcKind::periodic && (s == Side::south || s == Side::north))
    throw side_error(s, "periodic only in axis 1 (west/east)");
  if (k == BcKind::symmetry_axis && (s != Side::south || !axi))
    throw side_error(s, "symmetry_axis only on the south side (r = 0) of an axisymmetric grid");
  if ((k == BcKind::inflow || k == BcKind::outflow) && s == Side::south && axi)
    throw side_error(s, "no " + to_string(k) + " on the south side of an axisymmetric grid: it is the axis r = 0 "
                         "(kind symmetry_axis)");
  // The zero-gradient extrapolation needs an interior face next to the boundary one.
  const int across = s == Side::west || s == Side::east ? g.nx() : g.ny();
  if (k == BcKind::outflow && across < 2) throw side_error(s, "outflow needs at least 2 cells across the domain");
}

void Boundary::check_velocity(Side s, const SideBc& b) {
  if (!std::isfinite(b.normal) || !std::isfinite(b.tangential)) throw side_error(s, "velocities must be finite");
  switch (b.kind) {
    case BcKind::wall:
      if (b.normal != 0.0) throw side_error(s, "a wall's normal velocity must be 0");
      break;
    case BcKind::inflow:
      // Entering: against the outward direction, and not zero (that would be a wall).
      if (!(b.normal * outward(s) < 0))
        throw side_error(s, "an inflow's normal velocity must enter the domain (" +
                                std::string(outward(s) < 0 ? "> 0" : "< 0") + " on this side), got " +
                                std::to_string(b.normal));
      break;
    case BcKind::outflow:
    case BcKind::periodic:
    case BcKind::symmetry_axis:
      if (b.normal != 0.0 || b.tangential != 0.0)
        throw side_error(s, "a " + to_string(b.kind) + " side takes no prescribed velocity");
      break;
  }
}

void Boundary::validate(const Grid& g) const {
  for (Side s : kSides) {
    check_kind(g, s, (*this)[s].kind);
    check_velocity(s, (*this)[s]);
  }
  if ((side[0].kind == BcKind::periodic) != (side[1].kind == BcKind::periodic))
    throw InputError("boundary: west and east must both be periodic or neither");
  if (g.geometry() == Geometry::axisymmetric && side[2].kind != BcKind::symmetry_axis)
    throw InputError("boundary: an axisymmetric grid needs the symmetry_axis kind on the south side (r = 0)");
  if (side[0].kind == BcKind::periodic && g.nx() < 3)
    throw InputError("boundary: periodic in axis 1 needs at least 3 cells");
}

void apply_boundary_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v) {
  for (Side s : kSides) {
    const BcKind k = bc[s].kind;
    if (k == BcKind::periodic || k == BcKind::outflow) continue;
    const double un = bc[s].normal;  // 0 on walls and the axis
    for_side_faces(g, s, u, v, [un](double& ub, double, double) { ub = un; });
  }
  if (bc.periodic1())
    for (int j = 0; j < g.ny(); ++j) u(g.nx(), j) = u(0, j);
  apply_outflow_velocity(g, bc, u, v);
}

void apply_outflow_velocity(const Grid& g, const Boundary& bc, XFaceField& u, YFaceField& v) {
  if (!bc.any_outflow()) return;
  // Zero gradient first, summing the outflow it carries and the flux through the other sides.
  double q_out = 0, q_target = 0, area = 0;
  for (Side s : kSides) {
    const BcKind k = bc[s].kind;
    if (k == BcKind::periodic) continue;
    const double o = outward(s);
    if (k == BcKind::outflow) {
      for_side_faces(g, s, u, v, [&](double& ub, double ui, double a) {
        ub = ui;
        q_out += o * ub * a;
        area += a;
      });
    } else {
      for_side_faces(g, s, u, v, [&](double& ub, double, double a) { q_target -= o * ub * a; });
    }
  }
  // A uniform shift (not a scaling): defined whatever the extrapolated flux, even 0 at rest.
  const double shift = (q_target - q_out) / area;
  for (Side s : kSides)
    if (bc[s].kind == BcKind::outflow) {
      const double du = outward(s) * shift;
      for_side_faces(g, s, u, v, [du](double& ub, double, double) { ub += du; });
    }
}

double side_outflux(const Grid& g, const Boundary& bc, Side s, const XFaceField& u, const YFaceField& v) {
  if (bc[s].kind == BcKind::periodic) return 0.0;
  double q = 0;
  for_side_faces(g, s, u, v, [&](double ub, double, double a) { q += outward(s) * ub * a; });
  return q;
}

}  // namespace bouncekit::cfd
