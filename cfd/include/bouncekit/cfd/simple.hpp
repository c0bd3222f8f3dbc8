#pragma once
// One time step by SIMPLE outer iterations (paper §3):
//   explicit half of CN at t^n;
//   repeat: momentum predictor (u*, v*) -> outflow velocities from u*, v*
//           -> pressure correction (p', u, v, p)
//           -> rigidity force F (eqs 3.3-3.7, particles.hpp)
//              with collision (§4, collision.hpp) between the particle
//              velocities and the force when particles are in contact
//   until the predictor's mass residual, the change of velocity between
//   outer iterations and the rigidity residual are all below their tolerances;
//   then the particles move (update) and the density follows them.
// The continuity residual at the end of the step (after the last correction)
// is reported: it is at the p' solver's round-off.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bouncekit/cfd/anderson.hpp"
#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/film.hpp"
#include "bouncekit/cfd/momentum.hpp"
#include "bouncekit/cfd/particles.hpp"
#include "bouncekit/cfd/pressure.hpp"

namespace bouncekit::cfd {

struct SimpleSettings {
  MomentumSettings momentum;
  double alpha_p = 0.8;       // pressure under-relaxation in (0, 1]
  int max_outer = 50;         // outer iterations per step
  double tol_mass = 1e-6;     // predictor continuity residual (dimensionless, see continuity_residual)
  double tol_velocity = 1e-6; // max |u^{k+1} - u^k| / U_ref between outer iterations
  // The p' solver (pressure.hpp): "auto" takes the separable direct solver
  // where it is the cheaper (a uniform axis, or a short one), LDLT otherwise.
  std::string pressure_backend = "auto";
  // Velocity-correction scale. false (SIMPLE): tau = max rho V / a_P. true
  // (SIMPLEC, Van Doormaal & Raithby 1984): tau = max rho V / (a_P - sum a_nb).
  // SIMPLE neglects the neighbours' response to p', so when diffusion
  // dominates a_P (mu dt / (rho h^2) >> 1) the smooth p' modes are
  // over-corrected by a_P / (a_P - sum a_nb) and the outer iterations
  // diverge (measured: the periodic channel with mu dt / h^2 = 13 at
  // alpha_p = 0.8). SIMPLEC is exact for smooth modes and under-corrects
  // only the rough ones. Default false: the cavity cases were tuned with SIMPLE.
  bool simplec = false;
  // The pressure update p += alpha_p (p' - theta mu div u*) (Cahouet & Chabard
  // 1988): for a uniform grid and density the inverse of the Schur complement
  // of the momentum operator rho/dt - theta mu Lap is (rho/dt) Lap^-1 + theta mu,
  // and p' supplies only the first part. Without the second, the p' error
  // modes of wavenumber k decay by 1/(1 + nu dt k^2) per outer iteration:
  // fine at nu dt / h^2 <~ 1, a stall at nu dt / h^2 = 64 (the low-Re bounce).
  // Meant with simplec = true and alpha_u = 1 (tau = dt then, the smooth
  // modes' exact response).
  bool viscous_pressure = false;
  // Anderson acceleration of the outer iterations (anderson.hpp): its depth
  // m, 0 = plain SIMPLE. It is for the blended rim's slow outer mode
  // (RigiditySettings::rim_resistance): a sedimenting disc meets the 1e-6
  // tolerances in 129 iterations per step instead of 377 (unit.cfd_particles).
  // That mode does not move the particles much: the DKT kiss of
  // dkt-glowinski.toml at t = 0.25 s is 20.571 cm/s with 8 or 20 plain and
  // 20 or 40 mixed iterations per step (2026-12-18; the spread of 20.02-21.36
  // measured before was the pair's carried push, ParticleSystem::carry_force).
  // On the DKT case's 41k cells the mixing is 12.6% of a step (bench-cfd's
  // breakdown, 2026-12-18; memory-bound: ~25 doubles read or written per
  // unknown and iteration). Off by default. It had diverged in contacts from
  // two defects since fixed: the carried force kept a torque
  // (ParticleSystem::carry_force), and a catch step handed on its own
  // 1/dt-sized p and F (run.cpp).
  int anderson = 0;
  RigiditySettings rigidity;  // the DLM force iteration (runs with particles)
  CollisionSettings collision;  // §4 (collision.hpp): off unless the case has [collision]
  FilmSettings film;            // the sub-grid film (film.hpp): "none" unless the case has [film]
  void validate() const;      // InputError on out-of-range values
};

struct StepReport {
  int outer = 0;               // outer iterations used
  bool converged = false;
  double mass_residual = 0;    // of the last predictor
  double velocity_change = 0;  // of the last outer iteration
  double continuity = 0;       // after the last correction
  double rigidity = 0;         // max phi |u - u_P| / U_ref before the last force update (0 without particles)
  double max_du = 0;           // max |u^{n+1} - u^n| over the step
  long sweeps = 0;             // ADI sweeps of the u and v predictor solves, summed over the outer iterations
  double seconds_momentum = 0, seconds_pressure = 0, seconds_rigidity = 0, seconds_mix = 0;  // mix: Anderson
};

class SimpleSolver {
 public:
  // u_ref: the velocity scale of the residuals (the lid speed, the inflow...).
  // With particles, the density becomes rho_f / rho_P through phi and gravity
  // acts through (rho - rho_f) g (Material::rho_ref = rho_f).
  SimpleSolver(Grid grid, Boundary bc, Material mat, SimpleSettings set, double u_ref,
               std::vector<ParticleSpec> particles = {});
  const Grid& grid() const { return grid_; }
  const Boundary& boundary() const { return bc_; }
  const Material& material() const { return mat_; }
  const ParticleSystem& particles() const { return particles_; }
  // The film model's lambda_grid table (film.hpp, film_calibration.hpp); none: ignored.
  void set_film_table(std::shared_ptr<const FilmTable> table);
  void restore_film_state(const std::vector<double>& state) { particles_.restore_film_state(state); }
  // From a checkpoint: the particles' state, then the density that follows from it.
  void restore_particles(const std::vector<ParticleState>& states, std::vector<Contact> contacts = {});
  // The solver's dynamic state between steps (particles, density, boundary):
  // with a copy of the FlowState, enough to redo a step (a contact's
  // overshoot, particles.hpp).
  struct Snapshot {
    ParticleSystem particles;
    Material mat;
    Boundary bc, bc_old;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& k);
  // Advances s by dt. NumericalError (naming the step and time) on NaN or divergence.
  StepReport step(FlowState& s, double dt);
  // New boundary velocities from the next step on (a moving domain: sliding
  // walls, a changing inflow). Only the velocities may change, not the kinds
  // (the p' matrix depends on the kinds only, so it is not refactored):
  // InputError otherwise, or if the new velocities are invalid. They are the
  // values at the end of the next step, t^{n+1}; the explicit half of
  // Crank-Nicolson keeps the ones of the previous step (t^n).
  void set_boundary(const Boundary& bc);
  // A Galilean change of frame between steps (moving_frame.hpp): the frame's
  // velocity along axis 1 or 2 grows by dV, so every velocity of s along that
  // axis (all faces) and every particle's drops by dV; `bc` is the boundary
  // seen from the new frame, for both halves of CN (the lab boundary being
  // steady, it is the same at t^n and t^{n+1}). Kinds as in set_boundary.
  void change_frame(int axis, double dV, FlowState& s, const Boundary& bc);
  double seconds_factor() const { return seconds_factor_; }

