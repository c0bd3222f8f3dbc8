#pragma once
// What the files of bounce_measures share (bounce_measures.hpp): the
// context of one record, where a contact sits in it, the arithmetic of
// intervals, and the measures read from one branch.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "bouncekit/reduced/bounce_measures.hpp"

namespace bouncekit::reduced::detail {

// Fewest samples on a branch: the cubic of the truncation term needs 5.
inline constexpr std::size_t kMinBranch = 5;

inline Estimate exact(double v) { return {v, v, v}; }
inline Estimate negated(const Estimate& e) { return {-e.value, -e.hi, -e.lo}; }
inline Estimate hull(Estimate a, const Estimate& b) {
  a.lo = std::min(a.lo, b.lo);
  a.hi = std::max(a.hi, b.hi);
  return a;
}
inline Estimate clamped(double value, double lo, double hi) { return {std::clamp(value, lo, hi), lo, hi}; }
// a/b for b > 0: every quotient of the two intervals (interval arithmetic).
// Not a quadrature of the relative half-widths: each interval holds a
// truncation term (and, for e_dt, the t_c bracket shared by both ends), which
// are systematic and correlated, not independent scatter; on a solver's
// noise-free output a quadrature under-covered e_dt by 7% of its half-width.
inline Estimate ratio_bounds(const Estimate& a, const Estimate& b) {
  if (!(b.lo > 0)) return {a.value / b.value, -INFINITY, INFINITY};
  const double q[] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {a.value / b.value, *std::min_element(q, q + 4), *std::max_element(q, q + 4)};
}



// Where one bounce's contact sits in the samples.
struct Contact {
  std::size_t approach_last = 0;  // last sample of the approach branch
  std::size_t rebound_first = 0;  // first sample of the rebound branch (== n: none)
  bool sampled = false;
  double t = NAN, t_lo = NAN, t_hi = NAN, gap = NAN;
};

struct Context {
  std::span<const double> t, gap, u;
  const BounceMeasureSettings& s;
  double sigma_gap, sigma_u, out_gap;
  BranchFit branch(std::size_t first, std::size_t last) const {
    return BranchFit(t, gap, u, first, last, s.window, sigma_gap, sigma_u, s.coverage);
  }
};

// |U| over an interval of U < 0.
inline Estimate speed(const Estimate& U) { return U.value < 0 ? negated(U) : U; }

double bisect(const std::function<double(double)>& f, double a, double b);
Estimate velocity_over(const BranchFit& b, double tau, double lo, double hi);
Estimate sampled_velocity(const Context& c, const BranchFit& b, std::size_t i);
Estimate edge_velocity(const Context& c, const BranchFit& b, std::size_t edge, std::size_t inner);

// The measures of one bounce from its approach branch A and rebound branch R
// (bounce_measures_branch.cpp). measure_approach returns whether the fastest
// sample is the last before the contact.
bool measure_approach(const Context& c, const BranchFit& A, std::size_t scan_first, double t_contact, BounceMeasures& m);
void measure_contact(const Context& c, const BranchFit& A, const BranchFit* R, const Contact& k, bool accelerating,
                     BounceMeasures& m);
void measure_camera(const Context& c, const BranchFit& A, const BranchFit& R, BounceMeasures& m);
void measure_rebound(const Context& c, const BranchFit& R, BounceMeasures& m);

}  // namespace bouncekit::reduced::detail
