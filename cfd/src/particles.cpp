#include "bouncekit/cfd/particles.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bouncekit/cfd/volume_fraction.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::cfd {

std::string to_string(Motion m) { return m == Motion::free ? "free" : "prescribed"; }

void RigiditySettings::validate() const {
  if (!(relaxation > 0 && relaxation < 2)) throw InputError("dlm: relaxation must be in (0, 2)");
  if (!(tol > 0)) throw InputError("dlm: tol must be > 0");
  if (!(min_fraction >= 0 && min_fraction < 1)) throw InputError("dlm: min_fraction must be in [0, 1)");
  if (!(rim_resistance > 0)) throw InputError("dlm: rim_resistance must be > 0");
}

ParticleSystem::ParticleSystem(const Grid& g, const Boundary& bc, double rho_f, std::vector<ParticleSpec> specs,
                               RigiditySettings set)
    : geometry_(g.geometry()), bc_(bc), lo1_(g.x().lo()), hi1_(g.x().hi()), lo2_(g.y().lo()), hi2_(g.y().hi()),
      rho_f_(rho_f), set_(set), phi_cell_(g), gu_(g), gv_(g) {
  set_.validate();
  const bool axi = geometry_ == Geometry::axisymmetric;
  const double pi = std::numbers::pi;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const ParticleSpec& sp = specs[k];
    const std::string who = "particle " + std::to_string(k + 1);
    if (!(sp.radius > 0) || !(sp.density > 0)) throw InputError(who + ": radius and density must be > 0");
    if (axi && (sp.c2 != 0 || sp.u2 != 0 || sp.omega != 0))
      throw InputError(who + ": in an axisymmetric run a particle is a sphere on the axis (r = 0, v = 0, omega = 0)");
    if (sp.c1 - sp.radius < lo1_ || sp.c1 + sp.radius > hi1_ || (!axi && (sp.c2 - sp.radius < lo2_)) ||
        sp.c2 + sp.radius > hi2_)
      throw InputError(who + ": it must lie inside the domain");
    ParticleState s;
    s.spec = sp;
    s.c1 = sp.c1;
    s.c2 = sp.c2;
    s.u1 = sp.u1;
    s.u2 = sp.u2;
    s.omega = sp.omega;
    const double R = sp.radius;
    s.volume = axi ? 4.0 / 3.0 * pi * R * R * R : pi * R * R;
    s.mass = sp.density * s.volume;
    s.inertia = axi ? 0.4 * s.mass * R * R : 0.5 * s.mass * R * R;
    p_.push_back(s);
  }
  cover_.resize(p_.size());
  for (std::size_t k = 0; k < p_.size(); ++k) compute_cover(g, k);
  refresh_cell_fraction(g);
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_[k].gap = gap_of(k);
    if (p_[k].gap < 0) throw InputError("particle " + std::to_string(k + 1) + ": overlaps another particle");
  }
}

void ParticleSystem::restore(const Grid& g, const std::vector<ParticleState>& states) {
  if (states.size() != p_.size()) throw InputError("checkpoint: the number of particles differs from the case");
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const ParticleSpec spec = p_[k].spec;
    p_[k] = states[k];
    p_[k].spec = spec;
    compute_cover(g, k);
  }
  refresh_cell_fraction(g);
}

void ParticleSystem::compute_cover(const Grid& g, std::size_t k) {
  const ParticleState& s = p_[k];
  const Particle geo{s.c1, s.c2, s.spec.radius};
  Cover& c = cover_[k];
  c.u.clear();
  c.v.clear();
  c.all_u.clear();
  c.all_v.clear();
  const int nx = g.nx(), ny = g.ny();
  const bool per = bc_.periodic1();
  // Interior faces only: the boundary faces are not momentum unknowns.
  const XFaceField fu = xface_fractions(g, geo);
  for (int j = 0; j < ny; ++j)
    for (int i = per ? 0 : 1; i < nx; ++i)
      if (fu(i, j) > 0) {
        const Entry e{i, j, fu(i, j) * control_volume(g, Location::xface, i, j), fu(i, j), g.x().face[i] - s.c1,
                      g.y().centre[j] - s.c2};
        c.all_u.push_back(e);
        if (e.phi >= set_.min_fraction) c.u.push_back(e);
      }
  const YFaceField fv = yface_fractions(g, geo);
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (fv(i, j) > 0) {
        const Entry e{i, j, fv(i, j) * control_volume(g, Location::yface, i, j), fv(i, j), g.x().centre[i] - s.c1,
                      g.y().face[j] - s.c2};
        c.all_v.push_back(e);
        if (e.phi >= set_.min_fraction) c.v.push_back(e);
      }
}

