// `bouncekit assess` on other codes' files (verify/assess.hpp): bouncekit's own
// CFD bounce read as an external CSV (verify/examples/assess/bouncekit-cfd/),
// the same bounce in waLBerla's result layout, sub-sampled and camera-like
// versions of it, and the reader's refusals.
//
// What the CFD reports is measure_bounces on its own step-by-step series with
// its contact log (contacts.csv: the time and the velocities before and after
// each jump), which is how bouncekit cfd reports its bounces; assess sees only
// the samples and must hold those values within the intervals it states.
#define BOOST_TEST_MODULE assess
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <iomanip>
#include <map>
#include <numbers>
#include <random>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/verify/assess.hpp"
#include "test_support.hpp"

namespace bdata = boost::unit_test::data;
namespace fs = std::filesystem;
using namespace bouncekit;
using namespace bouncekit::verify;
using bouncekit::test::TempDir;

namespace {

const fs::path kExamples = fs::path(BOUNCEKIT_SOURCE_DIR) / "verify/examples/assess";
const fs::path kCfdCsv = kExamples / "bouncekit-cfd/timeseries.csv";
const fs::path kCase = kExamples / "sphere-wall-bounce.toml";

struct Series {
  std::vector<double> t, gap, u;
  std::vector<reduced::ContactRecord> contacts;
};

Series cfd_series() {
  Series s;
  const auto csv = test::read_csv(kCfdCsv);
  std::size_t it = 0, ig = 0, iu = 0;
  for (std::size_t k = 0; k < csv.header.size(); ++k) {
    if (csv.header[k] == "t") it = k;
    if (csv.header[k] == "p1_gap") ig = k;
    if (csv.header[k] == "p1_u") iu = k;
  }
  for (const auto& r : csv.rows) {
    s.t.push_back(std::stod(r[it]));
    s.gap.push_back(std::stod(r[ig]));
    s.u.push_back(std::stod(r[iu]));
  }
  const auto contacts = test::read_csv(kExamples / "bouncekit-cfd/contacts.csv");
  for (const auto& r : contacts.rows)  // t_start, w_pre, w_jump: columns 3, 6, 7 (a wall below: w = U)
    s.contacts.push_back({std::stod(r[2]), std::stod(r[5]), std::stod(r[6])});
  return s;
}

reduced::BounceMeasureSettings case_settings() {
  const reduced::DimensionalCase c = reduced::load_case(kCase);
  reduced::BounceMeasureSettings st;
  st.radius = c.radius();
  st.h_min = c.h_min;
  st.e_dc = c.e_dc;
  st.camera_dt = c.camera_dt;
  return st;
}

// The CFD's own report: its series at every step with its contact log.
reduced::BounceAnalysis cfd_report() {
  const Series s = cfd_series();
  reduced::BounceMeasureSettings st = case_settings();
  st.contacts = s.contacts;
  return reduced::measure_bounces(s.t, s.gap, s.u, st);
}

void write_csv(const fs::path& f, const Series& s, std::size_t stride, bool with_u) {
  std::ostringstream o;
  o << std::setprecision(17) << "# every " << stride << "th row of " << kCfdCsv.string() << "\nt,gap" << (with_u ? ",u" : "")
    << "\n";
  for (std::size_t i = 0; i < s.t.size(); i += stride) {
    o << s.t[i] << "," << s.gap[i];
    if (with_u) o << "," << s.u[i];
    o << "\n";
  }
  test::write_text(f, o.str());
}

AssessOptions options(const fs::path& trajectory, const std::string& columns) {
  AssessOptions o;
  o.trajectory = trajectory;
  o.case_file = kCase;
  o.format.columns = columns;
  return o;
}

void check_contains(const reduced::Estimate& e, double truth, const std::string& what) {
  BOOST_TEST_INFO(std::setprecision(10) << what << ": " << e.value << " in [" << e.lo << ", " << e.hi << "], CFD "
                                        << truth);
  BOOST_TEST(e.contains(truth));
}

// eps, e_dt and e_out of the first two bounces (the second's apex lies past
// the record's end) within the intervals assess states.
void check_against_cfd(const reduced::BounceAnalysis& got, const reduced::BounceAnalysis& cfd) {
  BOOST_TEST_REQUIRE(got.bounces.size() == cfd.bounces.size());
  for (std::size_t k = 0; k < cfd.bounces.size(); ++k) {
    BOOST_TEST_CONTEXT("bounce " << k + 1) {
      const auto &g = got.bounces[k], &c = cfd.bounces[k];
      check_contains(g.t_contact, c.t_contact.value, "t_c");
      check_contains(g.V_inf, c.V_inf.value, "V_inf");
      check_contains(g.eps, c.eps.value, "eps");
      check_contains(g.e_dt, c.e_dt.value, "e_dt");
      check_contains(g.e_out, c.e_out.value, "e_out");
    }
  }
}

}  // namespace

