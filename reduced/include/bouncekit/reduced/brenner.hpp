#pragma once
// Drag on a sphere moving normal to a plane no-slip wall in Stokes flow,
// as the correction lambda = F / (6 pi mu a U) (paper eq 5.6, Brenner 1961).
//
// Lengths are in units of the radius a; `gap` is the distance from the sphere
// surface to the wall. The paper writes cosh(alpha) = h/a, which holds for the
// centre-to-wall distance; with the gap, cosh(alpha) = 1 + gap.
#include <cstdint>
#include <memory>

namespace bouncekit::reduced {

struct BrennerValue {
  double lambda;     // the series, summed to ~1e-15 relative (or the asymptote, see terms)
  double asymptote;  // a/gap - (1/5) ln(gap/a) + 0.97128 (Cox & Brenner 1967)
  std::int64_t terms;  // series terms summed; 0 where the asymptote is used instead
};

// Accepted range for any evaluation; outside it the model has no meaning.
inline constexpr double kMinGap = 1e-14;

// Below this gap the asymptote is used: there its truncation error,
// O(gap ln gap) absolute, is below 1e-13 relative to lambda ~ 1/gap.
inline constexpr double kAsymptoteBelow = 1e-8;

BrennerValue brenner(double gap);                // throws InputError for gap < kMinGap or non-finite
double brenner_series(double gap, std::int64_t* terms = nullptr);  // the series alone
double brenner_asymptote(double gap);            // lubrication limit
double brenner_far_field(double gap);            // 1 + (9/8) a/(a+gap), method of reflections

// lambda(gap) and d lambda / d gap for the ODE right-hand side: a natural
// cubic spline of q = lambda * gap / (1 + gap) in s = ln(gap), built once
// (q is smooth and O(1) over the whole range). Exact evaluation outside the table.
// The nodes are uniform in s, so a point's interval is found by one division,
// not a search; the cubic on it is GSL's own, coefficient for coefficient,
// so the values are those of gsl_spline_eval bit for bit.
class BrennerTable {
 public:
  static const BrennerTable& instance();  // built on first use, thread-safe
  explicit BrennerTable(int nodes_per_decade = 40);
  ~BrennerTable();
  BrennerTable(const BrennerTable&) = delete;
  BrennerTable& operator=(const BrennerTable&) = delete;

  double lambda(double gap) const;
  // lambda and its derivative with respect to gap.
  void lambda_and_slope(double gap, double& lambda, double& dlambda_dgap) const;
  // The same where ln(gap) is known already (the ODE's gap variable).
  void lambda_and_slope(double gap, double ln_gap, double& lambda, double& dlambda_dgap) const;

  static constexpr double kLowest = 1e-8;   // table range (gap/a)
  static constexpr double kHighest = 1e3;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bouncekit::reduced