void ParticleSystem::refresh_cell_fraction(const Grid& g) {
  std::fill(phi_cell_.data().begin(), phi_cell_.data().end(), 0.0);
  for (const ParticleState& q : p_) {
    const CellField f = cell_fractions(g, Particle{q.c1, q.c2, q.spec.radius});
    for (std::size_t n = 0; n < f.data().size(); ++n) phi_cell_.data()[n] = std::min(1.0, phi_cell_.data()[n] + f.data()[n]);
  }
}

void ParticleSystem::fill_density(const Grid& g, Material& m) const {
  std::fill(m.rho_u.data().begin(), m.rho_u.data().end(), m.rho_f);
  std::fill(m.rho_v.data().begin(), m.rho_v.data().end(), m.rho_f);
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double drho = p_[k].spec.density - m.rho_f;
    for (const Entry& e : cover_[k].all_u) m.rho_u(e.i, e.j) += drho * e.phi;
    for (const Entry& e : cover_[k].all_v) m.rho_v(e.i, e.j) += drho * e.phi;
  }
  if (bc_.periodic1())  // the seam face is one unknown
    for (int j = 0; j < g.ny(); ++j) m.rho_u(g.nx(), j) = m.rho_u(0, j);
}

// The rigid velocity field of particle k at a face node.
namespace {
inline double rigid_u(const ParticleState& p, double d2) { return p.u1 - p.omega * d2; }
inline double rigid_v(const ParticleState& p, double d1) { return p.u2 + p.omega * d1; }
}  // namespace

void ParticleSystem::impose_rigid_velocity(const Grid& g, FlowState& s) const {
  for (std::size_t k = 0; k < p_.size(); ++k) {
    for (const Entry& e : cover_[k].u) s.u(e.i, e.j) = rigid_u(p_[k], e.d2);
    for (const Entry& e : cover_[k].v) s.v(e.i, e.j) = rigid_v(p_[k], e.d1);
  }
  if (bc_.periodic1())
    for (int j = 0; j < g.ny(); ++j) s.u(g.nx(), j) = s.u(0, j);
}

void ParticleSystem::begin_step() {
  u1_old_.resize(p_.size());
  u2_old_.resize(p_.size());
  om_old_.resize(p_.size());
  for (std::size_t k = 0; k < p_.size(); ++k) {
    u1_old_[k] = p_[k].u1;
    u2_old_[k] = p_[k].u2;
    om_old_[k] = p_[k].omega;
  }
}

void ParticleSystem::shift_velocity(int axis, double du) {
  for (std::size_t k = 0; k < p_.size(); ++k) {
    (axis == 1 ? p_[k].u1 : p_[k].u2) += du;
    if (k < u1_old_.size()) (axis == 1 ? u1_old_[k] : u2_old_[k]) += du;
  }
}

// Eq 3.7 as the weighted least-squares rigid fit (see the header).
void ParticleSystem::rigid_fit(const XFaceField& a, const YFaceField& b, std::size_t k, double& U1, double& U2,
                               double& W, const Material* by_density) const {
  const Cover& c = cover_[k];
  double wu = 0, wv = 0, su = 0, sv = 0, wu_d2 = 0, wv_d1 = 0, i2 = 0, mom = 0;
  for (const Entry& e : c.u) {
    const double u = a(e.i, e.j);
    const double w = by_density ? e.w / e.phi * by_density->rho_u(e.i, e.j) : e.w;
    wu += w;
    su += w * u;
    wu_d2 += w * e.d2;
    i2 += w * e.d2 * e.d2;
    mom -= w * e.d2 * u;
  }
  for (const Entry& e : c.v) {
    const double v = b(e.i, e.j);
    const double w = by_density ? e.w / e.phi * by_density->rho_v(e.i, e.j) : e.w;
    wv += w;
    sv += w * v;
    wv_d1 += w * e.d1;
    i2 += w * e.d1 * e.d1;
    mom += w * e.d1 * v;
  }
  if (!(wu > 0)) throw NumericalError("particle " + std::to_string(k + 1) + ": covers no u-face (smaller than a cell?)");
  if (geometry_ == Geometry::axisymmetric) {
    U1 = su / wu;
    U2 = 0;
    W = 0;
    return;
  }
  Eigen::Matrix3d A;
  A << wu, 0, -wu_d2, 0, wv, wv_d1, -wu_d2, wv_d1, i2;
  const Eigen::Vector3d x = A.ldlt().solve(Eigen::Vector3d(su, sv, mom));
  U1 = x[0];
  U2 = x[1];
  W = x[2];
}

