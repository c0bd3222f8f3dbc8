// CFD case files (cfd/case.hpp): a good file loads with its values; each
// kind of error names file:line and the key.
#define BOOST_TEST_MODULE cfd_case
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/error.hpp"
#include "test_support.hpp"

using namespace bouncekit::cfd;
using bouncekit::test::TempDir;
namespace bdata = boost::unit_test::data;

namespace {
// Line numbers below refer to this text (line 1 = units).
const std::string kGood = R"(units = "CGS"
[grid]
geometry = "planar"
[grid.x]
segments = [{length = 1.0, cells = 16}]
[grid.y]
segments = [{length = 2.0, cells = 8}]
[fluid]
density = 1.0
viscosity = 0.01
[boundary.west]
kind = "wall"
[boundary.east]
kind = "wall"
[boundary.south]
kind = "wall"
[boundary.north]
kind = "wall"
tangential = 2.0
[time]
dt = 0.01
t_end = 0.5
[simple]
alpha_p = 0.7
[output]
vtk = 5
checkpoint = 10
[gravity]
y = -981.0
)";

CfdCase load(const TempDir& dir, const std::string& text) {
  const auto file = dir / "case.toml";
  bouncekit::test::write_text(file, text);
  return load_case(file);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  BOOST_REQUIRE(k != std::string::npos);
  return s.replace(k, from.size(), to);
}

std::string error_of(const std::string& text) {
  TempDir dir;
  try {
    load(dir, text);
  } catch (const bouncekit::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

BOOST_AUTO_TEST_CASE(good_case_loads) {
  TempDir dir;
  const CfdCase c = load(dir, kGood);
  BOOST_TEST(c.units == "CGS");
  BOOST_TEST(c.grid.nx() == 16);
  BOOST_TEST(c.grid.ny() == 8);
  BOOST_TEST(c.viscosity == 0.01);
  BOOST_TEST(c.boundary[Side::north].tangential == 2.0);
  BOOST_TEST(c.u_ref == 2.0);  // default: the fastest boundary
  BOOST_TEST(bool(c.dt));
  BOOST_TEST(*c.dt == 0.01);
  BOOST_TEST(!c.steady);
  BOOST_TEST(c.simple.alpha_p == 0.7);
  BOOST_TEST(c.every_vtk == 5);
  BOOST_TEST(c.every_checkpoint == 10);
  BOOST_TEST(c.gravity2 == -981.0);
  BOOST_TEST(c.physics_hash.size() == 16u);
}

BOOST_AUTO_TEST_CASE(inflow_and_outflow_load) {
  TempDir dir;
  std::string text = replace(kGood, "[boundary.west]\nkind = \"wall\"", "[boundary.west]\nkind = \"inflow\"\nnormal = 3.0\ntangential = 0.5");
  text = replace(text, "[boundary.east]\nkind = \"wall\"", "[boundary.east]\nkind = \"outflow\"");
  const CfdCase c = load(dir, text);
  BOOST_TEST((c.boundary[Side::west].kind == BcKind::inflow));
  BOOST_TEST(c.boundary[Side::west].normal == 3.0);
  BOOST_TEST(c.boundary[Side::west].tangential == 0.5);
  BOOST_TEST((c.boundary[Side::east].kind == BcKind::outflow));
  BOOST_TEST(c.u_ref == 3.0);  // default: the fastest boundary velocity, here the inflow
}

BOOST_AUTO_TEST_CASE(hash_ignores_t_end_but_not_physics) {
  TempDir dir;
  const std::string h = load(dir, kGood).physics_hash;
  BOOST_TEST(load(dir, replace(kGood, "t_end = 0.5", "t_end = 5.0")).physics_hash == h);
  BOOST_TEST(load(dir, "# a comment\n" + kGood).physics_hash == h);  // the parsed values, not the bytes
  BOOST_TEST(load(dir, replace(kGood, "viscosity = 0.01", "viscosity = 0.02")).physics_hash != h);
  BOOST_TEST(load(dir, replace(kGood, "dt = 0.01", "dt = 0.02")).physics_hash != h);
}

struct Bad {
  std::string what, from, to, expect1, expect2;
};
std::ostream& operator<<(std::ostream& o, const Bad& b) { return o << b.what; }

// Each: an edit of the good file and two substrings the message must contain
// (the file:line position and the key).
const Bad kBad[] = {
    {"unknown key", "viscosity = 0.01", "viscosity = 0.01\nviscosty = 0.02", "case.toml:11", "viscosty"},
    {"out of range", "density = 1.0", "density = -1.0", "case.toml:9", "fluid.density"},
    {"alpha out of range", "alpha_p = 0.7", "alpha_p = 1.5", "case.toml:24", "simple.alpha_p"},
    {"missing table", "[fluid]\ndensity = 1.0\nviscosity = 0.01\n", "", "case.toml", "fluid"},
    {"wrong axis name", "[grid.y]", "[grid.r]", "case.toml", "grid"},
    {"bad unit", "units = \"CGS\"", "units = \"furlongs\"", "case.toml:1", "units"},
    {"inflow leaving the domain", "[boundary.east]\nkind = \"wall\"", "[boundary.east]\nkind = \"inflow\"\nnormal = 1.0",
     "case.toml:15", "boundary.east.normal"},
    {"outflow with a velocity", "[boundary.east]\nkind = \"wall\"",
     "[boundary.east]\nkind = \"outflow\"\ntangential = 1.0", "case.toml:15", "boundary.east.tangential"},
    {"wall moving normally", "[boundary.east]\nkind = \"wall\"", "[boundary.east]\nkind = \"wall\"\nnormal = 1.0",
     "case.toml:15", "boundary.east.normal"},
    {"unknown kind", "[boundary.east]\nkind = \"wall\"", "[boundary.east]\nkind = \"sticky\"", "case.toml:14",
     "boundary.east.kind"},
    {"both dt and cfl", "dt = 0.01", "dt = 0.01\ncfl = 0.5", "case.toml:21", "time.dt"},
    {"negative interval", "vtk = 5", "vtk = -5", "case.toml:26", "output.vtk"},
    {"gravity axis name", "y = -981.0", "r = -981.0", "case.toml:29", "gravity.r"},
};

BOOST_DATA_TEST_CASE(errors_name_file_line_and_key, bdata::make(kBad), b) {
  const std::string msg = error_of(replace(kGood, b.from, b.to));
  BOOST_TEST_MESSAGE(b.what << ": " << msg);
  BOOST_TEST(msg.find(b.expect1) != std::string::npos, b.what << ": " << msg);
  BOOST_TEST(msg.find(b.expect2) != std::string::npos, b.what << ": " << msg);
}

// The example cases shipped in verify/cases/ load (steady 64^2 Re 100, 128^2 Re 1000).
BOOST_AUTO_TEST_CASE(shipped_cavity_cases_load) {
  const std::filesystem::path dir = std::filesystem::path(BOUNCEKIT_TEST_DATA_DIR) / ".." / "verify" / "cases";
  const CfdCase a = load_case(dir / "cavity-re100.toml");
  BOOST_TEST(a.grid.nx() == 64);
  BOOST_TEST(a.steady);
  BOOST_TEST(std::abs(a.density / a.viscosity - 100.0) < 1e-9);  // Re = rho U L / mu (U = L = 1); 0.01 is not exact in binary
  const CfdCase b = load_case(dir / "cavity-re1000.toml");
  BOOST_TEST(b.grid.nx() == 128);
  BOOST_TEST(std::abs(b.density / b.viscosity - 1000.0) < 1e-9);  // 1/0.001 within round-off
}
