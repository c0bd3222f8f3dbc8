#include "bouncekit/cfd/moving_frame.hpp"

#include <algorithm>
#include <cmath>

#include "bouncekit/cfd/simple.hpp"
#include "bouncekit/error.hpp"

namespace bouncekit::cfd {

MovingFrame::MovingFrame(const FrameSpec& spec, const Grid& g, const Boundary& lab,
                         const std::vector<ParticleSpec>& particles, double u_ref)
    : spec_(spec), lab_(lab) {
  if (!spec_.enabled) return;
  if (spec_.axis != 1 && spec_.axis != 2) throw InputError("frame: axis must be 1 or 2");
  if (spec_.follow >= particles.size())
    throw InputError("frame: follow = " + std::to_string(spec_.follow + 1) + " but the case has " +
                     std::to_string(particles.size()) + " particle(s)");
  const ParticleSpec& p = particles[spec_.follow];
  if (p.motion != Motion::free || !p.moves) throw InputError("frame: the followed particle must be free and moving");
  if (!(spec_.relaxation >= 1)) throw InputError("frame: relaxation must be >= 1 (steps)");
  if (g.geometry() == Geometry::axisymmetric && spec_.axis != 1)
    throw InputError("frame: in an axisymmetric run the frame can only move along the axis (z)");
  const Side lo = spec_.axis == 1 ? Side::west : Side::south, hi = spec_.axis == 1 ? Side::east : Side::north;
  const Side pa = spec_.axis == 1 ? Side::south : Side::west, pb = spec_.axis == 1 ? Side::north : Side::east;
  for (Side s : {pa, pb})
    if (!lab_.is(s, BcKind::wall) && !lab_.is(s, BcKind::symmetry_axis))
      throw InputError("frame: the sides parallel to the frame's axis must be walls (boundary " + to_string(s) +
                       " is " + to_string(lab_[s].kind) + ")");
  if (lab_.is(lo, BcKind::inflow) && lab_.is(hi, BcKind::outflow))
    inflow_ = lo;
  else if (lab_.is(hi, BcKind::inflow) && lab_.is(lo, BcKind::outflow))
    inflow_ = hi;
  else
    throw InputError("frame: of the sides normal to the frame's axis (" + to_string(lo) + ", " + to_string(hi) +
                     ") one must be inflow (upstream) and the other outflow");
  c0_ = spec_.axis == 1 ? p.c1 : p.c2;
  v_min_ = 1e-6 * u_ref;
  velocity_ = 0;  // at t = 0 the mesh is the lab frame (the case's initial state); the first step moves it
}

Boundary MovingFrame::boundary(double V) const {
  Boundary b = lab_;
  const Side pa = spec_.axis == 1 ? Side::south : Side::west, pb = spec_.axis == 1 ? Side::north : Side::east;
  for (Side s : {pa, pb})
    if (b.is(s, BcKind::wall)) b[s].tangential = lab_[s].tangential - V;
  b[inflow_].normal = -V;  // fluid at rest far upstream in the lab frame
  return b;
}

void MovingFrame::begin_step(SimpleSolver& solver, FlowState& s, double dt) {
  if (!spec_.enabled) return;
  const ParticleState& p = solver.particles().particles()[spec_.follow];
  const double u_mesh = spec_.axis == 1 ? p.u1 : p.u2;
  const double c_mesh = spec_.axis == 1 ? p.c1 : p.c2;
  double V = (u_mesh + velocity_) + (c_mesh - c0_) / (spec_.relaxation * dt);
  // Keep the inflow entering (inflow on the low side: -V > 0).
  const bool low = inflow_ == Side::west || inflow_ == Side::south;
  V = low ? std::min(V, -v_min_) : std::max(V, v_min_);
  solver.change_frame(spec_.axis, V - velocity_, s, boundary(V));
  velocity_ = V;
}

ParticleState MovingFrame::to_lab(ParticleState p) const {
  if (!spec_.enabled) return p;
  if (spec_.axis == 1) {
    p.c1 += offset_;
    p.u1 += velocity_;
  } else {
    p.c2 += offset_;
    p.u2 += velocity_;
  }
  return p;
}

}  // namespace bouncekit::cfd
