// Restitution measures of a sampled trajectory (reduced/bounce_measures.hpp)
// against trajectories whose measures are known exactly: a ballistic bounce
// (parabolas: the local quadratics are exact), the reduced model's own
// trajectory (eps, V_inf and the apex located as roots by CVODE, e_dt from its
// dense output), and that trajectory seen by a 1 kHz camera with noise.
#define BOOST_TEST_MODULE bounce_measures
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <iomanip>
#include <random>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/bounce_measures.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"

namespace bdata = boost::unit_test::data;
using namespace bouncekit::reduced;

namespace {

struct Samples {
  std::vector<double> t, gap, u;
};

// A ball in vacuum: released from rest at h0, U+ = -e U- at h = h_min.
struct Ballistic {
  double g = 9.81, h0 = 0.01, h_min = 1e-6, e = 0.8;
  double t1() const { return std::sqrt(2 * (h0 - h_min) / g); }  // first contact
  double V() const { return g * t1(); }
  double Uplus() const { return e * V(); }
  double t_apex() const { return t1() + Uplus() / g; }
  double h_apex() const { return h_min + Uplus() * Uplus() / (2 * g); }
  double t2() const { return t1() + 2 * Uplus() / g; }  // second contact
  void at(double t, double& h, double& u) const {
    if (t <= t1()) {
      h = h0 - 0.5 * g * t * t;
      u = -g * t;
    } else {
      const double s = t - t1();
      h = h_min + Uplus() * s - 0.5 * g * s * s;
      u = Uplus() - g * s;
    }
  }
  Samples sample(double dt, double t_end, double offset) const {
    Samples out;
    for (double t = offset; t <= t_end; t += dt) {
      double h, u;
      at(t, h, u);
      out.t.push_back(t);
      out.gap.push_back(h);
      out.u.push_back(u);
    }
    return out;
  }
};

BounceMeasureSettings settings(double a, double h_min, double e_dc, double camera_dt) {
  BounceMeasureSettings s;
  s.radius = a;
  s.h_min = h_min;
  s.e_dc = e_dc;
  s.camera_dt = camera_dt;
  return s;
}

void check_contains(const Estimate& e, double truth, const char* what) {
  BOOST_TEST_INFO(std::setprecision(15) << what << ": " << e.value << " in [" << e.lo << ", " << e.hi << "], truth " << truth);
  BOOST_TEST(e.contains(truth));
}

}  // namespace

// A parabola is fitted exactly by the quadratic, so every measure that does
// not touch the contact is exact to round-off and its interval is that
// narrow; eps (the contact) is bracketed between the last approach sample's
// speed and the first rebound sample's: with samples every 0.1 ms at ~0.44
// m/s the bracket spans g dt / V ~ 0.2%.
BOOST_AUTO_TEST_CASE(ballistic_bounce_is_measured_exactly_away_from_the_contact) {
  const Ballistic b;
  const Samples s = b.sample(1e-4, b.t2() + 0.01, 3.3e-5);  // the contact between two samples
  BounceMeasureSettings st = settings(0.003, b.h_min, 0.8, 1e-3);
  const BounceAnalysis r = measure_bounces(s.t, s.gap, {}, st);
  BOOST_TEST_REQUIRE(r.bounces.size() >= 2u);
  const BounceMeasures& m = r.bounces[0];
  BOOST_TEST(!m.contact_sampled);
  check_contains(m.t_contact, b.t1(), "t_c");
  check_contains(m.V_inf, b.V(), "V_inf");
  check_contains(m.eps, b.e, "eps");
  const double e_dt = (b.Uplus() - b.g * 1e-3) / (b.V() - b.g * 1e-3);
  check_contains(m.e_dt, e_dt, "e_dt");
  check_contains(m.h_apex, b.h_apex(), "h_apex");
  check_contains(m.t_apex, b.t_apex(), "t_apex");
  // e_out: U where the gap passes 0.1 a = 0.3 mm, over V.
  const double U_out = std::sqrt(b.Uplus() * b.Uplus() - 2 * b.g * (0.1 * 0.003 - b.h_min));
  check_contains(m.e_out, U_out / b.V(), "e_out");
  // Widths: exact fits leave only the contact's bracket (0.2%, above) and
  // the t_c interval (the branches meet to round-off).
  BOOST_TEST(m.eps.hi - m.eps.lo < 3e-3);
  BOOST_TEST(m.h_apex.hi - m.h_apex.lo < 1e-9 * b.h_apex());
  BOOST_TEST(m.e_out.hi - m.e_out.lo < 3e-3);  // divided by V_inf, whose interval is the contact's bracket
}

