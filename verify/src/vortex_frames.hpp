#pragma once
// Vorticity frames of an axisymmetric run with one sphere on the axis (the
// cfd-vortex-* checks, paper §5.4): taken at chosen steps through
// RunOptions::on_step, measured by sign and region, and written as VTK and
// as gnuplot contour data. omega = du_r/dz - du_z/dr (cfd::vorticity).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/cfd/vtk.hpp"

namespace bouncekit::verify {

// The grid's faces (z, then r) and the sphere's radius.
struct VortexGeometry {
  double a = 0;
  std::vector<double> zf, rf;
};

// The vorticity at one step; k labels it (the paper's frame time t - t_c, in tau').
struct VortexFrame {
  double k = 0;
  double t = 0;          // when taken
  double zc = 0, u = 0;  // the sphere's centre and velocity then
  cfd::CellField omega, phi;
  std::vector<std::array<double, 2>> streak;  // the streakline's dye then (z, r), oldest first
};

// A streakline (Fig. 24's black line): dye released every step at a point
// fixed to the sphere (an offset from its centre), each particle of dye
// advected by the fluid velocity (cfd::probe_u/v, Heun's method in the
// step's field). Dye that leaves the domain is dropped.
class Streakline {
 public:
  Streakline(cfd::Boundary bc, double dz, double dr, double t0) : bc_(std::move(bc)), dz_(dz), dr_(dr), t_(t0) {}
  void advance(const cfd::StepView& s);  // after each step: move the dye, then release one more
  const std::vector<std::array<double, 2>>& points() const { return dye_; }

 private:
  cfd::Boundary bc_;
  double dz_, dr_, t_;
  std::vector<std::array<double, 2>> dye_;
};

// The frame at this step (particle 1), written to `series` (u, v, p, phi) unless null.
VortexFrame take_frame(const cfd::StepView& s, double k, cfd::VtkSeries* series);

// Vorticity of one sign s (+1, -1) over the fluid cells (phi = 0) of a
// region in(z, r) of the r-z plane: its circulation sum s omega dz dr, and
// the position of its largest s omega.
struct Blob {
  double circulation = 0, peak = 0, z = NAN, r = NAN;
};
template <class In>
Blob blob(const VortexGeometry& g, const VortexFrame& f, double s, In&& in) {
  Blob b;
  const int nz = int(g.zf.size()) - 1, nr = int(g.rf.size()) - 1;
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nz; ++i) {
      const double z = 0.5 * (g.zf[i] + g.zf[i + 1]), r = 0.5 * (g.rf[j] + g.rf[j + 1]);
      const double w = s * f.omega(i, j);
      if (f.phi(i, j) > 0 || w <= 0 || !in(z, r)) continue;
      b.circulation += w * (g.zf[i + 1] - g.zf[i]) * (g.rf[j + 1] - g.rf[j]);
      if (w > b.peak) b.peak = w, b.z = z, b.r = r;
    }
  return b;
}

// The sign of the wake's (primary) vorticity: that of the larger circulation
// above the sphere's centre in a frame taken while it moves towards -z.
double primary_sign(const VortexGeometry& g, const VortexFrame& approaching);

// One frame as a gnuplot data block, "r/d z/d omega*scale" per cell with
// r < r_hi d, z < z_hi d, r negated if `left` (the left half of a frame);
// and the sphere's outline (r/d, z/d). Each ends with the two blank lines of a block.
std::string contour_block(const VortexGeometry& g, const VortexFrame& f, double scale, double r_hi, double z_hi,
                          bool left);
std::string outline_block(const VortexGeometry& g, const VortexFrame& f, bool left);
// The frame's streakline as a block "r/d z/d" per dye point, r negated if `left`.
std::string streak_block(const VortexGeometry& g, const VortexFrame& f, bool left);

// The gnuplot lines of a contour figure: terminal, palette clipped at +-clip,
// the map view and the window r/d in [r_lo, r_hi], z/d in [0, z_hi]; and one
// splot of block `index` of `dat` (third column clipped) with its outline(s)
// and, if `streak` names a file, the streakline's dots.
std::string contour_preamble(const std::string& png, const std::string& size, double clip, double r_lo, double r_hi,
                             double z_hi, const std::string& cblabel);
std::string contour_splot(const std::string& dat, const std::string& outline, const std::vector<int>& indices,
                          double clip, const std::string& streak = "");

}  // namespace bouncekit::verify
