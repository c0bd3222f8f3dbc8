// The CVODE wrapper (reduced/cvode.hpp) on problems with exact solutions, and
// the sphere-wall model reduced to one by its verification switches
// (wall_drag = false: lambda = 1; gravity = 0; constant added mass).
#define BOOST_TEST_MODULE cvode
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/cvode.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "test_support.hpp"

namespace bdata = boost::unit_test::data;
using namespace bouncekit::reduced;
using bouncekit::test::rel_err;

namespace {
constexpr double kRtol = 1e-10;

Cvode decay(double y0 = 1.0) {
  const std::array<double, 1> y{y0};
  Cvode ode(1, [](double, const double* y, double* f) { f[0] = -y[0]; return 0; }, 0.0, y);
  const std::array<double, 1> atol{1e-14};
  ode.set_tolerances(kRtol, atol);
  ode.set_jacobian([](double, const double*, const double*, double* J) { J[0] = -1.0; return 0; });
  ode.set_max_steps(100000);
  return ode;
}
}  // namespace

// y' = -y, y(0) = 1: every internal step against e^{-t}, and the root of
// y - 0.5 (direction -1) at t = ln 2.
BOOST_AUTO_TEST_CASE(exponential_decay_and_root) {
  Cvode ode = decay();
  const std::array<int, 1> dir{-1};
  ode.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] - 0.5; return 0; }, dir);
  double worst = 0.0;
  int steps = 0;
  double t_prev = 0.0;  // the last step before the root: the interpolant is valid from there on
  Cvode::Status s = Cvode::Status::step;
  while ((s = ode.step(10.0)) == Cvode::Status::step) {
    worst = std::max(worst, rel_err(ode.y()[0], std::exp(-ode.t())));
    BOOST_REQUIRE(++steps < 10000);
    t_prev = ode.t();
  }
  BOOST_REQUIRE(s == Cvode::Status::root);
  BOOST_TEST(ode.root_info() == std::vector<int>{-1}, boost::test_tools::per_element());
  BOOST_TEST_MESSAGE("y' = -y, rtol 1e-10: max relative error over " << steps << " steps " << worst
                     << ", root error " << ode.t() - std::numbers::ln2);
  // Global error of BDF at rtol 1e-10 over ~60 steps: measured 8.5e-10;
  // 1e-8 (100 rtol) is the usual allowance for global versus local error.
  BOOST_TEST(worst <= 100 * kRtol);
  // The root: the state error (<= 100 rtol relative) divided by |y'| / y = 1.
  BOOST_TEST(std::abs(ode.t() - std::numbers::ln2) <= 100 * kRtol);
  BOOST_TEST(std::abs(ode.y()[0] - 0.5) <= 100 * kRtol);
  BOOST_TEST(steps > 3);  // it did take internal steps
  BOOST_TEST(ode.num_steps() >= long(steps));
  BOOST_TEST(ode.num_rhs_evals() >= ode.num_steps());

  // The interpolant inside the last step (CVODE allows [tcur - hu, tcur]): value and first derivative.
  std::array<double, 1> v{}, d{};
  const double tm = 0.5 * (t_prev + ode.t());
  ode.dky(tm, 0, v);
  ode.dky(tm, 1, d);
  BOOST_TEST_MESSAGE("interpolant at " << tm << ": value error " << rel_err(v[0], std::exp(-tm)) << ", slope error "
                                        << rel_err(d[0], -std::exp(-tm)));
  BOOST_TEST(rel_err(v[0], std::exp(-tm)) <= 100 * kRtol);  // same global-error allowance
  // The slope of the interpolant: here y' = -y, so its error is the value's
  // (measured 8.6e-10): the same 100 rtol allowance.
  BOOST_TEST(rel_err(d[0], -std::exp(-tm)) <= 100 * kRtol);
}

// After a jump and reinit the root fires again exactly once per crossing.
BOOST_AUTO_TEST_CASE(reinit_after_jump) {
  Cvode ode = decay();
  const std::array<int, 1> dir{-1};
  int calls_with_root = 0;
  ode.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] - 0.5; return 0; }, dir);
  std::vector<double> roots;
  while (roots.size() < 3) {
    const auto s = ode.step(100.0);
    BOOST_REQUIRE(ode.t() < 10.0);
    if (s != Cvode::Status::root) continue;
    ++calls_with_root;
    roots.push_back(ode.t());
    const std::array<double, 1> up{1.0};  // jump back to 1: next crossing ln 2 later
    ode.reinit(ode.t(), up);
    BOOST_TEST(ode.y()[0] == 1.0);
  }
  BOOST_TEST(calls_with_root == 3);
  for (std::size_t i = 0; i < roots.size(); ++i)
    // Each root carries its own error (<= 100 rtol), and they add up.
    BOOST_TEST(std::abs(roots[i] - double(i + 1) * std::numbers::ln2) <= double(i + 1) * 100 * kRtol);
}