// The CFD's report itself, against the simplest reading of its output: eps
// is the jump over the fastest sampled approach speed. The report smooths the
// samples (their step-to-step scatter is ~1e-3 cm/s), so the raw reading lies
// within the report's interval, not on its value.
BOOST_AUTO_TEST_CASE(the_cfd_report_is_the_jump_over_the_fastest_approach) {
  const Series s = cfd_series();
  const reduced::BounceAnalysis cfd = cfd_report();
  BOOST_TEST_REQUIRE(cfd.bounces.size() == 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    double vmax = 0;
    for (std::size_t i = k == 0 ? 0 : cfd.bounces[1].approach_first; s.t[i] < s.contacts[k].t; ++i)
      vmax = std::max(vmax, -s.u[i]);
    BOOST_TEST(cfd.bounces[k].contact_known);
    check_contains(cfd.bounces[k].V_inf, vmax, "V_inf (raw)");
    check_contains(cfd.bounces[k].eps, s.contacts[k].u_after / vmax, "eps (raw)");
  }
}

// The whole CSV, with and without its velocity column, and every 2nd and 5th
// row (what `[output] timeseries = 2` or 5 would write; the 5th misses the
// contact rows): assess holds the CFD's values within its intervals, and with
// every row and the velocity column the intervals are narrow: the contact is
// sampled, so eps is the jump to within the scatter and the fastest
// approach's place between samples (measured: half-widths 2.0e-3 eps, 7.9e-4
// e_dt, 2.6e-3 e_out; bound at twice that).
BOOST_DATA_TEST_CASE(a_cfd_csv_gives_the_cfd_measures, bdata::make({1, 2, 5}) * bdata::make({true, false}), stride,
                     with_u) {
  const reduced::BounceAnalysis cfd = cfd_report();
  TempDir dir;
  const fs::path f = dir / "trajectory.csv";
  write_csv(f, cfd_series(), std::size_t(stride), with_u);
  const AssessResult r = assess(options(f, with_u ? "t=t,gap=gap,u=u" : "t=t,gap=gap"));
  check_against_cfd(r.analysis, cfd);
  for (const auto& b : r.analysis.bounces)
    BOOST_TEST_MESSAGE("stride " << stride << (with_u ? " with U" : " gap only") << ", bounce " << b.index
                                 << ": half-widths eps " << b.eps.half_width() << ", e_dt " << b.e_dt.half_width()
                                 << ", e_out " << b.e_out.half_width());
  if (stride == 1 && with_u) {
    const auto& b = r.analysis.bounces[0];
    BOOST_TEST(b.contact_sampled);
    BOOST_TEST(b.eps.half_width() < 4e-3);
    BOOST_TEST(b.e_dt.half_width() < 1.6e-3);
    BOOST_TEST(b.e_out.half_width() < 5.2e-3);
  }
}

