// Added-mass coefficient C_M(gap) (reduced/added_mass.hpp): the fit of paper
// eq 5.4, Milne-Thomson's form and the unbounded constant, with their slopes.
#define BOOST_TEST_MODULE added_mass
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/added_mass.hpp"

namespace bdata = boost::unit_test::data;
namespace tt = boost::test_tools;
using namespace bouncekit::reduced;

// Boost.Test prints data-test samples: name the model.
namespace bouncekit::reduced {
inline std::ostream& operator<<(std::ostream& o, AddedMassModel m) { return o << to_string(m); }
}  // namespace bouncekit::reduced

namespace {
AddedMass model(AddedMassModel m) {
  AddedMass a;
  a.model = m;
  return a;
}
}  // namespace

BOOST_AUTO_TEST_CASE(default_is_the_fit) { BOOST_TEST(int(AddedMass{}.model) == int(AddedMassModel::fit)); }

BOOST_AUTO_TEST_CASE(fit_at_contact) {
  const double v = model(AddedMassModel::fit).value(0.0);
  // 0.5 (1 + 1.591/1.917^3.887) = 0.56340 (to 5 digits): half a unit of the 4th decimal.
  BOOST_TEST(std::abs(v - 0.5634) <= 5e-5);
  // The paper quotes 0.563: half a unit of its 3rd decimal.
  BOOST_TEST(std::abs(v - 0.563) <= 5e-4);
  // And the closed form itself, to round-off.
  BOOST_TEST(v == 0.5 * (1.0 + 1.591 / std::pow(1.917, 3.887)), tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(milne_thomson_at_contact) {
  // 0.5 (1 + 3/8) = 0.6875 exactly in binary: closed form to round-off.
  BOOST_TEST(model(AddedMassModel::milne_thomson).value(0.0) == 0.6875, tt::tolerance(1e-15));
  // and at gap = a: 0.5 (1 + 3/64)
  BOOST_TEST(model(AddedMassModel::milne_thomson).value(1.0) == 0.5 * (1.0 + 3.0 / 64.0), tt::tolerance(1e-15));
}

BOOST_DATA_TEST_CASE(constant_is_one_half, bdata::make({0.0, 1e-6, 0.5, 3.0, 1e3}), h) {
  BOOST_TEST(model(AddedMassModel::constant).value(h) == 0.5);  // exact by definition
  BOOST_TEST(model(AddedMassModel::constant).slope(h) == 0.0);
}

// Both wall forms tend to the unbounded value 1/2 from above, monotonically.
BOOST_DATA_TEST_CASE(unbounded_limit, bdata::make({AddedMassModel::fit, AddedMassModel::milne_thomson}), m) {
  const AddedMass a = model(m);
  double previous = a.value(0.0);
  for (double h : {0.01, 0.1, 1.0, 10.0, 100.0, 1e3}) {
    const double v = a.value(h);
    BOOST_TEST(v > 0.5);
    BOOST_TEST(v < previous);
    previous = v;
  }
  // At gap 1e3 the excess is 0.1875/1001^3 = 1.9e-10 (Milne-Thomson) or
  // 0.80/1002^3.887 = 1.7e-12 (fit): below 2e-10.
  BOOST_TEST(a.value(1e3) - 0.5 <= 2e-10);
  // At 1e6 both excesses are below 1e-18, under double round-off of 0.5.
  BOOST_TEST(a.value(1e6) == 0.5, tt::tolerance(1e-15));
}

// slope() against a fourth-order centred difference of value(): with step
// d = 2e-4 the truncation error is d^4 |f^(5)|/30 <= 2.5e-14 (|f^(5)| <= 472,
// Milne-Thomson at gap 0) and the round-off 1.5 * 1.1e-16 * 0.7 / d ~ 6e-13,
// so 5e-12 absolute is ample and still 4e-9 of the smallest slope checked
// (fit at gap 3: -1.3e-3).
BOOST_DATA_TEST_CASE(slope_matches_finite_difference,
                     bdata::make({AddedMassModel::fit, AddedMassModel::milne_thomson}) *
                         bdata::make({0.0, 1e-4, 0.01, 0.3, 1.0, 3.0}),
                     m, h) {
  const AddedMass a = model(m);
  const double d = 2e-4;
  const double fd = (8.0 * (a.value(h + d) - a.value(h - d)) - (a.value(h + 2 * d) - a.value(h - 2 * d))) / (12.0 * d);
  BOOST_TEST(std::abs(a.slope(h) - fd) <= 5e-12);
  BOOST_TEST(a.slope(h) < 0.0);
}

BOOST_AUTO_TEST_CASE(names_round_trip) {
  const auto& names = added_mass_names();
  BOOST_REQUIRE_EQUAL(names.size(), 4u);  // fit, milne-thomson, constant, exact
  for (const auto& n : names) BOOST_TEST(to_string(parse_added_mass(n)) == n);
  BOOST_TEST(int(parse_added_mass("fit")) == int(AddedMassModel::fit));
  BOOST_TEST(int(parse_added_mass("milne-thomson")) == int(AddedMassModel::milne_thomson));
  BOOST_TEST(int(parse_added_mass("constant")) == int(AddedMassModel::constant));
  BOOST_TEST(int(parse_added_mass("exact")) == int(AddedMassModel::exact));
}

BOOST_DATA_TEST_CASE(unknown_names_rejected, bdata::make({"", "Fit", "milne_thomson", "potential", "fit "}), name) {
  try {
    (void)parse_added_mass(name);
    BOOST_ERROR("accepted '" << name << "'");
  } catch (const bouncekit::InputError& e) {
    const std::string msg = e.what();
    // The message names the bad value and lists the choices.
    BOOST_TEST(msg.find("'" + std::string(name) + "'") != std::string::npos);
    BOOST_TEST(msg.find("milne-thomson") != std::string::npos);
  }
}
