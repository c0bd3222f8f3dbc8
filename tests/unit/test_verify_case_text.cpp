// verify's case-file helpers (verify/src/case_text.hpp, case_variant.hpp): the
// interpolation the collision checks compare reference curves with, the typed
// key edits that make a check's grid, step or parameters, and the CSV reader
// of a run's outputs.
#define BOOST_TEST_MODULE verify_case_text
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "bouncekit/error.hpp"
#include "case_text.hpp"

using namespace bouncekit;
using namespace bouncekit::verify;

BOOST_AUTO_TEST_CASE(interpolation_is_linear_inside_and_nan_outside) {
  const std::vector<double> x{0.0, 1.0, 3.0}, y{1.0, 3.0, -1.0};
  // Exact on a line: 1e-15 is round-off.
  BOOST_TEST(std::abs(interpolate_linear(x, y, 0.25) - 1.5) < 1e-15);
  BOOST_TEST(std::abs(interpolate_linear(x, y, 2.0) - 1.0) < 1e-15);
  BOOST_TEST(interpolate_linear(x, y, 0.0) == 1.0);  // the ends are nodes
  BOOST_TEST(interpolate_linear(x, y, 3.0) == -1.0);
  BOOST_TEST(std::isnan(interpolate_linear(x, y, -0.1)));
  BOOST_TEST(std::isnan(interpolate_linear(x, y, 3.1)));
}

namespace {
// A small valid case: a sphere above a wall, two refined axes.
const char* kCase = R"(units = "nondimensional"
[grid]
geometry = "axisymmetric"
[grid.z]
refined = {lo = 0.0, hi = 8.0, focus = 0.0, band = 3.0, fine = 0.25, coarse = 1.0, growth = 1.2}
[grid.r]
refined = {lo = 0.0, hi = 6.0, focus = 0.0, band = 1.5, fine = 0.25, coarse = 1.0, growth = 1.2}
[fluid]
density = 1.0
viscosity = 5.0
[boundary.west]
kind = "wall"
[boundary.east]
kind = "wall"
[boundary.south]
kind = "symmetry_axis"
[boundary.north]
kind = "wall"
[time]
dt = 0.05
t_end = 1.0
[[particle]]
radius = 1.0
density = 2.0
z = 4.0
[collision]
h_min = 0.25
e_dc = 1.0
[simple]
max_outer = 30
)";

std::filesystem::path write_case(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bouncekit-test-variant-" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "in.toml") << kCase;
  return dir;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_case_variant_sets_adds_and_scales_typed_keys_through_the_parser) {
  const auto dir = write_case("ok");
  const cfd::CfdCase base = CaseVariant{}.load(dir / "in.toml", dir / "base");
  CaseVariant v;
  v.scale_grid_and_step(0.25, 0.05, 0.5).set("fluid.viscosity", 2.5).set("particle[0].density", 3.0);
  v.set("simple.max_outer", 12).add("collision.jump", "free").until(0.5);
  const cfd::CfdCase c = v.load(dir / "in.toml", dir / "variant");
  // Exact: the values are written and read back (toml++ prints doubles round-trip).
  BOOST_TEST(c.viscosity == 2.5);
  BOOST_TEST(c.particles.at(0).density == 3.0);
  BOOST_TEST(c.simple.max_outer == 12);
  BOOST_TEST(*c.dt == 0.025);
  BOOST_TEST(c.t_end == 0.5);
  BOOST_TEST(int(c.simple.collision.jump) == int(cfd::CollisionSettings::Jump::free));
  // Halving the band's cell: more cells on both axes, the same extent.
  BOOST_TEST(c.grid.nx() > base.grid.nx());
  BOOST_TEST(c.grid.ny() > base.grid.ny());
  BOOST_TEST(c.grid.x().hi() == base.grid.x().hi());
  // The parser made the record: the parameters follow the edits.
  BOOST_TEST(c.physics_hash != base.physics_hash);
  BOOST_TEST(std::filesystem::exists(dir / "variant" / "case.toml"));
  // A value at 10 significant digits, as the checks' variants write them.
  BOOST_TEST(as_written(1.0 / 3.0, 10) == 0.3333333333);
}

