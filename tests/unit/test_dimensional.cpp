// The dimensional input mode (reduced/dimensional.hpp): case files in CGS and
// SI, the mapping onto the nondimensional model, the camera coefficient, and
// every kind of bad input with its position in the file.
#define BOOST_TEST_MODULE dimensional
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "test_support.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace bouncekit::reduced;
using bouncekit::test::rel_err;
using bouncekit::test::TempDir;

namespace {
// The paper's §5.3 case: steel sphere in oil, CGS. One key per line; line
// numbers (1-based) are what the error tests expect.
std::vector<std::string> cgs_lines() {
  return {"# steel sphere settling in oil (paper section 5.3)",  // 1
          "units = \"CGS\"",                                     // 2
          "rho_p = 7.8",                                         // 3
          "rho_f = 0.935",                                       // 4
          "mu    = 0.1",                                         // 5
          "d     = 0.3",                                         // 6
          "g     = 981",                                         // 7
          "h0    = 0.6",                                         // 8
          "U0    = 0.0",                                         // 9
          "h_min = 1.2e-4",                                      // 10
          "e_dc  = 0.97"};                                       // 11
}
// The same case in SI: densities x1000, viscosity x0.1, lengths x0.01, g 9.81.
std::vector<std::string> si_lines() {
  return {"units = \"SI\"", "rho_p = 7800", "rho_f = 935", "mu = 0.01", "d = 0.003", "g = 9.81",
          "h0 = 0.006",      "U0 = 0",      "h_min = 1.2e-6", "e_dc = 0.97"};
}
std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}
std::filesystem::path write_case(const TempDir& dir, const std::string& name, const std::vector<std::string>& lines) {
  const auto f = dir / name;
  bouncekit::test::write_text(f, join(lines));
  return f;
}
}  // namespace

BOOST_AUTO_TEST_CASE(cgs_case_loads) {
  TempDir dir;
  const auto file = write_case(dir, "steel.toml", cgs_lines());
  const DimensionalCase c = load_case(file);
  BOOST_TEST(int(c.units) == int(Units::CGS));
  BOOST_TEST(c.rho_p == 7.8);
  BOOST_TEST(c.rho_f == 0.935);
  BOOST_TEST(c.mu == 0.1);
  BOOST_TEST(c.d == 0.3);
  BOOST_TEST(c.g == 981.0);
  BOOST_TEST(c.h0 == 0.6);
  BOOST_TEST(c.U0 == 0.0);
  BOOST_TEST(c.h_min == 1.2e-4);
  BOOST_TEST(c.e_dc == 0.97);
  // Defaults of the optional keys.
  BOOST_TEST(c.camera_dt == 1e-3);
  BOOST_TEST(int(c.added_mass) == int(AddedMassModel::fit));
  BOOST_TEST(c.bounces == 1);
  BOOST_TEST(c.file == file);
  BOOST_TEST(c.radius() == 0.15);
}

// V_t = 2 (rho_p - rho_f) g a^2/(9 mu) and St_t = rho_p V_t d/(9 mu), worked
// by hand in exact decimals: V_t = 336.72825 cm/s, St_t = 875.49345,
// a/V_t = 4.4546307e-4 s. Tolerance: double round-off of a few operations.
BOOST_AUTO_TEST_CASE(cgs_nondimensional_numbers) {
  TempDir dir;
  const DimensionalCase c = load_case(write_case(dir, "steel.toml", cgs_lines()));
  BOOST_TEST(c.terminal_velocity() == 336.72825, tt::tolerance(1e-14));
  BOOST_TEST(c.St_t() == 875.49345, tt::tolerance(1e-14));
  BOOST_TEST(c.time_scale() == 0.15 / 336.72825, tt::tolerance(1e-14));
  const SphereWallParams p = c.nondimensional();
  BOOST_TEST(p.St_t == 875.49345, tt::tolerance(1e-14));
  BOOST_TEST(p.rho_ratio == 7.8 / 0.935, tt::tolerance(1e-15));
  BOOST_TEST(p.h0 == 4.0, tt::tolerance(1e-15));        // 0.6 / 0.15
  BOOST_TEST(p.h_min == 8e-4, tt::tolerance(1e-15));    // 1.2e-4 / 0.15
  BOOST_REQUIRE(p.U0.has_value());
  BOOST_TEST(*p.U0 == 0.0);
  BOOST_TEST(p.e_dc == 0.97);
  BOOST_TEST(p.camera_dt == 1e-3 * 336.72825 / 0.15, tt::tolerance(1e-14));  // 1 ms in units of a/V_t
  BOOST_TEST(p.rtol == 1e-10);
  BOOST_TEST(c.nondimensional(1e-12).rtol == 1e-12);
  BOOST_REQUIRE_NO_THROW(p.validate());
}

