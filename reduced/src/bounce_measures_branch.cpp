// The measures of one bounce read from its branches (bounce_measures.hpp):
// V_inf on the approach, the contact's bracket, the camera coefficient, e_out
// and the apex on the rebound.
#include <optional>

#include <gsl/gsl_cdf.h>

#include "bounce_measures_detail.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::reduced::detail {
namespace {
std::string num(double v) { return fmt_g(v, 6); }
}  // namespace

// The root in [a, b] of f, which changes sign once there, by bisection; the
// end where |f| is least when it does not change sign.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  const double fb = f(b);
  if (fa * fb > 0) return std::abs(fa) < std::abs(fb) ? a : b;
  for (int it = 0; it < 60; ++it) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) a = m, fa = fm;
    else b = m;
  }
  return 0.5 * (a + b);
}

// The velocity at tau when tau itself is only known within [lo, hi]: the hull
// of the estimates at both ends and at the value.
Estimate velocity_over(const BranchFit& b, double tau, double lo, double hi) {
  Estimate e = b.velocity_at(tau);
  if (hi > lo) e = hull(hull(e, b.velocity_at(lo)), b.velocity_at(hi));
  return e;
}

// U at sample i of a branch: the sample itself when U is measured (its
// scatter sigma_u), else the local fit's derivative there.
Estimate sampled_velocity(const Context& c, const BranchFit& b, std::size_t i) {
  if (c.u.empty()) return b.velocity_at(c.t[i]);
  const double w = c.s.coverage * c.sigma_u + 16 * std::numeric_limits<double>::epsilon() * std::abs(c.u[i]);
  return {c.u[i], c.u[i] - w, c.u[i] + w};
}

namespace {
// k of each of q one-sided bounds whose largest holds at the coverage k (Bonferroni).
double bonferroni_k(double k, double q) { return gsl_cdf_ugaussian_Qinv(gsl_cdf_ugaussian_Q(k) / q); }

// The fastest sample j lies within half a fit window of the contact (a
// camera: the wall brakes the sphere within a frame or two of it): the peak
// lies between the samples and the contact. V_inf >= |U| at each of the last
// samples, so the largest of their lower ends (each at the Bonferroni level)
// bounds it below; the approach fit carried to the contact bounds it above.
void peak_near_contact(const Context& c, const BranchFit& A, std::size_t scan_first, std::size_t j, double t_contact,
                       BounceMeasures& m) {
  const std::size_t half = std::size_t(c.s.window / 2);
  const std::size_t i_first = std::max(scan_first, A.last() >= half ? A.last() - half : 0);
  const double k_each = bonferroni_k(c.s.coverage, double(A.last() - i_first + 1));
  const Estimate best = speed(sampled_velocity(c, A, j));
  double lo = -INFINITY, hi = best.hi;
  for (std::size_t i = i_first; i <= A.last(); ++i) {
    const Estimate e = speed(sampled_velocity(c, A, i));
    lo = std::max(lo, e.value - (e.value - e.lo) * k_each / c.s.coverage);
    hi = std::max(hi, e.hi);
  }
  for (double f : {0.5, 1.0}) {
    const double tau = c.t[A.last()] + f * (t_contact - c.t[A.last()]);
    const Estimate e = A.velocity_at(tau);
    if (e.value < 0) hi = std::max(hi, speed(e).hi);
  }
  m.V_inf = clamped(best.value, lo, hi);
  m.t_V_inf = {c.t[j], c.t[j], t_contact};
  if (j < A.last()) m.note += "V_inf: the fastest approach is within half a fit window of the contact, bracketed; ";
}

// The vertex of the least-squares parabola v = p0 + p1 x + p2 x^2 (x = t - t_j)
// through the smoothed U of samples i0..i1, within the samples next to j.
double peak_time(const Context& c, const BranchFit& A, std::size_t j, std::size_t i0, std::size_t i1) {
  const double tj = c.t[j];
  double S[5] = {0, 0, 0, 0, 0}, B[3] = {0, 0, 0};
  for (std::size_t i = i0; i <= i1; ++i) {
    const double x = c.t[i] - tj, v = A.velocity_quick(i);
    double xp = 1;
    for (int e = 0; e < 5; ++e) {
      S[e] += xp;
      if (e < 3) B[e] += xp * v;
      xp *= x;
    }
  }
  const double det =
      S[0] * (S[2] * S[4] - S[3] * S[3]) - S[1] * (S[1] * S[4] - S[3] * S[2]) + S[2] * (S[1] * S[3] - S[2] * S[2]);
  if (!(std::abs(det) > 0)) return tj;
  const double p1 = (S[0] * (B[1] * S[4] - S[3] * B[2]) - B[0] * (S[1] * S[4] - S[3] * S[2]) +
                     S[2] * (S[1] * B[2] - B[1] * S[2])) / det;
  const double p2 = (S[0] * (S[2] * B[2] - B[1] * S[3]) - S[1] * (S[1] * B[2] - B[1] * S[2]) +
                     B[0] * (S[1] * S[3] - S[2] * S[2])) / det;
  return p2 > 0 ? std::clamp(tj - p1 / (2 * p2), c.t[j - 1], c.t[j + 1]) : tj;
}

// With measured U: the true maximum is at least each true sample, so the
// fastest samples (Bonferroni over the window) bound it from below, and a
// peak sharper than the fit (a corner) lifts the upper end to them; between
// the samples it may rise by up to half a step's change on either side.
void measured_peak_bounds(const Context& c, const BranchFit& A, std::size_t i0, std::size_t i1, BounceMeasures& m) {
  const double k_each = bonferroni_k(c.s.coverage, double(i1 - i0 + 1)) / c.s.coverage;
  std::size_t jt = i0;
  for (std::size_t i = i0; i <= i1; ++i)
    if (-c.u[i] > -c.u[jt]) jt = i;
  const double top = -c.u[jt], w = c.s.coverage * c.sigma_u;
  const double between = 0.5 * std::max(jt > A.first() ? std::abs(c.u[jt] - c.u[jt - 1]) : 0.0,
                                        jt < A.last() ? std::abs(c.u[jt + 1] - c.u[jt]) : 0.0);
  m.V_inf.lo = std::min(m.V_inf.value, std::max(m.V_inf.lo, top - k_each * w));
  m.V_inf.hi = std::max(m.V_inf.hi, top + between + k_each * w);
}

}  // namespace

