#include "bouncekit/cfd/simple.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::cfd {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Adds the time of its scope to `total` (StepReport's seconds_*).
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), t0_(Clock::now()) {}
  ~ScopedTimer() { total_ += since(t0_); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  Clock::time_point t0_;
};

// A contact's jump step and the two after it take this many times max_outer
// (ParticleSystem::tight_iteration: the jump changes the flow at once).
constexpr int kTightOuterFactor = 10;

template <class F>
double max_abs_diff(const F& a, const F& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.data().size(); ++k) d = std::max(d, std::abs(a.data()[k] - b.data()[k]));
  return d;
}
}  // namespace

void SimpleSettings::validate() const {
  if (!(momentum.alpha_u > 0 && momentum.alpha_u <= 1)) throw InputError("simple: alpha_u must be in (0, 1]");
  if (!(alpha_p > 0 && alpha_p <= 1)) throw InputError("simple: alpha_p must be in (0, 1]");
  if (max_outer < 1 || momentum.max_sweeps < 1) throw InputError("simple: max_outer and max_sweeps must be >= 1");
  if (!(tol_mass > 0) || !(tol_velocity > 0)) throw InputError("simple: tolerances must be > 0");
  if (!(momentum.sweep_reduction > 0 && momentum.sweep_reduction < 1))
    throw InputError("simple: sweep_reduction must be in (0, 1)");
  if (!(momentum.theta >= 0.5 && momentum.theta <= 1)) throw InputError("simple: theta must be in [0.5, 1]");
  rigidity.validate();
  collision.validate();
  film.validate();
}

SimpleSolver::SimpleSolver(Grid grid, Boundary bc, Material mat, SimpleSettings set, double u_ref,
                           std::vector<ParticleSpec> particles)
    : grid_(std::move(grid)), bc_(bc), bc_old_(bc), mat_(std::move(mat)), set_(set), u_ref_(u_ref), w_(grid_) {
  set_.validate();
  bc_.validate(grid_);
  momentum_ = std::make_unique<MomentumPredictor>(grid_, bc_, mat_.mu);
  if (!(u_ref_ > 0)) throw InputError("simple: the reference velocity must be > 0");
  if (mat_.rho_u.ni() != grid_.nx() + 1 || mat_.rho_v.nj() != grid_.ny() + 1)
    throw InputError("simple: the material fields do not match the grid");
  if (!particles.empty()) {
    particles_ = ParticleSystem(grid_, bc_, mat_.rho_f, std::move(particles), set_.rigidity, set_.collision,
                                mat_.gravity1, mat_.gravity2);
    mat_.rho_ref = mat_.rho_f;
    if (set_.rigidity.inertia == RigiditySettings::Inertia::rigid) mat_.rho_convect = mat_.rho_f;
    particles_.fill_density(grid_, mat_);
  }
  const auto t0 = Clock::now();
  pc_ = poisson_coefficients(grid_, bc_, mat_.rho_f);
  solver_ = make_pressure_solver(set_.pressure_backend);
  solver_->factor(grid_, pc_);  // constant coefficients (rho_f): once per run
  seconds_factor_ = since(t0);
}

void SimpleSolver::set_boundary(const Boundary& bc) {
  for (int k = 0; k < 4; ++k)
    if (bc.side[std::size_t(k)].kind != bc_.side[std::size_t(k)].kind)
      throw InputError("simple: set_boundary may change the velocities only, not the kind (" + to_string(Side(k)) +
                       ": " + to_string(bc_.side[std::size_t(k)].kind) + " -> " +
                       to_string(bc.side[std::size_t(k)].kind) + ")");
  bc.validate(grid_);
  bc_ = bc;
}

void SimpleSolver::change_frame(int axis, double dV, FlowState& s, const Boundary& bc) {
  set_boundary(bc);
  bc_old_ = bc_;
  if (axis == 1)
    for (double& x : s.u.data()) x -= dV;
  else
    for (double& x : s.v.data()) x -= dV;
  particles_.shift_velocity(axis, -dV);
}

