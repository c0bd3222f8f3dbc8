// The particles' excess inertia (RigiditySettings::inertia): a free sphere
// 1e4 times denser than the fluid, moving at Re 850 with no gravity, must keep
// its speed (its drag changes it by ~1e-4 U per d/U at this density ratio).
// Discretising rho Du/Dt with the faces' blended density ("mixture") turns the
// rim's non-rigid fluid velocity into a net force on the body: measured, its
// speed grows by ~4% in 0.5 d/U on this grid (d/h 8), against -0.13% with the
// rigid excess inertia (the default).
#define BOOST_TEST_MODULE cfd_inertia
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "test_support.hpp"

using namespace bouncekit::cfd;
using bouncekit::test::TempDir;

namespace {
double speed_after_half_a_transit(const std::string& dlm) {
  TempDir dir;
  bouncekit::test::write_text(
      dir / "case.toml",
      "units = \"nondimensional\"\n[grid]\ngeometry = \"axisymmetric\"\n[grid.z]\n"
      "refined = {lo = 0.0, hi = 12.0, focus = 0.0, band = 10.0, fine = 0.125, coarse = 0.5, growth = 1.05}\n"
      "[grid.r]\nrefined = {lo = 0.0, hi = 5.0, focus = 0.0, band = 2.0, fine = 0.125, coarse = 0.5, growth = 1.05}\n"
      "[fluid]\ndensity = 1.0\nviscosity = 0.0011764705882352941\n"
      "[boundary.west]\nkind = \"wall\"\n[boundary.east]\nkind = \"wall\"\n"
      "[boundary.south]\nkind = \"symmetry_axis\"\n[boundary.north]\nkind = \"wall\"\n"
      "[time]\ndt = 0.025\nt_end = 0.5\n[[particle]]\nradius = 0.5\ndensity = 10000.0\nz = 7.5\n"
      "motion = \"free\"\nu = -1.0\n[simple]\nmax_outer = 20\n" + dlm);
  double u0 = 0, u = 0;
  RunOptions o;
  o.quiet = true;
  o.out = dir / "run";
  o.on_step = [&](const StepView& s) {
    if (s.state.step == 1) u0 = s.particles[0].u1;  // after the impulsive start
    u = s.particles[0].u1;
  };
  run_case(load_case(dir / "case.toml"), o);
  return u / u0;
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_heavy_free_sphere_keeps_its_speed) {
  const double rigid = speed_after_half_a_transit("");
  const double mixture = speed_after_half_a_transit("[dlm]\ninertia = \"mixture\"\n");
  BOOST_TEST_MESSAGE("U(0.5) / U(dt): rigid " << rigid << ", mixture " << mixture);
  // 0.5%: four times the measured rigid change (-0.13%), an eighth of the mixture's (+3.8%).
  BOOST_TEST(std::abs(rigid - 1) < 0.005);
  // The literal form is what this guards against: it must show (> 2%).
  BOOST_TEST(mixture - 1 > 0.02);
}
