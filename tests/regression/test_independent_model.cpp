// An independent implementation of the reduced sphere-wall model (paper eq
// 5.5 with Brenner's eq 5.6 and the added-mass fit eq 5.4), sharing no code
// with reduced/: GSL's explicit rk8pd (Dormand-Prince 8(9)) at 1e-12, lambda
// summed directly from the series in long double, contact and apex located
// by Newton iteration on single steps of the same Runge-Kutta method.
// bouncekit's simulate() must reproduce its eps and V_impact to 1e-4, and eps
// to 1e-7 absolute at its default rtol 1e-10 (issue 28).
//
// Nondimensional: dh/dt = U, dU/dt = -(1 + lambda(h) U) / (St_t (1 + C_M(h)/R)),
// from h0 = 20 at U0 = -1/lambda(h0); contact at h = h_min, U+ = -e_dc U-.
#define BOOST_TEST_MODULE independent_model
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bouncekit/reduced/sphere_wall.hpp"
#include "test_support.hpp"

using bouncekit::test::rel_err;

namespace own {

// Brenner's series, eq 5.6, with cosh(alpha) = 1 + gap (gap = h/a, surface to wall):
//   lambda = 4/3 sinh a sum_n n(n+1)/((2n-1)(2n+3)) [N_k / D_k - 1],  k = 2n + 1,
//   N_k = 2 sinh(k a) + k sinh(2a),  D_k = 4 sinh^2(k a/2) - k^2 sinh^2(a).
// Both are multiplied by E = e^{-k a} (no overflow at large k a):
//   N_k E = (1 - E)(1 + E) + k sinh(2a) E,     D_k E = (1 - E)^2 - k^2 sinh^2(a) E,
// and the bracket's "- 1" is taken analytically, (N_k - D_k) E = E (2 (1 - E) + k sinh 2a + k^2 sinh^2 a),
// so only D_k E cancels at small k a (by (k a)^2/12): long double's 64-bit
// mantissa keeps ~14 digits there for gaps >= 1e-5.
long double lambda(long double gap) {
  const long double sh = std::sqrt(gap * (2.0L + gap));  // sinh(alpha)
  const long double alpha = std::log1p(gap + sh);
  const long double sh2a = 2.0L * sh * (1.0L + gap);     // sinh(2 alpha)
  const long double shsq = sh * sh;
  const long double q = std::exp(-2.0L * alpha), one_minus_q = -std::expm1(-2.0L * alpha);
  long double sum = 0.0L, E = 0.0L, D = 0.0L;
  for (long n = 1;; ++n) {
    const long double k = 2.0L * n + 1.0L, ka = k * alpha;
    if (ka < 4.0L || n == 1) {
      E = std::exp(-ka);  // direct where 1 - E is small and must be exact
      D = -std::expm1(-ka);
    } else {
      D += E * one_minus_q;  // 1 - E q = (1 - E) + E (1 - q): a sum of positive terms
      E *= q;
    }
    const long double den = D * D - k * k * shsq * E;
    const long double bracket = E * (2.0L * D + k * sh2a + k * k * shsq) / den;
    const long double nn = n;
    const long double term = nn * (nn + 1.0L) / ((2.0L * nn - 1.0L) * (2.0L * nn + 3.0L)) * bracket;
    sum += term;
    // Past k a ~ 2 the terms fall geometrically with ratio ~ q: tail < term / (1 - q).
    if (ka > 2.0L && term < 1e-21L * sum * one_minus_q) break;
    if (n > 10'000'000) throw std::runtime_error("own Brenner series did not converge");
  }
  return 4.0L / 3.0L * sh * sum;
}

double added_mass_fit(double h) { return 0.5 * (1.0 + 1.591 / std::pow(1.917 + h, 3.887)); }  // eq 5.4

struct Model {
  double St_t, R, h_min, e_dc;
  long rhs_calls = 0;
};

int rhs(double, const double y[], double f[], void* params) {
  auto* m = static_cast<Model*>(params);
  ++m->rhs_calls;
  if (!(y[0] > 1e-12) || !std::isfinite(y[1])) return GSL_EBADFUNC;  // a trial stage through the wall
  const double lam = double(lambda(y[0]));
  f[0] = y[1];
  f[1] = -(1.0 + lam * y[1]) / (m->St_t * (1.0 + added_mass_fit(y[0]) / m->R));
  return GSL_SUCCESS;
}

struct Result {
  double V_inf = 0, V_impact = 0, t_contact = 0, t_apex = NAN, h_apex = NAN;
  bool at_rest = false;
  long steps = 0;
};

class Integrator {
 public:
  explicit Integrator(Model& m) : m_(m) {
    sys_ = {rhs, nullptr, 2, &m_};
    step_ = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
    // Tolerance per component: 1e-12 of |y| plus 1e-12 of h_min (gap) and of
    // h_min again for U (velocities near contact are of order h_min per unit time).
    const double scale_abs[2] = {m.h_min, m.h_min};
    control_ = gsl_odeiv2_control_scaled_new(kTol, kTol, 1.0, 0.0, scale_abs, 2);
    evolve_ = gsl_odeiv2_evolve_alloc(2);
    if (!step_ || !control_ || !evolve_) throw std::runtime_error("gsl_odeiv2 allocation failed");
  }
  ~Integrator() {
    gsl_odeiv2_evolve_free(evolve_);
    gsl_odeiv2_control_free(control_);
    gsl_odeiv2_step_free(step_);
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  void start(double t, double h, double U) {
    t_ = t, y_[0] = h, y_[1] = U;
    gsl_odeiv2_evolve_reset(evolve_);
    gsl_odeiv2_step_reset(step_);
  }
  // One adaptive step; a trial stage that leaves the domain halves the step.
  void step() {
    for (int tries = 0;; ++tries) {
      const int s = gsl_odeiv2_evolve_apply(evolve_, control_, step_, &sys_, &t_, 1e9, &dt_, y_);
      if (s == GSL_SUCCESS) break;
      if (s != GSL_EBADFUNC || tries > 60) throw std::runtime_error("gsl_odeiv2_evolve_apply failed: " + std::to_string(s));
      dt_ *= 0.5;
    }
    ++steps_;
    if (t_ > 1e7) throw std::runtime_error("own integrator: no event by t = 1e7");
  }
  // The state after one single Runge-Kutta step of size dt from (t0, y0).
  void single_step(double t0, const double y0[2], double dt, double out[2]) {
    double err[2];
    out[0] = y0[0], out[1] = y0[1];
    gsl_odeiv2_step_reset(step_);
    const int s = gsl_odeiv2_step_apply(step_, t0, dt, out, err, nullptr, nullptr, &sys_);
    if (s != GSL_SUCCESS) throw std::runtime_error("gsl_odeiv2_step_apply failed");
  }
  // Root of y[i] = target inside the last step (t_a, y_a) -> (t_, y_): Newton
  // on dt, with the derivative from the ODE (y[0]' = U, y[1]' = dU/dt),
  // safeguarded by bisection; each trial is one rk8pd step from t_a.
  void locate(double t_a, const double y_a[2], int i, double target) {
    double lo = 0.0, hi = t_ - t_a;
    double dt = hi * (y_a[i] - target) / (y_a[i] - y_[i]);  // linear guess
    double y[2] = {y_[0], y_[1]};
    for (int it = 0; it < 100; ++it) {
      single_step(t_a, y_a, dt, y);
      const double g = y[i] - target;
      if ((y_a[i] - target) * g > 0) lo = dt; else hi = dt;
      double f[2] = {0.0, 0.0};
      if (rhs(0.0, y, f, &m_) != GSL_SUCCESS) throw std::runtime_error("own integrator: root search left the domain");
      double next = dt - g / f[i];
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - dt) <= 1e-15 * std::abs(t_a + dt) || hi - lo <= 1e-15 * std::abs(t_a + dt);
      dt = next;
      if (done) break;
    }
    single_step(t_a, y_a, dt, y);
    t_ = t_a + dt, y_[0] = y[0], y_[1] = y[1];
  }

