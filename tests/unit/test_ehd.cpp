// Unit tests of the EHD collision model (reduced/ehd.hpp): the Boussinesq
// operator against the Hertz solution, the rigid film against its closed
// form, the analytic Jacobian, energy, threshold, trend and convergence.
// Coarse grids (n = 40..120) keep the suite at a few seconds in Release.
#define BOOST_TEST_MODULE ehd
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/ehd.hpp"

using namespace bouncekit::reduced;

namespace {
EhdParams params(double St, double eps, int n) {
  EhdParams p;
  p.St = St;
  p.epsilon = eps;
  p.grid.n = n;
  return p;
}
}  // namespace

// Hertz: p = sqrt(1 - r^2/a^2) on r < a gives, in model units (W = eps Int P s/(r+s) K ds),
// W/eps = pi^2 (2 a^2 - r^2)/(16 a) inside the contact (Johnson, Contact Mechanics, §3.4).
// The pressure's square-root edge limits the piecewise-linear quadrature to
// O(h^{3/2}) there; measured 0.2% at n = 160; tolerance 1%.
BOOST_AUTO_TEST_CASE(boussinesq_operator_matches_hertz) {
  const double a = 0.5;
  EhdOperator op(160, 30.0, 0.1);
  const auto& r = op.rho();
  std::vector<double> P(op.n(), 0.0);
  for (int i = 0; i < op.n(); ++i) P[i] = r[i] < a ? std::sqrt(1.0 - r[i] * r[i] / (a * a)) : 0.0;
  const auto W = op.deformation(P);
  double worst = 0.0;
  for (int i = 0; i < op.n() && r[i] < 0.8 * a; ++i) {
    const double exact = M_PI * M_PI * (2 * a * a - r[i] * r[i]) / (16 * a);
    worst = std::max(worst, std::abs(W[i] - exact) / exact);
  }
  BOOST_TEST_MESSAGE("Hertz deformation: max relative error " << worst);
  BOOST_TEST(worst < 1e-2);
  BOOST_TEST(op.asymmetry() < 0.01);  // A K symmetric before symmetrising up to quadrature error
}

// Quasi-steady rigid film: second-order grid error against the exact
// truncated-domain force; 0.13% at n = 160 (tolerance 0.2%), ratio ~4 on halving.
BOOST_AUTO_TEST_CASE(rigid_film_force_second_order) {
  EhdOperator coarse(80, 30.0, 0.02), fine(160, 30.0, 0.02);
  for (double X : {1.0, 0.01}) {
    const double exact = fine.rigid_force_exact_truncated(X, -1.0);
    const double ec = std::abs(coarse.rigid_force(X, -1.0) - exact) / exact;
    const double ef = std::abs(fine.rigid_force(X, -1.0) - exact) / exact;
    BOOST_TEST_MESSAGE("X = " << X << ": errors " << ec << ", " << ef << ", ratio " << ec / ef);
    BOOST_TEST(ef < 2e-3);
    BOOST_TEST(ec / ef > 3.0);
    BOOST_TEST(ec / ef < 5.0);
  }
}

// The analytic Jacobian only changes the Newton iteration, not the solution:
// e with it and with CVODE's difference quotients agree to the integration
// tolerance (rtol 1e-8; tolerance 1e-5 allows the global-error amplification).
BOOST_AUTO_TEST_CASE(analytic_jacobian_matches_difference_quotients) {
  EhdParams p = params(30, 1e-4, 40);
  p.rtol = 1e-8;
  const auto a = simulate_ehd(p);
  p.analytic_jacobian = false;
  const auto d = simulate_ehd(p);
  BOOST_TEST(a.returned);
  BOOST_TEST(std::abs(a.e - d.e) < 1e-5);
  BOOST_TEST(a.jac_evals > 0);
}

