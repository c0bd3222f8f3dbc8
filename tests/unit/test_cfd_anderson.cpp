// Anderson acceleration of the outer iterations (cfd/anderson.hpp), on fixed-
// point maps whose answer is known.
//
// 1. A linear map G(x) = x* + M (x - x*) with M diagonal and k distinct
//    eigenvalues: Anderson with depth m >= k is GMRES on (I - M) in exact
//    arithmetic (Walker & Ni 2011, Theorem 2.2), so it lands on x* after
//    k + 1 maps, where the plain iteration has only shrunk the slowest mode
//    by 0.99^(k + 1).
// 2. Every mixed iterate is an affine combination of maps: a sum that every
//    G(x) preserves (here sum u = 1 over the faces) is preserved by the mix.
// 3. Only the listed force faces are mixed; the others keep G's value.
#define BOOST_TEST_MODULE cfd_anderson
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numeric>

#include "bouncekit/cfd/anderson.hpp"
#include "bouncekit/error.hpp"

using namespace bouncekit;
using namespace bouncekit::cfd;

namespace {
Grid small_grid() { return Grid(make_axis(0.0, {{1.0, 6, 1.0}}), make_axis(0.0, {{1.0, 5, 1.0}}), Geometry::planar); }

// Applies G to every entry of a vector: x* + rate (x - x*), with one of three
// rates and a target that depends on the entry's index.
void apply(std::vector<double>& d, double offset) {
  static const double rates[3] = {0.99, 0.9, 0.5};
  for (std::size_t n = 0; n < d.size(); ++n) {
    const double target = offset + 0.01 * double(n);
    d[n] = target + rates[n % 3] * (d[n] - target);
  }
}
void G(FlowState& s) {
  apply(s.u.data(), 1.0);
  apply(s.v.data(), 2.0);
  apply(s.p.data(), 3.0);
  apply(s.fx.data(), 4.0);
  apply(s.fy.data(), 5.0);
}
double error(const FlowState& s) {
  double e = 0;
  auto one = [&](const std::vector<double>& d, double offset) {
    for (std::size_t n = 0; n < d.size(); ++n) e = std::max(e, std::abs(d[n] - offset - 0.01 * double(n)));
  };
  one(s.u.data(), 1.0);
  one(s.v.data(), 2.0);
  one(s.p.data(), 3.0);
  one(s.fx.data(), 4.0);
  one(s.fy.data(), 5.0);
  return e;
}
std::vector<std::size_t> all(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), std::size_t(0));
  return v;
}
}  // namespace

BOOST_AUTO_TEST_CASE(linear_map_with_three_rates_is_solved_in_four_maps) {
  const Grid g = small_grid();
  FlowState plain(g), mixed(g);
  AndersonMixer mixer(3, 1.0, 1.0, 1.0, all(mixed.fx.data().size()), all(mixed.fy.data().size()), mixed);
  for (int k = 0; k < 4; ++k) {
    G(plain);
    G(mixed);
    mixer.mix(mixed);
    BOOST_TEST_MESSAGE("map " << k + 1 << ": error plain " << error(plain) << ", mixed " << error(mixed));
  }
  const double e0 = 5.0 + 0.01 * double(mixed.fy.data().size());  // the start's error (x = 0)
  // Exact in 4 maps up to round-off: measured 1.1e-12 of e0 (by QR; the
  // normal equations gave 0.1 of e0); 1e-9 leaves room for dF's condition.
  BOOST_TEST(error(mixed) < 1e-9 * e0);
  // The plain iteration keeps 0.99^4 = 0.96 of the slowest modes' error.
  BOOST_TEST(error(plain) > 0.9 * 0.99 * 0.99 * 0.99 * 0.99 * 1.0);
}

BOOST_AUTO_TEST_CASE(an_affine_constraint_of_every_map_holds_for_the_mix) {
  const Grid g = small_grid();
  FlowState s(g);
  AndersonMixer mixer(2, 1.0, 1.0, 1.0, {}, {}, s);
  const double n = double(s.u.data().size());
  for (int k = 0; k < 6; ++k) {
    // G: a contraction followed by the projection onto sum u = 1.
    apply(s.u.data(), 0.0);
    for (std::size_t i = 0; i < s.u.data().size(); ++i) s.u.data()[i] += 0.3 * std::sin(double(i + k));
    const double sum = std::accumulate(s.u.data().begin(), s.u.data().end(), 0.0);
    for (double& x : s.u.data()) x += (1.0 - sum) / n;
    mixer.mix(s);
    // Round-off of sums of ~40 terms of order 1: 1e-12.
    BOOST_TEST(std::abs(std::accumulate(s.u.data().begin(), s.u.data().end(), 0.0) - 1.0) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(faces_not_listed_keep_the_maps_value) {
  const Grid g = small_grid();
  FlowState s(g);
  AndersonMixer mixer(3, 1.0, 1.0, 1.0, {0, 2}, {1}, s);
  for (int k = 0; k < 5; ++k) {
    G(s);
    const FlowState before = s;
    mixer.mix(s);
    for (std::size_t n = 0; n < s.fx.data().size(); ++n)
      if (n != 0 && n != 2) BOOST_TEST(s.fx.data()[n] == before.fx.data()[n]);
    for (std::size_t n = 0; n < s.fy.data().size(); ++n)
      if (n != 1) BOOST_TEST(s.fy.data()[n] == before.fy.data()[n]);
  }
}

BOOST_AUTO_TEST_CASE(bad_settings_are_input_errors) {
  const Grid g = small_grid();
  const FlowState s(g);
  BOOST_CHECK_THROW(AndersonMixer(0, 1.0, 1.0, 1.0, {}, {}, s), InputError);
  BOOST_CHECK_THROW(AndersonMixer(3, 0.0, 1.0, 1.0, {}, {}, s), InputError);
}
