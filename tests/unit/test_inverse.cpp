// Inverse estimates (reduced/inverse.hpp): roughness from a measured eps,
// and Monte-Carlo bands from uncertain inputs.
#define BOOST_TEST_MODULE inverse
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/inverse.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace bouncekit::reduced;

namespace {
SphereWallParams steel(double St) {
  SphereWallParams p;
  p.St_t = St;
  p.rho_ratio = 7.8 / 0.935;
  p.e_dc = 0.97;
  p.h_min = 1e-3;
  return p;
}
double eps_of(SphereWallParams p, double h) {
  p.h_min = h;
  return simulate(p).bounces.front().eps;
}
}  // namespace

// Round trip: h_min -> eps -> h_min. d eps/d ln h ~ e_dc/St (check roughness-log),
// so |eps - target| <= 1e-7 fixes ln h_min to ~1e-7 St/e_dc; with eps itself
// good to ~3e-7 (rtol 1e-10) the round trip closes to 1e-4 relative up to St 300.
BOOST_DATA_TEST_CASE(round_trip, bdata::make({30.0, 58.0, 301.0}) * bdata::make({1e-6, 1e-4, 1e-2}), St, h) {
  const auto p = steel(St);
  const double eps = eps_of(p, h);
  const RoughnessEstimate r = infer_roughness(p, eps);
  BOOST_TEST(r.h_min == h, tt::tolerance(1e-4));
  BOOST_TEST(std::abs(r.eps - eps) <= 1e-7);  // the stated eps tolerance
  BOOST_TEST(r.model_runs < 40);              // Brent, not bisection: ~15 runs
  BOOST_TEST(r.eps_smoothest < eps);
  BOOST_TEST(eps < r.eps_roughest);
}

// No h_min can give eps > e_dc (the fluid only removes momentum), nor eps above
// what the roughest sphere (0.1 a) reaches, nor below the smoothest (1e-10 a).
BOOST_AUTO_TEST_CASE(unreachable_targets_are_input_errors) {
  const auto p = steel(58);
  auto message = [&](double eps) {
    try {
      (void)infer_roughness(p, eps);
    } catch (const bouncekit::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  BOOST_TEST(message(0.99).find("exceeds e_dc") != std::string::npos, message(0.99));
  BOOST_TEST(message(0.969).find("roughest") != std::string::npos, message(0.969));
  BOOST_TEST(message(0.3).find("smoothest") != std::string::npos, message(0.3));
  BOOST_TEST(message(0.0).find("> 0") != std::string::npos, message(0.0));
  BOOST_TEST(message(NAN).find("finite") != std::string::npos, message(NAN));
}

BOOST_AUTO_TEST_CASE(parse_forms) {
  const auto u = parse_uncertainty("edc=0.97\xC2\xB1" "0.02,St=58+-5%,hmin=1e-4*[0.5,2],rho-ratio=[7,9]");
  BOOST_REQUIRE_EQUAL(u.size(), 4u);
  BOOST_TEST(int(u[0].kind) == int(Uncertain::Kind::normal));
  BOOST_TEST(u[0].a == 0.97);
  BOOST_TEST(u[0].b == 0.02);
  BOOST_TEST(u[1].b == 2.9, tt::tolerance(1e-14));  // 5% of 58, to round-off
  BOOST_TEST(int(u[2].kind) == int(Uncertain::Kind::log_uniform));
  BOOST_TEST(u[2].a == 0.5e-4, tt::tolerance(1e-14));
  BOOST_TEST(u[2].b == 2e-4, tt::tolerance(1e-14));
  BOOST_TEST(int(u[3].kind) == int(Uncertain::Kind::uniform));
  // Re-centring keeps the relative width (sweeps apply one spec at every grid point).
  const Uncertain r = u[2].recentred(1e-2);
  BOOST_TEST(r.a == 0.5e-2, tt::tolerance(1e-14));
  BOOST_TEST(r.b == 2e-2, tt::tolerance(1e-14));
}

BOOST_DATA_TEST_CASE(bad_specs, bdata::make({"", "edc", "edc=", "foo=1+-2", "edc=0.97+-0", "edc=0.97+-x",
                                             "hmin=1e-4*[2,0.5]", "hmin=1e-4*[0.5]", "St=[5,1]", "edc=[0.9,1],edc=[0.8,1]"}),
                     spec) {
  BOOST_CHECK_THROW((void)parse_uncertainty(spec), bouncekit::InputError);
}

// With only e_dc uncertain, eps is exactly proportional to e_dc, so the band is
// eps/e_dc times the quantiles of the normal: 0.97 -+ 1.96 s. The Monte-Carlo
// standard error of a 2.5% quantile is sqrt(p(1-p)/N)/pdf = 0.042 s at N = 4000;
// 4 standard errors. The truncation at e_dc <= 1 is 6 sd away (s = 0.005): negligible.
BOOST_AUTO_TEST_CASE(band_matches_closed_form) {
  auto p = steel(58);
  p.h_min = 1e-4;
  const double eps = eps_of(p, 1e-4), k = eps / 0.97, s = 0.005;
  const auto band = propagate(p, parse_uncertainty("edc=0.97+-0.005"), 4000, 11, 2);
  BOOST_TEST(std::abs(band.eps.lo - k * (0.97 - 1.96 * s)) <= 4 * 0.042 * s * k);
  BOOST_TEST(std::abs(band.eps.hi - k * (0.97 + 1.96 * s)) <= 4 * 0.042 * s * k);
  BOOST_TEST(std::abs(band.eps.sd - k * s) <= 4 * k * s / std::sqrt(2.0 * 4000));  // s.e. of an sd: s/sqrt(2N)
  // eps/e_dc does not depend on e_dc at all: its band has zero width, to round-off.
  BOOST_TEST(band.eps_over_edc.hi - band.eps_over_edc.lo <= 1e-12);
}

// Reproducible for a seed, whatever the thread count (samples are drawn first, from one generator).
BOOST_AUTO_TEST_CASE(band_is_reproducible) {
  const auto p = steel(100);
  const auto spec = parse_uncertainty("hmin=1e-3*[0.5,2]");
  const auto a = propagate(p, spec, 50, 3, 1);
  const auto b = propagate(p, spec, 50, 3, 2);
  BOOST_TEST(a.eps_samples == b.eps_samples, tt::per_element());
  const auto c = propagate(p, spec, 50, 4, 2);
  BOOST_TEST(c.eps_samples != a.eps_samples);
}
