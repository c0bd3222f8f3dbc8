// Elastohydrodynamic collision, Davis, Serayssol & Hinch (1986). The
// equations, the scaling and the numerical method are in ehd.hpp.
#include "bouncekit/reduced/ehd.hpp"

#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_ellint.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/reduced/cvode.hpp"
#include "bouncekit/reduced/gsl.hpp"
#include "ehd_system.hpp"

namespace bouncekit::reduced {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

// Gauss-Legendre nodes and weights on [a, b] from GSL's fixed tables.
struct GaussRule {
  std::vector<double> x, w;  // on [-1, 1]
  explicit GaussRule(int n) {
    gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(std::size_t(n));
    if (!t) throw NumericalError("gsl_integration_glfixed_table_alloc failed");
    for (int i = 0; i < n; ++i) {
      double xi = 0, wi = 0;
      gsl_integration_glfixed_point(-1.0, 1.0, std::size_t(i), &xi, &wi, t);
      x.push_back(xi);
      w.push_back(wi);
    }
    gsl_integration_glfixed_table_free(t);
  }
};

// K(k) with k = 2 sqrt(c s)/(c + s), complete elliptic integral of the first kind.
double kernel_K(double c, double s) {
  const double k = 2.0 * std::sqrt(c * s) / (c + s);
  gsl_sf_result r;
  gsl::check(gsl_sf_ellint_Kcomp_e(std::min(k, 1.0 - 1e-16), GSL_PREC_DOUBLE, &r), "gsl_sf_ellint_Kcomp_e");
  return r.val;
}

// K(k) + ln k' with k' = |c - s|/(c + s), the smooth remainder near s = c.
// K = R_F(0, k'^2, 1) (Carlson; what gsl_sf_ellint_Kcomp evaluates), called
// with k'^2 directly so that 1 - k^2 is not formed by cancellation.
double kernel_K_plus_log(double c, double s) {
  const double kp = std::abs(c - s) / (c + s);
  gsl_sf_result r;
  gsl::check(gsl_sf_ellint_RF_e(0.0, kp * kp, 1.0, GSL_PREC_DOUBLE, &r), "gsl_sf_ellint_RF_e");
  return r.val + std::log(kp);
}

// Int_a^b (alpha + beta s) ln|c - s| ds, exactly.
double log_moment(double a, double b, double c, double alpha, double beta) {
  auto F0 = [](double u) { return u == 0.0 ? 0.0 : u * std::log(std::abs(u)) - u; };
  auto F1 = [](double u) { return u == 0.0 ? 0.0 : 0.5 * u * u * std::log(std::abs(u)) - 0.25 * u * u; };
  const double ua = a - c, ub = b - c;
  return (alpha + beta * c) * (F0(ub) - F0(ua)) + beta * (F1(ub) - F1(ua));
}

}  // namespace

double EhdGrid::resolved_rho_a(double epsilon) const {
  if (rho_a > 0.0) return rho_a;
  // The deformation matters where the gap is ~ eps^{2/5} x0, i.e. rho ~ eps^{1/5}.
  const double e = std::max(epsilon, 1e-12);
  return std::clamp(0.5 * std::pow(e, 0.2), 0.02, 1.0);
}

