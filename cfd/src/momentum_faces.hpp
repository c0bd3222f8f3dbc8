#pragma once
// The momentum predictor's face machinery (momentum.cpp), internal to cfd/:
// QUICK weights, the faces of a u- or v-node, the operator's rows.
#include <algorithm>
#include <array>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/state.hpp"
#include "line_solver.hpp"

namespace bouncekit::cfd::detail::momentum {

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
  // The weights of face k for a flux towards k+1 (pos) and towards k (neg),
  // on nodes (k-1, k, k+1) and (k+2, k+1, k): the interior rows of momentum.cpp.
  const std::array<double, 3>& pos(int k) const { return pos_[std::size_t(k)]; }
  const std::array<double, 3>& neg(int k) const { return neg_[std::size_t(k)]; }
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

QuickTables quick_tables(const Grid& g, const Boundary& bc);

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
NodeCoefficients u_coefficients(const Grid& g, const Boundary& bc, double mu, int i, int j);

// u-node (i, j), with its grid-only coefficients c (u_coefficients).
Faces4 u_faces(const Grid& g, const Boundary& bc, const QuickTables& q, const NodeCoefficients& c, const XFaceField& u,
               const YFaceField& v, int i, int j);

// v-node (i, j), 1 <= j <= ny-1.
NodeCoefficients v_coefficients(const Grid& g, const Boundary& bc, double mu, int i, int j);

// v-node (i, j), with its grid-only coefficients c (v_coefficients).
Faces4 v_faces(const Grid& g, const Boundary& bc, const QuickTables& q, const NodeCoefficients& c, const XFaceField& u,
               const YFaceField& v, int i, int j);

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


}  // namespace bouncekit::cfd::detail::momentum
