// verify's vortex-frame helpers (verify/src/vortex_frames.hpp), which the
// cfd-vortex-* checks measure the rings with: the circulation of one sign
// over the fluid cells of a region, the wake's sign, the mirrored contour data.
#define BOOST_TEST_MODULE verify_vortex_frames
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "vortex_frames.hpp"

using namespace bouncekit;
using namespace bouncekit::verify;

namespace {

cfd::CellField cells(const std::vector<double>& v) {
  // A CellField needs a grid; the helpers only read (i, j) with i (z) fastest.
  cfd::Grid grid(cfd::Axis::from_faces({0, 1, 2, 3, 4}), cfd::Axis::from_faces({0, 1, 3}), cfd::Geometry::axisymmetric);
  cfd::CellField c(grid);
  c.data() = v;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(blob_sums_one_sign_over_fluid_cells_of_a_region) {
  VortexGeometry g{0.5, {0, 1, 2, 3, 4}, {0, 1, 3}};
  VortexFrame f;
  f.zc = 1;
  //                 z cells: 0.5   1.5   2.5   3.5     (r 0.5, then r 2)
  f.omega = cells({-1.0, -2.0, 3.0, -4.0, /* r = 2 */ -5.0, 1.0, 0.5, -6.0});
  f.phi = cells({1.0, 0, 0, 0, 0, 0, 0, 0});  // the first cell inside the sphere: not counted
  const Blob neg = blob(g, f, -1, [](double, double) { return true; });
  // -2 (1x1), -4 (1x1), -5 (1x2), -6 (1x2): 2 + 4 + 10 + 12; the peak 6 at z 3.5, r 2.
  BOOST_TEST(neg.circulation == 28.0);
  BOOST_TEST(neg.peak == 6.0);
  BOOST_TEST(neg.z == 3.5);
  BOOST_TEST(neg.r == 2.0);
  const Blob pos_above = blob(g, f, +1, [](double z, double) { return z > 2; });
  BOOST_TEST(pos_above.circulation == 3.0 + 0.5 * 2);
  // Above the centre z = 1 the negative circulation (26) exceeds the positive (4.5): the wake's sign is -1.
  BOOST_TEST(primary_sign(g, f) == -1.0);
}

BOOST_AUTO_TEST_CASE(contour_block_mirrors_the_left_half_and_clips_the_window) {
  VortexGeometry g{0.5, {0, 1, 2, 3, 4}, {0, 1, 3}};
  VortexFrame f;
  f.zc = 1;
  f.omega = cells({1, 2, 3, 4, 5, 6, 7, 8});
  f.phi = cells({0, 0, 0, 0, 0, 0, 0, 0});
  // d = 1; the window r < 1 d, z < 2 d keeps the cells at r 0.5 and z 0.5, 1.5; omega scaled by 2.
  BOOST_TEST(contour_block(g, f, 2.0, 1.0, 2.0, false) == "0.5 0.5 2\n\n0.5 1.5 4\n\n\n");
  BOOST_TEST(contour_block(g, f, 2.0, 1.0, 2.0, true) == "-0.5 0.5 2\n\n-0.5 1.5 4\n\n\n");
  // The outline: 41 points from the bottom to the top; the 21st is the equator, at r = -a on the left.
  std::istringstream ol(outline_block(g, f, true));
  std::string line;
  for (int k = 0; k <= 20; ++k) std::getline(ol, line);
  BOOST_TEST(line == "-0.5 1");
}

// The streakline's dye in a uniform stream u = 2 (the walls sliding with it,
// so the probes see 2 everywhere) and v = 0: Heun's method is exact there,
// so the point released m steps of 0.1 ago is 0.2 m downstream of the release
// point, to round-off; dye carried past the east side (z = 3) is dropped.
BOOST_AUTO_TEST_CASE(streakline_dye_moves_with_a_uniform_stream) {
  const cfd::Grid grid(cfd::Axis::from_faces({0, 0.5, 1.2, 2, 3}), cfd::Axis::from_faces({0, 0.4, 1, 2}),
                       cfd::Geometry::planar);
  cfd::Boundary bc;
  bc[cfd::Side::south].tangential = bc[cfd::Side::north].tangential = 2.0;
  cfd::FlowState s(grid);
  for (double& u : s.u.data()) u = 2.0;
  std::vector<cfd::ParticleState> ps(1);
  ps[0].c1 = 0.5;
  ps[0].c2 = 1.0;
  const cfd::CellField phi(grid);
  Streakline streak(bc, 0.15, 0.2, 0.0);  // released at (0.65, 1.2)
  const auto& d = streak.points();
  for (int n = 1; n <= 15; ++n) {
    s.t = 0.1 * n;
    streak.advance(cfd::StepView{grid, s, ps, phi});
    // Kept: 0.65 + 0.2 m <= 3, i.e. m <= 11, so min(n, 12) points.
    BOOST_REQUIRE(d.size() == std::size_t(std::min(n, 12)));
    for (std::size_t k = 0; k < d.size(); ++k) {
      const double m = double(d.size() - 1 - k);
      BOOST_TEST(std::abs(d[k][0] - (0.65 + 0.2 * m)) < 1e-13);
      BOOST_TEST(std::abs(d[k][1] - 1.2) < 1e-15);
    }
  }
}

// In the stream u = z (v = 0; the probes are exact for a linear field) each
// step of Heun's method multiplies z by g = 1 + dt + dt^2/2 exactly, so the
// point released m steps ago is at 0.65 g^m to round-off. A first-order or
// wrongly predicted step misses it by O(dt^2) = 1e-2 relative per step.
BOOST_AUTO_TEST_CASE(streakline_dye_takes_heun_steps_in_a_linear_stream) {
  const cfd::Grid grid(cfd::Axis::from_faces({0, 0.5, 1.2, 2, 3}), cfd::Axis::from_faces({0, 0.4, 1, 2}),
                       cfd::Geometry::planar);
  cfd::Boundary bc;
  cfd::FlowState s(grid);
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i <= grid.nx(); ++i) s.u(i, j) = grid.x().face[i];
  std::vector<cfd::ParticleState> ps(1);
  ps[0].c1 = 0.5;
  ps[0].c2 = 1.0;
  const cfd::CellField phi(grid);
  Streakline streak(bc, 0.15, 0.2, 0.0);  // released at (0.65, 1.2), between the centre rows 0.7 and 1.5
  const double dt = 0.1, g = 1 + dt + 0.5 * dt * dt;
  for (int n = 1; n <= 10; ++n) {
    s.t = dt * n;
    streak.advance(cfd::StepView{grid, s, ps, phi});
  }
  const auto& d = streak.points();
  BOOST_REQUIRE(d.size() == 10u);
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double want = 0.65 * std::pow(g, double(d.size() - 1 - k));
    BOOST_TEST(std::abs(d[k][0] / want - 1) < 1e-13);
  }
}
