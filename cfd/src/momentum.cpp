#include "bouncekit/cfd/momentum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "line_solver.hpp"

namespace bouncekit::cfd {
namespace {

using detail::adi;
using detail::System;

// The QUICK - upwind face value of one line of nodes as weights of three
// nodes. The weights depend on the node and face positions only, which are
// fixed for a run, so they are built once per run for each line (O(nx + ny),
// MomentumPredictor) instead of at every face of every iterate.
//
// Face k lies between nodes k and k+1 of a line of n nodes. For a flux from
// k to k+1 (F >= 0) the face value is the quadratic through nodes k-1, k, k+1
// evaluated at the face, minus the upwind value u_k; from k+1 to k, through
// k+2, k+1, k, minus u_{k+1}. Where the second upstream node does not exist,
// the face value is linear in the two nodes (weight 0 on the missing one).
class QuickLine {
 public:
  template <class Pos, class FacePos>
  QuickLine(int n, const Pos& pos, const FacePos& face) : n_(n), pos_(std::size_t(std::max(n - 1, 0))), neg_(pos_.size()) {
    for (int k = 0; k + 1 < n; ++k) {
      const double xf = face(k), x0 = pos(k), x1 = pos(k + 1);
      const double t = (xf - x0) / (x1 - x0);
      if (k - 1 < 0) {
        pos_[k] = {0.0, -t, t};
      } else {
        const auto w = lagrange(pos(k - 1), x0, x1, xf);
        pos_[k] = {w[0], w[1] - 1.0, w[2]};
      }
      if (k + 2 >= n) {
        neg_[k] = {0.0, t - 1.0, 1.0 - t};
      } else {
        const auto w = lagrange(pos(k + 2), x1, x0, xf);
        neg_[k] = {w[0], w[1] - 1.0, w[2]};
      }
    }
  }
  // QUICK - upwind on face k for the signed flux F, node values val(m).
  template <class Val>
  double operator()(const Val& val, int k, double F) const {
    if (F >= 0) {
      const auto& w = pos_[std::size_t(k)];
      return w[0] * val(k > 0 ? k - 1 : k) + w[1] * val(k) + w[2] * val(k + 1);
    }
    const auto& w = neg_[std::size_t(k)];
    return w[0] * val(k + 2 < n_ ? k + 2 : k + 1) + w[1] * val(k + 1) + w[2] * val(k);
  }