// V_inf: the fastest approach, the vertex of the smoothed U around the
// fastest sample, or bracketed when that sample is next to the contact.
// Returns whether it is the last sample (the sphere accelerates into the contact).
bool measure_approach(const Context& c, const BranchFit& A, std::size_t scan_first, double t_contact,
                      BounceMeasures& m) {
  std::size_t j = scan_first;
  double vmin = INFINITY;
  for (std::size_t i = scan_first; i <= A.last(); ++i) {
    const double v = A.velocity_quick(i);
    if (v < vmin) vmin = v, j = i;
  }
  if (!(vmin < 0)) {
    m.note += "no approach motion before the contact; ";
    return false;
  }
  m.V_inf_at_record_start = j == 0;
  const std::size_t half = std::size_t(c.s.window / 2);
  if (j + half > A.last()) {
    peak_near_contact(c, A, scan_first, j, t_contact, m);
    return j == A.last();
  }
  const std::size_t i0 = std::max(scan_first, j >= half ? j - half : 0), i1 = j + half;
  const double tj = j > scan_first ? peak_time(c, A, j, i0, i1) : c.t[j];
  m.t_V_inf = j > scan_first ? Estimate{tj, c.t[j - 1], c.t[j + 1]} : exact(tj);
  m.V_inf = speed(A.velocity_at(tj));
  if (!c.u.empty()) measured_peak_bounds(c, A, i0, i1, m);
  return false;
}

// The speed of a branch at its end next to the contact, as a bound that
// holds while U changes monotonically there (the film brakes the approach and
// the rebound): with U samples, the sample; from the gap alone, the secant of
// the two samples nearest the contact (U at the end lies beyond their mean),
// not a fit, which cannot follow the film's braking.
Estimate edge_velocity(const Context& c, const BranchFit& b, std::size_t edge, std::size_t inner) {
  if (!c.u.empty() || b.last() == b.first()) return sampled_velocity(c, b, edge);
  const double dt = c.t[inner] - c.t[edge];
  const double v = (c.gap[inner] - c.gap[edge]) / dt;
  const double w = c.s.coverage * std::sqrt(2.0) * c.sigma_gap / std::abs(dt) +
                   16 * std::numeric_limits<double>::epsilon() * std::abs(v);
  return {v, v - w, v + w};
}

// V_impact and U(t_c+) inside their brackets (see the header).
void measure_contact(const Context& c, const BranchFit& A, const BranchFit* R, const Contact& k, bool accelerating,
                     BounceMeasures& m) {
  const double tc = k.t;
  const Estimate fit_minus = speed(A.velocity_at(tc));
  const Estimate last = speed(sampled_velocity(c, A, A.last()));
  const bool decelerating = A.acceleration_at(c.t[A.last()]).lo > 0;
  double hi = decelerating ? speed(edge_velocity(c, A, A.last(), A.last() - 1)).hi : std::max(last.hi, fit_minus.hi);
  if (m.V_inf.known() && !accelerating) hi = std::min(hi, m.V_inf.hi);  // V_inf is the largest approach speed
  std::optional<Estimate> first_rebound;
  if (R) first_rebound = edge_velocity(c, *R, R->first(), R->first() + 1);
  const double e_dc = c.s.e_dc;
  // Below: the rebound's first sample (the film's braking just before the
  // contact is not resolved by a fit); without a rebound, only the fit.
  const double lo = first_rebound ? std::max(0.0, first_rebound->lo) / e_dc : fit_minus.lo;
  if (lo > hi) {
    m.note += "the contact bracket is inconsistent (rebound faster than e_dc times the impact): hull taken; ";
  }
  // The value: the sample in contact when U is measured there; else the
  // middle of the bracket, since a fit carried to the contact overshoots
  // (it cannot follow the film's braking) and the truth may lie anywhere in it.
  const double vlo = std::min(lo, hi), vhi = std::max(lo, hi);
  const bool at_sample = k.sampled && !c.u.empty();
  m.V_impact = clamped(at_sample ? last.value : 0.5 * (vlo + vhi), vlo, vhi);
  if (R) {
    // The jump: U(t_c+) = e_dc V_impact, within what the rebound's first sample allows.
    double plo = first_rebound->lo, phi = e_dc * m.V_impact.hi;
    if (plo > phi) std::swap(plo, phi);
    m.U_rebound = clamped(e_dc * m.V_impact.value, plo, phi);
  }
}

