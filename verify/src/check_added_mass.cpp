// Check `added-mass`: the fit of eq 5.4 against Milne-Thomson's form.
//
// Physics: the added-mass coefficient C_M(h) of a sphere moving normal to a
// plane wall, from potential flow. Forms:
//   fit (paper eq 5.4)  C_M = 1/2 {1 + 1.591/(1.917 + h/a)^3.887}
//   Milne-Thomson 1968  C_M = 1/2 {1 + 3/8 (a/(a+h))^3}, valid to O((a/(a+h))^3)
// Expected: both tend to the unbounded value 1/2; they agree where the
// (a/(a+h))^3 term is small, and differ most at contact, where the truncated
// image series is least reliable: fit 0.5634 (the paper quotes 0.563) against
// 0.6875. Which contact value is right is settled by the exact image series
// (issue 5); here the difference is measured and reported.
#include <cmath>
#include <cstdio>

#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

CheckResult check_added_mass(const CheckContext&) {
  CheckResult res;
  res.summary = "Eq 5.4 (the default in the reduced model) against the leading image term of Milne-Thomson, "
                "over 0 <= h/a <= 10.";
  const AddedMass fit{AddedMassModel::fit}, mt{AddedMassModel::milne_thomson};

  res.items.push_back({.name = "fit C_M at contact",
                       .kind = Kind::validation,
                       .measured = fit.value(0.0),
                       .expected = 0.563,
                       .tolerance = 5e-4,
                       .source = "the paper quotes 0.563 (§5.3): half a unit of its last digit"});
  res.items.push_back({.name = "Milne-Thomson C_M at contact",
                       .kind = Kind::invariant,
                       .measured = mt.value(0.0),
                       .expected = 0.6875,
                       .tolerance = 1e-15,
                       .source = "the formula's own value 1/2 (1 + 3/8): round-off"});

  double worst = 0, where = 0, worst_far = 0, where_far = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double h = 10.0 * i / 1000.0;
    const double d = std::abs(fit.value(h) - mt.value(h));
    if (d > worst) worst = d, where = h;
    if (h >= 2.0 && d / mt.value(h) > worst_far) worst_far = d / mt.value(h), where_far = h;
  }
  char note[160];
  std::snprintf(note, sizeof note, "largest at h/a = %.3g: the fit lies %.1f%% below Milne-Thomson there", where,
                100.0 * worst / mt.value(where));
  res.items.push_back({.name = "max |fit - Milne-Thomson| over 0 <= h/a <= 10", .measured = worst, .note = note});
  std::snprintf(note, sizeof note, "worst at h/a = %.3g", where_far);
  res.items.push_back({.name = "max rel. difference for h/a >= 2",
                       .kind = Kind::validation,
                       .measured = worst_far,
                       .expected = 0.0,
                       .tolerance = 0.01,
                       .source = "Milne-Thomson 1968 to O((a/(a+h))^3): the correction is under 1.4% of C_M beyond "
                                 "h = 2a, so forms of that order agree within 1%",
                       .note = note});
  res.items.push_back({.name = "|fit - 1/2| at h/a = 10",
                       .kind = Kind::validation,
                       .measured = std::abs(fit.value(10.0) - 0.5),
                       .expected = 0.0,
                       .tolerance = 1e-3,
                       .source = "the unbounded value 1/2 (potential flow): the (a/(a+h))^3 correction is < 1e-3 at h = 10a"});

  // The figure (Fig. 22) is drawn by added-mass-exact, with the exact curve beside these two.
  return res;
}

const CheckRegistration kAddedMass{{
    .name = "added-mass",
    .title = "Added-mass fit (eq 5.4) against Milne-Thomson's form",
    .run = check_added_mass,
    .cost_s = 1,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