  double t() const { return t_; }
  double h() const { return y_[0]; }
  double U() const { return y_[1]; }
  long steps() const { return steps_; }

  static constexpr double kTol = 1e-12;

 private:
  Model& m_;
  gsl_odeiv2_system sys_{};
  gsl_odeiv2_step* step_ = nullptr;
  gsl_odeiv2_control* control_ = nullptr;
  gsl_odeiv2_evolve* evolve_ = nullptr;
  double t_ = 0, y_[2] = {0, 0}, dt_ = 1e-3;
  long steps_ = 0;
};

// Approach from h0 = 20, contact, and the rebound to its apex.
Result simulate(Model& m) {
  Result r;
  Integrator ode(m);
  const double U0 = -1.0 / double(lambda(20.0L));
  ode.start(0.0, 20.0, U0);
  r.V_inf = -U0;
  while (true) {
    const double t_a = ode.t(), y_a[2] = {ode.h(), ode.U()};
    ode.step();
    if (ode.h() <= m.h_min) {
      ode.locate(t_a, y_a, 0, m.h_min);
      break;
    }
    r.V_inf = std::max(r.V_inf, -ode.U());
  }
  r.t_contact = ode.t();
  r.V_impact = -ode.U();
  ode.start(r.t_contact, m.h_min, m.e_dc * r.V_impact);
  while (true) {
    const double t_a = ode.t(), y_a[2] = {ode.h(), ode.U()};
    ode.step();
    if (ode.U() <= 0.0) {
      ode.locate(t_a, y_a, 1, 0.0);
      break;
    }
  }
  r.t_apex = ode.t();
  r.h_apex = ode.h();
  r.at_rest = r.h_apex - m.h_min < m.h_min;  // the sphere cannot clear its own roughness
  r.steps = ode.steps();
  return r;
}

}  // namespace own

