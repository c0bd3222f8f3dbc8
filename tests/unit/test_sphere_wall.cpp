// The sphere-wall model (reduced/sphere_wall.hpp): event bookkeeping over
// several bounces, the no-rebound regime, and parameter validation.
#define BOOST_TEST_MODULE sphere_wall
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "test_support.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace bouncekit::reduced;
using bouncekit::test::rel_err;

namespace {
SphereWallParams params(double St_t, double R, double h_min, double e_dc, int bounces = 1) {
  SphereWallParams p;
  p.St_t = St_t;
  p.rho_ratio = R;
  p.h_min = h_min;
  p.e_dc = e_dc;
  p.bounces = bounces;
  return p;
}
double lambda(double h) { return brenner(h).lambda; }
const char* name(Event::Kind k) {
  return k == Event::Kind::contact ? "contact" : k == Event::Kind::apex ? "apex" : "peak";
}
}  // namespace

// Three bounces at St_t 58 (the paper's Fig. 12 case, h_min 1e-3).
BOOST_AUTO_TEST_CASE(three_bounces_event_sequence) {
  const SphereWallParams p = params(58, 8.342, 1e-3, 0.97, 3);
  const SphereWallResult r = simulate(p);

  std::vector<std::string> kinds;
  std::vector<Event> contacts, apexes, peaks;
  for (const auto& e : r.events) {
    if (e.kind == Event::Kind::contact) contacts.push_back(e), kinds.push_back("contact");
    else if (e.kind == Event::Kind::apex) apexes.push_back(e), kinds.push_back("apex");
    else peaks.push_back(e);
  }
  // Exactly one contact per approach, no re-trigger right after the re-init.
  const std::vector<std::string> expected{"contact", "apex", "contact", "apex", "contact", "apex"};
  BOOST_TEST(kinds == expected, tt::per_element());

  for (std::size_t i = 1; i < r.events.size(); ++i)
    BOOST_TEST_CONTEXT("event " << i << " (" << name(r.events[i].kind) << ")")
      BOOST_TEST(r.events[i].t > r.events[i - 1].t);

  BOOST_REQUIRE_EQUAL(r.bounces.size(), 3u);
  BOOST_REQUIRE_EQUAL(contacts.size(), 3u);
  BOOST_REQUIRE_EQUAL(apexes.size(), 3u);
  BOOST_TEST(!r.at_rest);
  for (std::size_t i = 0; i < 3; ++i) {
    BOOST_TEST_CONTEXT("bounce " << i + 1) {
      const Bounce& b = r.bounces[i];
      // CVODE locates a root in t to ~100 u (|t| + |step|) <= 1e-11 here
      // (t < 120); times |U| < 1 that is the bound on |h - h_min| (measured <= 2e-13).
      BOOST_TEST(std::abs(contacts[i].h - p.h_min) <= 1e-11);
      // At the apex U = 0 to the same time resolution times |dU/dt| ~ 1/St_t.
      BOOST_TEST(std::abs(apexes[i].U) <= 1e-12);
      BOOST_TEST(b.t_contact == contacts[i].t);
      BOOST_TEST(b.V_impact == -contacts[i].U);
      BOOST_TEST(b.t_apex == apexes[i].t);
      BOOST_TEST(b.h_apex == apexes[i].h);
      BOOST_TEST(b.t_apex > b.t_contact);
      BOOST_TEST(b.rebound);
      // The jump and the derived numbers are plain products: round-off.
      BOOST_TEST(b.V_rebound == p.e_dc * b.V_impact, tt::tolerance(1e-15));
      BOOST_TEST(b.eps == b.V_rebound / b.V_inf, tt::tolerance(1e-15));
      BOOST_TEST(b.eps_over_edc == b.eps / p.e_dc, tt::tolerance(1e-15));
      BOOST_TEST(b.St == p.St_t * b.V_inf, tt::tolerance(1e-15));
      BOOST_TEST(b.St_star == p.St_t * (1 + 0.5 / p.rho_ratio) * b.V_inf, tt::tolerance(1e-15));
      BOOST_TEST(b.V_impact < b.V_inf);  // the film always slows the approach
      if (i > 0) {
        // Each rebound is lower, slower and less elastic than the one before.
        BOOST_TEST(b.h_apex < r.bounces[i - 1].h_apex);
        BOOST_TEST(b.V_inf < r.bounces[i - 1].V_inf);
        BOOST_TEST(b.eps < r.bounces[i - 1].eps);
        BOOST_TEST(b.t_contact > r.bounces[i - 1].t_apex);
      }
    }
  }
  // First approach: released at the local terminal velocity, |U| only falls,
  // so V_inf is the start value 1/lambda(h0). Tolerance: the table's error
  // (<= 2e-9, test_brenner) can nudge |U| above it, by far less than 1e-8.
  BOOST_TEST(rel_err(r.bounces[0].V_inf, 1.0 / lambda(p.h0)) <= 1e-8);
  // Later approaches start at rest: V_inf is the located maximum of |U|,
  // where dU/dt = 0, i.e. U = -1/lambda(h). One peak per later approach.
  BOOST_REQUIRE_EQUAL(peaks.size(), 2u);
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    BOOST_TEST_CONTEXT("peak " << i + 1) {
      BOOST_TEST(peaks[i].t > apexes[i].t);
      BOOST_TEST(peaks[i].t < contacts[i + 1].t);
      BOOST_TEST(r.bounces[i + 1].V_inf == -peaks[i].U);
      // Residual of dU/dt = 0 with the series lambda: the table error
      // (2e-9 relative) dominates the root location; measured 5e-10.
      BOOST_TEST(std::abs(1.0 + lambda(peaks[i].h) * peaks[i].U) <= 1e-8);
      // The peak is below the apex it fell from, so V_inf < 1/lambda(h_apex).
      BOOST_TEST(r.bounces[i + 1].V_inf < 1.0 / lambda(apexes[i].h));
    }
  }
}

