#pragma once
// The runs of the low-Re sphere-wall checks (cfd-vs-reduced-lowre,
// cfd-roughness-slope, cfd-legendre-beta, film-lowre-lubrication,
// film-rigid-limit): verify/cases/vs-reduced-lowre.toml with a variant, the
// CFD's bounce read back and the reduced model (eq 5.5) started from the
// CFD's state at the gap kStartGap a.
#include <cmath>
#include <filesystem>
#include <vector>

#include "bouncekit/cfd/film.hpp"

namespace bouncekit::verify {

constexpr double kStartGap = 3.0;  // gap / a at which the model takes the CFD's state

// One bounce, in units of a and V_t, time from the start state.
struct LowReBounce {
  double St = NAN, St_star = NAN, V_inf = NAN, V_c = NAN, eps = NAN, e_camera = NAN, h_apex = NAN, t_c = NAN;
  std::vector<double> t, h, U;  // the trajectory from the start state
};

struct LowReRun {
  int per_a = 0, max_outer = 0;
  double dt = 0, seconds = 0, Re = NAN, gap_c = NAN, h_start = NAN, U_start = NAN, t_start = NAN;
  double St_t = NAN, rho_ratio = NAN, h_min = NAN, e_dc = NAN;
  LowReBounce cfd, model;
};

// A variant of the case file: a/h = per_a (dt with h), max_outer iterations
// per step, and optionally another roughness (h_min / a) or density ratio
// (the gravity then keeps V_t = 1, so only St changes), and an earlier end.
struct LowReVariant {
  int per_a = 16, max_outer = 30;  // the case file's
  double h_min = NAN, rho_p = NAN, t_end = NAN;
  cfd::FilmSettings film{};  // the case file's "none" unless set
};

// The variant run in dir and measured, the model beside it.
LowReRun run_lowre_variant(const LowReVariant& w, const std::filesystem::path& dir);
// The same, run once per process for a variant and a report root (RunOnce):
// cfd-roughness-slope and cfd-legendre-beta share the case file's run.
LowReRun run_lowre(const LowReVariant& w, const std::filesystem::path& dir);
// The reduced model (eq 5.5) from the CFD's state at the start gap, with roughness h_min / a.
LowReBounce model_bounce(const LowReRun& r, double h_min);

}  // namespace bouncekit::verify