// The file as written (17 columns, bouncekit's header) read by name.
BOOST_AUTO_TEST_CASE(the_cfd_timeseries_file_as_written) {
  const AssessResult r = assess(options(kCfdCsv, "t=t,gap=p1_gap,u=p1_u"));
  check_against_cfd(r.analysis, cfd_report());
  BOOST_TEST(r.trajectory.provenance.front().find("bouncekit") != std::string::npos);
}

// The same bounce in waLBerla's result layout, in lattice units (its README
// gives the scales). The file is the CFD's samples interpolated onto a denser
// lattice, which smooths their step-to-step scatter (~1e-3 cm/s): its own
// intervals are narrower than the CSV's, and the two measurements of one
// bounce must agree within their intervals taken together.
BOOST_AUTO_TEST_CASE(walberla_layout_gives_the_cfd_measures) {
  AssessOptions o;
  o.trajectory = kExamples / "walberla-layout/ResultBouncingSphere.txt";
  o.case_file = kExamples / "sphere-wall-bounce-si.toml";
  o.format = {"t=t,gap=gapSize,u=velZ", "SI", "t=1.343750739e-5,gap=1.5e-4,u=11.16278456"};
  const AssessResult r = assess(o);
  BOOST_TEST(r.trajectory.column_gap == "gapSize");
  // The file counts time from the step after the first contact: shift the CFD's times.
  reduced::BounceAnalysis cfd = cfd_report();
  const double shift = r.analysis.bounces[0].t_contact.value - cfd.bounces[0].t_contact.value;
  BOOST_TEST(std::abs(shift + 0.03626) < 2e-5);  // step 2699 x dt = 0.036268 s, the CFD's t_c = 0.036257
  for (auto& b : cfd.bounces) {
    b.t_contact.value += shift;
    b.V_inf = {b.V_inf.value * 1e-2, b.V_inf.lo * 1e-2, b.V_inf.hi * 1e-2};  // cm/s -> m/s
  }
  auto agree = [](const reduced::Estimate& a, const reduced::Estimate& b, const char* what) {
    BOOST_TEST_INFO(std::setprecision(10) << what << ": lattice file " << a.value << " [" << a.lo << ", " << a.hi
                                          << "], CFD " << b.value << " [" << b.lo << ", " << b.hi << "]");
    BOOST_TEST((a.lo <= b.hi && b.lo <= a.hi));
  };
  for (std::size_t k = 0; k < cfd.bounces.size(); ++k) {
    BOOST_TEST_CONTEXT("bounce " << k + 1) {
      const auto &g = r.analysis.bounces[k], &c = cfd.bounces[k];
      agree(g.V_inf, c.V_inf, "V_inf");
      agree(g.eps, c.eps, "eps");
      agree(g.e_dt, c.e_dt, "e_dt");
      agree(g.e_out, c.e_out, "e_out");
    }
  }
  // The stated resolution of the lattice file (half-widths, bounce 1,
  // measured 1.8e-3 eps and 2.5e-4 e_dt) is no coarser than the CSV's (the
  // bounds of a_cfd_csv_gives_the_cfd_measures).
  BOOST_TEST(r.analysis.bounces[0].eps.half_width() < 4e-3);
  BOOST_TEST(r.analysis.bounces[0].e_dt.half_width() < 1.6e-3);
}