EhdOperator::EhdOperator(int n, double rho_max, double rho_a) : n_(n), rho_a_(rho_a) {
  gsl::init();
  if (n < 8 || n > 4000) throw InputError("--n (EHD grid) must be in [8, 4000] (got " + std::to_string(n) + ")");
  if (!(rho_max > 1.0 && rho_max <= 1e4))
    throw InputError("--rho-max must be in (1, 1e4] (got " + num(rho_max) + ")");
  if (!(rho_a > 0.0 && rho_a < rho_max)) throw InputError("EHD grid stretching rho_a must be in (0, rho_max)");
  auto I = std::make_shared<Impl>();
  const int N = n;
  I->N = N;
  const double S = std::asinh(rho_max / rho_a);
  I->rho.resize(N + 1);
  for (int i = 0; i <= N; ++i) I->rho[i] = rho_a * std::sinh(S * double(i) / double(N));
  I->rho[N] = rho_max;
  const auto& r = I->rho;
  I->half_rho2.resize(N + 1);
  for (int i = 0; i <= N; ++i) I->half_rho2[i] = 0.5 * r[i] * r[i];
  I->A.resize(N);
  I->s.resize(N);
  // Faces: rho_f,k^2 = rho_k^2 + rho_k L + L^2/3 (L = rho_{k+1} - rho_k), which
  // makes each control area equal the mass of its hat function, Int hat_i rho
  // drho (the midpoint to second order; rho_1/sqrt(3) next to the axis).
  // Then A K is symmetric up to quadrature error, including the axis row.
  double prev = 0.0;
  for (int i = 0; i < N; ++i) {
    const double L = r[i + 1] - r[i];
    const double rf = std::sqrt(r[i] * r[i] + r[i] * L + L * L / 3.0);
    I->A[i] = 0.5 * (rf * rf - prev * prev);
    I->s[i] = rf * rf / (3.0 * (r[i + 1] * r[i + 1] - r[i] * r[i]));
    prev = rf;
  }

  // Boussinesq kernel rows at nodes 0..N, columns: the hat functions of nodes 0..N-1.
  const GaussRule far(8), near(16);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(N + 1, N);
  for (int i = 0; i <= N; ++i) {
    const double c = r[i];
    for (int q = 0; q < N; ++q) {
      const double a = r[q], bq = r[q + 1], L = bq - a;
      const double dist = c < a ? a - c : (c > bq ? c - bq : 0.0);
      double left = 0.0, right = 0.0;  // Int hat_q G ds, Int hat_{q+1} G ds
      if (c == 0.0 || dist >= 2.0 * L) {
        // Smooth integrand (at c = 0, G = pi/2 exactly): Gauss-Legendre.
        for (std::size_t g = 0; g < far.x.size(); ++g) {
          const double sg = 0.5 * (a + bq) + 0.5 * L * far.x[g], wg = 0.5 * L * far.w[g];
          const double G = c == 0.0 ? M_PI / 2 : sg / (c + sg) * kernel_K(c, sg);
          left += wg * G * (bq - sg) / L;
          right += wg * G * (sg - a) / L;
        }
      } else {
        // G = g(s)[K + ln k' + ln(c+s)] - (g(s) - g(c)) ln|c-s| - g(c) ln|c-s|, g(s) = s/(c+s), g(c) = 1/2:
        // the first two terms are bounded (Gauss), the last is integrated exactly.
        for (std::size_t g = 0; g < near.x.size(); ++g) {
          const double sg = 0.5 * (a + bq) + 0.5 * L * near.x[g], wg = 0.5 * L * near.w[g];
          const double gs = sg / (c + sg);
          const double smooth = gs * (kernel_K_plus_log(c, sg) + std::log(c + sg)) -
                                (gs - 0.5) * std::log(std::abs(c - sg));
          left += wg * smooth * (bq - sg) / L;
          right += wg * smooth * (sg - a) / L;
        }
        left -= 0.5 * log_moment(a, bq, c, bq / L, -1.0 / L);
        right -= 0.5 * log_moment(a, bq, c, -a / L, 1.0 / L);
      }
      K(i, q) += left;
      if (q + 1 < N) K(i, q + 1) += right;
    }
  }
  // Symmetrise M = A K (the discrete <P, W>) so that the elastic energy is a quadratic form.
  Eigen::MatrixXd M(N, N);
  for (int i = 0; i < N; ++i) M.row(i) = I->A[i] * K.row(i);
  const Eigen::MatrixXd Ms = 0.5 * (M + M.transpose());
  asymmetry_ = (M - M.transpose()).cwiseAbs().maxCoeff() / M.cwiseAbs().maxCoeff();
  I->Kp.resize(N, N);
  for (int i = 0; i < N; ++i) I->Kp.row(i) = Ms.row(i) / I->A[i];
  I->Kout = K.row(N);
  Eigen::LLT<Eigen::MatrixXd> llt(Ms);
  if (llt.info() != Eigen::Success)
    throw NumericalError("EHD operator: the symmetrised Boussinesq matrix is not positive definite (n = " +
                         std::to_string(N) + ", rho_a = " + num(rho_a) + ")");
  Eigen::MatrixXd Adiag = Eigen::MatrixXd::Zero(N, N);
  for (int i = 0; i < N; ++i) Adiag(i, i) = I->A[i];
  I->C = llt.solve(Adiag);
  I->b = I->C * Eigen::VectorXd::Ones(N);
  rho_ = I->rho;
  area_ = I->A;
  impl_ = std::move(I);
}