BOOST_AUTO_TEST_CASE(a_case_variant_names_the_file_and_path_of_a_key_it_cannot_edit) {
  const auto dir = write_case("bad");
  auto fails = [&](const CaseVariant& v) { return message_of([&] { v.load(dir / "in.toml", dir / "out"); }); };
  const std::string missing = fails(CaseVariant{}.set("fluid.viscositx", 1.0));
  BOOST_TEST(missing.find("in.toml") != std::string::npos);
  BOOST_TEST(missing.find("fluid.viscositx") != std::string::npos);
  BOOST_TEST(fails(CaseVariant{}.set("simple.max_outer", 2.0)).find("another type") != std::string::npos);
  BOOST_TEST(fails(CaseVariant{}.add("collision.h_min", 0.1)).find("has it already") != std::string::npos);
  BOOST_TEST(fails(CaseVariant{}.add("film.model", "none")).find("no table") != std::string::npos);
  BOOST_TEST(fails(CaseVariant{}.scale_grid_and_step(0.125, 0.05, 0.5)).find("edit both together") != std::string::npos);
  BOOST_TEST(fails(CaseVariant{}.scale_grid_and_step(0.25, 0.04, 0.5)).find("time.dt") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(csv_columns_by_name_text_as_nan_and_bad_rows_named) {
  const auto dir = std::filesystem::temp_directory_path() / "bouncekit-test-case-text";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "ok.csv");
    f << "# a comment\nparticle,t,gap\np1,0.5,2e-5\np2,1.5,nan\n";
  }
  const auto cols = read_csv_columns(dir / "ok.csv");
  BOOST_TEST(cols.at("t").size() == 2u);
  BOOST_TEST(cols.at("t")[1] == 1.5);
  BOOST_TEST(cols.at("gap")[0] == 2e-5);
  BOOST_TEST(std::isnan(cols.at("particle")[0]));  // text fields read as NaN
  {
    std::ofstream f(dir / "bad.csv");
    f << "t,gap\n0.5,2e-5\n1.5\n";
  }
  try {
    read_csv_columns(dir / "bad.csv");
    BOOST_FAIL("no error for a short row");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()).find("bad.csv:3") != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

// The first contact the bounce checks read back: the first row of
// contacts.csv (the run's own format), the approach speed -w_pre, and NaN
// with a count of 0 when the run had none. Exact: the values are copied.
BOOST_AUTO_TEST_CASE(first_contact_is_the_first_row_and_nan_without_one) {
  const auto dir = std::filesystem::temp_directory_path() / "bouncekit-test-first-contact";
  std::filesystem::create_directories(dir);
  const std::string header = "# contacts\nparticle,other,t_start,t_end,gap_start,w_pre,w_jump,w_post,w_end,N_max,"
                             "impulse,n1,n2,active\n";
  {
    std::ofstream f(dir / "contacts.csv");
    f << header << "1,wall,0.0354,0.0356,3.0e-5,-21.5,20.855,19.0,18.0,5.0,0.01,-1,0,1\n"
      << "1,wall,0.09,0.0901,3.0e-5,-3.0,2.91,2.0,1.0,1.0,0.001,-1,0,0\n";
  }
  const FirstContact c = read_first_contact(dir);
  BOOST_TEST(c.count == 2u);
  BOOST_TEST(c.t_start == 0.0354);
  BOOST_TEST(c.t_end == 0.0356);
  BOOST_TEST(c.gap == 3.0e-5);
  BOOST_TEST(c.active == 1.0);
  BOOST_TEST(c.approach_speed() == 21.5);
  BOOST_TEST(c.w_jump == 20.855);
  {
    std::ofstream f(dir / "contacts.csv");
    f << header;
  }
  const FirstContact none = read_first_contact(dir);
  BOOST_TEST(none.count == 0u);
  BOOST_TEST(std::isnan(none.t_start));
  BOOST_TEST(std::isnan(none.approach_speed()));
  std::filesystem::remove_all(dir);
}