namespace {

// The reduced model (eq 5.5) in dimensional form, with its trajectory.
struct ModelRun {
  DimensionalCase c;
  SphereWallResult r;
  double T = 0, a = 0, V = 0;  // time, length and velocity scales
};

// Steel in oil (the paper's §5.3 sphere, verify/cases/reduced-steel-oil.toml)
// released from rest 0.45 cm above the wall: V_inf ~ 25 cm/s, St ~ 60.
ModelRun steel_in_oil(int bounces) {
  ModelRun m;
  DimensionalCase& c = m.c;
  c.units = Units::CGS;
  c.rho_p = 7.8, c.rho_f = 0.935, c.mu = 0.1, c.d = 0.3, c.g = 981, c.h0 = 0.45, c.U0 = 0;
  c.h_min = 1.2e-4, c.e_dc = 0.97, c.camera_dt = 1e-3, c.bounces = bounces;
  SphereWallParams p = c.nondimensional();
  p.record_trajectory = true;
  m.r = simulate(p);
  m.T = c.time_scale(), m.a = c.radius(), m.V = c.terminal_velocity();
  return m;
}

// Every recorded step, dimensional; at a contact the model records the state
// before and after the jump at the same t: the sample keeps the one before.
Samples dense(const ModelRun& m) {
  Samples s;
  for (const TrajectoryPoint& q : m.r.trajectory) {
    const double t = q.t * m.T;
    if (!s.t.empty() && !(t > s.t.back())) continue;
    s.t.push_back(t);
    s.gap.push_back(q.h * m.a);
    s.u.push_back(q.U * m.V);
  }
  return s;
}

// gap and U at t by cubic Hermite interpolation between recorded steps (U
// and dU/dt are the slopes), on the side of a jump that t lies on.
void model_at(const ModelRun& m, double t, double& h, double& U) {
  const auto& tr = m.r.trajectory;
  const double tn = t / m.T;
  auto it = std::lower_bound(tr.begin(), tr.end(), tn, [](const TrajectoryPoint& p, double v) { return p.t < v; });
  BOOST_REQUIRE(it != tr.begin() && it != tr.end());
  const TrajectoryPoint& b = *it;
  const TrajectoryPoint& a = *(it - 1);
  const double dt = b.t - a.t, s = (tn - a.t) / dt;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  h = (h00 * a.h + h10 * dt * a.U + h01 * b.h + h11 * dt * b.U) * m.a;
  U = (h00 * a.U + h10 * dt * a.dUdt + h01 * b.U + h11 * dt * b.dUdt) * m.V;
}

// e_out of the model: U where the gap first passes 0.1 a after contact k (the
// rebound decelerates, so that is the largest U beyond it), over V_inf.
double model_e_out(const ModelRun& m, std::size_t k) {
  const Bounce& b = m.r.bounces[k];
  double lo = b.t_contact * m.T * (1 + 1e-12), hi = b.t_apex * m.T, h, U;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    model_at(m, mid, h, U);
    (h < 0.1 * m.a ? lo : hi) = mid;
  }
  model_at(m, hi, h, U);
  return U / (b.V_inf * m.V);
}

void check_model_bounce(const BounceMeasures& got, const ModelRun& m, std::size_t k) {
  const Bounce& b = m.r.bounces[k];
  BOOST_TEST_CONTEXT("bounce " << k + 1) {
    check_contains(got.t_contact, b.t_contact * m.T, "t_c");
    check_contains(got.V_inf, b.V_inf * m.V, "V_inf");
    check_contains(got.V_impact, b.V_impact * m.V, "V_impact");
    check_contains(got.eps, b.eps, "eps");
    check_contains(got.e_dt, b.e_camera, "e_dt");
    check_contains(got.e_out, model_e_out(m, k), "e_out");
    check_contains(got.h_apex, b.h_apex * m.a, "h_apex");
    check_contains(got.t_apex, b.t_apex * m.T, "t_apex");
  }
}

void print(const BounceAnalysis& r) {
  for (const auto& m : r.bounces)
    BOOST_TEST_MESSAGE("bounce " << m.index << std::setprecision(7) << ": t_c " << m.t_contact.value << " ["
                                 << m.t_contact.lo << ", " << m.t_contact.hi << "] V_inf " << m.V_inf.value << " +-"
                                 << m.V_inf.half_width() << " V_imp " << m.V_impact.value << " +-"
                                 << m.V_impact.half_width() << " eps " << m.eps.value << " [" << m.eps.lo << ", "
                                 << m.eps.hi << "] e_dt " << m.e_dt.value << " +-" << m.e_dt.half_width() << " e_out "
                                 << m.e_out.value << " +-" << m.e_out.half_width() << " apex " << m.h_apex.value
                                 << " +-" << m.h_apex.half_width() << " at " << m.t_apex.value << " +-"
                                 << m.t_apex.half_width() << " | " << m.note);
  BOOST_TEST_MESSAGE("sigma_gap " << r.sigma_gap << " sigma_u " << r.sigma_u);
}

}  // namespace