double EhdOperator::rigid_force(double X, double Xdot) const {
  const auto& I = *impl_;
  std::vector<double> H(n_ + 1), P;
  for (int i = 0; i <= n_; ++i) H[i] = X + I.half_rho2[i];
  I.quasi_steady(H, Xdot, P);
  double F = 0.0;
  for (int i = 0; i < n_; ++i) F += I.A[i] * P[i];
  return F / 3.0;
}

std::vector<double> EhdOperator::deformation(std::span<const double> P) const {
  if (P.size() != std::size_t(n_)) throw InputError("EhdOperator::deformation: need n nodal pressures");
  const auto& I = *impl_;
  Eigen::Map<const Eigen::VectorXd> Pv(P.data(), n_);
  const Eigen::VectorXd W = I.Kp * Pv;
  std::vector<double> out(W.data(), W.data() + n_);
  out.push_back(I.Kout.dot(Pv));
  return out;
}

double EhdOperator::rigid_force_exact_truncated(double X, double Xdot) const {
  // P = -3 Xdot (1/H^2 - 1/Hm^2); Int P rho drho = Int_X^Hm P dH.
  const double Hm = X + 0.5 * rho_max() * rho_max();
  return -Xdot * ((1.0 / X - 1.0 / Hm) - (Hm - X) / (Hm * Hm));
}

std::shared_ptr<const EhdOperator> ehd_operator(const EhdParams& p) {
  static std::mutex m;
  static std::map<std::tuple<int, double, double>, std::shared_ptr<const EhdOperator>> cache;
  const double ra = p.grid.resolved_rho_a(p.epsilon);
  const auto key = std::make_tuple(p.grid.n, p.grid.rho_max, ra);
  std::lock_guard lock(m);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  auto op = std::make_shared<const EhdOperator>(p.grid.n, p.grid.rho_max, ra);
  cache[key] = op;
  return op;
}

void EhdParams::validate() const {
  require(std::isfinite(St) && St > 0.0 && St <= 1e6, "--St must be in (0, 1e6] (got " + num(St) + ")");
  require(std::isfinite(epsilon) && epsilon >= 0.0 && epsilon <= 1.0,
          "--epsilon must be in [0, 1] (0: rigid sphere) (got " + num(epsilon) + ")");
  require(epsilon == 0.0 || epsilon >= 1e-12, "--epsilon must be 0 (rigid) or >= 1e-12 (got " + num(epsilon) + ")");
  require(grid.n >= 8 && grid.n <= 4000, "--n (EHD grid nodes) must be in [8, 4000] (got " + std::to_string(grid.n) + ")");
  require(std::isfinite(grid.rho_max) && grid.rho_max > 1.0 && grid.rho_max <= 1e4,
          "--rho-max must be in (1, 1e4] (got " + num(grid.rho_max) + ")");
  require(grid.rho_a >= 0.0 && grid.rho_a < grid.rho_max, "EHD grid rho_a must be in [0, rho_max)");
  require(rtol >= 1e-12 && rtol <= 1e-3, "--rtol must be in [1e-12, 1e-3] (got " + num(rtol) + ")");
  require(t_max >= 0.0 && std::isfinite(t_max), "EHD t_max must be >= 0 (0: automatic)");
  require(snapshots >= 0 && snapshots <= 100, "EHD snapshots must be in [0, 100]");
}


double ehd_stokes(double m, double V0, double mu, double R) { return m * V0 / (6 * std::numbers::pi * mu * R * R); }