// Regression (was a bug): a camera interval longer than the time to the next
// contact re-armed the camera deadline at every contact, so the run went on
// until the sphere rested and reported at_rest = true while its only bounce
// rebounded. at_rest must describe the last reported bounce.
BOOST_AUTO_TEST_CASE(camera_window_does_not_leak_later_rest) {
  SphereWallParams p = params(58, 8.342, 1e-3, 0.97, 1);
  p.camera_dt = 70.0;  // a/V_t; the second contact comes ~66 after the first
  const SphereWallResult r = simulate(p);
  BOOST_TEST(r.at_rest == !r.bounces.back().rebound);  // "the last approach ended at rest"
}

// A camera window does not change the bounce it looks at.
BOOST_AUTO_TEST_CASE(camera_window_keeps_first_bounce) {
  SphereWallParams p = params(58, 8.342, 1e-3, 0.97, 1);
  const Bounce plain = simulate(p).bounces.at(0);
  for (double dt : {1.0, 70.0}) {
    p.camera_dt = dt;
    const SphereWallResult r = simulate(p);
    BOOST_TEST_CONTEXT("camera_dt " << dt) {
      BOOST_REQUIRE_EQUAL(r.bounces.size(), 1u);  // the bounces asked for, no more
      BOOST_TEST(r.bounces[0].rebound);
      // The same first approach; only CVODE's step sequence may differ (the
      // run's time limit differs): the integration error, 1e-6 (tolerance_independence).
      BOOST_TEST(rel_err(r.bounces[0].eps, plain.eps) <= 1e-6);
      BOOST_TEST(rel_err(r.bounces[0].t_contact, plain.t_contact) <= 1e-6);
    }
  }
  // Where the window fits in the recorded trajectory, e_camera is finite and below e_dc.
  p.camera_dt = 1.0;
  const Bounce b = simulate(p).bounces.at(0);
  BOOST_TEST(std::isfinite(b.e_camera));
  BOOST_TEST(b.e_camera > 0.0);
  BOOST_TEST(b.e_camera < p.e_dc);
}