// GSL's default error handler aborts the process; statuses are checked instead.
struct GslErrorsAreStatuses {
  GslErrorsAreStatuses() { gsl_set_error_handler_off(); }
};
BOOST_TEST_GLOBAL_FIXTURE(GslErrorsAreStatuses);

BOOST_AUTO_TEST_SUITE(independent_model)

// The own series against the 40-digit reference, before anything relies on it.
BOOST_AUTO_TEST_CASE(own_lambda) {
  const auto csv = bouncekit::test::read_csv(std::string(BOUNCEKIT_TEST_DATA_DIR) + "/brenner1961_lambda_mp40.csv");
  int checked = 0;
  for (const auto& row : csv.rows) {
    const long double gap = std::stold(row[0]), ref = std::stold(row[1]);
    if (gap < 1e-5L) continue;  // the range the long-double form is designed for
    ++checked;
    const long double e = std::abs(own::lambda(gap) / ref - 1.0L);
    // 14 digits survive the (k alpha)^2/12 cancellation at gap 1e-5; 1e-13 also
    // covers the 20 printed reference digits.
    BOOST_TEST_CONTEXT("gap/a " << row[0]) BOOST_TEST(double(e) <= 1e-13);
  }
  BOOST_TEST(checked >= 13);
}

namespace {
struct Worst {
  double eps = 0, V_impact = 0, t_contact = 0, h_apex = 0;
};

void compare_grid(double R) {
  using bouncekit::reduced::SphereWallParams;
  Worst worst;
  int rests = 0;
  const auto t0 = std::chrono::steady_clock::now();
  long own_steps = 0, own_rhs = 0;
  for (double St : {10.0, 30.0, 100.0, 300.0, 1000.0}) {
    for (double h_min : {1e-5, 1e-4, 1e-3, 1e-2}) {
      BOOST_TEST_CONTEXT("St_t " << St << ", h_min " << h_min << ", R " << R) {
        SphereWallParams p;
        p.St_t = St;
        p.rho_ratio = R;
        p.h_min = h_min;
        p.e_dc = 0.97;
        const auto bk = bouncekit::reduced::simulate(p);
        BOOST_REQUIRE(!bk.bounces.empty());
        const auto& b = bk.bounces[0];

        own::Model m{St, R, h_min, 0.97};
        const own::Result o = own::simulate(m);
        own_steps += o.steps;
        own_rhs += m.rhs_calls;
        const double own_eps = o.at_rest ? 0.0 : m.e_dc * o.V_impact / o.V_inf;

        // Both classify the rebound the same way.
        BOOST_TEST(bk.at_rest == o.at_rest);
        BOOST_TEST(b.rebound == !o.at_rest);
        // Comparison tolerance (the issue's): 1e-4 relative. Both sides are far
        // more accurate (bouncekit ~2e-9, the error of its lambda table, see
        // test_brenner and tolerance_independence; this side ~1e-11), so 1e-4 is a loose ceiling.
        const double dV = rel_err(b.V_impact, o.V_impact);
        BOOST_TEST(dV <= 1e-4);
        worst.V_impact = std::max(worst.V_impact, dV);
        const double dt = rel_err(b.t_contact, o.t_contact);
        BOOST_TEST(dt <= 1e-4);
        worst.t_contact = std::max(worst.t_contact, dt);
        // V_inf: the start value is the maximum in this mode (released at the local
        // terminal velocity); same number from two lambda implementations.
        // (1e-14: the start has dU/dt = 0 only to round-off, which may lift |U| by an ulp or so.)
        BOOST_TEST(rel_err(o.V_inf, 1.0 / double(own::lambda(20.0L))) <= 1e-14);
        BOOST_TEST(rel_err(b.V_inf, o.V_inf) <= 1e-4);
        // The rebound apex from both sides (rise above h_min: it is ~1e-5 h_min for a
        // quasi-static rest, so compare the rise itself). Same 1e-4 ceiling.
        const double rise_bk = b.h_apex - h_min, rise_own = o.h_apex - h_min;
        const double dh = rel_err(rise_bk, rise_own);
        BOOST_TEST(dh <= 1e-4);
        worst.h_apex = std::max(worst.h_apex, dh);
        if (bk.at_rest) {
          ++rests;
          BOOST_TEST(b.eps == 0.0);
          // The film can only slow the sphere down to its drainage velocity 1/lambda(h_min):
          // inertia adds to it, never subtracts.
          const double drain = 1.0 / double(own::lambda(h_min));
          BOOST_TEST(b.V_impact > drain);
          // Rest is decided by the rebound: integrating eq 5.5 from contact to apex,
          // m dU = -dt - lambda dh, so m V_rebound = (t_apex - t_c) + int_{h_min}^{h_apex} lambda dh,
          // with m = St_t (1 + C_M/R) constant to 1e-5 over [h_min, 2 h_min]. The integral
          // by Simpson's rule on 200 intervals (lambda ~ 1/h varies by < 2x: error < 1e-9).
          const double m0 = St * (1.0 + own::added_mass_fit(h_min) / R);
          const int n = 200;
          const double dx = (b.h_apex - h_min) / n;
          double integral = 0.0;
          for (int i = 0; i <= n; ++i) {
            const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            integral += w * double(own::lambda(h_min + i * dx));
          }
          integral *= dx / 3.0;
          const double lhs = m0 * b.V_rebound, rhs = (b.t_apex - b.t_contact) + integral;
          // Tolerance 1e-4: the C_M variation (1e-5) and the apex's own error (measured above).
          BOOST_TEST(rel_err(lhs, rhs) <= 1e-4);
          BOOST_TEST_MESSAGE("at rest: St_t " << St << ", h_min " << h_min << ", R " << R << ": V_impact lambda(h_min) = "
                             << b.V_impact / drain << ", h_apex/h_min = " << b.h_apex / h_min
                             << ", impulse balance m V+ vs t_rise + int lambda dh: " << rel_err(lhs, rhs));
        } else {
          const double de = rel_err(b.eps, own_eps);
          BOOST_TEST(de <= 1e-4);
          // Issue 28's requirement on the fast integration (rtol 1e-10): eps within 1e-7 of this implementation.
          BOOST_TEST(std::abs(b.eps - own_eps) <= 1e-7);
          worst.eps = std::max(worst.eps, de);
        }
      }
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("independent model, R = " << R << ": max relative deviation eps " << worst.eps << ", V_impact "
                     << worst.V_impact << ", t_contact " << worst.t_contact << ", apex rise " << worst.h_apex << "; "
                     << rests << " of 20 runs at rest; own rk8pd " << own_steps << " steps, " << own_rhs
                     << " rhs calls; " << secs << " s");
}
}  // namespace

BOOST_AUTO_TEST_CASE(R1_5) { compare_grid(1.5); }
BOOST_AUTO_TEST_CASE(R3) { compare_grid(3.0); }
BOOST_AUTO_TEST_CASE(R8) { compare_grid(8.0); }

BOOST_AUTO_TEST_SUITE_END()