// The model's own steps (dense near the contact, as a solver's output):
// every measure within its interval, and eps, whose bracket closes on the
// sampled contact (the step that lands on h_min), to 1e-6.
BOOST_AUTO_TEST_CASE(reduced_model_trajectory_reproduces_the_model_measures) {
  const ModelRun m = steel_in_oil(3);
  const Samples s = dense(m);
  for (bool with_u : {true, false}) {
    BOOST_TEST_CONTEXT((with_u ? "with U samples" : "gap only")) {
      const BounceAnalysis r =
          measure_bounces(s.t, s.gap, with_u ? std::span<const double>(s.u) : std::span<const double>{},
                          settings(m.a, m.c.h_min, m.c.e_dc, m.c.camera_dt));
      print(r);
      BOOST_TEST_REQUIRE(r.bounces.size() >= 2u);
      for (std::size_t k = 0; k < 2; ++k) check_model_bounce(r.bounces[k], m, k);
      if (with_u) {
        // The bracket of eps closes to what the samples leave open: U falls
        // from e_dc V_impact at the jump to U at the model's first step after
        // it, which bounds eps from below; beside that only the scatter of
        // the two bracketing samples (k sigma_u each) and V_inf's interval.
        const Bounce& b = m.r.bounces[0];
        const auto after = std::upper_bound(s.t.begin(), s.t.end(), b.t_contact * m.T);
        const double u_first = s.u[std::size_t(after - s.t.begin())], V = b.V_inf * m.V;
        const double open = (m.c.e_dc * b.V_impact * m.V - u_first) / V;
        const double scatter = 2 * (r.coverage * r.sigma_u / V + r.bounces[0].V_inf.half_width() / V);
        BOOST_TEST(r.bounces[0].eps.hi - r.bounces[0].eps.lo <= open + scatter);
        BOOST_TEST(open < 3e-4);  // the model steps finely after the jump
      }
    }
  }
}

namespace {
Samples camera(const ModelRun& m, unsigned seed, double frame_dt, double sigma) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const double phase = std::uniform_real_distribution<double>(0, frame_dt)(rng);
  Samples s;
  for (double t = phase; t < m.r.t_final * m.T; t += frame_dt) {
    double h, U;
    model_at(m, t, h, U);
    s.t.push_back(t);
    s.gap.push_back(h + noise(rng));
  }
  return s;
}
}  // namespace