// A run asked for many bounces stops once the sphere comes to rest.
BOOST_AUTO_TEST_CASE(stops_at_rest_before_all_bounces) {
  const SphereWallParams p = params(58, 8.342, 1e-3, 0.97, 20);
  const SphereWallResult r = simulate(p);
  BOOST_TEST(r.at_rest);
  BOOST_REQUIRE(!r.bounces.empty());
  BOOST_TEST(r.bounces.size() < 20u);
  for (std::size_t i = 0; i + 1 < r.bounces.size(); ++i) BOOST_TEST(r.bounces[i].rebound);
  const Bounce& last = r.bounces.back();
  BOOST_TEST(!last.rebound);
  BOOST_TEST(last.eps == 0.0);
  BOOST_TEST(last.eps_over_edc == 0.0);
  // The rest criterion of the header: the apex stays within h_min of contact.
  BOOST_TEST(last.h_apex - p.h_min < p.h_min);
  std::size_t contacts = 0;
  for (const auto& e : r.events) contacts += e.kind == Event::Kind::contact;
  BOOST_TEST(contacts == r.bounces.size());
}

// St_t = 5 at h_min = 1e-4: the film drains quasi-statically and the rebound
// dies inside the roughness.
BOOST_AUTO_TEST_CASE(no_rebound_at_low_stokes) {
  const SphereWallParams p = params(5, 8.342, 1e-4, 0.97);
  const SphereWallResult r = simulate(p);
  BOOST_REQUIRE_EQUAL(r.bounces.size(), 1u);
  const Bounce& b = r.bounces[0];
  BOOST_TEST(b.eps == 0.0);  // exactly: the model's definition of rest
  BOOST_TEST(b.eps_over_edc == 0.0);
  BOOST_TEST(!b.rebound);
  BOOST_TEST(r.at_rest);
  BOOST_TEST(b.h_apex - p.h_min < p.h_min);
  // Drainage velocity: U = -1/lambda(h) plus the inertial lag. With
  // m = St_t (1 + C_M(h)/R), m dU/dt = -(1 + lambda U) gives to first order
  // V lambda - 1 = m |lambda'| / lambda^3 (~ m h_min = 5e-4 here).
  const double h = p.h_min, lam = lambda(h);
  const double dlam = (lambda(h * (1 + 1e-5)) - lambda(h * (1 - 1e-5))) / (2e-5 * h);
  const double m = p.St_t * (1 + p.added_mass.value(h) / p.rho_ratio);
  const double lag = m * std::abs(dlam) / (lam * lam * lam);
  BOOST_TEST_MESSAGE("St_t 5, h_min 1e-4: V_impact lambda(h_min) - 1 = " << b.V_impact * lam - 1
                                                                       << ", first-order lag " << lag);
  // "Within a few %": the lag itself is 5e-4, so 1% is a generous bound.
  BOOST_TEST(std::abs(b.V_impact * lam - 1.0) <= 0.01);
  // Sharper: the first-order lag to 5% (the neglected terms are O(m h) = 5e-4
  // relative to it, plus the integration error ~1e-8 / 5e-4).
  BOOST_TEST(rel_err(b.V_impact * lam - 1.0, lag) <= 0.05);
}

// The quasi-static lag down to tiny roughness: V lambda(h_min) - 1 = m |lambda'|/lambda^3
// (~ m h_min) at St_t 5 for h_min 1e-4 .. 1e-7. The lag is 5e-4 .. 5e-7 of V, so this
// holds the near-wall velocity to ~1e-9 relative: a test of the velocity tolerance.
// Tolerance 1%: the neglected O(m h_min) relative terms (1.6e-3 at 1e-4, measured) plus
// the integration error (<= 1e-9 of V, i.e. 0.2% of the smallest lag).
BOOST_DATA_TEST_CASE(quasi_static_lag_small_roughness, bdata::make({1e-4, 1e-5, 1e-6, 1e-7}), h) {
  const SphereWallParams p = params(5, 8.342, h, 0.97);
  const SphereWallResult r = simulate(p);
  const Bounce& b = r.bounces.at(0);
  BOOST_TEST(r.at_rest);
  const double lam = lambda(h);
  const double dlam = (lambda(h * (1 + 1e-5)) - lambda(h * (1 - 1e-5))) / (2e-5 * h);  // FD error ~1e-10 relative
  const double m = p.St_t * (1 + p.added_mass.value(h) / p.rho_ratio);
  const double lag = m * std::abs(dlam) / (lam * lam * lam);
  BOOST_TEST(rel_err(b.V_impact * lam - 1.0, lag) <= 0.01);
}