// Direction filter: a decreasing y never triggers a +1 root; the stop time is hit exactly.
BOOST_AUTO_TEST_CASE(direction_filter_and_stop_time) {
  Cvode ode = decay();
  const std::array<int, 1> dir{+1};
  ode.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] - 0.5; return 0; }, dir);
  ode.set_stop_time(2.0);
  Cvode::Status s;
  int n = 0;
  while ((s = ode.step(5.0)) == Cvode::Status::step && ode.t() < 5.0) BOOST_REQUIRE(++n < 10000);
  BOOST_TEST(int(s) == int(Cvode::Status::stop_time));
  BOOST_TEST(ode.t() == 2.0);  // CVODE returns tstop exactly
  BOOST_TEST(rel_err(ode.y()[0], std::exp(-2.0)) <= 100 * kRtol);  // global-error allowance as above
}

// Harmonic oscillator y'' = -y with roots in both directions: sin t crosses 0
// downward at pi and upward at 2 pi; cos t crosses 0 downward at pi/2 and upward at 3 pi/2.
BOOST_AUTO_TEST_CASE(oscillator_roots_both_directions) {
  const std::array<double, 2> y0{0.0, 1.0};  // y = sin t, y' = cos t
  Cvode ode(2, [](double, const double* y, double* f) { f[0] = y[1]; f[1] = -y[0]; return 0; }, 0.0, y0);
  const std::array<double, 2> atol{1e-14, 1e-14};
  ode.set_tolerances(kRtol, atol);
  const std::array<int, 2> dir{0, 0};
  ode.set_roots(2, [](double, const double* y, double* g) { g[0] = y[0]; g[1] = y[1]; return 0; }, dir);
  std::vector<std::pair<double, std::vector<int>>> found;
  while (ode.t() < 6.5) {
    if (ode.step(6.5) == Cvode::Status::root) found.emplace_back(ode.t(), ode.root_info());
  }
  const double pi = std::numbers::pi;
  const std::vector<std::pair<double, std::vector<int>>> expected{
      {pi / 2, {0, -1}}, {pi, {-1, 0}}, {3 * pi / 2, {0, 1}}, {2 * pi, {1, 0}}};
  BOOST_REQUIRE_EQUAL(found.size(), expected.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < found.size(); ++i) worst = std::max(worst, std::abs(found[i].first - expected[i].first));
  BOOST_TEST_MESSAGE("oscillator, rtol 1e-10: max root time error " << worst);
  for (std::size_t i = 0; i < found.size(); ++i) {
    BOOST_TEST_CONTEXT("root " << i) {
      // The global-error allowance 100 rtol again (measured 2.9e-10 over 2 pi).
      BOOST_TEST(std::abs(found[i].first - expected[i].first) <= 100 * kRtol);
      BOOST_TEST(found[i].second == expected[i].second, boost::test_tools::per_element());
    }
  }
}

BOOST_AUTO_TEST_CASE(fatal_rhs_failure_throws) {
  const std::array<double, 1> y{1.0};
  Cvode ode(1, [](double t, const double*, double* f) { f[0] = -1.0; return t > 0.1 ? -1 : 0; }, 0.0, y);
  const std::array<double, 1> atol{1e-12};
  ode.set_tolerances(1e-8, atol);
  bool thrown = false;
  try {
    for (int i = 0; i < 100000; ++i) ode.step(10.0);
  } catch (const bouncekit::NumericalError& e) {
    thrown = true;
    BOOST_TEST(std::string(e.what()).find("CVode") != std::string::npos);  // names the call
  }
  BOOST_TEST(thrown);
}

BOOST_AUTO_TEST_CASE(wrong_sizes_throw) {
  const std::array<double, 2> y{1.0, 2.0};
  auto rhs = [](double, const double*, double* f) { f[0] = 0; return 0; };
  BOOST_CHECK_THROW(Cvode(1, rhs, 0.0, y), bouncekit::NumericalError);
  Cvode ok(1, rhs, 0.0, std::span<const double>(y.data(), 1));
  BOOST_CHECK_THROW(ok.set_tolerances(1e-8, y), bouncekit::NumericalError);
}

BOOST_AUTO_TEST_CASE(move_keeps_the_integrator) {
  Cvode a = decay();
  for (int i = 0; i < 5; ++i) a.step(1.0);
  const double t = a.t();
  Cvode b(std::move(a));
  BOOST_TEST(b.t() == t);
  b.step(1.0);
  BOOST_TEST(b.t() > t);
  BOOST_TEST(rel_err(b.y()[0], std::exp(-b.t())) <= 100 * kRtol);
}

// ---------------------------------------------------------------------------
// The model in closed form. With lambda = 1, no gravity and C_M = 1/2:
//   dU/dt = -U / tau,  tau = St_t (1 + 0.5/R)
//   U = U0 e^{-t/tau},  h = h0 + U0 tau (1 - e^{-t/tau}),
//   t_c = -tau ln(1 - (h0 - h_min)/(|U0| tau)).

