#include "bouncekit/cfd/momentum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "line_solver.hpp"
#include "momentum_faces.hpp"

namespace bouncekit::cfd {
namespace {
using detail::adi;
using detail::System;
using namespace detail::momentum;

// Row j of a field (its nodes i = 0, 1, ...).
template <class F>
const double* row(const F& f, int j) {
  return f.data().data() + f.index(0, j);
}

// One face's part of a row (fill_row, for a face neither fixed nor across the seam).
inline void add_face(double& aP, double& b, double& anb, double D, double F, double dq, double rc, double theta) {
  aP += theta * (D + rc * std::max(F, 0.0));
  anb = theta * (D + rc * std::max(-F, 0.0));
  b -= theta * rc * F * dq;  // deferred correction: QUICK - upwind, from the latest iterate
}

// The four faces W, E, S, N of a node (F the outward fluxes), then the
// under-relaxed diagonal and source (fill_row's end) and the diagonals SIMPLE
// needs (MomentumResult).
inline void finish_row(System& sys, std::size_t k, const NodeCoefficients& c, const std::array<double, 4>& F,
                       const std::array<double, 4>& dq, double aP, double b, double rc, double theta, double alpha,
                       double x_cur, double& ap, double& nb) {
  double* anb[4] = {&sys.aW[k], &sys.aE[k], &sys.aS[k], &sys.aN[k]};
  for (int q = 0; q < 4; ++q) add_face(aP, b, *anb[q], c.D[q], F[q], dq[q], rc, theta);
  const double aPr = aP / alpha;
  sys.aP[k] = aPr;
  sys.b[k] = b + (aPr - aP) * x_cur;
  ap = aPr;
  nb = sys.aW[k] + sys.aE[k] + sys.aS[k] + sys.aN[k] + sys.wW[k] + sys.wE[k];
}

// The QUICK - upwind value of a face from its weights (QuickLine::operator()):
// towards the next node (F >= 0) on (m1, p0, p1), else on (p2, p1, p0).
inline double quick(const QuickLine& q, int k, double F, double m1, double p0, double p1, double p2) {
  if (F >= 0) {
    const auto& w = q.pos(k);
    return w[0] * m1 + w[1] * p0 + w[2] * p1;
  }
  const auto& w = q.neg(k);
  return w[0] * p2 + w[1] * p1 + w[2] * p0;
}

// The rows of the u-nodes (i, j), i0 <= i < i1, of a row j whose every
// neighbour and QUICK node is an interior node (not periodic, 2 <= i <= nx-2,
// 2 <= j <= ny-3): u_faces and fill_row without their boundary branches,
// the same arithmetic in the same order (bit-identical; 40% of a step's
// instructions were spent in the general path's branches and Faces4).
void u_rows_interior(const Grid& g, const QuickTables& q, const NodeCoefficients* c, const Material& m,
                     const MomentumExplicit& ex, double dt, const MomentumSettings& set, const FlowState& s, int j,
                     int i0, int i1, System& su, MomentumResult& res) {
  const Axis& X = g.x();
  const int nx = g.nx();
  const double Ax = g.xface_area(j), mfs = g.metric_face(j), mfn = g.metric_face(j + 1);
  const double* u = row(s.u, j);
  const double* uS = row(s.u, j - 1);
  const double* uSS = row(s.u, j - 2);
  const double* uN = row(s.u, j + 1);
  const double* uNN = row(s.u, j + 2);
  const double* vS = row(s.v, j);
  const double* vN = row(s.v, j + 1);
  const double theta = set.theta, alpha = set.alpha_u;
  const std::size_t k0 = std::size_t(j) * (nx + 1);
  for (int i = i0; i < i1; ++i) {
    const std::size_t k = k0 + std::size_t(i);
    const NodeCoefficients& cf = c[k];
    const double rho = m.rho_u(i, j), rc = convect(m, rho);
    const double hw = 0.5 * X.width(i - 1), he = 0.5 * X.width(i);
    const double Fw = 0.5 * (u[i - 1] + u[i]) * Ax;
    const double Fe = 0.5 * (u[i] + u[i + 1]) * Ax;
    const double Fs = (vS[i - 1] * hw + vS[i] * he) * mfs;
    const double Fn = (vN[i - 1] * hw + vN[i] * he) * mfn;
    const double dqw = quick(q.ux, i - 1, Fw, u[i - 2], u[i - 1], u[i], u[i + 1]);
    const double dqe = quick(q.ux, i, Fe, u[i - 1], u[i], u[i + 1], u[i + 2]);
    const double dqs = quick(q.uy, j, Fs, uSS[i], uS[i], u[i], uN[i]);
    const double dqn = quick(q.uy, j + 1, Fn, uS[i], u[i], uN[i], uNN[i]);
    const double vol = g.u_volume(i, j);
    const double force = s.fx(i, j) + (rho - m.rho_ref) * m.gravity1;
    double aP = rho * vol / dt + theta * cf.sink;
    double b = ex.ru(i, j) + (s.p(i - 1, j) - s.p(i, j)) * Ax + force * vol;
    finish_row(su, k, cf, {-Fw, Fe, -Fs, Fn}, {dqw, dqe, dqs, dqn}, aP, b, rc, theta, alpha, u[i], res.ap_u(i, j),
               res.nb_u(i, j));
  }
}

// The v-nodes' counterpart (v_faces): not periodic, 2 <= i <= nx-3, 2 <= j <= ny-2.
void v_rows_interior(const Grid& g, const QuickTables& q, const NodeCoefficients* c, const Material& m,
                     const MomentumExplicit& ex, double dt, const MomentumSettings& set, const FlowState& s, int j,
                     int i0, int i1, System& sv, MomentumResult& res) {
  const Axis &X = g.x(), &Y = g.y();
  const int nx = g.nx();
  const bool axi = g.geometry() == Geometry::axisymmetric;
  const double hs = 0.5 * Y.width(j - 1), hn = 0.5 * Y.width(j);
  const double mcs = g.metric_centre(j - 1), mcn = g.metric_centre(j);
  const double* v = row(s.v, j);
  const double* vS = row(s.v, j - 1);
  const double* vSS = row(s.v, j - 2);
  const double* vN = row(s.v, j + 1);
  const double* vNN = row(s.v, j + 2);
  const double* uS = row(s.u, j - 1);
  const double* uN = row(s.u, j);
  const double theta = set.theta, alpha = set.alpha_u;
  const std::size_t k0 = std::size_t(j) * nx;
  for (int i = i0; i < i1; ++i) {
    const std::size_t k = k0 + std::size_t(i);
    const NodeCoefficients& cf = c[k];
    const double rho = m.rho_v(i, j), rc = convect(m, rho);
    const double Fw = (uS[i] * hs * mcs + uN[i] * hn * mcn);
    const double Fe = (uS[i + 1] * hs * mcs + uN[i + 1] * hn * mcn);
    const double As = X.width(i) * mcs, An = X.width(i) * mcn;
    const double Fs = 0.5 * (vS[i] + v[i]) * As;
    const double Fn = 0.5 * (v[i] + vN[i]) * An;
    // Along x the QUICK line's node m is v(m - 1): face m between nodes m and m + 1.
    const double dqw = quick(q.vx, i, Fw, v[i - 2], v[i - 1], v[i], v[i + 1]);
    const double dqe = quick(q.vx, i + 1, Fe, v[i - 1], v[i], v[i + 1], v[i + 2]);
    const double dqs = quick(q.vy, j - 1, Fs, vSS[i], vS[i], v[i], vN[i]);
    const double dqn = quick(q.vy, j, Fn, vS[i], v[i], vN[i], vNN[i]);
    const double vol = g.v_volume(i, j);
    const double dp = s.p(i, j - 1) - s.p(i, j);
    const double fp = axi ? dp / Y.centre_gap(j) * vol : dp * g.yface_area(i, j);
    const double force = s.fy(i, j) + (rho - m.rho_ref) * m.gravity2;
    double aP = rho * vol / dt + theta * cf.sink;
    double b = ex.rv(i, j) + fp + force * vol;
    finish_row(sv, k, cf, {-Fw, Fe, -Fs, Fn}, {dqw, dqe, dqs, dqn}, aP, b, rc, theta, alpha, v[i], res.ap_v(i, j),
               res.nb_v(i, j));
  }
}

}  // namespace

// The grid-only tables of a run, and the systems' storage between calls.
struct MomentumPredictor::Impl {
  int nx, ny;
  double mu;
  QuickTables q;
  std::vector<NodeCoefficients> cu, cv;  // per u-node (x-face) and v-node (y-face), the fields' layout
  System su, sv;
  detail::LineFactors lu, lv;
  Impl(const Grid& g, const Boundary& bc, double mu_)
      : nx(g.nx()), ny(g.ny()), mu(mu_), q(quick_tables(g, bc)), cu(std::size_t(nx + 1) * ny),
        cv(std::size_t(nx) * (ny + 1)), su(nx + 1, ny), sv(nx, ny + 1) {
    const int i0 = bc.periodic1() ? 0 : 1;
    for (int j = 0; j < ny; ++j)
      for (int i = i0; i < nx; ++i) cu[std::size_t(j) * (nx + 1) + i] = u_coefficients(g, bc, mu, i, j);
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) cv[std::size_t(j) * nx + i] = v_coefficients(g, bc, mu, i, j);
    if (bc.periodic1()) {
      su.np = sv.np = nx;
      su.cyclic = sv.cyclic = true;
    }
  }
  const NodeCoefficients& at_u(int i, int j) const { return cu[std::size_t(j) * (nx + 1) + i]; }
  const NodeCoefficients& at_v(int i, int j) const { return cv[std::size_t(j) * nx + i]; }
  void check(const Grid& g, const Material& m) const {
    if (g.nx() != nx || g.ny() != ny || m.mu != mu)
      throw std::logic_error("MomentumPredictor: called with another grid or viscosity than it was built for");
  }
};