BOOST_AUTO_TEST_CASE(cgs_case_simulates) {
  TempDir dir;
  const DimensionalCase c = load_case(write_case(dir, "steel.toml", cgs_lines()));
  const SphereWallParams p = c.nondimensional();
  const SphereWallResult r = simulate(p);
  BOOST_REQUIRE_EQUAL(r.bounces.size(), 1u);
  const Bounce& b = r.bounces[0];
  BOOST_TEST_MESSAGE("steel in oil (CGS): St_t " << p.St_t << ", eps " << b.eps << ", e_camera(1 ms) " << b.e_camera
                                                 << ", V_inf " << b.V_inf << " V_t");
  BOOST_TEST(b.rebound);
  BOOST_TEST(b.eps > 0.0);
  BOOST_TEST(b.eps < c.e_dc);
  // Released from rest 4 radii up at St_t 875 the sphere is far from its
  // terminal velocity. Energy bound: d(U^2/2) = |U| (1 - lambda |U|)/m dt <= |dh|/m_min,
  // m_min = St_t (1 + 0.5/R), so V_inf <= sqrt(2 h0 / m_min) = 0.0928.
  // Drag is at most lambda V <= 1.5 * 0.093 = 14% of the weight over the first
  // two radii (lambda(2) < 1.5), so V_inf >= sqrt(2 * 2 * 0.86 / m_max) > 0.06 > 0.5 of the bound.
  const double free_fall = std::sqrt(2.0 * p.h0 / (p.St_t * (1.0 + 0.5 / p.rho_ratio)));
  BOOST_TEST(b.V_inf < free_fall);
  BOOST_TEST(b.V_inf > 0.5 * free_fall);
  // The camera coefficient U(t_c + 1 ms)/|U(t_c - 1 ms)|: the sphere is still
  // rising 1 ms after contact (> 0) and has lost speed on both sides of the
  // contact: after it (drag, gravity) and before it (the film), so < e_dc.
  BOOST_REQUIRE(std::isfinite(b.e_camera));
  BOOST_TEST(b.e_camera > 0.0);
  BOOST_TEST(b.e_camera < c.e_dc);
  BOOST_TEST(b.t_apex - b.t_contact > p.camera_dt);  // consistent with U(t_c + dt) > 0
}

// As the camera interval shrinks, e_camera -> e_dc: U(t_c +- dt) -> +-V_impact
// (times e_dc after). To first order 1 - e_camera/e_dc = dt (|U'(t_c-)|/V_impact + |U'(t_c+)|/V_rebound),
// with U' from eq 5.5 on either side of the jump.
BOOST_AUTO_TEST_CASE(camera_limit_small_interval) {
  TempDir dir;
  DimensionalCase c = load_case(write_case(dir, "steel.toml", cgs_lines()));
  c.camera_dt = 2e-7;  // seconds; 4.5e-4 a/V_t
  const SphereWallParams p = c.nondimensional();
  const Bounce b = simulate(p).bounces.at(0);
  const double a_before = std::abs(sphere_wall_acceleration(p, p.h_min, -b.V_impact));
  const double a_after = std::abs(sphere_wall_acceleration(p, p.h_min, b.V_rebound));
  const double first_order = p.camera_dt * (a_before / b.V_impact + a_after / b.V_rebound);
  const double measured = 1.0 - b.e_camera / c.e_dc;
  BOOST_TEST_MESSAGE("camera dt 0.2 us: 1 - e_camera/e_dc = " << measured << ", first order " << first_order);
  BOOST_TEST(first_order < 0.05);  // the interval is short enough for first order to hold
  // Second-order terms are O(first_order^2) relative ~ first_order; 20% covers
  // them and the change of lambda over the gap travelled (V dt / h_min ~ 0.1 here).
  BOOST_TEST(rel_err(measured, first_order) <= 0.2);
}