struct ClosedCase {
  double St_t, R, U0, h_min;
};
std::ostream& operator<<(std::ostream& o, const ClosedCase& c) {
  return o << "St_t " << c.St_t << " R " << c.R << " U0 " << c.U0 << " h_min " << c.h_min;
}

BOOST_DATA_TEST_CASE(closed_form_approach,
                     bdata::make(std::vector<ClosedCase>{{10, 2, -2, 1}, {3, 8.342, -10, 1e-3}, {100, 1.5, -0.5, 0.1}}),
                     c) {
  SphereWallParams p;
  p.St_t = c.St_t;
  p.rho_ratio = c.R;
  p.h_min = c.h_min;
  p.e_dc = 0.8;
  p.h0 = 20.0;
  p.U0 = c.U0;
  p.wall_drag = false;
  p.gravity = 0.0;
  p.added_mass.model = AddedMassModel::constant;
  p.rtol = kRtol;
  p.record_trajectory = true;

  const double tau = c.St_t * (1.0 + 0.5 / c.R), V0 = -c.U0;
  BOOST_REQUIRE(V0 * tau > p.h0 - p.h_min);  // the case does reach contact
  const double tc = -tau * std::log1p(-(p.h0 - p.h_min) / (V0 * tau));
  const double Vc = V0 * std::exp(-tc / tau);

  const SphereWallResult r = simulate(p);
  BOOST_REQUIRE_EQUAL(r.bounces.size(), 1u);
  const Bounce& b = r.bounces[0];

  double worst_h = 0.0, worst_dh = 0.0, worst_U = 0.0, worst_a = 0.0;
  int compared = 0;
  for (const auto& q : r.trajectory) {
    if (q.U > 0.0) break;  // the jump at contact: the rest is the rebound
    const double e = std::exp(-q.t / tau);
    const double h = p.h0 + c.U0 * tau * (1.0 - e);
    worst_h = std::max(worst_h, rel_err(q.h, h));
    worst_dh = std::max(worst_dh, std::abs(q.h - h) / p.h0);
    worst_U = std::max(worst_U, rel_err(q.U, c.U0 * e));
    worst_a = std::max(worst_a, rel_err(q.dUdt, -q.U / tau));
    ++compared;
  }
  BOOST_TEST_MESSAGE(c << ": " << compared << " points, max error h " << worst_dh << " h0 (" << worst_h
                       << " relative), U " << worst_U
                       << "; t_c error " << rel_err(b.t_contact, tc) << ", V_impact error " << rel_err(b.V_impact, Vc));
  BOOST_TEST(compared > 10);
  // Each local error is held to rtol |y| (rtol 1e-10); the global error is
  // their accumulation: the usual allowance 100 rtol (measured <= 2.6e-9 for U).
  // For h the local errors scale with |h| <= h0 while h itself falls to h_min,
  // so the bound is 100 rtol h0 absolute (measured <= 1e-9 h0), not relative.
  BOOST_TEST(worst_dh <= 100 * kRtol);
  BOOST_TEST(worst_U <= 100 * kRtol);
  // The recorded acceleration is the right-hand side itself: round-off only.
  BOOST_TEST(worst_a <= 1e-14);
  // Contact time: the h error (<= 1e-8 h) divided by |U| (>= 0.2 of |U0| here) is <= 1e-8 t_c.
  BOOST_TEST(rel_err(b.t_contact, tc) <= 100 * kRtol);
  BOOST_TEST(rel_err(b.V_impact, Vc) <= 100 * kRtol);
  // |U| only falls, so the maximum is the start value itself, exactly.
  BOOST_TEST(b.V_inf == V0);
  // The jump and the derived numbers, to round-off.
  BOOST_TEST(b.V_rebound == p.e_dc * b.V_impact, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(b.eps == b.V_rebound / V0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(b.St == c.St_t * V0, boost::test_tools::tolerance(1e-15));
  // Bookkeeping: without gravity there is no apex, one contact event only.
  BOOST_TEST(b.rebound);
  BOOST_TEST(!r.at_rest);
  BOOST_TEST(std::isnan(b.h_apex));
  BOOST_REQUIRE_EQUAL(r.events.size(), 1u);
  BOOST_TEST(int(r.events[0].kind) == int(Event::Kind::contact));
  BOOST_TEST(r.events[0].t == b.t_contact);
  // The state restarts at h_min exactly with U+ = e_dc V_impact.
  const auto jump = std::find_if(r.trajectory.begin(), r.trajectory.end(), [](const auto& q) { return q.U > 0; });
  BOOST_REQUIRE(jump != r.trajectory.end());
  BOOST_TEST(jump->h == p.h_min);
  BOOST_TEST(jump->U == b.V_rebound);
  BOOST_TEST(jump->t == b.t_contact);
}