MomentumPredictor::MomentumPredictor(const Grid& g, const Boundary& bc, double mu)
    : impl_(std::make_unique<Impl>(g, bc, mu)) {}
MomentumPredictor::~MomentumPredictor() = default;
MomentumPredictor::MomentumPredictor(MomentumPredictor&&) noexcept = default;
MomentumPredictor& MomentumPredictor::operator=(MomentumPredictor&&) noexcept = default;

void MomentumPredictor::explicit_part(const Grid& g, const Boundary& bc, const Material& m, const FlowState& s,
                                      double dt, double theta, const FlowState* body, MomentumExplicit& ex) const {
  impl_->check(g, m);
  if (ex.ru.ni() != g.nx() + 1 || ex.rv.nj() != g.ny() + 1)
    throw std::logic_error("MomentumPredictor::explicit_part: the storage is not of this grid");
  const Impl& t = *impl_;
  const FlowState& b = body ? *body : s;
  const int nx = g.nx(), ny = g.ny();
  const int i0 = bc.periodic1() ? 0 : 1;
  for (int j = 0; j < ny; ++j)
    for (int i = i0; i < nx; ++i) {
      const double rho = m.rho_u(i, j), rc = convect(m, rho);
      const Faces4 f = u_faces(g, bc, t.q, t.at_u(i, j), s.u, s.v, i, j);
      const double vol = u_vol(g, bc, i, j);  // rho V u^n / dt, plus the excess's correction (0 without bodies)
      ex.ru(i, j) = rho * vol / dt * s.u(i, j) + (rho - rc) * vol / dt * (b.u(i, j) - s.u(i, j)) +
                    (1 - theta) * apply_L(f, s.u(i, j), rc);
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double rho = m.rho_v(i, j), rc = convect(m, rho);
      const Faces4 f = v_faces(g, bc, t.q, t.at_v(i, j), s.u, s.v, i, j);
      const double vol = g.v_volume(i, j);
      ex.rv(i, j) = rho * vol / dt * s.v(i, j) + (rho - rc) * vol / dt * (b.v(i, j) - s.v(i, j)) +
                    (1 - theta) * apply_L(f, s.v(i, j), rc);
    }
}