// The same case in SI gives the same nondimensional problem, so the same
// numbers: St_t to round-off of the unit conversion (1e-13), eps to 1e-8
// (the two CVODE runs see parameters that differ in the last bits only).
BOOST_AUTO_TEST_CASE(si_equals_cgs) {
  TempDir dir;
  const DimensionalCase cgs = load_case(write_case(dir, "cgs.toml", cgs_lines()));
  const DimensionalCase si = load_case(write_case(dir, "si.toml", si_lines()));
  BOOST_TEST(int(si.units) == int(Units::SI));
  BOOST_TEST(si.terminal_velocity() == 0.01 * cgs.terminal_velocity(), tt::tolerance(1e-13));  // cm/s -> m/s
  BOOST_TEST(si.time_scale() == cgs.time_scale(), tt::tolerance(1e-13));                      // seconds both
  const SphereWallParams ps = si.nondimensional(), pc = cgs.nondimensional();
  BOOST_TEST(ps.St_t == pc.St_t, tt::tolerance(1e-13));
  BOOST_TEST(ps.rho_ratio == pc.rho_ratio, tt::tolerance(1e-13));
  BOOST_TEST(ps.h_min == pc.h_min, tt::tolerance(1e-13));
  BOOST_TEST(ps.h0 == pc.h0, tt::tolerance(1e-13));
  BOOST_TEST(ps.camera_dt == pc.camera_dt, tt::tolerance(1e-13));
  const Bounce bs = simulate(ps).bounces.at(0), bc = simulate(pc).bounces.at(0);
  BOOST_TEST(rel_err(bs.eps, bc.eps) <= 1e-8);
  BOOST_TEST(rel_err(bs.St, bc.St) <= 1e-8);
  BOOST_TEST(rel_err(bs.e_camera, bc.e_camera) <= 1e-8);
}

// A non-zero initial velocity maps to U0 / V_t in both unit systems.
BOOST_AUTO_TEST_CASE(initial_velocity_scaling) {
  TempDir dir;
  auto cgs = cgs_lines();
  cgs[8] = "U0    = -10.0";  // cm/s, toward the wall
  auto si = si_lines();
  si[7] = "U0 = -0.1";  // the same in m/s
  const SphereWallParams pc = load_case(write_case(dir, "cgs.toml", cgs)).nondimensional();
  const SphereWallParams ps = load_case(write_case(dir, "si.toml", si)).nondimensional();
  BOOST_REQUIRE(pc.U0.has_value());
  BOOST_REQUIRE(ps.U0.has_value());
  BOOST_TEST(*pc.U0 == -10.0 / 336.72825, tt::tolerance(1e-14));  // V_t by hand, round-off only
  BOOST_TEST(*ps.U0 == *pc.U0, tt::tolerance(1e-13));
  BOOST_TEST(pc.initial_velocity() == *pc.U0);
}

BOOST_AUTO_TEST_CASE(optional_keys) {
  TempDir dir;
  auto lines = cgs_lines();
  lines.push_back("camera_dt = 2e-3");
  lines.push_back("added_mass = \"milne-thomson\"");
  lines.push_back("bounces = 3");
  const DimensionalCase c = load_case(write_case(dir, "opt.toml", lines));
  BOOST_TEST(c.camera_dt == 2e-3);
  BOOST_TEST(int(c.added_mass) == int(AddedMassModel::milne_thomson));
  BOOST_TEST(c.bounces == 3);
  const SphereWallParams p = c.nondimensional();
  BOOST_TEST(p.bounces == 3);
  BOOST_TEST(int(p.added_mass.model) == int(AddedMassModel::milne_thomson));
}

