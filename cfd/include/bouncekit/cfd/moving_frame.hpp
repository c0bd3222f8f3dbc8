#pragma once
// A computational domain that follows one particle along one axis (paper
// §5.1: "a moving computational domain is used in order to simulate an
// infinite channel ... the vertical walls move with the average vertical
// velocity of the particle").
//
// Case file:  [frame] follow = 1, axis = "y" (+ relaxation = 20)
//
// The mesh is an inertial frame within each time step, moving along `axis`
// at the frame velocity V (lab frame). At the start of every step V is
// chosen anew,
//   V = U_lab + (c_mesh - c_0) / (relaxation dt),
// the followed particle's lab velocity along the axis plus a term that pulls
// it back to its initial mesh position c_0 (in about `relaxation` steps); V is
// then kept at least 1e-6 u_ref entering through the inflow side (a frame at
// rest would make the inflow a wall, which the p' matrix does not allow).
// The change of frame by dV = V_new - V_old is a Galilean transformation,
// exact because the frame does not accelerate within a step:
//   - every axis velocity of the field (all u- or v-faces, inside the
//     particles too) and every particle's velocity drop by dV; the pressure
//     and the rigidity force are invariant;
//   - the boundary seen from the mesh: the walls parallel to the axis slide
//     at (their case-file lab value) - V, the inflow side (normal to the
//     axis) carries normal velocity -V (fluid at rest far upstream in the lab
//     frame; the case file's inflow normal is a placeholder that only selects
//     the kind), the other side normal to the axis is an outflow (zero
//     gradient, flux balanced). The explicit half of CN uses the same
//     boundary (the lab boundary is steady, and seen from the new frame it is
//     the same at t^n and t^{n+1}): SimpleSolver::change_frame.
//   - the frame offset X = int V dt accumulates after each step.
// A particle's force M dU/dt within a step is the same in both frames.
// Outputs are lab-frame: position along the axis = mesh position + X,
// velocity along the axis = mesh velocity + V (timeseries pk_*, summary.json);
// the frame's X and V are written as columns frame_offset, frame_velocity and
// kept in the checkpoint (so --resume stays bit-identical).
#include <cstddef>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/particles.hpp"
#include "bouncekit/cfd/state.hpp"

namespace bouncekit::cfd {

class SimpleSolver;

struct FrameSpec {
  bool enabled = false;
  std::size_t follow = 0;   // index of the followed particle (0-based; 1-based in the case file)
  int axis = 2;             // 1 or 2
  double relaxation = 20;   // steps over which the particle is pulled back to its initial mesh position
};

class MovingFrame {
 public:
  MovingFrame() = default;
  // Checks the setup (InputError): the particle exists and is free, the sides
  // parallel to the axis are walls (or the symmetry axis), of the two normal to
  // it one is inflow and the other outflow. `lab` is the case file's boundary.
  MovingFrame(const FrameSpec& spec, const Grid& g, const Boundary& lab, const std::vector<ParticleSpec>& particles,
              double u_ref);
  bool enabled() const { return spec_.enabled; }
  const FrameSpec& spec() const { return spec_; }
  double offset() const { return offset_; }      // X = int V dt
  double velocity() const { return velocity_; }  // V of the last (or current) step
  void restore(double offset, double velocity) { offset_ = offset, velocity_ = velocity; }
  // Start of a step: chooses V, changes the frame of s and of the solver's particles and boundary.
  void begin_step(SimpleSolver& solver, FlowState& s, double dt);
  // End of a step of length dt: X += V dt.
  void end_step(double dt) { offset_ += velocity_ * dt; }
  // The mesh-frame boundary for a frame moving at V.
  Boundary boundary(double V) const;
  // Lab-frame position and velocity of a particle (the mesh state in, the lab state out).
  ParticleState to_lab(ParticleState p) const;

 private:
  FrameSpec spec_;
  Boundary lab_;
  Side inflow_ = Side::south;
  double c0_ = 0, v_min_ = 0;
  double offset_ = 0, velocity_ = 0;
};

}  // namespace bouncekit::cfd