// Not a test: how often each interval holds the truth over many camera seeds
// (run with --run_test=camera_coverage_study; docs/assess.md quotes it).
BOOST_AUTO_TEST_CASE(camera_coverage_study, *boost::unit_test::disabled()) {
  const ModelRun m = steel_in_oil(3);
  const char* names[] = {"t_c", "V_inf", "V_impact", "eps", "e_dt", "e_out", "h_apex", "t_apex"};
  std::vector<int> held(8, 0), total(8, 0);
  std::vector<std::vector<double>> width(8), error(8);
  const int seeds = 500;
  for (int seed = 1000; seed < 1000 + seeds; ++seed) {
    const Samples s = camera(m, unsigned(seed), 1e-3, 5e-4);
    const BounceAnalysis r = measure_bounces(s.t, s.gap, {}, settings(m.a, m.c.h_min, m.c.e_dc, m.c.camera_dt));
    for (std::size_t k = 0; k < 2 && k < r.bounces.size(); ++k) {
      const BounceMeasures& g = r.bounces[k];
      const Bounce& b = m.r.bounces[k];
      const Estimate* e[] = {&g.t_contact, &g.V_inf, &g.V_impact, &g.eps, &g.e_dt, &g.e_out, &g.h_apex, &g.t_apex};
      const double truth[] = {b.t_contact * m.T, b.V_inf * m.V, b.V_impact * m.V, b.eps, b.e_camera,
                              model_e_out(m, k), b.h_apex * m.a, b.t_apex * m.T};
      for (int q = 0; q < 8; ++q) {
        ++total[q];
        held[q] += e[q]->contains(truth[q]);
        width[q].push_back(e[q]->half_width() / std::abs(truth[q]));
        error[q].push_back(std::abs(e[q]->value - truth[q]) / std::abs(truth[q]));
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  for (int q = 0; q < 8; ++q)
    BOOST_TEST_MESSAGE(names[q] << ": held " << held[q] << "/" << total[q] << ", median half-width "
                                << median(width[q]) << ", median |error| " << median(error[q]) << " (relative)");
}

// A camera at 1 kHz (Gondret et al. filmed at 500 frames/s; §5.3 reads the
// velocity 1 ms from the contact) sees the same run as positions only, with
// tracking noise of 5 um (1/50 of the 0.25 mm a frame moves at 25 cm/s; a
// sub-pixel centroid on a ~20 um pixel): every measure of the first two
// bounces within its stated interval, for three seeds (the frame phase and
// the noise). The intervals are asked for at k = 3: at the default k = 2 each
// holds the truth 95-100% of the time (camera_coverage_study, 500 seeds), so
// 16 measures at k = 2 would all hold for a seed only about half the time.
BOOST_DATA_TEST_CASE(camera_frames_with_noise_give_the_measures_within_their_intervals, bdata::make({1, 2, 3}), seed) {
  const ModelRun m = steel_in_oil(3);
  const Samples s = camera(m, unsigned(seed), 1e-3, 5e-4);  // cm
  BounceMeasureSettings st = settings(m.a, m.c.h_min, m.c.e_dc, m.c.camera_dt);
  st.coverage = 3;
  const BounceAnalysis r = measure_bounces(s.t, s.gap, {}, st);
  print(r);
  BOOST_TEST_REQUIRE(r.bounces.size() >= 2u);
  for (std::size_t k = 0; k < 2; ++k) check_model_bounce(r.bounces[k], m, k);
  // What a 1 kHz camera resolves here (half-widths at k = 3, relative; the
  // study's medians at k = 2 are 5.5% V_inf, 6.6% e_dt, 7.6% e_out): the
  // measures away from the contact to within 15%, eps only to its bracket.
  const BounceMeasures& b = r.bounces[0];
  BOOST_TEST(b.V_inf.half_width() / b.V_inf.value < 0.15);
  BOOST_TEST(b.e_dt.half_width() / b.e_dt.value < 0.15);
  BOOST_TEST(b.e_out.half_width() / b.e_out.value < 0.15);
  BOOST_TEST(b.h_apex.half_width() / b.h_apex.value < 0.01);
}

// Bad records are refused with a message that says what is wrong.
BOOST_AUTO_TEST_CASE(records_that_cannot_be_judged_are_refused) {
  const Ballistic b;
  const BounceMeasureSettings st = settings(0.003, b.h_min, 0.8, 1e-3);
  auto refused = [&](const Samples& s, const std::string& says) {
    try {
      measure_bounces(s.t, s.gap, {}, st);
    } catch (const bouncekit::InputError& e) {
      BOOST_TEST_INFO(e.what());
      BOOST_TEST(std::string(e.what()).find(says) != std::string::npos);
      return;
    }
    BOOST_ERROR("not refused: expected '" << says << "'");
  };
  Samples s = b.sample(1e-4, b.t2() + 0.01, 3.3e-5);
  Samples back = s;
  back.t[100] = back.t[98];
  refused(back, "time must increase strictly: sample 101");
  Samples far = s;
  for (double& g : far.gap) g += 0.01;  // 1 cm above: never within 0.1 a = 0.3 mm
  refused(far, "the gap never approaches the wall");
  refused(b.sample(12e-3, b.t2() + 0.01, 3.3e-5), "too few samples");
  Samples nan = s;
  nan.gap[7] = NAN;
  refused(nan, "sample 8 is not finite");
}

// A solver that knows its contacts gives them, and they are used as given.
BOOST_AUTO_TEST_CASE(known_contacts_are_used_as_given) {
  const Ballistic b;
  const Samples s = b.sample(1e-4, b.t2() + 0.01, 3.3e-5);
  BounceMeasureSettings st = settings(0.003, b.h_min, 0.8, 1e-3);
  st.contacts = {{b.t1(), -b.V(), b.Uplus()}};
  const BounceAnalysis r = measure_bounces(s.t, s.gap, {}, st);
  const BounceMeasures& m = r.bounces[0];
  BOOST_TEST(m.contact_known);
  BOOST_TEST(m.t_contact.value == b.t1());
  BOOST_TEST(m.eps.value == b.e, boost::test_tools::tolerance(1e-12));  // V_inf = V_impact = V: exact
  BOOST_TEST(m.eps.hi - m.eps.lo < 1e-10);  // round-off of the fits carried to the contact
  BOOST_TEST(!r.bounces[1].contact_known);
}