// Released from rest (U0 = 0) the approach has one maximum of |U|, located
// once: the quasi-static drainage after it must not produce more peak roots.
BOOST_DATA_TEST_CASE(one_peak_per_approach_from_rest,
                     bdata::make({1.0, 5.0, 58.0}) * bdata::make({1e-3, 1e-6, 1e-8, kMinContactGap}), St, h) {
  SphereWallParams p = params(St, 8.342, h, 0.97, 2);
  p.U0 = 0.0;
  const SphereWallResult r = simulate(p);
  int peaks = 0;
  double peak_U = 0.0;
  for (const auto& e : r.events) {
    if (e.kind == Event::Kind::contact) break;
    if (e.kind == Event::Kind::peak) ++peaks, peak_U = e.U;
  }
  BOOST_TEST(peaks == 1);
  BOOST_TEST(r.bounces.at(0).V_inf == -peak_U);  // V_inf is that located maximum
  // Every approach (at most the two asked for) has at most one peak.
  int per_approach = 0;
  for (const auto& e : r.events) {
    if (e.kind == Event::Kind::peak) BOOST_TEST(++per_approach <= 1);
    if (e.kind == Event::Kind::contact) per_approach = 0;
  }
}

// The rest rule of the header, at its threshold: a rebound whose apex rises
// less than h_min above contact is "at rest" (eps = 0), otherwise it counts.
// St_t 9.5 .. 11 at h_min 1e-4, R 3 straddles the threshold (rise/h_min from
// ~0 to ~3), including rises between 0.5 and 1 h_min.
BOOST_AUTO_TEST_CASE(rest_rule_at_threshold) {
  int rests = 0, rebounds = 0, near = 0;
  for (int i = 0; i <= 12; ++i) {
    const double St = 9.5 + 0.125 * i;
    const SphereWallParams p = params(St, 3.0, 1e-4, 0.97);
    const SphereWallResult r = simulate(p);
    const Bounce& b = r.bounces.at(0);
    const double rise = (b.h_apex - p.h_min) / p.h_min;
    BOOST_TEST_CONTEXT("St_t " << St << ", rise " << rise << " h_min") {
      BOOST_TEST(r.at_rest == (rise < 1.0));
      BOOST_TEST(b.rebound == !r.at_rest);
      if (r.at_rest) BOOST_TEST(b.eps == 0.0);
      else BOOST_TEST(b.eps == p.e_dc * b.V_impact / b.V_inf, tt::tolerance(1e-15));
      BOOST_TEST(rise > 0.0);  // it always lifts off a little (e_dc > 0)
    }
    rests += r.at_rest;
    rebounds += !r.at_rest;
    near += rise >= 0.5 && rise < 1.0;
  }
  // The scan does straddle the threshold (otherwise the test above proves little).
  BOOST_REQUIRE(rests >= 2);
  BOOST_REQUIRE(rebounds >= 2);
  BOOST_REQUIRE(near >= 1);
}

BOOST_DATA_TEST_CASE(dead_stop_without_dry_restitution, bdata::make({5.0, 58.0, 1000.0}), St) {
  const SphereWallParams p = params(St, 8.342, 1e-3, 0.0, 3);
  const SphereWallResult r = simulate(p);
  BOOST_REQUIRE_EQUAL(r.bounces.size(), 1u);
  BOOST_TEST(r.at_rest);
  BOOST_TEST(!r.bounces[0].rebound);
  BOOST_TEST(r.bounces[0].eps == 0.0);
  BOOST_TEST(r.bounces[0].V_rebound == 0.0);
  BOOST_TEST(r.bounces[0].V_impact > 0.0);
  BOOST_REQUIRE_EQUAL(r.events.size(), 1u);
  BOOST_TEST(int(r.events[0].kind) == int(Event::Kind::contact));
}

