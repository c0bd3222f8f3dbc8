#include "bouncekit/reduced/sphere_wall.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <sstream>
#include <string>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/cvode.hpp"
#include "sphere_wall_ode.hpp"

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
using detail::Variable;

double run_time_estimate(const SphereWallParams& p) {
  const double U0 = std::abs(p.initial_velocity());
  return 4.0 * (p.h0 / std::max(U0, 0.05) + p.bounces * (p.St_t * (1.0 + 0.5 / p.rho_ratio) + 10.0));
}
}  // namespace

double sphere_wall_acceleration(const SphereWallParams& p, double h, double U, double history_integral) {
  const detail::Terms t = detail::terms_at(p, BrennerTable::instance(), h, U, false);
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

namespace {

// The events, located as roots: contact (h falls through h_min), apex (U
// falls through 0), the extremum of |U| on the way down (the peak: dU/dt rises
// through 0), t_end. A phase carries only those that can happen in it (a
// root function costs a dense-output evaluation every step): in time the
// first three; in the gap approaching the peak and t_end, its end point being
// the contact; in the gap receding t_end alone. The peak is off while the
// sphere starts at (or above) its local terminal velocity: then dU/dt starts
// at ~0 and never changes sign, V_inf = |U0|, and a root function that is
// zero at t0 would only confuse the root finder. It is switched on at the
// first contact. A change of variable or method is no root: it is decided
// after each step (where it happens does not matter; change_scheme).
enum class Root { contact, apex, peak, time_end };

// One run of simulate(): CVODE over phases of the motion, each in time or in
// the gap (sphere_wall_ode.hpp) and with Adams-Moulton or BDF, restarted at
// each contact and each change of variable or method. Measured over the
// bench grid (docs/performance.md): eq 5.5 in the gap form with Adams
// (orders to 12) takes 339 steps a run against 1028 for BDF in time, and 669
// for BDF in the gap form. Where the film's relaxation is fast against the
// motion (the quasi-static drainage, a start from rest) Adams is held to
// small steps by its stability: there BDF (h_min 1e-10, St_t 5: 641 278 steps
// with Adams, 4154 with BDF in time). The history states add relaxation
// modes down to tau ~ 1e-7, stiff throughout: BDF in time there (St 58,
// h_min 1e-4: 4989 steps; 6206 in the gap form, 109 000 with Adams).
class Run {
 public:
  // adams, bdf: CVODE memories from an earlier run to reuse where they fit (SphereWallSolver), or empty.
  Run(const SphereWallParams& p, const HistoryKernel& kernel, std::optional<Cvode>& adams, std::optional<Cvode>& bdf)
      : p_(p), ode_(p, kernel), n_(ode_.size()), phys_(n_), Y_(n_), gap_form_(!p.history.enabled), memory_{&adams, &bdf} {
    // Time limit: far beyond any physical approach (Stokes drainage brings
    // the gap down by e per unit time), so hitting it means something is wrong.
    t_approach_ = 1e3 * (p.h0 + 50.0) * (1.0 + p.St_t);  // per bounce
    t_limit_ = t_approach_ * p.bounces;
  }
  SphereWallResult go();

 private:
  struct Scheme {
    bool gap = false, adams = false;
    bool operator==(const Scheme&) const = default;
  };
  const SphereWallParams& p_;
  detail::SphereWallOde ode_;
  int n_;
  std::vector<double> phys_, Y_;  // phys_ = (h, U, z): the state after the last step
  bool gap_form_;  // else in time throughout, with BDF
  double t_ = 0.0, tout_ = 0.0, t_approach_ = 0.0, t_limit_ = 0.0;
  std::array<std::optional<Cvode>*, 2> memory_;  // Adams, BDF
  std::array<bool, 2> bound_{false, false};       // memory_[i] is this run's (callbacks bound to this Run)
  Cvode* cv_ = nullptr;                          // the current phase's
  Scheme scheme_;
  std::vector<Root> roots_;  // those of the current phase, in CVODE's order
  bool track_peak_ = false, awaiting_apex_ = false, reached_end_ = false;
  double V_inf_ = 0.0, camera_deadline_ = -1.0;
  int contacts_ = 0;
  long steps_ = 0, rhs_evals_ = 0;  // of the phases before the current one (CVODE's counters restart)
  Bounce current_;
  SphereWallResult out_;

  bool gap_phase() const { return scheme_.gap; }
  Scheme choose(double h, double U, double ln_h, const Scheme* now) const;
  void start_phase(double t, const std::vector<double>& phys, Scheme scheme);
  Cvode& memory(bool adams, double x);
  void set_roots(bool gap, bool toward);
  int roots(double x, const double* Y, double* g);
  void record(double t, const double* phys);
  void contact();
  void root_event();
  void change_scheme();
};

// The gap form needs U away from zero (the drag a fraction of the weight,
// with a hysteresis: no restart after restart where the drag hovers) and,
// approaching, the contact still ahead by more than round-off. Adams where
// the film's relaxation is slow against the motion, BDF where it is fast
// (again with a hysteresis). `now`: the current phase's scheme, null for a new start.
Run::Scheme Run::choose(double h, double U, double ln_h, const Scheme* now) const {
  if (!gap_form_) return {};
  const auto r = ode_.regime(h, U, ln_h);
  Scheme s;
  const double drag = now && now->gap ? detail::kGapLeaveDrag : detail::kGapEnterDrag;
  s.gap = U != 0.0 && (U > 0.0 || h > p_.h_min * (1.0 + 1e-9)) && r.drag >= drag * ode_.weight();
  const double stiff = now && !now->adams ? detail::kStiffLeave : detail::kStiffEnter;
  s.adams = r.stiffness < stiff;
  return s;
}

// The phase's CVODE memory, re-initialised at (x, Y_): created for this size
// and method if the one held does not fit.
Cvode& Run::memory(bool adams, double x) {
  std::optional<Cvode>& m = *memory_[adams ? 0 : 1];
  bool& bound = bound_[adams ? 0 : 1];
  if (cv_) {
    steps_ += cv_->num_steps();
    rhs_evals_ += cv_->num_rhs_evals();
  }
  if (bound) {
    m->reinit(x, Y_);
    return *m;
  }
  const auto method = adams ? Cvode::Method::adams : Cvode::Method::bdf;
  auto rhs = [this](double s, const double* y, double* f) { return ode_.rhs(s, y, f); };
  if (m && m->size() == n_ && m->method() == method) {
    m->set_rhs(rhs);
    m->reinit(x, Y_);
  } else {
    m.emplace(n_, rhs, x, Y_, Cvode::DenseSolver::sundials, method);
    m->set_max_steps(2'000'000);
  }
  m->set_error_weights([this](const double* y, double* w) { return ode_.weights(y, w); });
  m->set_jacobian([this](double s, const double* y, const double*, double* J) { return ode_.jacobian(s, y, J); });
  bound = true;
  return *m;
}

void Run::start_phase(double t, const std::vector<double>& phys, Scheme scheme) {
  const bool toward = phys[1] < 0.0;
  scheme_ = scheme;
  ode_.set_phase(scheme.gap ? Variable::gap : Variable::time, toward ? -1.0 : 1.0);
  double x = 0.0;
  ode_.to_integration(t, phys.data(), x, Y_.data());
  cv_ = &memory(scheme.adams, x);
  set_roots(scheme.gap, toward);
  if (scheme.gap) {
    const double x_end = toward ? -std::log(p_.h_min) : x + 50.0;  // the contact; or far beyond any apex
    cv_->set_stop_time(x_end);  // also replaces a stop left from an earlier phase
    tout_ = x_end;
  } else {
    cv_->set_stop_time(p_.t_end ? *p_.t_end : 1e300);
    tout_ = 2.0 * t_approach_;  // independent of p.bounces: same steps for bounce 1
  }
}

void Run::set_roots(bool gap, bool toward) {
  roots_.clear();
  std::vector<int> directions;
  auto add = [&](Root r, int direction) {
    roots_.push_back(r);
    directions.push_back(direction);
  };
  if (!gap) add(Root::contact, -1), add(Root::apex, -1);
  if (track_peak_ && (!gap || toward)) add(Root::peak, +1);
  if (gap && p_.t_end) add(Root::time_end, +1);  // in time it is the stop time
  cv_->set_roots(int(roots_.size()), [this](double s, const double* y, double* g) { return roots(s, y, g); },
                 directions);
}

int Run::roots(double x, const double* Y, double* g) {
  double t = 0.0;
  ode_.to_physical(x, Y, t, phys_.data());  // phys_ is rewritten after every step anyway
  const double h = phys_[0], U = phys_[1];
  if (!(h > kMinGap) || !std::isfinite(U)) return 1;
  for (std::size_t k = 0; k < roots_.size(); ++k) {
    switch (roots_[k]) {
      case Root::contact: g[k] = h - p_.h_min; break;
      case Root::apex: g[k] = U; break;
      case Root::peak:
        g[k] = track_peak_ ? ode_.acceleration(h, U, phys_.data() + 2, gap_phase() ? ode_.sigma() * x : NAN) : 1.0;
        break;
      case Root::time_end: g[k] = t - *p_.t_end; break;
    }
  }
  return 0;
}

void Run::record(double t, const double* phys) {
  if (!p_.record_trajectory && std::isnan(p_.camera_dt)) return;
  const double h = phys[0], U = phys[1];
  const double a = h > kMinGap && std::isfinite(U) ? ode_.acceleration(h, U, phys + 2) : NAN;
  out_.trajectory.push_back({t, h, U, a});
}

// The velocity jump of the dry collision, then a restart at h_min exactly.
void Run::contact() {
  const double U = phys_[1];
  out_.events.push_back({Event::Kind::contact, t_, phys_[0], U});
  ++contacts_;
  current_ = Bounce{};
  current_.V_inf = V_inf_;
  current_.V_impact = -U;
  current_.V_rebound = p_.e_dc * current_.V_impact;
  current_.t_contact = t_;
  current_.St = p_.St_t * V_inf_;
  current_.St_star = p_.St_t * (1.0 + 0.5 / p_.rho_ratio) * V_inf_;
  current_.eps = current_.V_rebound / V_inf_;
  current_.eps_over_edc = p_.e_dc > 0.0 ? current_.eps / p_.e_dc : 0.0;
  if (current_.V_rebound <= 0.0) {
    // e_dc = 0: the particle stops dead on its roughness.
    current_.rebound = false;
    current_.eps = current_.eps_over_edc = 0.0;
    out_.at_rest = true;
    out_.bounces.push_back(current_);
    return;
  }
  // The jump U- -> U+ is an impulsive acceleration: every history state z_i gains Delta U (history.hpp).
  std::vector<double> plus = phys_;
  plus[0] = p_.h_min;
  plus[1] = current_.V_rebound;
  for (int i = 2; i < n_; ++i) plus[i] += current_.V_rebound - U;
  track_peak_ = true;
  start_phase(t_, plus, choose(plus[0], plus[1], NAN, nullptr));
  phys_ = plus;
  record(t_, plus.data());
  if (!std::isnan(p_.camera_dt) && contacts_ <= p_.bounces) camera_deadline_ = t_ + p_.camera_dt;
  awaiting_apex_ = p_.gravity > 0.0;  // without gravity nothing brings the sphere back: no apex
  if (!awaiting_apex_) out_.bounces.push_back(current_);
}

void Run::root_event() {
  const auto info = cv_->root_info();
  auto fired = [&](Root r) {
    for (std::size_t k = 0; k < roots_.size(); ++k)
      if (roots_[k] == r) return info[k] != 0;
    return false;
  };
  const double h = phys_[0], U = phys_[1];
  using K = Event::Kind;
  if (fired(Root::contact)) return contact();
  if (fired(Root::time_end)) reached_end_ = true;
  if (fired(Root::apex)) {
    out_.events.push_back({K::apex, t_, h, U});
    if (awaiting_apex_) {
      // Apex of the rebound: the next approach starts here.
      current_.t_apex = t_;
      current_.h_apex = h;
      if (h - p_.h_min < p_.h_min) {
        current_.rebound = false;  // cannot clear its own roughness: rests at h_min
        current_.eps = current_.eps_over_edc = 0.0;
        out_.at_rest = true;
      }
      out_.bounces.push_back(current_);
      awaiting_apex_ = false;
    }
    V_inf_ = 0.0;  // the approach starts here (also after an upward launch, U0 > 0)
  } else if (fired(Root::peak)) {
    out_.events.push_back({K::peak, t_, h, U});
    if (U < 0.0) {
      V_inf_ = std::max(V_inf_, -U);  // located maximum of |U| on the way down
      // One maximum per approach; in the quasi-static drainage that follows
      // dU/dt hovers near zero and must not generate roots.
      track_peak_ = false;
    }
  }
  if (out_.events.size() > 100u * std::size_t(p_.bounces) + 100u)
    throw NumericalError("reduced model: " + std::to_string(out_.events.size()) + " root events by t = " + num(t_) +
                         " (h = " + num(h) + ", U = " + num(U) + "): the event logic is not converging");
}

// After each step: another variable or method where choose() asks for it.
void Run::change_scheme() {
  const Scheme next = choose(phys_[0], phys_[1], gap_phase() ? ode_.sigma() * cv_->t() : NAN, &scheme_);
  if (!(next == scheme_)) start_phase(t_, phys_, next);
}

SphereWallResult Run::go() {
  phys_[0] = p_.h0;
  phys_[1] = p_.initial_velocity();
  const double gravity_scale = std::max(p_.gravity, 1e-300) / (p_.St_t * (1.0 + p_.added_mass.value(p_.h0) / p_.rho_ratio));
  track_peak_ = sphere_wall_acceleration(p_, phys_[0], phys_[1]) < -1e-6 * gravity_scale;
  V_inf_ = std::max(0.0, -phys_[1]);
  start_phase(0.0, phys_, choose(phys_[0], phys_[1], NAN, nullptr));
  record(0.0, phys_.data());
  while (true) {
    const bool done = !awaiting_apex_ && contacts_ >= p_.bounces && t_ >= camera_deadline_;
    if (done || out_.at_rest || reached_end_ || (p_.t_end && t_ >= *p_.t_end)) break;
    if (t_ > t_limit_)
      throw NumericalError("reduced model: no " + std::string(awaiting_apex_ ? "apex" : "contact") + " by t = " +
                           num(t_) + " (h = " + num(phys_[0]) + ", U = " + num(phys_[1]) + "); St_t = " +
                           num(p_.St_t) + ", hmin = " + num(p_.h_min));
    const auto status = cv_->step(tout_);
    ode_.to_physical(cv_->t(), cv_->y().data(), t_, phys_.data());
    const double U = phys_[1];
    if (!std::isfinite(phys_[0]) || !std::isfinite(U) || !std::isfinite(t_))
      throw NumericalError("reduced model: non-finite state at t = " + num(t_));
    record(t_, phys_.data());
    if (U < 0.0) V_inf_ = std::max(V_inf_, -U);
    if (status == Cvode::Status::stop_time && gap_phase() && ode_.sigma() < 0.0) {
      contact();
      continue;
    }
    if (status == Cvode::Status::root) root_event();
    if (gap_form_ && !out_.at_rest) change_scheme();
  }
  out_.steps = steps_ + cv_->num_steps();
  out_.rhs_evals = rhs_evals_ + cv_->num_rhs_evals();
  out_.t_final = t_;
  return std::move(out_);
}

}  // namespace

struct SphereWallSolver::Impl {
  std::optional<Cvode> adams, bdf;
};

SphereWallSolver::SphereWallSolver() : impl_(std::make_unique<Impl>()) {}
SphereWallSolver::~SphereWallSolver() = default;
SphereWallSolver::SphereWallSolver(SphereWallSolver&&) noexcept = default;
SphereWallSolver& SphereWallSolver::operator=(SphereWallSolver&&) noexcept = default;

SphereWallResult simulate(const SphereWallParams& p) {
  SphereWallSolver solver;
  return solver.simulate(p);
}

SphereWallResult SphereWallSolver::simulate(const SphereWallParams& p) {
  p.validate();
  (void)BrennerTable::instance();
  HistoryKernel kernel;
  if (p.history.enabled) kernel = history_kernel_for(p);
  SphereWallResult out;
  try {
    Run run(p, kernel, impl_->adams, impl_->bdf);
    out = run.go();
  } catch (...) {
    impl_->adams.reset();  // a failed run leaves no memory half-way for the next
    impl_->bdf.reset();
    throw;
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
  if (p.history.enabled) {
    out.history.used = true;
    out.history.terms = int(kernel.w.size());
    out.history.coefficient = history_coefficient(p.St_t, p.rho_ratio);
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
