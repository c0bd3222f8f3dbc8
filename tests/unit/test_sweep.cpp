// Parameter sweeps (reduced/sweep.hpp): the range syntax and the threaded
// runner, which must give exactly what serial runs give.
#define BOOST_TEST_MODULE sweep
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/sweep.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace bouncekit::reduced;

BOOST_AUTO_TEST_CASE(log_range) {
  const auto v = parse_range("10:1000:20log", "--St");
  BOOST_REQUIRE_EQUAL(v.size(), 20u);
  BOOST_TEST(v.front() == 10.0);  // both ends exactly as written (exp(log(10)) is not 10)
  BOOST_TEST(v.back() == 1000.0);
  // Log-uniform: every ratio is 100^(1/19). Each value is exp of a sum of
  // rounded logs: ~10 ulp, so 1e-14 relative.
  const double ratio = std::pow(100.0, 1.0 / 19.0);
  for (std::size_t i = 1; i < v.size(); ++i) BOOST_TEST(v[i] / v[i - 1] == ratio, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(lin_range) {
  const auto v = parse_range("0.1:0.9:5lin", "--x");
  BOOST_REQUIRE_EQUAL(v.size(), 5u);
  const double expected[] = {0.1, 0.3, 0.5, 0.7, 0.9};
  for (std::size_t i = 0; i < 5; ++i) BOOST_TEST(v[i] == expected[i], tt::tolerance(1e-15));
  BOOST_TEST(v.back() == 0.9);
}

BOOST_AUTO_TEST_CASE(lists_and_single_values) {
  BOOST_TEST(parse_range("1,2,5", "--St") == (std::vector<double>{1, 2, 5}), tt::per_element());
  BOOST_TEST(parse_range("58", "--St") == std::vector<double>{58}, tt::per_element());
  BOOST_TEST(parse_range("1e-3,2.5e-2", "--hmin") == (std::vector<double>{1e-3, 2.5e-2}), tt::per_element());
  const auto one = parse_range("7:7:1log", "--St");  // a one-point range is its lower end, exactly
  BOOST_TEST(one == std::vector<double>{7}, tt::per_element());
}

BOOST_DATA_TEST_CASE(bad_specs_rejected,
                     bdata::make({"", "10:1000", "10:1000:20", "10:1000:xlog", "10:1000:0log", "10:1000:2.5log",
                                  "0:10:5log", "-1:10:5log", "10:1:5log", "1,,2", "a,b", "1,nan", "inf", "10:1000:20log:3",
                                  "5x", "1:2:-3lin", "10:1000:2000000log", "30,100,"}),
                     spec) {
  try {
    (void)parse_range(spec, "--St");
    BOOST_ERROR("accepted '" << spec << "'");
  } catch (const bouncekit::InputError& e) {
    BOOST_TEST(std::string(e.what()).find("--St") != std::string::npos, e.what());  // names the flag
  }
}

namespace {
SphereWallParams base() {
  SphereWallParams p;
  p.St_t = 1.0;
  p.h_min = 1e-3;
  p.rho_ratio = 8.342;
  p.e_dc = 0.97;
  return p;
}
}  // namespace

// Threads change nothing: each run is deterministic and owns its solver, so
// the threaded sweep equals serial simulate() bit for bit, in St-major order.
BOOST_AUTO_TEST_CASE(threaded_equals_serial_bitwise) {
  const std::vector<double> St{10, 30, 100, 300, 1000}, hmin{1e-5, 1e-4, 1e-3, 1e-2};
  std::atomic<std::size_t> last{0};
  std::atomic<int> calls{0};
  const auto rows = run_sweep(St, hmin, base(), 2, [&](std::size_t d) {
    last = d;
    ++calls;
  });
  BOOST_REQUIRE_EQUAL(rows.size(), St.size() * hmin.size());
  BOOST_TEST(last.load() == rows.size());  // the last report is "all done"
  BOOST_TEST(calls.load() >= 1);
  const auto serial_jobs = run_sweep(St, hmin, base(), 1);
  for (std::size_t i = 0; i < St.size(); ++i)
    for (std::size_t j = 0; j < hmin.size(); ++j) {
      const SweepRow& r = rows[i * hmin.size() + j];
      BOOST_TEST_CONTEXT("St_t " << St[i] << ", h_min " << hmin[j]) {
        BOOST_TEST(r.St_t == St[i]);
        BOOST_TEST(r.h_min == hmin[j]);
        SphereWallParams p = base();
        p.St_t = St[i];
        p.h_min = hmin[j];
        const SphereWallResult s = simulate(p);
        const Bounce& b = s.bounces.front();
        // Bitwise: no tolerance.
        BOOST_TEST(r.bounce.eps == b.eps);
        BOOST_TEST(r.bounce.V_inf == b.V_inf);
        BOOST_TEST(r.bounce.V_impact == b.V_impact);
        BOOST_TEST(r.bounce.t_contact == b.t_contact);
        BOOST_TEST(r.bounce.St_star == b.St_star);
        BOOST_TEST(r.bounce.rebound == b.rebound);
        BOOST_TEST((std::isnan(r.bounce.h_apex) ? std::isnan(b.h_apex) : r.bounce.h_apex == b.h_apex));
        BOOST_TEST(r.at_rest == s.at_rest);
        BOOST_TEST(r.steps == s.steps);
        const SweepRow& q = serial_jobs[i * hmin.size() + j];
        BOOST_TEST(q.bounce.eps == r.bounce.eps);
        BOOST_TEST(q.steps == r.steps);
      }
    }
}

// Bad input anywhere in the grid fails before any run.
BOOST_AUTO_TEST_CASE(invalid_point_fails_fast) {
  BOOST_CHECK_THROW(run_sweep({10, 100}, {1e-3, 30.0}, base(), 2), bouncekit::InputError);  // h_min >= h0
  BOOST_CHECK_THROW(run_sweep({10, 0.0}, {1e-3}, base(), 2), bouncekit::InputError);        // St_t = 0
  SphereWallParams b = base();
  b.e_dc = 1.5;
  BOOST_CHECK_THROW(run_sweep({10}, {1e-3}, b, 1), bouncekit::InputError);
}

BOOST_AUTO_TEST_CASE(more_jobs_than_runs) {
  const auto rows = run_sweep({58}, {1e-3}, base(), 8);
  BOOST_REQUIRE_EQUAL(rows.size(), 1u);
  SphereWallParams p = base();
  p.St_t = 58;
  BOOST_TEST(rows[0].bounce.eps == simulate(p).bounces.front().eps);  // bitwise, as above
}