// The right-hand side shared with the tests, against eq 5.5 written out.
BOOST_DATA_TEST_CASE(acceleration_is_eq_5_5, bdata::make({1e-4, 0.01, 0.5, 7.0, 20.0}) * bdata::make({-1.0, -1e-3, 0.3}),
                     h, U) {
  SphereWallParams p = params(58, 8.342, 1e-5, 0.97);
  const double expected = -(1.0 + lambda(h) * U) / (p.St_t * (1.0 + p.added_mass.value(h) / p.rho_ratio));
  // The table's lambda (<= 2e-9 relative, test_brenner) enters through lambda U:
  // bound 2e-9 |lambda U| / (1 + lambda U) is below 1e-6 relative for these points.
  BOOST_TEST(std::abs(sphere_wall_acceleration(p, h, U) - expected) <= 1e-6 * std::abs(expected) + 1e-15);
  p.wall_drag = false;
  p.gravity = 0.25;
  const double plain = -(0.25 + U) / (p.St_t * (1.0 + p.added_mass.value(h) / p.rho_ratio));
  BOOST_TEST(sphere_wall_acceleration(p, h, U) == plain, tt::tolerance(1e-15));
}

// ---------------------------------------------------------------------------
// Validation: every out-of-range parameter is an InputError naming it.
struct Bad {
  const char* what;
  const char* key;  // a word the message must contain
  void (*apply)(SphereWallParams&);
};
std::ostream& operator<<(std::ostream& o, const Bad& b) { return o << b.what; }

BOOST_DATA_TEST_CASE(validate_rejects,
                     bdata::make(std::vector<Bad>{
                         {"St 0", "St", [](SphereWallParams& p) { p.St_t = 0; }},
                         {"St -1", "St", [](SphereWallParams& p) { p.St_t = -1; }},
                         {"St nan", "St", [](SphereWallParams& p) { p.St_t = NAN; }},
                         {"St inf", "St", [](SphereWallParams& p) { p.St_t = INFINITY; }},
                         {"R 1", "rho-ratio", [](SphereWallParams& p) { p.rho_ratio = 1.0; }},
                         {"R 0.5", "rho-ratio", [](SphereWallParams& p) { p.rho_ratio = 0.5; }},
                         {"h_min 0", "hmin", [](SphereWallParams& p) { p.h_min = 0; }},
                         {"h_min -1", "hmin", [](SphereWallParams& p) { p.h_min = -1; }},
                         {"h_min = h0", "hmin", [](SphereWallParams& p) { p.h_min = p.h0; }},
                         {"h_min 30", "hmin", [](SphereWallParams& p) { p.h_min = 30; }},
                         {"h_min nan", "hmin", [](SphereWallParams& p) { p.h_min = NAN; }},
                         {"h_min below floor", "hmin", [](SphereWallParams& p) { p.h_min = 0.5 * kMinContactGap; }},
                         {"e_dc 1.5", "edc", [](SphereWallParams& p) { p.e_dc = 1.5; }},
                         {"e_dc -0.1", "edc", [](SphereWallParams& p) { p.e_dc = -0.1; }},
                         {"h0 0", "h0", [](SphereWallParams& p) { p.h0 = 0; }},
                         {"bounces 0", "bounces", [](SphereWallParams& p) { p.bounces = 0; }},
                         {"U0 nan", "U0", [](SphereWallParams& p) { p.U0 = NAN; }},
                         {"rtol 1e-2", "rtol", [](SphereWallParams& p) { p.rtol = 1e-2; }},
                         {"camera_dt 0", "camera", [](SphereWallParams& p) { p.camera_dt = 0; }},
                         {"gravity -1", "gravity", [](SphereWallParams& p) { p.gravity = -1; }},
                     }),
                     bad) {
  SphereWallParams p = params(58, 8.342, 1e-3, 0.97);
  BOOST_REQUIRE_NO_THROW(p.validate());
  bad.apply(p);
  try {
    p.validate();
    BOOST_ERROR("accepted " << bad.what);
  } catch (const bouncekit::InputError& e) {
    BOOST_TEST(std::string(e.what()).find(bad.key) != std::string::npos, "message: " << e.what());
  }
  BOOST_CHECK_THROW(simulate(p), bouncekit::InputError);  // simulate validates too
}

BOOST_AUTO_TEST_CASE(validate_accepts_range_ends) {
  SphereWallParams p = params(58, 8.342, kMinContactGap, 0.0);
  BOOST_CHECK_NO_THROW(p.validate());  // the smallest roughness, a dead stop
  p.h_min = std::nextafter(p.h0, 0.0);
  p.e_dc = 1.0;
  BOOST_CHECK_NO_THROW(p.validate());  // just below h0, perfectly elastic
}