void measure_camera(const Context& c, const BranchFit& A, const BranchFit& R, BounceMeasures& m) {
  const double dt = c.s.camera_dt;
  const Estimate& tc = m.t_contact;
  if (tc.lo - dt < c.t[A.first()] || tc.hi + dt > c.t[R.last()]) {
    m.note += "e_dt: t_c +- " + num(dt) + " is outside the smooth record around this contact; ";
    return;
  }
  m.U_minus_dt = speed(velocity_over(A, tc.value - dt, tc.lo - dt, tc.hi - dt));
  m.U_plus_dt = velocity_over(R, tc.value + dt, tc.lo + dt, tc.hi + dt);
  m.e_dt = ratio_bounds(m.U_plus_dt, m.U_minus_dt);
}

// e_out and the apex on the rebound branch.
void measure_rebound(const Context& c, const BranchFit& R, BounceMeasures& m) {
  std::size_t ja = R.first();
  for (std::size_t i = R.first(); i <= R.last(); ++i)
    if (c.gap[i] > c.gap[ja]) ja = i;
  m.rebound_last = ja;
  const bool apex_seen = ja < R.last();
  if (apex_seen) {
    // The apex is where the fitted U changes sign; its interval, where the
    // upper and the lower ends of U's interval do.
    const std::size_t i0 = ja >= R.first() + 2 ? ja - 2 : R.first(), i1 = std::min(R.last(), ja + 2);
    const double a = c.t[i0], b = c.t[i1];
    const double ta = bisect([&](double x) { return R.velocity_at(x).value; }, a, b);
    const double t_lo = bisect([&](double x) { return R.velocity_at(x).lo; }, a, b);
    const double t_hi = bisect([&](double x) { return R.velocity_at(x).hi; }, a, b);
    m.t_apex = {ta, std::min({t_lo, t_hi, ta}), std::max({t_lo, t_hi, ta})};
    m.h_apex = R.gap_at(ta);
  } else {
    m.note += "the record ends before the rebound's apex; ";
  }
  // e_out: the first time the gap passes out_gap, then the largest U after it.
  std::size_t j = R.first();
  while (j <= ja && c.gap[j] < c.out_gap) ++j;
  if (j > ja) {
    m.note += "the rebound does not reach the gap " + num(c.out_gap) + " of e_out; ";
    return;
  }
  double a = j > R.first() ? c.t[j - 1] : m.t_contact.value, b = c.t[j];
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (a + b);
    (R.gap_at(mid).value < c.out_gap ? a : b) = mid;
  }
  const double t_out = 0.5 * (a + b);
  Estimate U_out = R.velocity_at(t_out);
  const double dt_out = U_out.value > 0 ? R.gap_at(t_out).half_width() / U_out.value : 0;
  m.t_out = {t_out, t_out - dt_out, t_out + dt_out};
  if (j == R.first()) {
    // Already past out_gap at the first rebound sample: the fit reaches back
    // to t_out (beyond 0.1 a the film force is weak and U smooth), and U
    // there is at least U at that sample (the rebound decelerates).
    const Estimate first = sampled_velocity(c, R, j);
    U_out.lo = std::max(U_out.lo, first.lo);
    U_out.hi = std::max(U_out.hi, first.hi);
    U_out.value = std::clamp(U_out.value, U_out.lo, U_out.hi);
  } else {
    U_out = velocity_over(R, t_out, t_out - dt_out, t_out + dt_out);
  }
  std::optional<std::size_t> later;  // a sample after t_out that is faster still (a rebound that accelerates)
  double vbest = U_out.value;
  for (std::size_t i = j; i <= ja; ++i) {
    const double v = R.velocity_quick(i);
    if (v > vbest) vbest = v, later = i;
  }
  const Estimate best = later ? R.velocity_at(c.t[*later]) : U_out;
  if (m.V_inf.known()) {
    m.e_out = ratio_bounds(best, m.V_inf);
    if (m.eps.known() && m.e_out.hi > m.eps.hi) {  // the rebound decelerates: e_out <= eps
      m.e_out.hi = m.eps.hi;
      m.e_out.value = std::min(m.e_out.value, m.e_out.hi);
    }
  }
}

}  // namespace bouncekit::reduced::detail
