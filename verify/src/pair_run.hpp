#pragma once
// Two-disc collision cases (verify/cases/dkt-*.toml, singh2003.toml): a run of
// the case file with some lines replaced, its time series and its first
// contact, and the figures the checks share. Disc 1 leads (falls first).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {

struct PairRun {
  std::string label;  // for the figures' keys
  double h = 0, dt = 0, h_min = 0, d = 0, rho_p = 0, rho_f = 0, mu = 0, weight = 0, seconds = 0;
  double t_c = NAN, t_sep = NAN, gap_c = NAN, w_c = NAN, min_gap = NAN;  // the first contact (t_sep NaN: not ended)
  std::vector<double> t, y1, y2, v1, v2, u1, u2, gap, N;
};

// Runs verify/cases/<name>.toml with `variant` in dir (case_text.hpp) and reads it back.
PairRun run_pair(const std::string& name, const std::string& label, const CaseVariant& variant,
                 const std::filesystem::path& dir);

double re_max(const PairRun& r, double before = INFINITY);  // rho_f max(|v1|, |v2|) d / mu over t < before
double impact_stokes(const PairRun& r);                // rho_p w d / (9 mu), w the approach speed at the contact
double peak_approach_stokes(const PairRun& r);         // the same at the fastest approach before it
double largest_gap_after_contact(const PairRun& r, double window);  // over [t_c, t_c + window]
// The contact's guards, invariants: caught within 1% of h_min (unless
// gap_caught is NaN), and the smallest gap never below the catch window.
void add_contact_invariants(double gap_caught, double min_gap, double h_min, std::vector<Measurement>& items);
// max |v2(run) - v2(ref)| / max |v2(ref)| over ref's times before its contact: the grid or step dependence.
double velocity_change_before_contact(const PairRun& run, const PairRun& ref);
// max over both discs of |v(run, run_t0 + tau) - v(ref, ref_t0 + tau)| / max |v(ref)|, tau in
// [0, window] (shortened to what both runs cover): the motion after an event (a contact's start,
// a separation), shifted to its time. NaN if either time is.
double velocity_change_shifted(const PairRun& run, double run_t0, const PairRun& ref, double ref_t0, double window);

// v (top) and u (bottom) of both discs, one block per run; the file stem names the .dat and .png.
FigureRef draw_pair_velocity_figure(const CheckContext& ctx, const std::string& stem, const std::string& title,
                                    const std::vector<const PairRun*>& runs, const std::string& caption);
// N(t)'s two kinds of step: the first step of a contact carries the jump
// (eqs 4.9-4.10), so N there is its impulse over that step, J / dt; the
// others hold the pair together. The largest of each, and the lowest N.
struct NormalForceScale {
  double held = 0;                      // largest N outside the first steps
  double jump_N = 0, jump_J = 0, jump_t = 0;  // the largest first step: N, N dt and its time
  double lo = 0;                        // the lowest finite N (<= 0)
  bool jumps_off_scale() const { return held > 0 && jump_N > 3 * held; }
};
NormalForceScale normal_force_scale(const std::vector<double>& t, const std::vector<double>& N);
// N(t) of one run (the paper's Fig. 8), with a disc's buoyant weight in the caption.
FigureRef draw_normal_force_figure(const CheckContext& ctx, const std::string& stem, const std::string& title,
                                   const std::vector<double>& t, const std::vector<double>& N, double weight,
                                   const std::string& label);

}  // namespace bouncekit::verify
