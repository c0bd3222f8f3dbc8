#pragma once
// Inverse estimates with the reduced model (sphere_wall.hpp):
//   infer_roughness  the roughness height h_min that reproduces a measured eps;
//   propagate        a Monte-Carlo band on eps from uncertain inputs.
#include <cstdint>
#include <string>
#include <vector>

#include "bouncekit/reduced/sphere_wall.hpp"

namespace bouncekit::reduced {

struct RoughnessEstimate {
  double h_min = 0;        // / a
  double eps = 0;          // the model's eps at h_min (equals the target within eps_tol)
  double St = 0, St_star = 0;
  int model_runs = 0;
  double eps_smoothest = 0, eps_roughest = 0;  // eps at the ends of the search range
  double h_lo = 0, h_hi = 0;                   // the search range / a
};

// Largest roughness height searched: asperities taller than a tenth of the
// radius are not roughness, and the film model behind eq 5.5 means nothing there.
inline constexpr double kMaxRoughness = 0.1;

// eps(h_min) rises monotonically with h_min (§5.3): Brent's method in
// ln h_min over [kMinContactGap, min(h0/2, kMaxRoughness)] to |eps - target| <= eps_tol.
// `base.h_min` is ignored. Throws InputError, with the reachable range, when
// no h_min reproduces `eps` (eps > e_dc, eps above what the roughest sphere
// reaches, or eps inside the no-rebound gap at low St).
RoughnessEstimate infer_roughness(const SphereWallParams& base, double eps, double eps_tol = 1e-7);

// St_t of a nondimensional run whose impact Stokes number is St_impact: the
// sphere starts at its local terminal velocity, so V_inf = 1/lambda(h0) and
// St = St_t / lambda(h0). InputError unless St_impact is finite and > 0.
double terminal_stokes(double St_impact, double h0);

// An uncertain input: "name=spec" with spec one of
//   X±s  or X+-s      normal, standard deviation s (X±s% : s percent of X)
//   X*[a,b]           log-uniform between a X and b X
//   [a,b]             uniform between a and b
// Names: St, rho-ratio, hmin, edc. Samples outside a parameter's valid range
// are redrawn (a truncated distribution), e.g. e_dc stays in [0, 1].
struct Uncertain {
  enum class Kind { normal, log_uniform, uniform } kind;
  std::string name;
  double a = 0, b = 0;       // normal: mean, sd; log-uniform and uniform: the ends
  double centre = 0;         // X of X±s and X*[a,b]
  // Moves a normal or log-uniform distribution to a new centre, keeping its
  // relative width (sweeps apply one spec at every grid point). InputError for uniform.
  Uncertain recentred(double x) const;
};
std::vector<Uncertain> parse_uncertainty(const std::string& spec);  // InputError naming the bad item

struct Band {
  double median = 0, lo = 0, hi = 0;  // 2.5%, 50%, 97.5% quantiles
  double mean = 0, sd = 0;
  int samples = 0;
};

struct UncertaintyResult {
  Band eps, eps_over_edc;
  std::vector<double> eps_samples;  // in sampling order
};

// Monte Carlo over the uncertain inputs around `base` (reproducible for a seed).
UncertaintyResult propagate(const SphereWallParams& base, const std::vector<Uncertain>& inputs, int samples,
                            std::uint64_t seed, int jobs);

}  // namespace bouncekit::reduced