// The CFD bounce seen by a 1 kHz camera with 5 um (5e-4 cm) tracking noise,
// positions only: the CFD's measures within the stated intervals (k = 3, see
// tests/unit/test_bounce_measures.cpp for why), three seeds.
BOOST_DATA_TEST_CASE(camera_frames_of_the_cfd_bounce, bdata::make({1, 2, 3}), seed) {
  const Series s = cfd_series();
  const reduced::BounceAnalysis cfd = cfd_report();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 5e-4);
  const double phase = std::uniform_real_distribution<double>(0, 1e-3)(rng);
  Series cam;
  std::size_t i = 0;
  for (double tau = phase; tau < s.t.back(); tau += 1e-3) {
    while (s.t[i + 1] < tau) ++i;
    // Cubic Hermite in the gap with U as its slope; after a contact the jump's velocity.
    const double h = s.t[i + 1] - s.t[i], x = (tau - s.t[i]) / h;
    double u0 = s.u[i];
    for (const auto& c : s.contacts)
      if (c.t == s.t[i]) u0 = c.u_after;
    const double g = (1 + 2 * x) * (1 - x) * (1 - x) * s.gap[i] + x * (1 - x) * (1 - x) * h * u0 +
                     x * x * (3 - 2 * x) * s.gap[i + 1] + x * x * (x - 1) * h * s.u[i + 1];
    cam.t.push_back(tau);
    cam.gap.push_back(g + noise(rng));
  }
  reduced::BounceMeasureSettings st = case_settings();
  st.coverage = 3;
  const reduced::BounceAnalysis got = reduced::measure_bounces(cam.t, cam.gap, {}, st);
  check_against_cfd(got, cfd);
}

// Legendre's correlation as coded against the tabulated one (5 decimals).
BOOST_AUTO_TEST_CASE(legendre_correlation_matches_its_table) {
  const auto csv = test::read_csv(fs::path(BOUNCEKIT_TEST_DATA_DIR) / "legendre2006_correlation.csv");
  for (const auto& r : csv.rows) BOOST_TEST(std::abs(legendre_correlation(std::stod(r[0])) - std::stod(r[1])) <= 5e-6);
  BOOST_TEST(legendre_band(50) == 0.1);
  BOOST_TEST(legendre_band(49.9) == 0.15);
}

