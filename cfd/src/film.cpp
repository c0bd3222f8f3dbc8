// The sub-grid film of a sphere against an axial wall: the part of the
// lubrication force the grid misses, as a uniform acceleration of the body.
// The film models of film.hpp ([film]), and the older cut-off law of
// collision.hpp (CollisionSettings::lubrication_cutoff, not in the paper).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bouncekit/cfd/particles.hpp"
#include "bouncekit/error.hpp"

namespace bouncekit::cfd {

void ParticleSystem::axial_wall(std::size_t k, double& s, double& h) const {
  walls_.nearest_axial(p_[k].c1, p_[k].spec.radius, s, h);
}

void ParticleSystem::set_film(const FilmSettings& film, std::shared_ptr<const FilmTable> table, double wall_cell) {
  film_ = film;
  film_table_ = film.model == FilmModel::none ? nullptr : std::move(table);
  ehd_hf_ = film.h_f > 0 ? film.h_f : 2.0 * wall_cell;  // "ehd": two cells at the wall by default
  ehd_.reset();
}

double ParticleSystem::film_floor() const {
  // An iterate past the catch window is held above h_min / 2 (end_step redoes
  // such a step); with h_min = 0, at the table's first sample.
  return col_.h_min > 0 ? 0.5 * col_.h_min : film_table_->gaps().front();
}

double ParticleSystem::film_end_gap(std::size_t k, double side, double h, double U1) const {
  // The gap at the end of the step, from the CN position update (end_step).
  return std::max(h + side * 0.5 * dt_ * (u1_pos_[k] + U1), film_floor());
}

double ParticleSystem::film_force(std::size_t k, double mu, double U1, bool elastic) const {
  double side = 0, h = 0;
  axial_wall(k, side, h);
  if (side == 0 || k != 0) return 0.0;  // the table is particle 1's
  const ParticleState& p = p_[k];
  const double H0 = std::max(p.lub_gap, film_floor()), H1 = film_end_gap(k, side, h, U1);
  if (H0 == H1) return 0.0;
  // J = -int 6 pi mu a dlambda dh, along the normal away from the wall (film.hpp).
  double J = -6.0 * std::numbers::pi * mu * p.spec.radius * (film_table_->integral(H1) - film_table_->integral(H0));
  if (elastic && film_.model == FilmModel::ehd) J += ehd_impulse(H0, H1, mu);
  return side * J / dt_;
}

double ParticleSystem::solve_film_force(const Grid& g, std::size_t k, double mu) const {
  // The film force F(U1) and the body's U1 are coupled within the step: a
  // lagged F (U1 from the last outer iteration) multiplies an error by -g,
  // g = 3 pi mu a dlambda dt / M (dF/dU1 = -3 pi mu a dlambda through the CN
  // end gap; dU1/dF ~ dt / M, M the cover's mass, which the force
  // accelerates uniformly), and g reaches 10^2-10^3 on a film of a/1000: the
  // lagged iteration diverges. Instead F solves F = Phi(U1 + (F - F_k) dt / M),
  // Phi the rigid film force, F_k the force applied: the root of an increasing
  // function (Phi decreases with U1 away from the wall), bracketed by F_k and
  // Phi(U1), by bisection. dt / M bounds the outer iteration's response, so the
  // next iterate overshoots nothing. The "ehd" film's elastic part is added at
  // the solved U1 (its stiffness is below the rigid film's).
  const ParticleState& p = p_[k];
  const double Fk = lub_force_[k], U1 = p.u1;
  const double M = cover_mass(g, cover_[k], p.spec.density);
  if (!(M > 0)) return film_force(k, mu, U1, true);
  const double r = dt_ / M;
  auto U_at = [&](double F) { return U1 + (F - Fk) * r; };
  const double Fphi = film_force(k, mu, U1, false);
  double lo = std::min(Fk, Fphi), hi = std::max(Fk, Fphi);
  // psi(F) = F - Phi(U(F)) < 0 at lo, > 0 at hi; 60 halvings reach the double's resolution.
  for (int it = 0; it < 60 && hi - lo > 1e-15 * std::max(std::abs(lo), std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid - film_force(k, mu, U_at(mid), false) < 0 ? lo : hi) = mid;
  }
  const double F = 0.5 * (lo + hi);
  if (film_.model != FilmModel::ehd) return F;
  return film_force(k, mu, U_at(F), true);
}

double ParticleSystem::ehd_impulse(double H0, double H1, double mu) const {
  if (!ehd_ || !(H1 > 0)) return 0.0;
  // One film integration per new end gap (the outer iterations repeat the same one near convergence).
  if (H1 != ehd_trial_H1_ || dt_ != ehd_trial_dt_) {
    ehd_trial_ = ehd_->advance(H1 / ehd_hf_, dt_ * ehd_V0_ / ehd_hf_);
    ehd_trial_H1_ = H1;
    ehd_trial_dt_ = dt_;
  }
  (void)H0;  // the film starts where its last accepted step ended
  // Impulses in units of 6 pi mu R^2 V0 / x0 times x0 / V0: 6 pi mu R^2.
  const double R = p_[0].spec.radius;
  return 6.0 * std::numbers::pi * mu * R * R * (ehd_trial_.impulse - ehd_trial_.rigid_impulse);
}

void ParticleSystem::advance_ehd(double mu) {
  if (film_.model != FilmModel::ehd || !film_table_ || p_.empty()) return;
  const ParticleState& p = p_[0];
  double side = 0, h = 0;
  axial_wall(0, side, h);
  const double U = -side * p.u1;  // approach speed (> 0 towards the wall)
  if (ehd_ && ehd_trial_H1_ > 0 && ehd_trial_dt_ == dt_) ehd_->accept(ehd_trial_);
  ehd_trial_H1_ = ehd_trial_dt_ = -1;
  if (ehd_ && h > ehd_hf_) ehd_.reset();  // back above h_f: the film lets go
  if (!ehd_ && h <= ehd_hf_ && U > 0 && !in_any_contact(0)) {
    // Engage: x0 = h_f, V0 the approach speed now; eps = 4 theta mu V0 R^{3/2} / x0^{5/2} (Davis et al. 1986).
    const double R = p.spec.radius, theta = film_.particle.compliance() + film_.wall.compliance();
    ehd_V0_ = U;
    const double eps = reduced::ehd_elasticity(theta, mu, U, R, ehd_hf_);
    reduced::EhdGrid grid;
    grid.n = 80;
    // Below 1e-14 the deformation is under 1e-5.6 of x0 everywhere (it scales as eps^{2/5}) and the
    // elastic system's P = C W / eps is singular in floating point: the rigid film, exactly.
    ehd_.emplace(eps < 1e-14 ? 0.0 : std::min(eps, 1.0), grid, 1e-6);
    ehd_->start(h / ehd_hf_, -1.0);
  }
}

double ParticleSystem::film_thickness() const { return ehd_ ? ehd_->h_min() * ehd_hf_ : NAN; }

std::vector<double> ParticleSystem::film_state() const {
  if (!ehd_) return {};
  std::vector<double> st{ehd_V0_, ehd_->epsilon()};
  const std::vector<double> f = ehd_->state();
  st.insert(st.end(), f.begin(), f.end());
  return st;
}

void ParticleSystem::restore_film_state(const std::vector<double>& st) {
  ehd_.reset();
  if (st.empty()) return;
  if (st.size() < 4 || !(st[1] >= 0 && st[1] <= 1))
    throw InputError("checkpoint: the EHD film's state is not one (" + std::to_string(st.size()) + " numbers)");
  ehd_V0_ = st[0];
  reduced::EhdGrid grid;
  grid.n = 80;
  ehd_.emplace(st[1], grid, 1e-6);
  ehd_->restore(std::span<const double>(st).subspan(2));
}

double ParticleSystem::lubrication_force(std::size_t k, double mu) const {
  double side = 0, h = 0;
  axial_wall(k, side, h);
  if (side == 0) return 0.0;
  const ParticleState& p = p_[k];
  const double hc = col_.lubrication_cutoff, R = p.spec.radius;
  // The gap at the end of the step, from the CN position update (end_step).
  const double h1 = h + side * 0.5 * dt_ * (u1_pos_[k] + p.u1);
  // Only the part of the path below h_c; an iterate past the catch window is
  // held above h_min / 2 (end_step redoes such a step).
  auto clip = [&](double x) { return std::clamp(x, 0.5 * col_.h_min, hc); };
  const double H0 = clip(p.lub_gap), H1 = clip(h1);
  if (H0 == H1) return 0.0;
  // J = -int 6 pi mu a^2 (1/h - 1/h_c) dh, along the normal away from the wall.
  const double J = -6.0 * std::numbers::pi * mu * R * R * (std::log(H1 / H0) - (H1 - H0) / hc);
  return side * J / dt_;
}

double ParticleSystem::cover_mass(const Grid& g, const Cover& c, double rho_p) const {
  const double geo = geometry_ == Geometry::axisymmetric ? 2 * std::numbers::pi : 1.0;
  double S = 0;  // sum rho_P phi dV
  for (const Entry& e : c.u) S += rho_p * e.phi * g.u_volume(e.i, e.j) * geo;
  return S;
}

void ParticleSystem::add_axial_force(const Grid& g, const Cover& c, double rho_p, double F, XFaceField& fx) const {
  const double S = cover_mass(g, c, rho_p);  // a uniform acceleration F / S on every u-face sums to F
  if (S > 0)
    for (const Entry& e : c.u) fx(e.i, e.j) += rho_p * e.phi * F / S;
}

void ParticleSystem::lubricate(const Grid& g, const Material& m, FlowState& s) {
  for (std::size_t k = 0; k < p_.size(); ++k) {
    if (!lub_active_[k]) continue;
    // The film models solve the coupling of force and velocity within the step (solve_film_force).
    const double F = film_table_ ? solve_film_force(g, k, m.mu) : lubrication_force(k, m.mu), dF = F - lub_force_[k];
    if (dF == 0) continue;
    add_axial_force(g, cover_[k], p_[k].spec.density, dF, s.fx);
    lub_force_[k] = F;
  }
}

}  // namespace bouncekit::cfd