double ParticleSystem::rigidify(const Grid& g, const MomentumResult& mr, const Material& m, double u_ref,
                                FlowState& s) {
  double residual = 0;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    ParticleState& p = p_[k];
    if (p.spec.motion == Motion::free) rigid_fit(s, k, p.u1, p.u2, p.omega);
    const Cover& c = cover_[k];
    // C: the phi-weighted mean of a_P / (rho V) over the particle's faces.
    double num = 0, den = 0;
    for (const Entry& e : c.u) {
      num += e.w * mr.ap_u(e.i, e.j) / (m.rho_u(e.i, e.j) * g.u_volume(e.i, e.j));
      den += e.w;
    }
    for (const Entry& e : c.v) {
      num += e.w * mr.ap_v(e.i, e.j) / (m.rho_v(e.i, e.j) * g.v_volume(e.i, e.j));
      den += e.w;
    }
    const double C = set_.relaxation * num / den;
    // The increment: C rho (u_P - u) on every covered face (see the header: eq
    // 3.3's C rho_P phi (u_P - u) divided by phi, the same fixed point), made
    // zero-sum for a free particle by removing its rho dV-weighted rigid part.
    // With the blended rim a partly covered face takes the implicit step
    // F' = (F + C rho (u_P - u)) / (1 + C / kappa) instead (RigiditySettings):
    // its velocity part q = (F' - F) / (C rho).
    const bool blended = set_.rim == RigiditySettings::Rim::blended;
    auto part = [&](double phi, double f, double rho, double ap, double vol, double du) {
      if (!blended || phi >= 1.0) return du;
      const double kappa = set_.rim_resistance * phi / (1.0 - phi) * ap / (rho * vol);
      return ((f + C * rho * du) / (1.0 + C / kappa) - f) / (C * rho);
    };
    for (const Entry& e : c.u) {
      const double du = part(e.phi, s.fx(e.i, e.j), m.rho_u(e.i, e.j), mr.ap_u(e.i, e.j), g.u_volume(e.i, e.j),
                             rigid_u(p, e.d2) - s.u(e.i, e.j));
      gu_(e.i, e.j) = du;
    }
    for (const Entry& e : c.v) {
      const double dv = part(e.phi, s.fy(e.i, e.j), m.rho_v(e.i, e.j), mr.ap_v(e.i, e.j), g.v_volume(e.i, e.j),
                             rigid_v(p, e.d1) - s.v(e.i, e.j));
      gv_(e.i, e.j) = dv;
    }
    double G1 = 0, G2 = 0, GW = 0;
    if (p.spec.motion == Motion::free) rigid_fit(gu_, gv_, k, G1, G2, GW, &m);
    // The residual: the part of the update that is not rigid (a free
    // particle's fixed point has a rigid q, zero with the rigid rim).
    for (const Entry& e : c.u) {
      const double q = gu_(e.i, e.j) - (G1 - GW * e.d2);
      residual = std::max(residual, e.phi * std::abs(q));
      s.fx(e.i, e.j) += C * m.rho_u(e.i, e.j) * q;
    }
    for (const Entry& e : c.v) {
      const double q = gv_(e.i, e.j) - (G2 + GW * e.d1);
      residual = std::max(residual, e.phi * std::abs(q));
      s.fy(e.i, e.j) += C * m.rho_v(e.i, e.j) * q;
    }
  }
  if (bc_.periodic1())
    for (int j = 0; j < g.ny(); ++j) s.fx(g.nx(), j) = s.fx(0, j);
  return residual / u_ref;
}

void ParticleSystem::carry_force(const Grid& g, FlowState& s) const {
  XFaceField fx(g);
  YFaceField fy(g);
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const Cover& c = cover_[k];
    for (const Entry& e : c.u) fx(e.i, e.j) = s.fx(e.i, e.j);
    for (const Entry& e : c.v) fy(e.i, e.j) = s.fy(e.i, e.j);
    if (p_[k].spec.motion != Motion::free) continue;
    // F = rho_P phi g on the cover; fit g like a velocity and subtract the rigid part.
    XFaceField gx(g);
    YFaceField gy(g);
    const double rp = p_[k].spec.density;
    for (const Entry& e : c.u) gx(e.i, e.j) = fx(e.i, e.j) / (rp * e.phi);
    for (const Entry& e : c.v) gy(e.i, e.j) = fy(e.i, e.j) / (rp * e.phi);
    double G1 = 0, G2 = 0, GW = 0;
    rigid_fit(gx, gy, k, G1, G2, GW);
    for (const Entry& e : c.u) fx(e.i, e.j) -= rp * e.phi * (G1 - GW * e.d2);
    for (const Entry& e : c.v) fy(e.i, e.j) -= rp * e.phi * (G2 + GW * e.d1);
  }
  if (bc_.periodic1())
    for (int j = 0; j < g.ny(); ++j) fx(g.nx(), j) = fx(0, j);
  s.fx = std::move(fx);
  s.fy = std::move(fy);
}