 private:
  // Lagrange weights at x of the quadratic through a, b, c.
  static std::array<double, 3> lagrange(double a, double b, double c, double x) {
    return {(x - b) * (x - c) / ((a - b) * (a - c)), (x - a) * (x - c) / ((b - a) * (b - c)),
            (x - a) * (x - b) / ((c - a) * (c - b))};
  }
  int n_;
  std::vector<std::array<double, 3>> pos_, neg_;
};

// One face of a momentum control volume, seen from its node P.
// No default member values: u_faces and v_faces set every field, and
// zeroing the 200-byte Faces4 first (a `rep stos`) was measured at a fifth
// of their time on the Re 1000 cavity.
struct Face {
  double F;      // outward volume flux
  double D;      // diffusive conductance mu A / delta
  double nb;     // neighbour value
  bool fixed;    // neighbour is a boundary value (goes to the source)
  bool wrap;     // neighbour is across the periodic seam (axis 1)
  double dq;     // QUICK - upwind face value
};

// The four faces (W, E, S, N) of every interior momentum node, from the
// velocity field (fluxes, neighbour values) of one iterate, and the
// implicit sink coefficient of the node (the hoop stress, axisymmetric v only).
struct Faces4 {
  Face f[4];
  double sink;
};

// A face on an outflow side. Its neighbour node is the ghost equal to the
// node itself (zero normal gradient, set by the caller), so the face value is
// the node's whichever way the flux goes: upwind, no QUICK correction, and no
// diffusive flux.
inline void outflow_face(Face& f) {
  f.D = 0;
  f.dq = 0;
}

inline int wrap_index(int k, int n) { return ((k % n) + n) % n; }
inline int wrap_shift(int k, int n) { return (k - wrap_index(k, n)) / n; }

// Periodic in axis 1: the distance between the centres of cells nx-1 and 0 across the seam.
inline double seam_gap(const Axis& X) { return 0.5 * (X.width(X.cells() - 1) + X.width(0)); }

// The QUICK lines of the u and v nodes along each axis (see u_faces and
// v_faces for the node numbering). Periodic in axis 1, a line along x is four
// periods long, node m standing for node m - nx shifted by whole periods.
struct QuickTables {
  QuickLine ux, uy, vx, vy;
};

QuickTables quick_tables(const Grid& g, const Boundary& bc) {
  const Axis &X = g.x(), &Y = g.y();
  const int nx = g.nx(), ny = g.ny();
  const double L = X.hi() - X.lo();
  const bool axis = bc.axis_south();
  auto periodic = [&](const std::vector<double>& at, int k) { return at[wrap_index(k, nx)] + L * wrap_shift(k, nx); };
  auto ux = bc.periodic1()
                ? QuickLine(4 * nx, [&](int m) { return periodic(X.face, m - nx); },
                            [&](int m) { return periodic(X.centre, m - nx); })
                : QuickLine(nx + 1, [&](int k) { return X.face[k]; }, [&](int k) { return X.centre[k]; });
  auto uy = QuickLine(
      ny + 2, [&](int m) { return m == 0 ? (axis ? -Y.centre[0] : Y.lo()) : m == ny + 1 ? Y.hi() : Y.centre[m - 1]; },
      [&](int m) { return Y.face[m]; });
  auto vx = bc.periodic1()
                ? QuickLine(4 * nx, [&](int q) { return periodic(X.centre, q - nx - 1); },
                            [&](int q) { return periodic(X.face, q - nx); })
                : QuickLine(
                      nx + 2, [&](int m) { return m == 0 ? X.lo() : m == nx + 1 ? X.hi() : X.centre[m - 1]; },
                      [&](int m) { return X.face[m]; });
  auto vy = QuickLine(ny + 1, [&](int k) { return Y.face[k]; }, [&](int k) { return Y.centre[k]; });
  return {std::move(ux), std::move(uy), std::move(vx), std::move(vy)};
}

// The u control volume around x-face (i, j) (i = 0 is the seam face when periodic).
inline double u_vol(const Grid& g, const Boundary& bc, int i, int j) {
  if (bc.periodic1() && i == 0) return seam_gap(g.x()) * g.xface_area(j);
  return g.u_volume(i, j);
}

// The parts of a momentum node's operator that depend on the grid only, so
// they are built once per run (MomentumPredictor) rather than at every
// iterate: the diffusive conductances mu A / delta of the W, E, S, N faces
// (zero through an outflow side) and the implicit sink (the hoop stress).
struct NodeCoefficients {
  std::array<double, 4> D{};
  double sink = 0;
};

// u-node (i, j): 1 <= i <= nx-1, and i = 0 (the seam) when periodic in axis 1.
NodeCoefficients u_coefficients(const Grid& g, const Boundary& bc, double mu, int i, int j) {
  const Axis &X = g.x(), &Y = g.y();
  const int nx = g.nx(), ny = g.ny();
  const bool per = bc.periodic1();
  const double Ax = g.xface_area(j);
  const int cw = per ? wrap_index(i - 1, nx) : i - 1;
  const double gap = 0.5 * X.width(cw) + 0.5 * X.width(i);
  NodeCoefficients c;
  c.D = {mu * Ax / X.width(cw), mu * Ax / X.width(i), mu * gap * g.metric_face(j) / Y.centre_gap(j),
         mu * gap * g.metric_face(j + 1) / Y.centre_gap(j + 1)};
  if (j == 0 && bc.is(Side::south, BcKind::outflow)) c.D[2] = 0;
  if (j + 1 == ny && bc.is(Side::north, BcKind::outflow)) c.D[3] = 0;
  return c;
}

// u-node (i, j), with its grid-only coefficients c (u_coefficients).
Faces4 u_faces(const Grid& g, const Boundary& bc, const QuickTables& q, const NodeCoefficients& c, const XFaceField& u,
               const YFaceField& v, int i, int j) {
  const Axis& X = g.x();
  const int nx = g.nx(), ny = g.ny();
  const bool per = bc.periodic1(), axis = bc.axis_south();
  const bool outS = bc.is(Side::south, BcKind::outflow), outN = bc.is(Side::north, BcKind::outflow);
  const double uS = bc[Side::south].tangential, uN = bc[Side::north].tangential;
  Faces4 r;
  const double Ax = g.xface_area(j);
  const int cw = per ? wrap_index(i - 1, nx) : i - 1;  // the cell west of the node
  const double ww = X.width(cw);
  // Along x: nodes u(k, j) at X.face[k], k = 0..nx; face k at X.centre[k].
  // Periodic: node k for any integer k is u(k mod nx) shifted by whole periods.
  auto vx = [&](int k) { return u(k, j); };
  auto pvx = [&](int m) { return u(wrap_index(m - nx, nx), j); };
  auto dq_x = [&](int k, double F) { return per ? q.ux(pvx, k + nx, F) : q.ux(vx, k, F); };
  {
    const double uW = u(cw, j);
    const double Fw = 0.5 * (uW + u(i, j)) * Ax;
    Face& w = r.f[0];
    w.F = -Fw;
    w.D = c.D[0];
    w.nb = uW;
    w.fixed = !per && (i - 1 == 0);
    w.wrap = per && i == 0;
    w.dq = dq_x(i - 1, Fw);
    const double Fe = 0.5 * (u(i, j) + u(i + 1, j)) * Ax;  // u(nx, j) = u(0, j) when periodic
    Face& e = r.f[1];
    e.F = Fe;
    e.D = c.D[1];
    e.nb = u(i + 1, j);
    e.fixed = !per && (i + 1 == nx);
    e.wrap = per && (i + 1 == nx);
    e.dq = dq_x(i, Fe);
  }
  // Along y: extended nodes m = 0 (south wall), 1..ny (centres), ny+1 (north wall).
  // On the symmetry axis u_z is even in r: node 0 is the mirror image of the first centre.
  // On an outflow side the boundary node equals the first centre (zero gradient).
  auto vy = [&](int m) {
    return m == 0 ? (axis || outS ? u(i, 0) : uS) : m == ny + 1 ? (outN ? u(i, ny - 1) : uN) : u(i, m - 1);
  };
  const double hw = 0.5 * ww, he = 0.5 * X.width(i);
  {
    // On the axis metric_face(0) = 0: no flux, no conductance.
    const double Fs = (v(cw, j) * hw + v(i, j) * he) * g.metric_face(j);
    Face& s = r.f[2];
    s.F = -Fs;
    s.D = c.D[2];
    s.nb = vy(j);
    s.fixed = (j == 0);
    s.wrap = false;
    s.dq = q.uy(vy, j, Fs);
    if (j == 0 && outS) outflow_face(s);
    const double Fn = (v(cw, j + 1) * hw + v(i, j + 1) * he) * g.metric_face(j + 1);
    Face& n = r.f[3];
    n.F = Fn;
    n.D = c.D[3];
    n.nb = vy(j + 2);
    n.fixed = (j + 1 == ny);
    n.wrap = false;
    n.dq = q.uy(vy, j + 1, Fn);
    if (j + 1 == ny && outN) outflow_face(n);
  }
  r.sink = c.sink;
  return r;
}

// v-node (i, j), 1 <= j <= ny-1.
NodeCoefficients v_coefficients(const Grid& g, const Boundary& bc, double mu, int i, int j) {
  const Axis &X = g.x(), &Y = g.y();
  const int nx = g.nx();
  const bool per = bc.periodic1(), axi = g.geometry() == Geometry::axisymmetric;
  const double gap = 0.5 * Y.width(j - 1) + 0.5 * Y.width(j);
  // The v-cell's face normal to axis 1. Axisymmetric: the exact integral of
  // r dr over the cell's radial span, as in its volume.
  const double Ay = axi ? g.v_volume(i, j) / X.width(i) : gap * g.metric_face(j);
  NodeCoefficients c;
  c.D = {mu * Ay / (per && i == 0 ? seam_gap(X) : X.centre_gap(i)),
         mu * Ay / (per && i + 1 == nx ? seam_gap(X) : X.centre_gap(i + 1)),
         mu * (X.width(i) * g.metric_centre(j - 1)) / Y.width(j - 1), mu * (X.width(i) * g.metric_centre(j)) / Y.width(j)};
  if (i == 0 && bc.is(Side::west, BcKind::outflow)) c.D[0] = 0;
  if (i + 1 == nx && bc.is(Side::east, BcKind::outflow)) c.D[1] = 0;
  // Hoop stress. The viscous term here is the Laplacian form mu lap(u)
  // (uniform mu, div u = 0: div 2 mu D = mu lap u), whose radial component in
  // (z, r) is mu [ (1/r) d/dr (r du_r/dr) + d2u_r/dz2 - u_r / r^2 ]. The fluxes
  // (v_faces) are the first two; the last, integrated over the v-cell, is
  // -mu u_r V / r^2 (with r at the v-node). The stress-divergence form
  // writes it as -2 mu u_r / r^2 together with the transpose-gradient terms,
  // which the Laplacian form has already folded in.
  if (axi) c.sink = mu * g.v_volume(i, j) / (Y.face[j] * Y.face[j]);
  return c;
}

// v-node (i, j), with its grid-only coefficients c (v_coefficients).
Faces4 v_faces(const Grid& g, const Boundary& bc, const QuickTables& q, const NodeCoefficients& c, const XFaceField& u,
               const YFaceField& v, int i, int j) {
  const Axis &X = g.x(), &Y = g.y();
  const int nx = g.nx(), ny = g.ny();
  const bool per = bc.periodic1();
  const bool outW = bc.is(Side::west, BcKind::outflow), outE = bc.is(Side::east, BcKind::outflow);
  const double vW = bc[Side::west].tangential, vE = bc[Side::east].tangential;
  Faces4 r;
  // Along x: extended nodes m = 0 (west wall), 1..nx (centres), nx+1 (east wall);
  // on an outflow side the boundary node equals the first centre (zero gradient).
  // Periodic: node m for any integer m is the centre of cell (m-1) mod nx, shifted by whole periods.
  auto vx = [&](int m) {
    return m == 0 ? (outW ? v(0, j) : vW) : m == nx + 1 ? (outE ? v(nx - 1, j) : vE) : v(m - 1, j);
  };
  auto pvx = [&](int m) { return v(wrap_index(m - nx - 1, nx), j); };
  auto dq_x = [&](int m, double F) { return per ? q.vx(pvx, m + nx, F) : q.vx(vx, m, F); };
  const double hs = 0.5 * Y.width(j - 1), hn = 0.5 * Y.width(j);
  {
    const double Fw = (u(i, j - 1) * hs * g.metric_centre(j - 1) + u(i, j) * hn * g.metric_centre(j));
    Face& w = r.f[0];
    w.F = -Fw;
    w.D = c.D[0];
    w.nb = per && i == 0 ? v(nx - 1, j) : vx(i);
    w.fixed = !per && (i == 0);
    w.wrap = per && (i == 0);
    w.dq = dq_x(i, Fw);
    if (i == 0 && outW) outflow_face(w);
    const double Fe = (u(i + 1, j - 1) * hs * g.metric_centre(j - 1) + u(i + 1, j) * hn * g.metric_centre(j));
    Face& e = r.f[1];
    e.F = Fe;
    e.D = c.D[1];
    e.nb = per && i + 1 == nx ? v(0, j) : vx(i + 2);
    e.fixed = !per && (i + 1 == nx);
    e.wrap = per && (i + 1 == nx);
    e.dq = dq_x(i + 1, Fe);
    if (i + 1 == nx && outE) outflow_face(e);
  }
  // Along y: nodes v(i, k) at Y.face[k], k = 0..ny; face k at Y.centre[k].
  auto vy = [&](int k) { return v(i, k); };
  {
    const double As = X.width(i) * g.metric_centre(j - 1);
    const double Fs = 0.5 * (v(i, j - 1) + v(i, j)) * As;
    Face& s = r.f[2];
    s.F = -Fs;
    s.D = c.D[2];
    s.nb = v(i, j - 1);
    s.fixed = (j - 1 == 0);
    s.wrap = false;
    s.dq = q.vy(vy, j - 1, Fs);
    const double An = X.width(i) * g.metric_centre(j);
    const double Fn = 0.5 * (v(i, j) + v(i, j + 1)) * An;
    Face& n = r.f[3];
    n.F = Fn;
    n.D = c.D[3];
    n.nb = v(i, j + 1);
    n.fixed = (j + 1 == ny);
    n.wrap = false;
    n.dq = q.vy(vy, j, Fn);
  }
  r.sink = c.sink;
  return r;
}

// L u at a node: -rho sum F_out u_face(QUICK) + sum D (u_nb - u_P).
inline double apply_L(const Faces4& f, double uP, double rho) {
  double L = 0;
  for (const Face& x : f.f) {
    const double up = x.F >= 0 ? uP : x.nb;
    L += -rho * x.F * (up + x.dq) + x.D * (x.nb - uP);
  }
  return L - f.sink * uP;
}

inline double convect(const Material& m, double rho_face) { return m.rho_convect > 0 ? m.rho_convect : rho_face; }

// Fills row k of the system from the faces of an interior node.
// rho: the density of the time derivative; rc: of the convection (Material::rho_convect).
inline void fill_row(System& sys, std::size_t k, const Faces4& f, double rho, double rc, double vol, double dt,
                     double ex, double dp_area, double force, double alpha, double x_cur, double theta) {
  double aP = rho * vol / dt + theta * f.sink;
  double b = ex + dp_area + force * vol;
  double* anb[4] = {&sys.aW[k], &sys.aE[k], &sys.aS[k], &sys.aN[k]};
  double* wrap[4] = {&sys.wW[k], &sys.wE[k], nullptr, nullptr};
  for (int q = 0; q < 4; ++q) {
    const Face& x = f.f[q];
    if (x.wrap) {
      *anb[q] = 0.0;
      *wrap[q] = theta * (x.D + rc * std::max(-x.F, 0.0));
      aP += theta * (x.D + rc * std::max(x.F, 0.0));
      b -= theta * rc * x.F * x.dq;
      continue;
    }
    aP += theta * (x.D + rc * std::max(x.F, 0.0));
    const double a = theta * (x.D + rc * std::max(-x.F, 0.0));
    b -= theta * rc * x.F * x.dq;  // deferred correction: QUICK - upwind, from the latest iterate
    if (x.fixed) {
      b += a * x.nb;
      *anb[q] = 0.0;
    } else {
      *anb[q] = a;
    }
  }
  const double aPr = aP / alpha;
  sys.aP[k] = aPr;
  sys.b[k] = b + (aPr - aP) * x_cur;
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

MomentumExplicit MomentumPredictor::explicit_part(const Grid& g, const Boundary& bc, const Material& m,
                                                  const FlowState& s, double dt, double theta,
                                                  const FlowState* body) const {
  impl_->check(g, m);
  const Impl& t = *impl_;
  MomentumExplicit ex{XFaceField(g), YFaceField(g)};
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
  return ex;
}

MomentumResult MomentumPredictor::predict(const Grid& g, const Boundary& bc, const Material& m,
                                          const MomentumExplicit& ex, double dt, const MomentumSettings& set,
                                          FlowState& s) {
  impl_->check(g, m);
  Impl& t = *impl_;
  const int nx = g.nx(), ny = g.ny();
  MomentumResult res{XFaceField(g), YFaceField(g), XFaceField(g), YFaceField(g), 0, 0};
  // Both systems are linearised about the same iterate (u, v): assemble both,
  // then solve. Every row is rewritten here (the boundary rows' b, the
  // interior rows' coefficients; the seam links wW, wE on the same rows each
  // time), so the storage of the last call needs no reset.
  const bool per = bc.periodic1(), axi = g.geometry() == Geometry::axisymmetric;
  const int i0 = per ? 0 : 1;
  System &su = t.su, &sv = t.sv;
  for (int j = 0; j < ny; ++j) {
    su.b[std::size_t(j) * (nx + 1)] = s.u(0, j);
    su.b[std::size_t(j) * (nx + 1) + nx] = s.u(nx, j);
    for (int i = i0; i < nx; ++i) {
      const std::size_t k = std::size_t(j) * (nx + 1) + i;
      const Faces4 f = u_faces(g, bc, t.q, t.at_u(i, j), s.u, s.v, i, j);
      const int iw = per && i == 0 ? nx - 1 : i - 1;
      fill_row(su, k, f, m.rho_u(i, j), convect(m, m.rho_u(i, j)), u_vol(g, bc, i, j), dt, ex.ru(i, j),
               (s.p(iw, j) - s.p(i, j)) * g.xface_area(j), s.fx(i, j) + (m.rho_u(i, j) - m.rho_ref) * m.gravity1, set.alpha_u,
               s.u(i, j), set.theta);
      res.ap_u(i, j) = su.aP[k];
      res.nb_u(i, j) = su.aW[k] + su.aE[k] + su.aS[k] + su.aN[k] + su.wW[k] + su.wE[k];
    }
  }
  for (int i = 0; i < nx; ++i) {
    sv.b[std::size_t(i)] = s.v(i, 0);
    sv.b[std::size_t(ny) * nx + i] = s.v(i, ny);
  }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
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
    }
  res.sweeps_u = adi(su, s.u.data(), set.max_sweeps, set.sweep_reduction, nullptr, &t.lu);
  res.sweeps_v = adi(sv, s.v.data(), set.max_sweeps, set.sweep_reduction, nullptr, &t.lv);
  return res;
}

}  // namespace bouncekit::cfd
