// VTK output of the CFD fields (cfd/vtk.hpp) and the vorticity it writes.
#define BOOST_TEST_MODULE cfd_vtk
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>

#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/vtk.hpp"
#include "test_support.hpp"

using namespace bouncekit::cfd;
using bouncekit::test::TempDir;
using bouncekit::test::read_text;

namespace {
// A stretched planar grid: the vorticity stencil must not assume uniform cells.
Grid stretched() {
  return Grid(make_axis(0.0, {{1.0, 12, 1.1}, {0.5, 5, 1.0}}), make_axis(-1.0, {{2.0, 15, 0.93}}), Geometry::planar);
}

int count_values(const std::string& text, const std::string& name) {
  const std::regex re("Name=\"" + name + "\"[^>]*>([^<]*)</DataArray>");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return -1;
  std::istringstream s(m[1].str());
  int n = 0;
  for (double x; s >> x;) ++n;
  return n;
}
}  // namespace

// Linear velocity fields make the centred differences exact, so in the
// interior (away from the one-sided boundary corners) the vorticity of solid
// rotation is 2 Omega and of simple shear -gamma, to round-off.
BOOST_AUTO_TEST_CASE(vorticity_of_linear_fields_is_exact_in_the_interior) {
  const Grid g = stretched();
  const double Omega = 0.7, gamma = 1.3;
  XFaceField u(g), us(g);
  YFaceField v(g), vs(g);
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) {
      u(i, j) = -Omega * g.y().centre[j];
      us(i, j) = gamma * g.y().centre[j];
    }
  for (int j = 0; j <= g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) v(i, j) = Omega * g.x().centre[i];
  const CellField w = vorticity(g, u, v), ws = vorticity(g, us, vs);
  for (int j = 1; j < g.ny() - 1; ++j)
    for (int i = 1; i < g.nx() - 1; ++i) {
      BOOST_TEST(std::abs(w(i, j) - 2.0 * Omega) <= 1e-12);  // round-off of O(10) operations on O(1) values
      BOOST_TEST(std::abs(ws(i, j) + gamma) <= 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(series_writes_complete_files) {
  TempDir dir;
  const Grid g = stretched();
  XFaceField u(g, 1.0);
  YFaceField v(g, 0.5);
  CellField p(g, 2.0), phi(g, 0.25);
  VtkSeries series(dir.path(), "fields");
  const FlowFields f{&u, &v, &p, {{"phi", &phi}}};
  series.write(g, f, 0.1, "test");
  series.write(g, f, 0.2, "test");
  const std::string vtr = read_text(dir / "fields_000002.vtr");
  const int n = g.nx() * g.ny();
  BOOST_TEST(count_values(vtr, "p") == n);
  BOOST_TEST(count_values(vtr, "phi") == n);
  BOOST_TEST(count_values(vtr, "velocity") == 3 * n);
  BOOST_TEST(count_values(vtr, "vorticity") == n);
  BOOST_TEST(count_values(vtr, "x") == g.nx() + 1);  // points are the faces
  BOOST_TEST(count_values(vtr, "y") == g.ny() + 1);
  BOOST_TEST(vtr.find("WholeExtent=\"0 17 0 15 0 0\"") != std::string::npos);
  const std::string pvd = read_text(dir / "fields.pvd");
  BOOST_TEST(pvd.find("timestep=\"0.1\"") != std::string::npos);
  BOOST_TEST(pvd.find("file=\"fields_000002.vtr\"") != std::string::npos);
  // Atomic writes: only the three finished files, no temporaries.
  BOOST_TEST(dir.entries() == (std::vector<std::string>{"fields.pvd", "fields_000001.vtr", "fields_000002.vtr"}),
             boost::test_tools::per_element());
}
