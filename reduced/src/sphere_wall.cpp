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
}

double SphereWallParams::initial_velocity() const {
  return U0 ? *U0 : -gravity / (wall_drag ? brenner(h0).lambda : 1.0);
}

double sphere_wall_acceleration(const SphereWallParams& p, double h, double U) {
  const double lam = p.wall_drag ? BrennerTable::instance().lambda(h) : 1.0;
  return -(p.gravity + lam * U) / (p.St_t * (1.0 + p.added_mass.value(h) / p.rho_ratio));
}

SphereWallResult simulate(const SphereWallParams& p) {
  p.validate();
  const BrennerTable& table = BrennerTable::instance();
  const double inv_R = 1.0 / p.rho_ratio;

  // State y = (h, U). A gap below h_min can only appear inside a rejected
  // trial step; lambda is still defined there down to kMinGap.
  auto rhs = [&](double, const double* y, double* f) -> int {
    if (!(y[0] > kMinGap) || !std::isfinite(y[1])) return 1;  // recoverable: CVODE cuts the step
    double lam = 1.0, dlam = 0.0;
    if (p.wall_drag) table.lambda_and_slope(y[0], lam, dlam);
    f[0] = y[1];
    f[1] = -(p.gravity + lam * y[1]) / (p.St_t * (1.0 + p.added_mass.value(y[0]) * inv_R));
    return 0;
  };
  auto jac = [&](double, const double* y, const double*, double* J) -> int {
    if (!(y[0] > kMinGap)) return 1;
    double lam = 1.0, dlam = 0.0;
    if (p.wall_drag) table.lambda_and_slope(y[0], lam, dlam);
    const double m = p.St_t * (1.0 + p.added_mass.value(y[0]) * inv_R);
    const double dm = p.St_t * p.added_mass.slope(y[0]) * inv_R;
    const double force = -(p.gravity + lam * y[1]);
    J[0] = 0.0;                                   // d(dh/dt)/dh
    J[1] = -dlam * y[1] / m - force * dm / (m * m);  // d(dU/dt)/dh
    J[2] = 1.0;                                   // d(dh/dt)/dU
    J[3] = -lam / m;                              // d(dU/dt)/dU
    return 0;
  };
  // g0: contact (h falls through h_min); g1: apex (U falls through 0);
  // g2: extremum of |U| on the way down (dU/dt rises through 0). g2 is off
  // while the sphere starts at (or above) its local terminal velocity: then
  // dU/dt starts at ~0 and never changes sign, V_inf = |U0|, and a root
  // function that is zero at t0 would only confuse the root finder. It is
  // switched on at the first contact, where the integration restarts anyway.
  std::array<double, 2> y0{p.h0, p.initial_velocity()};
  const double gravity_scale = std::max(p.gravity, 1e-300) / (p.St_t * (1.0 + p.added_mass.value(p.h0) * inv_R));
  bool track_peak = sphere_wall_acceleration(p, y0[0], y0[1]) < -1e-6 * gravity_scale;
  auto roots = [&](double, const double* y, double* g) -> int {
    double f[2];
    if (rhs(0.0, y, f) != 0) return 1;
    g[0] = y[0] - p.h_min;
    g[1] = y[1];
    g[2] = track_peak ? f[1] : 1.0;
    return 0;
  };

  Cvode ode(2, rhs, 0.0, y0);
  // Gap errors are held to rtol of h_min; velocity errors to rtol of the
  // smallest velocity that matters: 1e-3 V_t near the rebound threshold, or
  // the quasi-static drainage velocity ~ h_min V_t/a when that is smaller.
  const std::array<double, 2> atol{p.rtol * p.h_min, p.rtol * std::min(1e-3, p.h_min)};
  ode.set_tolerances(p.rtol, atol);
  ode.set_jacobian(jac);
  const std::array<int, 3> dirs{-1, -1, +1};
  ode.set_roots(3, roots, dirs);
  ode.set_max_steps(2'000'000);

  SphereWallResult out;
  auto record = [&](double t, double h, double U) {
    if (!p.record_trajectory && std::isnan(p.camera_dt)) return;
    out.trajectory.push_back({t, h, U, sphere_wall_acceleration(p, h, U)});
  };
  record(0.0, y0[0], y0[1]);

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
    if (done || out.at_rest) break;
    if (ode.t() > t_limit) {
      throw NumericalError("reduced model: no " + std::string(awaiting_apex ? "apex" : "contact") +
                           " by t = " + num(ode.t()) + " (h = " + num(ode.y()[0]) + ", U = " + num(ode.y()[1]) +
                           "); St_t = " + num(p.St_t) + ", hmin = " + num(p.h_min));
    }
    const auto status = ode.step(2.0 * t_approach);  // independent of p.bounces: same steps for bounce 1
    const double t = ode.t(), h = ode.y()[0], U = ode.y()[1];
    if (!std::isfinite(h) || !std::isfinite(U))
      throw NumericalError("reduced model: non-finite state at t = " + num(t));
    record(t, h, U);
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
      const std::array<double, 2> yplus{p.h_min, current.V_rebound};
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
      record(t, yplus[0], yplus[1]);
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
  return out;
}

}  // namespace bouncekit::reduced
