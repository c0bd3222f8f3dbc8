#include "bouncekit/reduced/sphere_wall.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <string>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/cvode.hpp"

namespace bouncekit::reduced {
namespace {

std::string num(double v) { return fmt_g(v); }

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

// Cubic Hermite interpolation in the recorded trajectory (values and slopes at
// each internal step): fourth order, well below the integration tolerance.
double velocity_at(const std::vector<TrajectoryPoint>& tr, double t) {
  auto it = std::lower_bound(tr.begin(), tr.end(), t, [](const TrajectoryPoint& p, double v) { return p.t < v; });
  if (it == tr.end() || it == tr.begin()) return (it == tr.begin() && it->t == t) ? it->U : NAN;
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double dt = b.t - a.t;
  if (dt <= 0.0) return a.U;
  const double s = (t - a.t) / dt;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * a.U + h10 * dt * a.dUdt + h01 * b.U + h11 * dt * b.dUdt;
}

}  // namespace

void SphereWallParams::validate() const {
  require(std::isfinite(St_t) && St_t > 0.0, "St must be a finite number > 0 (got " + num(St_t) + ")");
  require(std::isfinite(rho_ratio) && rho_ratio > 1.0,
          "rho-ratio rho_p/rho_f must be finite and > 1 so the sphere settles (got " + num(rho_ratio) + ")");
  require(std::isfinite(h0) && h0 > 0.0 && h0 <= 1e6, "h0/a must be in (0, 1e6] (got " + num(h0) + ")");
  require(std::isfinite(h_min) && h_min >= kMinContactGap && h_min < h0,
          "hmin/a must be in [1e-10, h0) with h0 = " + num(h0) + " (got " + num(h_min) + ")");
  require(std::isfinite(e_dc) && e_dc >= 0.0 && e_dc <= 1.0, "edc must be in [0, 1] (got " + num(e_dc) + ")");
  require(bounces >= 1 && bounces <= 1000, "bounces must be in [1, 1000] (got " + std::to_string(bounces) + ")");
  if (U0) require(std::isfinite(*U0), "U0 must be finite");
  require(std::isnan(camera_dt) || camera_dt > 0.0, "camera dt must be > 0 (got " + num(camera_dt) + ")");
  require(rtol >= 1e-14 && rtol <= 1e-3, "rtol must be in [1e-14, 1e-3] (got " + num(rtol) + ")");
  require(std::isfinite(gravity) && gravity >= 0.0, "gravity factor must be finite and >= 0");
  if (t_end) require(std::isfinite(*t_end) && *t_end > 0.0, "t_end must be finite and > 0 (got " + num(*t_end) + ")");
  if (history.enabled) {
    require(std::isnan(history.t_min) || (std::isfinite(history.t_min) && history.t_min > 0.0),
            "history-tmin must be finite and > 0 (got " + num(history.t_min) + ")");
    require(std::isnan(history.t_max) || (std::isfinite(history.t_max) && history.t_max > 0.0 && history.t_max <= 1e9),
            "history-tmax must be in (0, 1e9] (got " + num(history.t_max) + ")");
    // Observed: at rtol 1e-12 the error test near contact asks for steps below
    // the time resolution of t ~ 20 (the fastest history modes have tau ~ 1e-7).
    require(rtol >= 1e-11, "--rtol must be >= 1e-11 with --history (got " + num(rtol) +
                               "): tighter, the fastest history modes need steps below the resolution of t");
    require(history.nodes_per_decade >= 1.0 && history.nodes_per_decade <= 10.0,
            "history nodes per decade must be in [1, 10] (got " + num(history.nodes_per_decade) + ")");
  }
}

double SphereWallParams::initial_velocity() const {
  return U0 ? *U0 : -gravity / (wall_drag ? brenner(h0).lambda : 1.0);
}

namespace {
// Force and "mass" of the model at (h, U): m dU/dt = F - B (history integral).
struct Terms {
  double F, dF_dh, dF_dU, m, dm_dh;
};
Terms terms_at(const SphereWallParams& p, const BrennerTable& table, double h, double U, bool derivatives) {
  const double inv_R = 1.0 / p.rho_ratio;
  double lam = 1.0, dlam = 0.0;
  if (p.wall_drag) table.lambda_and_slope(h, lam, dlam);
  Terms t{};
  t.m = p.St_t * (1.0 + p.added_mass.value(h) * inv_R);
  t.F = -(p.gravity + lam * U);
  double cm1 = 0.0;
  if (p.added_mass_gradient || derivatives) cm1 = p.added_mass.slope(h);
  const double k = 0.5 * p.St_t * inv_R;  // (St_t / 2R) C_M' U^2
  if (p.added_mass_gradient) t.F -= k * cm1 * U * U;
  if (derivatives) {
    t.dm_dh = p.St_t * cm1 * inv_R;
    t.dF_dh = -dlam * U;
    t.dF_dU = -lam;
    if (p.added_mass_gradient) {
      t.dF_dh -= k * p.added_mass.curvature(h) * U * U;
      t.dF_dU -= 2.0 * k * cm1 * U;
    }
  }
  return t;
}

double run_time_estimate(const SphereWallParams& p) {
  const double U0 = std::abs(p.initial_velocity());
  return 4.0 * (p.h0 / std::max(U0, 0.05) + p.bounces * (p.St_t * (1.0 + 0.5 / p.rho_ratio) + 10.0));
}
}  // namespace

double sphere_wall_acceleration(const SphereWallParams& p, double h, double U, double history_integral) {
  const Terms t = terms_at(p, BrennerTable::instance(), h, U, false);
  const double B = p.history.enabled ? history_coefficient(p.St_t, p.rho_ratio) : 0.0;
  return (t.F - B * history_integral) / t.m;
}

HistoryKernel history_kernel_for(const SphereWallParams& p) {
  const double t_min = std::isnan(p.history.t_min) ? 0.1 * p.h_min : p.history.t_min;
  const double t_max = !std::isnan(p.history.t_max) ? p.history.t_max : (p.t_end ? *p.t_end : run_time_estimate(p));
  if (!(t_max > t_min))
    throw InputError("history kernel range: --history-tmin (t_min = " + num(t_min) + ") must be below --history-tmax (t_max = " +
                     num(t_max) + ")");
  return fit_history_kernel(t_min, t_max, p.history.nodes_per_decade);
}

SphereWallResult simulate(const SphereWallParams& p) {
  p.validate();
  const BrennerTable& table = BrennerTable::instance();
  const double inv_R = 1.0 / p.rho_ratio;

  // State y = (h, U, z_1..z_K): the z_i are the history states (none without
  // the history force), dz_i/dt = dU/dt - z_i/tau_i.
  HistoryKernel kernel;
  if (p.history.enabled) kernel = history_kernel_for(p);
  const int nz = int(kernel.w.size());
  const int n = 2 + nz;
  const double B = p.history.enabled ? history_coefficient(p.St_t, p.rho_ratio) : 0.0;
  auto history_integral = [&](const double* y) {
    double I = 0.0;
    for (int i = 0; i < nz; ++i) I += kernel.w[i] * y[2 + i];
    return I;
  };

  // A gap below h_min can only appear inside a rejected trial step; lambda is
  // still defined there down to kMinGap.
  auto rhs = [&](double, const double* y, double* f) -> int {
    if (!(y[0] > kMinGap) || !std::isfinite(y[1])) return 1;  // recoverable: CVODE cuts the step
    const Terms t = terms_at(p, table, y[0], y[1], false);
    f[0] = y[1];
    f[1] = (t.F - B * history_integral(y)) / t.m;
    for (int i = 0; i < nz; ++i) f[2 + i] = f[1] - y[2 + i] / kernel.tau[i];
    return 0;
  };
  auto jac = [&](double, const double* y, const double*, double* J) -> int {
    if (!(y[0] > kMinGap)) return 1;
    const Terms t = terms_at(p, table, y[0], y[1], true);
    const double force = t.F - B * history_integral(y);
    std::fill(J, J + std::size_t(n) * std::size_t(n), 0.0);
    // Row 1 (dU/dt): d/dh, d/dU, d/dz_j.
    std::vector<double> row(n, 0.0);
    row[0] = t.dF_dh / t.m - force * t.dm_dh / (t.m * t.m);
    row[1] = t.dF_dU / t.m;
    for (int j = 0; j < nz; ++j) row[2 + j] = -B * kernel.w[j] / t.m;
    J[0 + n * 1] = 1.0;  // d(dh/dt)/dU
    for (int j = 0; j < n; ++j) {
      J[1 + n * j] = row[j];
      for (int i = 0; i < nz; ++i) J[(2 + i) + n * j] = row[j];  // dz_i/dt = dU/dt - z_i/tau_i
    }
    for (int i = 0; i < nz; ++i) J[(2 + i) + n * (2 + i)] -= 1.0 / kernel.tau[i];
    return 0;
  };
  // g0: contact (h falls through h_min); g1: apex (U falls through 0);
  // g2: extremum of |U| on the way down (dU/dt rises through 0). g2 is off
  // while the sphere starts at (or above) its local terminal velocity: then
  // dU/dt starts at ~0 and never changes sign, V_inf = |U0|, and a root
  // function that is zero at t0 would only confuse the root finder. It is
  // switched on at the first contact, where the integration restarts anyway.
  std::vector<double> y0(n, 0.0);
  y0[0] = p.h0;
  y0[1] = p.initial_velocity();
  const double gravity_scale = std::max(p.gravity, 1e-300) / (p.St_t * (1.0 + p.added_mass.value(p.h0) * inv_R));
  bool track_peak = sphere_wall_acceleration(p, y0[0], y0[1]) < -1e-6 * gravity_scale;
  std::vector<double> fbuf(n);
  auto roots = [&](double, const double* y, double* g) -> int {
    if (rhs(0.0, y, fbuf.data()) != 0) return 1;
    g[0] = y[0] - p.h_min;
    g[1] = y[1];
    g[2] = track_peak ? fbuf[1] : 1.0;
    return 0;
  };

  Cvode ode(n, rhs, 0.0, y0);
  // Gap errors are held to rtol of h_min; velocity errors (and the history
  // states, which are velocities) to rtol of the smallest velocity that
  // matters: 1e-3 V_t near the rebound threshold, or the quasi-static drainage
  // velocity ~ h_min V_t/a when that is smaller.
  std::vector<double> atol(n, p.rtol * std::min(1e-3, p.h_min));
  atol[0] = p.rtol * p.h_min;
  ode.set_tolerances(p.rtol, atol);
  ode.set_jacobian(jac);
  const std::array<int, 3> dirs{-1, -1, +1};
  ode.set_roots(3, roots, dirs);
  ode.set_max_steps(2'000'000);
  if (p.t_end) ode.set_stop_time(*p.t_end);

  SphereWallResult out;
  auto record = [&](double t, const double* y) {
    if (!p.record_trajectory && std::isnan(p.camera_dt)) return;
    if (rhs(t, y, fbuf.data()) != 0) fbuf[1] = NAN;
    out.trajectory.push_back({t, y[0], y[1], fbuf[1]});
  };
  record(0.0, y0.data());

  // Time limit: far beyond any physical approach (Stokes drainage brings the
  // gap down by e per unit time), so hitting it means something is wrong.
  const double t_approach = 1e3 * (p.h0 + 50.0) * (1.0 + p.St_t);  // per bounce; also CVODE's tout
  const double t_limit = t_approach * p.bounces;
  double V_inf = std::max(0.0, -y0[1]);
  double camera_deadline = -1.0;
  int contacts = 0;
  long steps_before_reinit = 0, rhs_before_reinit = 0;  // CVODE counters restart at each re-init
  Bounce current;
  bool awaiting_apex = false;

  while (true) {
    const bool done = !awaiting_apex && contacts >= p.bounces && ode.t() >= camera_deadline;
    if (done || out.at_rest || (p.t_end && ode.t() >= *p.t_end)) break;
    if (ode.t() > t_limit) {
      throw NumericalError("reduced model: no " + std::string(awaiting_apex ? "apex" : "contact") +
                           " by t = " + num(ode.t()) + " (h = " + num(ode.y()[0]) + ", U = " + num(ode.y()[1]) +
                           "); St_t = " + num(p.St_t) + ", hmin = " + num(p.h_min));
    }
    const auto status = ode.step(2.0 * t_approach);  // independent of p.bounces: same steps for bounce 1
    const double t = ode.t(), h = ode.y()[0], U = ode.y()[1];
    if (!std::isfinite(h) || !std::isfinite(U))
      throw NumericalError("reduced model: non-finite state at t = " + num(t));
    record(t, ode.y().data());
    if (U < 0.0) V_inf = std::max(V_inf, -U);
    if (status != Cvode::Status::root) continue;

    const auto info = ode.root_info();
    using K = Event::Kind;
    out.events.push_back({info[0] ? K::contact : (info[1] ? K::apex : K::peak), t, h, U});
    if (info[0] != 0) {
      // Contact: the velocity jump of the dry collision, then restart at h_min exactly.
      ++contacts;
      current = Bounce{};
      current.V_inf = V_inf;
      current.V_impact = -U;
      current.V_rebound = p.e_dc * current.V_impact;
      current.t_contact = t;
      current.St = p.St_t * V_inf;
      current.St_star = p.St_t * (1.0 + 0.5 * inv_R) * V_inf;
      current.eps = current.V_rebound / V_inf;
      current.eps_over_edc = p.e_dc > 0.0 ? current.eps / p.e_dc : 0.0;
      // The jump U- -> U+ is an impulsive acceleration: every history state
      // z_i gains Delta U (history.hpp).
      std::vector<double> yplus(ode.y().begin(), ode.y().end());
      yplus[0] = p.h_min;
      yplus[1] = current.V_rebound;
      for (int i = 0; i < nz; ++i) yplus[2 + i] += current.V_rebound - U;
      if (current.V_rebound <= 0.0) {
        // e_dc = 0: the particle stops dead on its roughness.
        current.rebound = false;
        current.eps = current.eps_over_edc = 0.0;
        out.at_rest = true;
        out.bounces.push_back(current);
        break;
      }
      track_peak = true;
      steps_before_reinit += ode.num_steps();
      rhs_before_reinit += ode.num_rhs_evals();
      ode.reinit(t, yplus);
      record(t, yplus.data());
      if (!std::isnan(p.camera_dt) && contacts <= p.bounces) camera_deadline = t + p.camera_dt;
      awaiting_apex = p.gravity > 0.0;  // without gravity nothing brings the sphere back: no apex
      if (!awaiting_apex) out.bounces.push_back(current);
    } else if (info[1] != 0 && awaiting_apex) {
      // Apex of the rebound: the next approach starts here.
      current.t_apex = t;
      current.h_apex = h;
      if (h - p.h_min < p.h_min) {
        current.rebound = false;  // cannot clear its own roughness: rests at h_min
        current.eps = current.eps_over_edc = 0.0;
        out.at_rest = true;
      }
      out.bounces.push_back(current);
      awaiting_apex = false;
      V_inf = 0.0;
    } else if (info[1] != 0) {
      V_inf = 0.0;  // apex of an upward launch (U0 > 0): the approach starts here
    } else if (info[2] != 0 && U < 0.0) {
      V_inf = std::max(V_inf, -U);  // located maximum of |U| on the way down
      // One maximum per approach; in the quasi-static drainage that follows
      // dU/dt hovers near zero and must not generate roots.
      track_peak = false;
    }
    if (out.events.size() > 100u * std::size_t(p.bounces) + 100u)
      throw NumericalError("reduced model: " + std::to_string(out.events.size()) + " root events by t = " + num(t) +
                           " (h = " + num(h) + ", U = " + num(U) + "): the event logic is not converging");
  }

  if (!std::isnan(p.camera_dt)) {
    for (auto& b : out.bounces) {
      const double before = velocity_at(out.trajectory, b.t_contact - p.camera_dt);
      const double after = velocity_at(out.trajectory, b.t_contact + p.camera_dt);
      if (std::isfinite(before) && std::isfinite(after) && before != 0.0) b.e_camera = after / std::abs(before);
    }
  }
  if (out.bounces.size() > std::size_t(p.bounces)) {
    out.bounces.resize(p.bounces);  // extras seen while waiting for the camera
    out.at_rest = !out.bounces.back().rebound;  // at_rest describes the last reported bounce
  }
  out.steps = steps_before_reinit + ode.num_steps();
  out.rhs_evals = rhs_before_reinit + ode.num_rhs_evals();
  out.t_final = ode.t();
  if (p.history.enabled) {
    out.history.used = true;
    out.history.terms = nz;
    out.history.coefficient = B;
    out.history.t_min = kernel.t_min;
    out.history.t_max = kernel.t_max;
    out.history.kernel_error_fit = kernel.max_rel_error(kernel.t_min, kernel.t_max, 1000);
    out.history.kernel_error_run =
        out.t_final > kernel.t_min ? kernel.max_rel_error(kernel.t_min, out.t_final, 1000) : 0.0;
    out.history.kernel_at_zero = kernel.at_zero();
  }
  return out;
}

SphereWallParams basset_release_case(double St_t, double rho_ratio, bool history) {
  SphereWallParams p;
  p.St_t = St_t;
  p.rho_ratio = rho_ratio;
  p.e_dc = 0.97;
  p.h0 = 1e6;  // never reaches the wall
  p.h_min = 1e-3;
  p.U0 = 0.0;
  p.wall_drag = false;
  p.added_mass.model = AddedMassModel::constant;
  p.history.enabled = history;
  p.history.t_min = 1e-6;
  p.t_end = 20.0 * St_t;
  p.record_trajectory = true;
  return p;
}

}  // namespace bouncekit::reduced