namespace {
// SIMPLE's d = V/a_P as one scalar for the field: tau = max rho V / a_P. The
// p' iteration's error operator has eigenvalues in [tau_min/tau, 1] times
// alpha_p, so the largest tau never over-corrects (the mean diverged on a
// 1.2-stretched grid where tau varies with the cell size). SIMPLEC divides by
// a_P - sum a_nb instead (see SimpleSettings). One scalar keeps the p' matrix
// fixed, so it is factored once per run.
double correction_scale(const Grid& g, const Material& mat, const MomentumResult& mr, bool simplec, double dt) {
  double tau = 0;
  const double c = simplec ? 1.0 : 0.0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 1; i < g.nx(); ++i)
      tau = std::max(tau, mat.rho_u(i, j) * g.u_volume(i, j) / (mr.ap_u(i, j) - c * mr.nb_u(i, j)));
  for (int j = 1; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      tau = std::max(tau, mat.rho_v(i, j) * g.v_volume(i, j) / (mr.ap_v(i, j) - c * mr.nb_v(i, j)));
  return tau > 0 ? tau : dt;
}
}  // namespace

void SimpleSolver::restore_particles(const std::vector<ParticleState>& states, std::vector<Contact> contacts) {
  particles_.restore(grid_, states, std::move(contacts));
  particles_.fill_density(grid_, mat_);
}

void SimpleSolver::set_film_table(std::shared_ptr<const FilmTable> table) {
  // The wall the table was measured against: the nearest axial one of particle 1 (film_calibration.cpp).
  const ParticleState& p = particles_.particles().at(0);
  const Axis& z = grid_.x();
  const bool west = p.c1 - z.lo() <= z.hi() - p.c1;
  particles_.set_film(set_.film, std::move(table), west ? z.width(0) : z.width(z.cells() - 1));
}

SimpleSolver::Snapshot SimpleSolver::snapshot() const { return {particles_, mat_, bc_, bc_old_}; }

void SimpleSolver::restore(const Snapshot& k) {
  particles_ = k.particles;
  mat_ = k.mat;
  bc_ = k.bc;
  bc_old_ = k.bc_old;
}

// One time step, §3: the explicit half at t^n, then SIMPLE outer iterations
// (predict, correct the pressure, rigidify) until converged, then the
// particles move.
StepReport SimpleSolver::step(FlowState& s, double dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw NumericalError("simple: step " + std::to_string(s.step + 1) + " at t = " + fmt_g(s.t) + ": bad dt " + fmt_g(dt));
  StepReport rep;
  begin_step(s, dt, rep);
  const int max_outer = outer_limit();
  for (int k = 1; k <= max_outer; ++k) {
    w_.uk.data() = s.u.data();  // the iterate before this iteration (copied into kept storage)
    w_.vk.data() = s.v.data();
    const double tau = predict(s, dt, rep);
    rep.mass_residual = correct_pressure(s, tau, rep);
    rep.rigidity = rigidify(s, rep);
    rep.outer = k;
    rep.velocity_change = iterate_change(s, dt, k);
    if (converged(rep)) {
      rep.converged = true;
      break;
    }
    if (k < max_outer) mix(s, rep);
  }
  end_step(s, dt, rep);
  return rep;
}

int SimpleSolver::outer_limit() const {
  return particles_.tight_iteration() ? kTightOuterFactor * set_.max_outer : set_.max_outer;
}