 private:
  // The steps of §3 (step() calls them in order), each adding its time to rep.
  void begin_step(FlowState& s, double dt, StepReport& rep);     // t^n: the explicit half of CN, boundaries
  double predict(FlowState& s, double dt, StepReport& rep);      // u*, v* (eqs 3.1-3.2); returns tau
  double correct_pressure(FlowState& s, double tau, StepReport& rep);  // p', u, v, p; returns the mass residual
  double rigidify(FlowState& s, StepReport& rep);               // F (eqs 3.3-3.7), with §4 in contact
  double iterate_change(const FlowState& s, double dt, int k) const;  // max |u^k - u^{k-1}| / U_ref; guards divergence
  bool converged(const StepReport& rep) const;
  void mix(FlowState& s, StepReport& rep);                        // Anderson (SimpleSettings::anderson)
  void end_step(FlowState& s, double dt, StepReport& rep);       // residuals, guards, the particles move
  int outer_limit() const;

  // The storage of a step, kept for the run: no grid-sized allocation per
  // step or outer iteration (glibc hands large blocks back to the kernel, and
  // each fresh one is faulted in and zeroed; the fields here are written, not
  // reset, each time: see MomentumPredictor and correct_pressure).
  struct Workspace {
    XFaceField u0, uk;  // u^n (for max_du) and the previous iterate (for the velocity change)
    YFaceField v0, vk;
    FlowState body;     // the bodies' rigid velocity (Material::rho_convect > 0)
    MomentumExplicit ex;
    MomentumResult mr;
    PressureWorkspace pressure;
    Workspace() = default;
    explicit Workspace(const Grid& g) : u0(g), uk(g), v0(g), vk(g), ex(g), mr(g), pressure(g) {}
  };

  Grid grid_;
  Boundary bc_;
  Boundary bc_old_;  // the boundary of the last step (t^n), for the explicit half of CN
  Material mat_;
  SimpleSettings set_;
  double u_ref_;
  ParticleSystem particles_;
  PoissonCoefficients pc_;
  std::unique_ptr<PressureSolver> solver_;
  std::unique_ptr<MomentumPredictor> momentum_;  // built once the boundary is validated
  std::optional<AndersonMixer> mixer_;           // kept from step to step: its storage is reused
  std::vector<std::size_t> force_fx_, force_fy_;  // the step's force faces, for the mixer
  double seconds_factor_ = 0;
  Workspace w_;  // after grid_: built from it
};

}  // namespace bouncekit::cfd