// ---------------------------------------------------------------------------
// Bad input: InputError naming the file, the line (where there is one) and the key.

struct BadCase {
  const char* what;
  std::function<void(std::vector<std::string>&)> edit;
  std::vector<std::string> must_contain;  // besides the file name
};
std::ostream& operator<<(std::ostream& o, const BadCase& b) { return o << b.what; }

const std::vector<BadCase> bad_cases{
    {"unknown key", [](auto& l) { l.push_back("colour = \"red\""); }, {":12:", "colour", "unknown key"}},
    {"value out of range", [](auto& l) { l[10] = "e_dc  = 1.5"; }, {":11:", "e_dc", "1.5", "[0, 1]"}},
    {"negative viscosity", [](auto& l) { l[4] = "mu    = -0.1"; }, {":5:", "mu", "-0.1"}},
    {"missing key", [](auto& l) { l.erase(l.begin() + 4); }, {"missing", "'mu'"}},
    {"non-ASCII byte", [](auto& l) { l[0] = "# acier \xc3\xa9 dans l'huile"; }, {":1:9:", "0xc3"}},
    {"control character", [](auto& l) { l[2] = "rho_p = 7.8\x01"; }, {":3:12:", "0x1"}},
    {"malformed TOML", [](auto& l) { l[3] = "rho_f = = 0.935"; }, {":4:", "malformed"}},
    {"duplicate key", [](auto& l) { l.push_back("mu = 0.2"); }, {":12:", "mu"}},
    {"string for a number", [](auto& l) { l[5] = "d     = \"0.3\""; }, {":6:", "'d'", "number"}},
    {"unknown units", [](auto& l) { l[1] = "units = \"imperial\""; }, {":2:", "units", "imperial"}},
    {"CGS numbers labelled SI", [](auto& l) { l[1] = "units = \"SI\""; }, {":7:", "'g'", "981"}},
    {"sphere lighter than fluid", [](auto& l) { l[3] = "rho_f = 9.0"; }, {":3:", "rho_p", "rho_f"}},
    {"h_min above h0", [](auto& l) { l[9] = "h_min = 0.7"; }, {":10:", "h_min", "h0"}},
    {"h_min below 1e-10 a", [](auto& l) { l[9] = "h_min = 1e-12"; }, {":10:", "h_min", "1e-10"}},
    {"bounces not an integer", [](auto& l) { l.push_back("bounces = 1.5"); }, {":12:", "bounces", "integer"}},
    {"unknown added mass", [](auto& l) { l.push_back("added_mass = \"potential\""); }, {":12:", "added_mass", "potential"}},
};

BOOST_DATA_TEST_CASE(bad_case_files, bdata::make(bad_cases), bad) {
  TempDir dir;
  auto lines = cgs_lines();
  bad.edit(lines);
  const auto file = write_case(dir, "bad-case.toml", lines);
  try {
    (void)load_case(file);
    BOOST_ERROR("accepted: " << bad.what);
  } catch (const bouncekit::InputError& e) {
    const std::string msg = e.what();
    BOOST_TEST_MESSAGE(bad.what << ": " << msg);
    BOOST_TEST(msg.find(file.string()) != std::string::npos, "file name missing: " << msg);
    for (const auto& s : bad.must_contain) BOOST_TEST(msg.find(s) != std::string::npos, "'" << s << "' missing: " << msg);
  }
}

BOOST_AUTO_TEST_CASE(missing_file) {
  try {
    (void)load_case("/nonexistent/dir/case.toml");
    BOOST_ERROR("accepted a missing file");
  } catch (const bouncekit::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("/nonexistent/dir/case.toml") != std::string::npos);
  }
}
