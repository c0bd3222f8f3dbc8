#include "bouncekit/reduced/inverse.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "bouncekit/error.hpp"
#include "bouncekit/number.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/gsl.hpp"

namespace bouncekit::reduced {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double eps_at(SphereWallParams p, double h_min) {
  p.h_min = h_min;
  p.record_trajectory = false;
  return simulate(p).bounces.front().eps;
}
}  // namespace

double terminal_stokes(double St_impact, double h0) {
  if (!(std::isfinite(St_impact) && St_impact > 0)) throw InputError("--St-impact must be a finite number > 0");
  return St_impact * brenner(h0).lambda;
}

RoughnessEstimate infer_roughness(const SphereWallParams& base, double eps, double eps_tol) {
  if (!std::isfinite(eps) || eps <= 0.0)
    throw InputError("--eps must be a finite number > 0 (got " + num(eps) + "); eps = 0 is any sphere at rest");
  if (eps > base.e_dc)
    throw InputError("--eps " + num(eps) + " exceeds e_dc = " + num(base.e_dc) +
                     ": the fluid only removes momentum, so no roughness height gives eps > e_dc");
  RoughnessEstimate out;
  out.h_lo = kMinContactGap;
  out.h_hi = std::min(0.5 * base.h0, kMaxRoughness);
  SphereWallParams probe = base;
  probe.h_min = out.h_lo;
  probe.validate();
  out.eps_smoothest = eps_at(base, out.h_lo);
  out.eps_roughest = eps_at(base, out.h_hi);
  out.model_runs = 2;
  if (eps > out.eps_roughest)
    throw InputError("--eps " + num(eps) + " is above what even the roughest sphere reaches at this St (eps = " +
                     num(out.eps_roughest) + " at h_min/a = " + num(out.h_hi) +
                     "): no h_min reproduces it; raise St or check e_dc");
  if (eps < out.eps_smoothest)
    throw InputError("--eps " + num(eps) + " is below the model's eps for the smoothest sphere (" +
                     num(out.eps_smoothest) + " at h_min/a = 1e-10): no h_min reproduces it at this St");
  // Brent in s = ln h_min; eps(s) is increasing and smooth except at the
  // no-rebound threshold, where it jumps from 0.
  const auto h_of = [&](double s) { return std::clamp(std::exp(s), out.h_lo, out.h_hi); };  // exp(log x) may round below x
  const double s = gsl::find_root(
      [&](double x) {
        ++out.model_runs;
        return eps_at(base, h_of(x)) - eps;
      },
      std::log(out.h_lo), std::log(out.h_hi), 1e-9, 0.0, "infer-roughness");
  out.h_min = h_of(s);
  SphereWallParams p = base;
  p.h_min = out.h_min;
  const Bounce b = simulate(p).bounces.front();
  ++out.model_runs;
  out.eps = b.eps;
  out.St = b.St;
  out.St_star = b.St_star;
  if (std::abs(out.eps - eps) > eps_tol)
    throw InputError("--eps " + num(eps) + " falls in the jump of eps at the no-rebound threshold (h_min/a = " +
                     num(out.h_min) + " gives eps = " + num(out.eps) + "): no h_min reproduces it");
  return out;
}

// ---------------------------------------------------------------------------

std::vector<Uncertain> parse_uncertainty(const std::string& spec) {
  std::vector<Uncertain> out;
  const std::string forms = " (forms: edc=0.97±0.02, St=58±5%, hmin=1e-4*[0.5,2], rho-ratio=[7,9])";
  auto number = [&](const std::string& s, const std::string& item) {
    std::string why;
    if (const auto v = parse_decimal(s, &why)) return *v;  // decimal only, as every flag
    throw InputError("--uncertainty item '" + item + "': '" + s + "' is not a finite number: it " + why + forms);
  };
  std::size_t start = 0;
  // Items are separated by commas outside brackets.
  std::vector<std::string> items;
  int depth = 0;
  for (std::size_t i = 0; i <= spec.size(); ++i) {
    if (i == spec.size() || (spec[i] == ',' && depth == 0)) {
      items.push_back(spec.substr(start, i - start));
      start = i + 1;
    } else if (spec[i] == '[') {
      ++depth;
    } else if (spec[i] == ']') {
      --depth;
    }
  }
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--uncertainty item '" + item + "' has no '='" + forms);
    Uncertain u;
    u.name = item.substr(0, eq);
    if (u.name == "e_dc") u.name = "edc";
    if (u.name == "h_min") u.name = "hmin";
    if (u.name != "St" && u.name != "rho-ratio" && u.name != "hmin" && u.name != "edc")
      throw InputError("--uncertainty: unknown parameter '" + u.name + "' (one of St, rho-ratio, hmin, edc)");
    for (const auto& prev : out)
      if (prev.name == u.name) throw InputError("--uncertainty: '" + u.name + "' given twice");
    const std::string v = item.substr(eq + 1);
    const std::string pm = "\xC2\xB1";  // ±
    std::size_t at;
    if ((at = v.find(pm)) != std::string::npos || (at = v.find("+-")) != std::string::npos) {
      const std::size_t len = v.compare(at, pm.size(), pm) == 0 ? pm.size() : 2;
      u.kind = Uncertain::Kind::normal;
      u.a = u.centre = number(v.substr(0, at), item);
      std::string sd = v.substr(at + len);
      const bool percent = !sd.empty() && sd.back() == '%';
      if (percent) sd.pop_back();
      u.b = number(sd, item) * (percent ? std::abs(u.a) / 100.0 : 1.0);
      if (!(u.b > 0)) throw InputError("--uncertainty item '" + item + "': the standard deviation must be > 0");
    } else if ((at = v.find("*[")) != std::string::npos && v.back() == ']') {
      u.kind = Uncertain::Kind::log_uniform;
      const double x = u.centre = number(v.substr(0, at), item);
      const std::string inner = v.substr(at + 2, v.size() - at - 3);
      const auto c = inner.find(',');
      if (c == std::string::npos) throw InputError("--uncertainty item '" + item + "': expected X*[a,b]" + forms);
      u.a = x * number(inner.substr(0, c), item);
      u.b = x * number(inner.substr(c + 1), item);
      if (!(u.a > 0 && u.b > u.a))
        throw InputError("--uncertainty item '" + item + "': log-uniform needs 0 < a X < b X");
    } else if (!v.empty() && v.front() == '[' && v.back() == ']') {
      u.kind = Uncertain::Kind::uniform;
      const std::string inner = v.substr(1, v.size() - 2);
      const auto c = inner.find(',');
      if (c == std::string::npos) throw InputError("--uncertainty item '" + item + "': expected [a,b]" + forms);
      u.a = number(inner.substr(0, c), item);
      u.b = number(inner.substr(c + 1), item);
      if (!(u.b > u.a)) throw InputError("--uncertainty item '" + item + "': uniform needs a < b");
    } else {
      throw InputError("--uncertainty item '" + item + "' is not of a known form" + forms);
    }
    out.push_back(u);
  }
  if (out.empty()) throw InputError("--uncertainty is empty" + forms);
  return out;
}