// mm-ms units read as SI: the same measures (m/s = mm/ms).
BOOST_AUTO_TEST_CASE(units_convert) {
  const Series s = cfd_series();
  TempDir dir;
  std::ostringstream o;
  o << std::setprecision(17) << "time_ms gap_mm\n";
  for (std::size_t i = 0; i < s.t.size(); ++i) o << s.t[i] * 1e3 << " " << s.gap[i] * 10 << "\n";
  test::write_text(dir / "mm.txt", o.str());
  AssessOptions mm = options(dir / "mm.txt", "t=time_ms,gap=gap_mm");
  mm.format.units = "mm-ms";
  const AssessResult a = assess(mm);
  write_csv(dir / "cgs.csv", s, 1, false);
  const AssessResult b = assess(options(dir / "cgs.csv", "t=1,gap=2"));
  BOOST_TEST(a.analysis.bounces[0].e_out.value == b.analysis.bounces[0].e_out.value, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(a.analysis.bounces[0].V_inf.value == b.analysis.bounces[0].V_inf.value, boost::test_tools::tolerance(1e-9));
}

// What the reader refuses, and that it says where.
BOOST_AUTO_TEST_CASE(bad_files_are_refused_with_file_line_and_column) {
  TempDir dir;
  auto refused = [&](const std::string& text, const std::string& columns, const std::string& says) {
    test::write_text(dir / "t.csv", text);
    try {
      assess(options(dir / "t.csv", columns));
    } catch (const InputError& e) {
      BOOST_TEST_INFO(e.what());
      BOOST_TEST(std::string(e.what()).find(says) != std::string::npos);
      return;
    }
    BOOST_ERROR("not refused: " << says);
  };
  refused("t,gap\n0,1\n0.1,0.9\n0.1,0.8\n", "", "t.csv:4: time 0.1 is not after the previous row's");
  refused("t,gap\n0,1\n0.1,x\n", "", "t.csv:3: gap column 'gap' (2): 'x' is not a finite number");
  refused("t,gap\n0,1\n0.1,nan\n", "", "'nan' is not a finite number");
  refused("t,h2\n0,1\n", "", "no column for gap (tried gap, h");
  refused("t,gap\n0,1\n", "t=t,gap=p1_gap", "no column 'p1_gap' (columns: t, gap)");
  refused("0 1\n1 2\n", "t=1,gap=3", "--columns: gap=3 is outside the file's columns 1..2");
  refused("t,gap\n0,1\n1,2,3\n", "", "t.csv:3: 3 fields where the header has 2");
  refused("# nothing\n", "", "no data rows");
  refused("t,gap\n0,1\n", "t=t,gap=gap,x=3", "--columns: unknown key 'x'");
}

// At Re < 1 the reduced model and Brenner's drag are references. The model's
// own trajectory (bouncekit reduced --csv, which writes each jump as two rows
// at one time) must meet every one of them: a judge that fails its
// reference's own trajectory is broken.
BOOST_AUTO_TEST_CASE(the_reduced_models_own_trajectory_meets_the_model) {
  const fs::path case_file = kExamples / "sphere-wall-lowre.toml";
  const reduced::DimensionalCase c = reduced::load_case(case_file);
  reduced::SphereWallParams p = c.nondimensional();
  p.bounces = 1;
  const reduced::SphereWallResult m = reduced::simulate(p);
  TempDir dir;
  reduced::write_trajectory_csv(dir / "model.csv", m, "# the reduced model\n", c.time_scale(), c.radius(),
                                c.terminal_velocity());
  AssessOptions o;
  o.trajectory = dir / "model.csv";
  o.case_file = case_file;
  o.format.columns = "t=t,gap=h,u=U";
  const AssessResult r = assess(o);
  BOOST_TEST(r.trajectory.jumps.size() == 1u);
  BOOST_TEST(r.analysis.bounces[0].contact_known);
  std::size_t judged = 0;
  for (const auto& item : r.check.items) {
    if (item.kind == Kind::report) continue;
    BOOST_TEST_INFO(item.name << ": " << item.measured << " against " << item.expected << "; " << item.note);
    BOOST_TEST((item.verdict() == Verdict::met || item.verdict() == Verdict::held));
    if (item.name.find("reduced model") != std::string::npos || item.name.find("lambda") != std::string::npos) ++judged;
  }
  BOOST_TEST(judged == 6u);  // V_inf, eps, e_dt, e_out; lambda at a and a/2 (the gap stops at h_min = a/4)
}

// bouncekit's CFD at Re 0.3 (verify/examples/assess/bouncekit-cfd-lowre/):
// the items are validation items, and their verdicts on this stored run are
// what assess found when the example was made (a regression of the judge):
// V_inf, eps and e_dt within their tolerances of the model, e_out 9% above
// it (0.675 against 0.618, tolerance 0.046: a miss), lambda within 3.3% of
// Brenner's at a and a/2.
BOOST_AUTO_TEST_CASE(the_cfd_at_re_0_3_against_the_model_and_brenner) {
  AssessOptions o;
  o.trajectory = kExamples / "bouncekit-cfd-lowre/timeseries.csv";
  o.case_file = kExamples / "sphere-wall-lowre.toml";
  o.format = {"t=t,gap=p1_gap,u=p1_u", "", "t=0.0032,gap=0.08,u=25"};
  const AssessResult r = assess(o);
  std::map<std::string, Verdict> want{{"bounce 1: V_inf against the reduced model (eq 5.5)", Verdict::met},
                                      {"bounce 1: eps against the reduced model (eq 5.5)", Verdict::met},
                                      {"bounce 1: e_dt against the reduced model (eq 5.5)", Verdict::met},
                                      {"bounce 1: e_out against the reduced model (eq 5.5)", Verdict::failed},
                                      {"approach drag lambda at h = 1 a (bounce 1)", Verdict::met},
                                      {"approach drag lambda at h = 0.5 a (bounce 1)", Verdict::met}};
  for (const auto& item : r.check.items) {
    const auto w = want.find(item.name);
    if (w == want.end()) continue;
    BOOST_TEST_INFO(item.name << ": " << item.measured << " against " << item.expected << " (" << item.criterion() << ")");
    BOOST_TEST((item.kind == Kind::validation));
    BOOST_TEST(int(item.verdict()) == int(w->second));
    want.erase(w);
  }
  BOOST_TEST(want.empty());
}

// --ehd on the Re 0.3 CFD bounce, steel on glass, x0 = a/2 (above the case's
// roughness h_min = a/4): one report item per bounce whose e is the rebound
// speed over the approach speed where the gap passes x0. Read independently
// here from the velocity column, linear between the samples either side of
// each crossing: the samples are 0.5-1% of a apart in gap there, so the
// linear reading and the local fit differ by the curvature over one step,
// under 1e-3 of e (the run's U changes by < 0.3% a step near x0); 2e-3 allows
// twice that. DSH's e is then simulate_ehd at St and elasticity recomputed
// from that approach speed and the materials' E, nu (data/materials.csv):
// within 1e-2 (the fit's V0 and the linear one differ by < 1e-3, and DSH's e
// moves by less than its St's relative change).
BOOST_AUTO_TEST_CASE(ehd_reads_e_at_the_film_height) {
  AssessOptions o;
  o.trajectory = kExamples / "bouncekit-cfd-lowre/timeseries.csv";
  o.case_file = kExamples / "sphere-wall-lowre.toml";
  o.format = {"t=t,gap=p1_gap,u=p1_u", "", "t=0.0032,gap=0.08,u=25"};
  o.film_height = 0.04;
  o.ehd = "steel:glass";
  const AssessResult r = assess(o);
  const auto& tr = r.trajectory;
  std::vector<const Measurement*> got;
  for (const auto& item : r.check.items)
    if (item.name.find("Davis, Serayssol & Hinch") != std::string::npos) got.push_back(&item);
  BOOST_TEST_REQUIRE(got.size() >= 1u);
  const reduced::BounceMeasures& b = r.analysis.bounces.at(0);
  auto u_at = [&](std::size_t from, std::size_t to, bool down) -> double {
    for (std::size_t i = from; i < to; ++i)
      if ((tr.gap[i] - 0.04) * (tr.gap[i + 1] - 0.04) <= 0 && (tr.gap[i + 1] < tr.gap[i]) == down) {
        const double w = (0.04 - tr.gap[i]) / (tr.gap[i + 1] - tr.gap[i]);
        return tr.u[i] + w * (tr.u[i + 1] - tr.u[i]);
      }
    return NAN;
  };
  const double V0 = -u_at(b.approach_first, b.approach_last, true), U1 = u_at(b.rebound_first, b.rebound_last, false);
  BOOST_TEST_INFO("e at x0 " << got[0]->measured << ", linear reading " << U1 / V0 << "; " << got[0]->note);
  BOOST_TEST(std::abs(got[0]->measured - U1 / V0) < 2e-3);
  BOOST_TEST((got[0]->kind == Kind::report));
  const double a = 0.08, mu = 10, m = 4.0 / 3.0 * std::numbers::pi * a * a * a * 180;
  const double theta = (1 - 0.29 * 0.29) / (std::numbers::pi * 10 * 203e9) + (1 - 0.2 * 0.2) / (std::numbers::pi * 10 * 69e9);
  reduced::EhdParams q;
  q.St = m * V0 / (6 * std::numbers::pi * mu * a * a);
  q.epsilon = 4 * theta * mu * V0 * std::pow(a, 1.5) / std::pow(0.04, 2.5);
  q.record_trace = false;
  const reduced::EhdResult dsh = reduced::simulate_ehd(q);
  BOOST_TEST_INFO("St " << q.St << " eps " << q.epsilon << ": DSH e " << dsh.e << ", assess's " << got[0]->expected);
  BOOST_TEST(std::abs(got[0]->expected - dsh.e) < 1e-2);
}
