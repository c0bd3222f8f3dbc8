// The faces of the momentum nodes (momentum_faces.hpp).
#include "momentum_faces.hpp"

namespace bouncekit::cfd::detail::momentum {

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

}  // namespace bouncekit::cfd::detail::momentum