Uncertain Uncertain::recentred(double x) const {
  Uncertain u = *this;
  if (kind == Kind::uniform)
    throw InputError("--uncertainty: '" + name + "' varies over the sweep grid, so give it a relative form "
                     "(X±s% or X*[a,b]), not [a,b]");
  const double f = x / centre;
  u.centre = x;
  u.a = a * f;
  u.b = b * std::abs(f);
  return u;
}

namespace {
struct RngFree {
  void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};

void set(SphereWallParams& p, const std::string& name, double v) {
  if (name == "St") p.St_t = v;
  else if (name == "rho-ratio") p.rho_ratio = v;
  else if (name == "hmin") p.h_min = v;
  else if (name == "edc") p.e_dc = v;
}

bool admissible(const SphereWallParams& p) {
  return p.St_t > 0 && p.rho_ratio > 1 && p.h_min >= kMinContactGap && p.h_min < p.h0 && p.e_dc >= 0 &&
         p.e_dc <= 1;
}

Band band(std::vector<double> v) {
  Band b;
  b.samples = int(v.size());
  gsl_sort(v.data(), 1, v.size());
  b.median = gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), 0.5);
  b.lo = gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), 0.025);
  b.hi = gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), 0.975);
  b.mean = gsl_stats_mean(v.data(), 1, v.size());
  b.sd = v.size() > 1 ? gsl_stats_sd(v.data(), 1, v.size()) : 0.0;
  return b;
}
}  // namespace

UncertaintyResult propagate(const SphereWallParams& base, const std::vector<Uncertain>& inputs, int samples,
                            std::uint64_t seed, int jobs) {
  if (samples < 10 || samples > 10'000'000)
    throw InputError("--samples must be in [10, 10000000] (got " + std::to_string(samples) + ")");
  // Draw every sample first, from one generator: the result does not depend on the thread count.
  std::unique_ptr<gsl_rng, RngFree> rng(gsl_rng_alloc(gsl_rng_mt19937));
  if (!rng) throw NumericalError("gsl_rng_alloc failed");
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  std::vector<SphereWallParams> draws(samples, base);
  for (auto& p : draws) {
    for (int attempt = 0;; ++attempt) {
      for (const auto& u : inputs) {
        double v = 0;
        switch (u.kind) {
          case Uncertain::Kind::normal: v = u.a + gsl_ran_gaussian(rng.get(), u.b); break;
          case Uncertain::Kind::uniform: v = gsl_ran_flat(rng.get(), u.a, u.b); break;
          case Uncertain::Kind::log_uniform:
            v = std::exp(gsl_ran_flat(rng.get(), std::log(u.a), std::log(u.b)));
            break;
        }
        set(p, u.name, v);
      }
      if (admissible(p)) break;
      if (attempt > 1000)
        throw InputError("--uncertainty: fewer than 1 in 1000 draws are valid inputs; narrow the distributions");
    }
  }
  std::vector<double> eps(samples), ratio(samples);
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex m;
  auto worker = [&] {
    for (int k; (k = next.fetch_add(1)) < samples;) {
      try {
        const Bounce b = simulate(draws[k]).bounces.front();
        eps[k] = b.eps;
        ratio[k] = b.eps_over_edc;
      } catch (...) {
        std::lock_guard lock(m);
        if (!failure) failure = std::current_exception();
        next = samples;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < std::max(1, jobs); ++t) pool.emplace_back(worker);
    worker();
  }
  if (failure) std::rethrow_exception(failure);
  UncertaintyResult r;
  r.eps = band(eps);
  r.eps_over_edc = band(ratio);
  r.eps_samples = std::move(eps);
  return r;
}

}  // namespace bouncekit::reduced