void SimpleSolver::begin_step(FlowState& s, double dt, StepReport& rep) {
  particles_.begin_step(dt);
  particles_.jump_free(grid_, s);  // collision at t^n: a free jump moves the fluid too (CollisionSettings::Jump)
  // The explicit half at t^n with the boundary of t^n, then the boundary of t^{n+1}.
  apply_boundary_velocity(grid_, bc_old_, s.u, s.v);
  w_.u0.data() = s.u.data();
  w_.v0.data() = s.v.data();
  {
    ScopedTimer timer(rep.seconds_momentum);
    const bool body = mat_.rho_convect > 0;  // the bodies' rigid velocity, for their excess inertia (RigiditySettings::inertia)
    if (body) {
      w_.body = s;
      particles_.impose_rigid_velocity(grid_, w_.body);
    }
    momentum_->explicit_part(grid_, bc_old_, mat_, s, dt, set_.momentum.theta, body ? &w_.body : nullptr, w_.ex);
    apply_boundary_velocity(grid_, bc_, s.u, s.v);
  }
  if (set_.anderson > 0) {
    ScopedTimer timer(rep.seconds_mix);
    if (!mixer_) mixer_.emplace(set_.anderson, u_ref_, mat_.rho_f);
    particles_.force_faces(s, force_fx_, force_fy_);
    mixer_->start(dt, force_fx_, force_fy_, s);
  }
}

double SimpleSolver::predict(FlowState& s, double dt, StepReport& rep) {
  ScopedTimer timer(rep.seconds_momentum);
  momentum_->predict(grid_, bc_, mat_, w_.ex, dt, set_.momentum, s, w_.mr);
  apply_outflow_velocity(grid_, bc_, s.u, s.v);  // from u*: held fixed (Neumann) in the p' solve
  rep.sweeps += w_.mr.sweeps_u + w_.mr.sweeps_v;
  return correction_scale(grid_, mat_, w_.mr, set_.simplec, dt);
}

double SimpleSolver::correct_pressure(FlowState& s, double tau, StepReport& rep) {
  ScopedTimer timer(rep.seconds_pressure);
  const double visc = set_.viscous_pressure ? set_.momentum.theta * mat_.mu : 0.0;
  return cfd::correct_pressure(grid_, pc_, *solver_, tau, set_.alpha_p, u_ref_, s, visc, w_.pressure).mass_residual;
}

double SimpleSolver::rigidify(FlowState& s, StepReport& rep) {
  if (particles_.empty()) return 0.0;
  ScopedTimer timer(rep.seconds_rigidity);
  return particles_.rigidify(grid_, w_.mr, mat_, u_ref_, s);
}

double SimpleSolver::iterate_change(const FlowState& s, double dt, int k) const {
  const double change = std::max(max_abs_diff(s.u, w_.uk), max_abs_diff(s.v, w_.vk)) / u_ref_;
  if (!std::isfinite(change) || change > 1e6)
    throw NumericalError("simple: step " + std::to_string(s.step + 1) + " at t = " + fmt_g(s.t + dt) +
                         ": the velocity diverged (outer iteration " + std::to_string(k) + ", change " +
                         fmt_g(change) + " U_ref)");
  return change;
}

bool SimpleSolver::converged(const StepReport& rep) const {
  return rep.mass_residual < set_.tol_mass && rep.velocity_change < set_.tol_velocity &&
         rep.rigidity < set_.rigidity.tol;
}

void SimpleSolver::mix(FlowState& s, StepReport& rep) {
  if (!mixer_) return;
  ScopedTimer timer(rep.seconds_mix);
  mixer_->mix(s);
}

void SimpleSolver::end_step(FlowState& s, double dt, StepReport& rep) {
  rep.continuity = continuity_residual(grid_, s.u, s.v, u_ref_);
  rep.max_du = std::max(max_abs_diff(s.u, w_.u0), max_abs_diff(s.v, w_.v0));
  for (double x : s.p.data())
    if (!std::isfinite(x))
      throw NumericalError("simple: step " + std::to_string(s.step + 1) + " at t = " + fmt_g(s.t + dt) +
                           ": NaN in the pressure");
  if (!particles_.empty()) {  // update: the particles move, the density follows
    ScopedTimer timer(rep.seconds_rigidity);
    particles_.end_step(grid_, mat_, s, dt, s.t + dt);
    particles_.fill_density(grid_, mat_);
    particles_.carry_force(grid_, s);
  }
  s.t += dt;
  ++s.step;
  bc_old_ = bc_;
}

}  // namespace bouncekit::cfd