void ParticleSystem::end_step(const Grid& g, const Material& m, const FlowState& s, double dt, double t) {
  const bool axi = geometry_ == Geometry::axisymmetric;
  const double geo = axi ? 2 * std::numbers::pi : 1.0;  // per radian -> whole body
  for (std::size_t k = 0; k < p_.size(); ++k) {
    ParticleState& p = p_[k];
    if (p.spec.motion == Motion::free) rigid_fit(s, k, p.u1, p.u2, p.omega);
    // The rigidity force on the fluid inside the particle: what holds it (eq 3.8: zero when free).
    double h1 = 0, h2 = 0, ht = 0;
    for (const Entry& e : cover_[k].u) {
      const double f = s.fx(e.i, e.j) * g.u_volume(e.i, e.j) * geo;
      h1 += f;
      ht -= e.d2 * f;
    }
    for (const Entry& e : cover_[k].v) {
      const double f = s.fy(e.i, e.j) * g.v_volume(e.i, e.j) * geo;
      h2 += f;
      ht += e.d1 * f;
    }
    if (axi) h2 = ht = 0;  // the r-components cancel round the axis
    p.hold1 = h1;
    p.hold2 = h2;
    p.hold_torque = ht;
    const double buoyant = p.mass - m.rho_f * p.volume;
    p.f1 = p.mass * (p.u1 - u1_old_[k]) / dt - buoyant * m.gravity1 - h1;
    p.f2 = axi ? 0.0 : p.mass * (p.u2 - u2_old_[k]) / dt - buoyant * m.gravity2 - h2;
    p.torque = axi ? 0.0 : p.inertia * (p.omega - om_old_[k]) / dt - ht;
    for (double x : {p.u1, p.u2, p.omega, p.f1, p.f2})
      if (!std::isfinite(x))
        throw NumericalError("particle " + std::to_string(k + 1) + " at t = " + fmt_g(t) + ": NaN in its velocity or force");
    if (p.spec.moves) {
      p.c1 += 0.5 * dt * (u1_old_[k] + p.u1);
      p.c2 += 0.5 * dt * (u2_old_[k] + p.u2);
      p.angle += 0.5 * dt * (om_old_[k] + p.omega);
    }
  }
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_[k].gap = gap_of(k);
    if (p_[k].gap <= 0)
      throw NumericalError("particle " + std::to_string(k + 1) + " at t = " + fmt_g(t) +
                           ": touches a wall or another particle (gap " + fmt_g(p_[k].gap) +
                           "); the collision strategy of §4 is not part of this run");
    if (p_[k].spec.moves) compute_cover(g, k);
  }
  refresh_cell_fraction(g);
}

double ParticleSystem::gap_of(std::size_t k) const {
  const ParticleState& p = p_[k];
  const double R = p.spec.radius;
  const bool axi = geometry_ == Geometry::axisymmetric;
  double gap = std::numeric_limits<double>::infinity();
  if (!bc_.periodic1()) {
    if (bc_[Side::west].kind == BcKind::wall) gap = std::min(gap, p.c1 - R - lo1_);
    if (bc_[Side::east].kind == BcKind::wall) gap = std::min(gap, hi1_ - p.c1 - R);
  }
  if (!axi && bc_[Side::south].kind == BcKind::wall) gap = std::min(gap, p.c2 - R - lo2_);
  if (bc_[Side::north].kind == BcKind::wall) gap = std::min(gap, hi2_ - (axi ? 0.0 : p.c2) - R);
  for (std::size_t q = 0; q < p_.size(); ++q) {
    if (q == k) continue;
    const double d = std::hypot(p.c1 - p_[q].c1, p.c2 - p_[q].c2);
    gap = std::min(gap, d - R - p_[q].spec.radius);
  }
  return gap;
}

}  // namespace bouncekit::cfd
