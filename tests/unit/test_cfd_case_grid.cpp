// The [grid] table of CFD case files (cfd/case_grid.hpp).
#define BOOST_TEST_MODULE cfd_case_grid
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <string>

#include "bouncekit/cfd/case_grid.hpp"
#include "bouncekit/error.hpp"
#include "test_support.hpp"

using namespace bouncekit::cfd;
using bouncekit::test::TempDir;
namespace bdata = boost::unit_test::data;

namespace {
Grid load(const TempDir& dir, const std::string& text) {
  const auto file = dir / "case.toml";
  bouncekit::test::write_text(file, text);
  const toml::table doc = bouncekit::load_toml_file(file);
  bouncekit::TomlReader root(doc, file);
  return read_grid(root.table("grid"));
}
}  // namespace

BOOST_AUTO_TEST_CASE(planar_segments) {
  TempDir dir;
  const Grid g = load(dir, R"([grid]
geometry = "planar"
[grid.x]
segments = [{length = 1.0, cells = 10}, {length = 0.5, cells = 5, ratio = 1.1}]
[grid.y]
origin = -1.0
segments = [{length = 2.0, cells = 8}]
)");
  BOOST_TEST(g.nx() == 15);
  BOOST_TEST(g.ny() == 8);
  BOOST_TEST(g.x().hi() == 1.5);  // segment ends exact
  BOOST_TEST(g.y().lo() == -1.0);
  BOOST_TEST(g.y().hi() == 1.0);
  BOOST_TEST(std::string(g.name1()) == "x");
}

BOOST_AUTO_TEST_CASE(axisymmetric_refined) {
  TempDir dir;
  const Grid g = load(dir, R"([grid]
geometry = "axisymmetric"
[grid.z]
refined = {lo = 0.0, hi = 4.0, focus = 0.0, band = 0.01, fine = 0.001, coarse = 0.04, growth = 1.05}
[grid.r]
segments = [{length = 2.0, cells = 40}]
)");
  BOOST_TEST(to_string(g.geometry()) == "axisymmetric");
  BOOST_TEST(std::abs(g.x().width(0) - 0.001) <= 1e-12);  // the contact band, to round-off of the face sums
  BOOST_TEST(g.x().hi() == 4.0);
  BOOST_TEST(std::string(g.name2()) == "r");
}

// Each bad file: InputError naming the file, the key and (where it exists) its line.
struct Bad {
  const char* toml;
  const char* expect;
};
std::ostream& operator<<(std::ostream& o, const Bad& b) { return o << b.expect; }

BOOST_DATA_TEST_CASE(bad_grids, bdata::make(std::vector<Bad>{
    {"[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = 1.0, cells = 4}]\n", "[grid.y]"},
    {"[grid]\ngeometry = \"round\"\n", "geometry"},
    {"[grid]\ngeometry = \"axisymmetric\"\n[grid.x]\nsegments = [{length = 1.0, cells = 4}]\n", "'z' and 'r'"},
    {"[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = 1.0, cells = 0}]\n[grid.y]\n"
     "segments = [{length = 1.0, cells = 4}]\n", "cells"},
    {"[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = 1.0, cells = 4, colour = 1}]\n[grid.y]\n"
     "segments = [{length = 1.0, cells = 4}]\n", "case.toml:4"},
    {"[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = 1.0, cells = 4}]\n"
     "refined = {lo = 0.0, hi = 1.0, focus = 0.5, band = 0.1, fine = 0.01, coarse = 0.1, growth = 1.1}\n"
     "[grid.y]\nsegments = [{length = 1.0, cells = 4}]\n", "exactly one"},
    {"[grid]\ngeometry = \"axisymmetric\"\n[grid.z]\nsegments = [{length = 1.0, cells = 4}]\n[grid.r]\n"
     "origin = 0.5\nsegments = [{length = 1.0, cells = 4}]\n", "r = 0"},
    {"[grid]\ngeometry = \"planar\"\n[grid.x]\nsegments = [{length = -1.0, cells = 4}]\n[grid.y]\n"
     "segments = [{length = 1.0, cells = 4}]\n", "length"},
}), bad) {
  TempDir dir;
  try {
    (void)load(dir, bad.toml);
    BOOST_ERROR("accepted a bad grid: " << bad.expect);
  } catch (const bouncekit::InputError& e) {
    const std::string msg = e.what();
    BOOST_TEST(msg.find("case.toml") != std::string::npos, msg);
    BOOST_TEST(msg.find(bad.expect) != std::string::npos, msg);
  }
}
