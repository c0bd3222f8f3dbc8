#pragma once
// Restitution measures of a sampled sphere–wall trajectory: any code's or an
// experiment's samples (t, gap, optionally U = d gap/dt) in, per bounce the
// measures of the paper's §5.3 and of Gondret et al. (2002) out, each with an
// interval that states how well the samples determine it. Pure computation:
// no files, no units (any consistent set), no physics beyond kinematics.
//
// Definitions (U = d gap/dt, negative on the approach; the film issue, item 4):
//   V_inf     the largest approach speed, max |U| on the approach (eq 5.1's V_inf)
//   V_impact  |U(t_c-)|, the speed when the contact starts
//   eps       U(t_c+)/V_inf (eq 5.1; Legendre's global coefficient)
//   e_dt      U(t_c + dt)/|U(t_c - dt)|, the camera coefficient (§5.3: dt = 1 ms)
//   e_out     max U after the gap has grown past out_gap (0.1 a, or the film
//             height where larger) over V_inf: Gondret et al.'s e, the ratio
//             of the velocities just outside the contact
//   apex      the largest gap of the rebound, and its time
//
// Smoothing and differentiation: a local least-squares polynomial in t over
// the `window` samples nearest the point, never across a contact (the
// trajectory is split into smooth branches at each contact). U is the
// derivative of a quadratic in the gap, or the value of a quadratic in the U
// samples when they are given. The standard uncertainty of an estimate is
//   u = sqrt(u_noise^2 + u_trunc^2),
// u_noise from the fit's covariance with the sample scatter sigma (the median
// residual variance of local quadratics over the whole record), u_trunc the
// change to one or two degrees more on the same window where that change
// exceeds twice what the scatter alone would put into it. Intervals are
// value ± k u (k = `coverage`, 2 by default); a ratio takes every quotient
// of its two intervals (their truncation terms are not independent). Measured coverage at k = 2 (1 kHz camera, 5 um noise,
// the reduced model's bounce, 500 seeds): 95-100% per measure.
//
// The contact itself is not sampled by a camera and is only bracketed by a
// solver's output: a contact changes U faster than any polynomial (the film
// force goes as 1/h, so U varies as ln(t - t_c) next to it). So U(t_c-) and
// U(t_c+) are bracketed with two facts instead of extrapolated:
//   - the rebound decelerates (gravity and the fluid both oppose a rising
//     sphere): U(t_c+) >= U at the first rebound sample;
//   - the contact dissipates: U(t_c+) <= e_dc |U(t_c-)|, e_dc the dry
//     restitution (1 if not known); and |U(t_c-)| <= |U| at the last approach
//     sample when the approach decelerates there;
// the branch fits extrapolated to t_c give the value inside the bracket.
// From the gap alone the nearest samples' speeds are their secants (the
// speed at a branch's end lies beyond its last secant while U is monotone).
// When the contact is sampled (a solver's step lands on it) the bracket
// closes: for bouncekit's CFD output it is the jump itself. A solver that
// knows its contacts passes them (`contacts`) and they are used as given.
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace bouncekit::reduced {

// A value with the interval the samples allow: [lo, hi] contains the true
// value with the stated coverage; lo == hi when it is known exactly.
struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
  bool known() const { return value == value; }
  double half_width() const { return 0.5 * (hi - lo); }
  bool contains(double x) const { return x >= lo && x <= hi; }
};

// A contact as a solver records it: its time and the normal velocity
// d gap/dt just before and just after (the jump).
struct ContactRecord {
  double t, u_before, u_after;
};

struct BounceMeasureSettings {
  double radius = 0;     // a, > 0
  double h_min = 0;      // contact gap (roughness height), >= 0; samples within it (+1%, +3 sigma) are in contact
  double e_dc = 1;       // dry restitution, (0, 1]: the bracket U(t_c+) <= e_dc |U(t_c-)|
  double out_gap = std::numeric_limits<double>::quiet_NaN();  // e_out's gap; NaN: 0.1 a
  double camera_dt = 0;  // e_dt's interval, > 0
  int window = 7;        // samples per local fit, [5, 101]
  double coverage = 2;   // k of the intervals
  int max_bounces = 0;   // measure only the first N bounces (0: all)
  std::vector<ContactRecord> contacts;  // known contacts (from the solver), optional
  void validate() const;  // InputError naming the setting and its range
};

struct BounceMeasures {
  int index = 0;  // 1, 2, ...
  Estimate t_contact;           // t_c (for a contact lasting several samples, its start)
  double contact_duration = 0;  // from the first to the last sample in contact (0 for a jump)
  double contact_gap = 0;       // smallest sampled gap of this contact
  bool contact_sampled = false; // a sample lies in the contact (else t_c is where the branches meet)
  bool contact_known = false;   // taken from BounceMeasureSettings::contacts
  Estimate V_inf, t_V_inf, V_impact, U_rebound;  // U_rebound = U(t_c+)
  bool V_inf_at_record_start = false;  // the approach was already at its fastest when the record starts
  Estimate eps, e_dt, e_out;
  Estimate U_minus_dt, U_plus_dt;   // |U(t_c - dt)| and U(t_c + dt)
  Estimate t_out;                   // when the gap passes out_gap on the rebound
  Estimate t_apex, h_apex;
  bool rebound = false;             // the gap rises again by more than the scatter
  std::string note;                 // why a measure is missing, if one is
  // Sample ranges [first, last] of the approach (from the previous apex or
  // the record's start) and of the rebound (to its apex, or the record's end).
  std::size_t approach_first = 0, approach_last = 0, rebound_first = 0, rebound_last = 0;
};

struct BounceAnalysis {
  std::vector<BounceMeasures> bounces;
  double sigma_gap = 0, sigma_u = 0;  // sample scatter about the local quadratics
  bool has_u = false;
  int window = 0;
  double coverage = 0;
  double out_gap = 0;
  double extremum_threshold = 0;  // the gap must turn by more than this to count as a contact or an apex
  bool at_rest = false;           // the record ends in contact
  std::string method;             // the smoothing, stated for reports
};

// The smooth branch of a trajectory between two contacts, and the local fits
// on it. Indices are into the samples; the branch is [first, last].
class BranchFit {
 public:
  BranchFit(std::span<const double> t, std::span<const double> gap, std::span<const double> u, std::size_t first,
            std::size_t last, int window, double sigma_gap, double sigma_u, double coverage);
  Estimate gap_at(double tau) const;
  Estimate velocity_at(double tau) const;      // U = d gap/dt
  Estimate acceleration_at(double tau) const;  // dU/dt
  // The velocity from the quadratic alone at sample i (no uncertainty): the
  // cheap estimate for scans over the branch.
  double velocity_quick(std::size_t i) const;
  std::size_t first() const { return first_; }
  std::size_t last() const { return last_; }

 private:
  std::span<const double> t_, gap_, u_;
  std::size_t first_, last_;
  int window_;
  double sigma_gap_, sigma_u_, k_;
};

// Every bounce of the record. Throws InputError when the record cannot be
// judged: fewer samples than a fit needs, times not strictly increasing,
// non-finite values, a gap that never comes within out_gap of the wall, or a
// branch with fewer than `window` samples (the message names the bounce).
BounceAnalysis measure_bounces(std::span<const double> t, std::span<const double> gap, std::span<const double> u,
                               const BounceMeasureSettings& s);

// The sample scatter about local quadratics of `window` samples: the median
// residual variance over the record, scaled to the variance (chi-square median).
double local_scatter(std::span<const double> t, std::span<const double> y, int window);

}  // namespace bouncekit::reduced