void MomentumPredictor::predict(const Grid& g, const Boundary& bc, const Material& m, const MomentumExplicit& ex,
                                double dt, const MomentumSettings& set, FlowState& s, MomentumResult& res) {
  impl_->check(g, m);
  if (res.ap_u.ni() != g.nx() + 1 || res.ap_v.nj() != g.ny() + 1)
    throw std::logic_error("MomentumPredictor::predict: the result's storage is not of this grid");
  Impl& t = *impl_;
  const int nx = g.nx(), ny = g.ny();
  // Both systems are linearised about the same iterate (u, v): assemble both,
  // then solve. Every row is rewritten here (the boundary rows' b, the
  // interior rows' coefficients; the seam links wW, wE on the same rows each
  // time), so the storage of the last call needs no reset.
  const bool per = bc.periodic1(), axi = g.geometry() == Geometry::axisymmetric;
  const int i0 = per ? 0 : 1;
  System &su = t.su, &sv = t.sv;
  // Each row: the interior nodes by the branch-free path, the rest by the general one.
  auto u_node = [&](int i, int j) {
    const std::size_t k = std::size_t(j) * (nx + 1) + i;
    const Faces4 f = u_faces(g, bc, t.q, t.at_u(i, j), s.u, s.v, i, j);
    const int iw = per && i == 0 ? nx - 1 : i - 1;
    fill_row(su, k, f, m.rho_u(i, j), convect(m, m.rho_u(i, j)), u_vol(g, bc, i, j), dt, ex.ru(i, j),
             (s.p(iw, j) - s.p(i, j)) * g.xface_area(j), s.fx(i, j) + (m.rho_u(i, j) - m.rho_ref) * m.gravity1,
             set.alpha_u, s.u(i, j), set.theta);
    res.ap_u(i, j) = su.aP[k];
    res.nb_u(i, j) = su.aW[k] + su.aE[k] + su.aS[k] + su.aN[k] + su.wW[k] + su.wE[k];
  };
  for (int j = 0; j < ny; ++j) {
    su.b[std::size_t(j) * (nx + 1)] = s.u(0, j);
    su.b[std::size_t(j) * (nx + 1) + nx] = s.u(nx, j);
    const bool inner = !per && j >= 2 && j <= ny - 3 && nx >= 4;
    const int a = inner ? 2 : nx, e = inner ? nx - 1 : nx;  // the interior run [a, e)
    for (int i = i0; i < std::min(a, nx); ++i) u_node(i, j);
    if (inner) u_rows_interior(g, t.q, t.cu.data(), m, ex, dt, set, s, j, a, e, su, res);
    for (int i = std::max(e, a); i < nx; ++i) u_node(i, j);
  }
  for (int i = 0; i < nx; ++i) {
    sv.b[std::size_t(i)] = s.v(i, 0);
    sv.b[std::size_t(ny) * nx + i] = s.v(i, ny);
  }
  auto v_node = [&](int i, int j) {
    const std::size_t k = std::size_t(j) * nx + i;
    const Faces4 f = v_faces(g, bc, t.q, t.at_v(i, j), s.u, s.v, i, j);
    // The pressure force: planar, the pressure difference times the
    // v-cell's face normal to axis 2. Axisymmetric, the gradient times the
    // volume: the pressure on the v-cell's sloping sides (p dA_r of the hoop
    // direction) makes the net force -dp/dr V, not the face-area difference.
    const double dp = s.p(i, j - 1) - s.p(i, j);
    const double fp = axi ? dp / g.y().centre_gap(j) * g.v_volume(i, j) : dp * g.yface_area(i, j);
    fill_row(sv, k, f, m.rho_v(i, j), convect(m, m.rho_v(i, j)), g.v_volume(i, j), dt, ex.rv(i, j), fp,
             s.fy(i, j) + (m.rho_v(i, j) - m.rho_ref) * m.gravity2, set.alpha_u, s.v(i, j), set.theta);
    res.ap_v(i, j) = sv.aP[k];
    res.nb_v(i, j) = sv.aW[k] + sv.aE[k] + sv.aS[k] + sv.aN[k] + sv.wW[k] + sv.wE[k];
  };
  for (int j = 1; j < ny; ++j) {
    const bool inner = !per && j >= 2 && j <= ny - 2 && nx >= 5;
    const int a = inner ? 2 : nx, e = inner ? nx - 2 : nx;  // the interior run [a, e)
    for (int i = 0; i < std::min(a, nx); ++i) v_node(i, j);
    if (inner) v_rows_interior(g, t.q, t.cv.data(), m, ex, dt, set, s, j, a, e, sv, res);
    for (int i = std::max(e, a); i < nx; ++i) v_node(i, j);
  }
  res.sweeps_u = adi(su, s.u.data(), set.max_sweeps, set.sweep_reduction, nullptr, &t.lu);
  res.sweeps_v = adi(sv, s.v.data(), set.max_sweeps, set.sweep_reduction, nullptr, &t.lv);
}

}  // namespace bouncekit::cfd