// Energy identity exact for the semi-discrete system: the residual is the
// time-integration error, measured 1-5 rtol; bound 20 rtol.
BOOST_AUTO_TEST_CASE(energy_balance_within_integration_tolerance) {
  for (double rtol : {1e-6, 1e-8}) {
    EhdParams p = params(30, 1e-4, 60);
    p.rtol = rtol;
    const auto r = simulate_ehd(p);
    BOOST_TEST(r.energy_error < 20 * rtol);
    // KE_in + E_el(0) = KE_out + D + E_el(end); E_el(0) is the quasi-steady film's at X = 1.
    const double balance = r.ke_in + r.trace.front().elastic - r.ke_out - r.dissipated - r.elastic_end;
    BOOST_TEST(std::abs(balance) < 20 * rtol * r.ke_in);
    BOOST_TEST(r.dissipated > 0.0);
  }
}

// Davis et al.: no return below a critical St (~10 for these eps); here 12.1
// at n = 80, so St = 8 must not return and St = 20 must.
BOOST_AUTO_TEST_CASE(threshold_brackets) {
  BOOST_TEST(!simulate_ehd(params(8, 1e-4, 60)).returned);
  const auto r = simulate_ehd(params(20, 1e-4, 60));
  BOOST_TEST(r.returned);
  BOOST_TEST(r.e > 0.0);
  BOOST_TEST(r.v_rebound_max >= r.e);
}

// e increases toward 1 with St.
BOOST_AUTO_TEST_CASE(restitution_increases_toward_one) {
  const double e1 = simulate_ehd(params(20, 1e-4, 60)).e, e2 = simulate_ehd(params(100, 1e-4, 60)).e,
               e3 = simulate_ehd(params(3000, 1e-4, 60)).e;
  BOOST_TEST_MESSAGE("e(20, 100, 3000) = " << e1 << ", " << e2 << ", " << e3);
  BOOST_TEST(e1 < e2);
  BOOST_TEST(e2 < e3);
  BOOST_TEST(e3 < 1.0);
  BOOST_TEST(e3 > 0.9);
}

// Mesh independence to 1% (measured 0.6% between n = 60 and 120 at St = 30).
BOOST_AUTO_TEST_CASE(mesh_independence) {
  const double e60 = simulate_ehd(params(30, 1e-4, 60)).e, e120 = simulate_ehd(params(30, 1e-4, 120)).e;
  BOOST_TEST(std::abs(e60 - e120) < 1e-2 * e120);
}

// Rigid sphere: stalls at X_f = exp(-St); ln X_f within 0.5% (grid force error).
BOOST_AUTO_TEST_CASE(rigid_sphere_stalls_at_exp_minus_St) {
  const auto r = simulate_ehd(params(3, 0.0, 160));
  BOOST_TEST(!r.returned);
  BOOST_TEST(std::abs(std::log(r.x_min) / -3.0 - 1.0) < 5e-3);
  BOOST_TEST(r.energy_error < 1e-4);
}

BOOST_AUTO_TEST_CASE(snapshots_are_consistent) {
  EhdParams p = params(30, 1e-4, 40);
  p.record_profiles = true;
  p.snapshots = 5;
  const auto r = simulate_ehd(p);
  BOOST_TEST(r.snapshots.size() == 5u);
  for (const auto& s : r.snapshots) {
    BOOST_TEST(s.h.size() == r.rho.size());
    for (std::size_t i = 0; i < s.h.size(); ++i) {
      BOOST_TEST(s.h[i] > 0.0);
      BOOST_TEST(std::abs(s.h[i] - (s.x + 0.5 * r.rho[i] * r.rho[i] + s.w[i])) < 1e-12 * (1 + s.h[i]));
    }
    BOOST_TEST(s.p.back() == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_an_input_error) {
  BOOST_CHECK_THROW(simulate_ehd(params(0.0, 1e-4, 40)), bouncekit::InputError);
  BOOST_CHECK_THROW(simulate_ehd(params(10, 2.0, 40)), bouncekit::InputError);
  BOOST_CHECK_THROW(simulate_ehd(params(10, 1e-4, 4)), bouncekit::InputError);
  EhdParams p = params(10, 1e-4, 40);
  p.rtol = 1.0;
  BOOST_CHECK_THROW(simulate_ehd(p), bouncekit::InputError);
}