double ehd_elasticity(double theta, double mu, double V0, double R, double x0) {
  return 4.0 * theta * mu * V0 * std::pow(R, 1.5) / std::pow(x0, 2.5);
}

EhdResult simulate_ehd(const EhdParams& p, std::shared_ptr<const EhdOperator> op_ptr) {
  p.validate();
  const auto t_start = std::chrono::steady_clock::now();
  if (!op_ptr) op_ptr = ehd_operator(p);
  const auto& op = op_ptr->impl();
  const int N = op.N;
  EhdSystem sys(op, p.St, p.epsilon);
  const int n = sys.size();
  const bool rigid = sys.rigid();
  const int iX = rigid ? 0 : N, iV = iX + 1, iD = iX + 2;

  // Initial state: X = 1, X' = -1 and the quasi-steady film at that gap (for
  // eps > 0 the deformation is found by damped fixed-point iteration).
  std::vector<double> y0(n, 0.0);
  y0[iX] = 1.0;
  y0[iV] = -1.0;
  if (!rigid) {
    Eigen::VectorXd Pv;
    if (!quasi_steady_elastic(op, p.epsilon, 1.0, -1.0, Pv))
      throw NumericalError("EHD initial film: the quasi-steady deformation at X = 1 did not converge (eps = " +
                           num(p.epsilon) + "; try a smaller --epsilon)");
    for (int i = 0; i < N; ++i) y0[i] = Pv[i];
  }

  Cvode cv(n, [&sys](double, const double* y, double* f) { return sys.rhs(y, f); }, 0.0, y0,
           rigid ? Cvode::DenseSolver::sundials : Cvode::DenseSolver::eigen_lu);
  std::vector<double> atol(n);
  for (int i = 0; i < n; ++i) atol[i] = p.rtol * 1e-3;  // pressure, in mu V R/x0^2 (>= O(1) where it matters)
  atol[iX] = p.rtol * 1e-5;                              // gaps down to ~1e-4 x0
  atol[iV] = p.rtol * 1e-3;
  atol[iD] = p.rtol * 1e-3 * 3.0 * p.St;                 // D is 3 St times the dissipated energy
  cv.set_tolerances(p.rtol, atol);
  long jac_evals = 0;
  if (!rigid && p.analytic_jacobian)
    cv.set_jacobian([&sys, &jac_evals](double, const double* y, const double*, double* J) {
      ++jac_evals;
      return sys.jacobian(y, J);
    });
  const std::array<int, 2> dirs{+1, +1};
  cv.set_roots(2, [iX, iV](double, const double* y, double* g) {
    g[0] = y[iX] - 1.0;  // back at the initial separation
    g[1] = y[iV];        // the turn: X' crosses 0 upward
    return 0;
  }, dirs);
  cv.set_max_steps(200000);
  const double t_max = p.t_max > 0.0 ? p.t_max : 200.0 + 20.0 * p.St;
  cv.set_stop_time(t_max);

  EhdResult res;
  res.rho = op.rho;
  res.x_min = 1.0;
  res.h_min = INFINITY;
  res.h_min_rebound = INFINITY;
  std::vector<std::vector<double>> profiles;  // P at every step, if recorded
  double E0 = 0.0;
  bool turned = false;  // set when the root X' = 0 fires; the step that lands on it counts as compression
  auto record = [&](double t, const double* y) {
    if (!sys.film(y)) throw NumericalError("EHD: the film closed (h <= 0) at t = " + num(t));
    const double F = sys.force(), E = sys.elastic(), D = y[iD] / (3.0 * p.St);
    double hmin = INFINITY, pmax = -INFINITY;
    for (int i = 0; i <= N; ++i) hmin = std::min(hmin, sys.H[i]), pmax = std::max(pmax, sys.P[i]);
    res.trace.push_back({t, y[iX], y[iV], F, hmin, pmax, E, D});
    if (p.record_profiles) profiles.emplace_back(sys.P.begin(), sys.P.end());
    double pmin = INFINITY;
    for (int i = 0; i <= N; ++i) pmin = std::min(pmin, sys.P[i]);
    res.p_min = std::min(res.p_min, pmin);
    if (!turned) {
      res.h_min = std::min(res.h_min, hmin);
      res.p_max = std::max(res.p_max, pmax);
    } else {
      res.h_min_rebound = std::min(res.h_min_rebound, hmin);
    }
    res.force_max = std::max(res.force_max, F);
    res.elastic_max = std::max(res.elastic_max, E);
    res.x_min = std::min(res.x_min, y[iX]);
    if (res.trace.size() == 1) E0 = E;
    const double total = 0.5 * y[iV] * y[iV] + E + D;
    res.energy_error = std::max(res.energy_error, std::abs(total - (0.5 + E0)) / 0.5);
    return E;
  };
  record(0.0, y0.data());

  for (;;) {
    const auto status = cv.step(t_max);
    const double t = cv.t();
    const auto y = cv.y();
    const double E = record(t, y.data());
    const double X = y[iX], V = y[iV];
    if (status == Cvode::Status::root) {
      const auto info = cv.root_info();
      if (info[1] != 0 && !turned) turned = true, res.t_turn = t;
      if (info[0] != 0 && turned) {
        res.returned = true;
        res.e = V;
        res.t_return = t;
        break;
      }
    }
    if (status == Cvode::Status::stop_time) break;
    if (turned) {
      res.v_rebound_max = std::max(res.v_rebound_max, V);
      // Once the elastic energy is spent the film is a rigid lubrication
      // damper: St dV = -phi dX/X with phi <= 1, so X cannot exceed X exp(St V / phi).
      // With phi >= 0.95 (checked: truncation and grid lower it by < 1%), no return is certain when:
      if (V <= 0.0 || (E < 1e-6 * res.ke_in && X * std::exp(p.St * V / 0.95) < 1.0)) break;
    } else if (V > -1e-10 && E < 1e-9 * res.ke_in) {
      break;  // at rest on the film (rigid: X -> exp(-St)); nothing is left to drive a rebound
    }
  }
  const auto& last = res.trace.back();
  res.ke_out = 0.5 * last.v * last.v;
  res.elastic_end = last.elastic;
  res.dissipated = last.dissipated;
  res.steps = cv.num_steps();
  res.rhs_evals = cv.num_rhs_evals();
  res.jac_evals = jac_evals;

  // Contact time: full width at half maximum of the force pulse (linear interpolation between steps).
  {
    const auto& tr = res.trace;
    const double half = 0.5 * res.force_max;
    double t1 = NAN, t2 = NAN;
    for (std::size_t k = 1; k < tr.size(); ++k) {
      if (std::isnan(t1) && tr[k].force >= half)
        t1 = tr[k - 1].t + (half - tr[k - 1].force) / (tr[k].force - tr[k - 1].force) * (tr[k].t - tr[k - 1].t);
      if (!std::isnan(t1) && tr[k - 1].force >= half && tr[k].force < half)
        t2 = tr[k - 1].t + (tr[k - 1].force - half) / (tr[k - 1].force - tr[k].force) * (tr[k].t - tr[k - 1].t);
    }
    // The rigid force is largest at the start (X = 1) or as the sphere stalls: the width is then not a contact time.
    res.t_contact = (std::isnan(t1) || std::isnan(t2) || tr.front().force >= half) ? NAN : t2 - t1;
  }

  if (p.record_profiles && p.snapshots > 0) {
    // Evenly in time over the part of the run where the force exceeds 5% of its peak.
    const auto& tr = res.trace;
    double ta = tr.front().t, tb = tr.back().t;
    for (const auto& q : tr)
      if (q.force >= 0.05 * res.force_max) { ta = q.t; break; }
    for (auto it = tr.rbegin(); it != tr.rend(); ++it)
      if (it->force >= 0.05 * res.force_max) { tb = it->t; break; }
    for (int s = 0; s < p.snapshots; ++s) {
      const double ts = p.snapshots == 1 ? ta : ta + (tb - ta) * double(s) / double(p.snapshots - 1);
      std::size_t best = 0;
      for (std::size_t k = 0; k < tr.size(); ++k)
        if (std::abs(tr[k].t - ts) < std::abs(tr[best].t - ts)) best = k;
      EhdSnapshot snap{tr[best].t, tr[best].x, tr[best].v, tr[best].force, {}, profiles[best], {}};
      Eigen::Map<const Eigen::VectorXd> Pv(snap.p.data(), N);
      snap.w.assign(N + 1, 0.0);
      if (!rigid) {
        const Eigen::VectorXd W = p.epsilon * (op.Kp * Pv);
        for (int i = 0; i < N; ++i) snap.w[i] = W[i];
        snap.w[N] = p.epsilon * op.Kout.dot(Pv);
      }
      snap.h.resize(N + 1);
      for (int i = 0; i <= N; ++i) snap.h[i] = snap.x + op.half_rho2[i] + snap.w[i];
      res.snapshots.push_back(std::move(snap));
    }
  }
  if (!p.record_trace) res.trace.clear();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

std::vector<EhdCurvePoint> ehd_curve(const EhdParams& base, std::span<const double> St, int jobs) {
  std::vector<EhdCurvePoint> out(St.size());
  for (std::size_t k = 0; k < St.size(); ++k) {
    EhdParams p = base;
    p.St = St[k];
    p.validate();  // all points before any thread starts
    out[k].St = St[k];
  }
  if (St.empty()) return out;
  const auto op = ehd_operator(base);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < out.size();) {
      try {
        EhdParams p = base;
        p.St = out[k].St;
        p.record_trace = false;
        p.record_profiles = false;
        out[k].r = simulate_ehd(p, op);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = out.size();
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < std::max(1, std::min<int>(jobs, int(St.size()))); ++t) pool.emplace_back(worker);
    worker();
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

double ehd_critical_stokes(const EhdParams& base, double lo, double hi, double rel_tol) {
  const auto op = ehd_operator(base);
  auto returns = [&](double St) {
    EhdParams p = base;
    p.St = St;
    p.record_trace = false;
    return simulate_ehd(p, op).returned;
  };
  if (returns(lo)) throw NumericalError("EHD critical St: the sphere already returns at St = " + num(lo));
  if (!returns(hi)) throw NumericalError("EHD critical St: the sphere does not return at St = " + num(hi));
  while (hi - lo > rel_tol * hi) {
    const double mid = std::sqrt(lo * hi);
    (returns(mid) ? hi : lo) = mid;
  }
  return std::sqrt(lo * hi);
}

std::vector<EhdCurvePoint> write_ehd_curve_dat(const std::filesystem::path& dat, double epsilon, double St_lo,
                                               double St_hi, int n, int jobs, const EhdParams& base) {
  if (!(St_lo > 0.0 && St_hi > St_lo)) throw InputError("EHD curve: need 0 < St_lo < St_hi");
  if (n < 2 || n > 10000) throw InputError("EHD curve: number of points must be in [2, 10000]");
  EhdParams b = base;
  b.epsilon = epsilon;
  b.St = St_lo;
  b.validate();
  std::vector<double> St(n);
  for (int k = 0; k < n; ++k) St[k] = St_lo * std::pow(St_hi / St_lo, double(k) / double(n - 1));
  const auto pts = ehd_curve(b, St, jobs);
  AtomicFile f(dat);
  auto& o = f.stream();
  o.precision(10);
  o << "# bouncekit EHD theory curve: Davis, Serayssol & Hinch (1986), elastic sphere on a rigid wall\n"
    << "# eps = " << epsilon << ", grid n = " << b.grid.n << ", rho_max = " << b.grid.rho_max
    << ", rho_a = " << b.grid.resolved_rho_a(epsilon) << ", rtol = " << b.rtol << "\n"
    << "# e = rebound velocity at the initial separation x0 / approach velocity at x0 (0: no return)\n"
    << "# columns (comma-separated): St e h_min/x0 p_max/(mu V R/x0^2) t_contact/(x0/V) returned\n";
  for (const auto& q : pts)
    o << q.St << "," << q.r.e << "," << q.r.h_min << "," << q.r.p_max << "," << q.r.t_contact << ","
      << int(q.r.returned) << "\n";
  f.commit();
  return pts;
}

}  // namespace bouncekit::reduced
