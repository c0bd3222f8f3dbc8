#include "sphere_wall_ode.hpp"

#include <algorithm>
#include <cmath>

namespace bouncekit::reduced::detail {

Terms terms_at(const SphereWallParams& p, const BrennerTable& table, double h, double U, bool derivatives,
               double ln_h) {
  const double inv_R = 1.0 / p.rho_ratio;
  double lam = 1.0, dlam = 0.0;
  if (p.wall_drag) {
    if (std::isnan(ln_h)) table.lambda_and_slope(h, lam, dlam);
    else table.lambda_and_slope(h, ln_h, lam, dlam);
  }
  Terms t;
  t.lambda = lam;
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

SphereWallOde::SphereWallOde(const SphereWallParams& p, const HistoryKernel& kernel)
    : p_(p), table_(BrennerTable::instance()), kernel_(kernel), nz_(int(kernel.w.size())) {
  B_ = p.history.enabled ? history_coefficient(p.St_t, p.rho_ratio) : 0.0;
  inv_R_ = 1.0 / p.rho_ratio;
  weight_ = std::max(p.gravity, 1e-3);
  atol_h_ = p.rtol * p.h_min;
  atol_U_ = p.rtol * std::min(1e-3, p.h_min);
}

double SphereWallOde::history_integral(const double* z) const {
  double I = 0.0;
  for (int i = 0; i < nz_; ++i) I += kernel_.w[i] * z[i];
  return I;
}

double SphereWallOde::acceleration(double h, double U, const double* z, double ln_h) const {
  const Terms t = terms_at(p_, table_, h, U, false, ln_h);
  return (t.F - B_ * history_integral(z)) / t.m;
}

SphereWallOde::Regime SphereWallOde::regime(double h, double U, double ln_h) const {
  double lam = 1.0, dlam = 0.0;
  if (p_.wall_drag) {
    if (std::isnan(ln_h)) table_.lambda_and_slope(h, lam, dlam);
    else table_.lambda_and_slope(h, ln_h, lam, dlam);
  }
  // The mass without its added part, St_t: a bound is enough to choose a method.
  const double speed = std::abs(U);
  return {lam * speed, speed > 0.0 ? lam * h / (p_.St_t * speed) : std::numeric_limits<double>::infinity()};
}

void SphereWallOde::to_integration(double t, const double* phys, double& x, double* Y) const {
  if (var_ == Variable::time) {
    x = t;
    std::copy(phys, phys + size(), Y);
    return;
  }
  x = sigma_ * std::log(phys[0]);
  Y[0] = t;
  Y[1] = std::log(std::abs(phys[1]));
  std::copy(phys + 2, phys + size(), Y + 2);
}

void SphereWallOde::to_physical(double x, const double* Y, double& t, double* phys) const {
  if (var_ == Variable::time) {
    t = x;
    std::copy(Y, Y + size(), phys);
    return;
  }
  t = Y[0];
  phys[0] = std::exp(sigma_ * x);
  phys[1] = sigma_ * std::exp(Y[1]);
  std::copy(Y + 2, Y + size(), phys + 2);
}

int SphereWallOde::rhs(double x, const double* Y, double* F) const {
  return var_ == Variable::time ? rhs_time(Y, F) : rhs_gap(x, Y, F);
}

int SphereWallOde::jacobian(double x, const double* Y, double* J) const {
  return var_ == Variable::time ? jacobian_time(Y, J) : jacobian_gap(x, Y, J);
}

// A gap below h_min can only appear inside a rejected trial step; lambda is
// still defined there down to kMinGap.
int SphereWallOde::rhs_time(const double* y, double* f) const {
  if (!(y[0] > kMinGap) || !std::isfinite(y[1])) return 1;  // recoverable: CVODE cuts the step
  const Terms t = terms_at(p_, table_, y[0], y[1], false);
  f[0] = y[1];
  f[1] = (t.F - B_ * history_integral(y + 2)) / t.m;
  for (int i = 0; i < nz_; ++i) f[2 + i] = f[1] - y[2 + i] / kernel_.tau[i];
  return 0;
}

int SphereWallOde::jacobian_time(const double* y, double* J) const {
  if (!(y[0] > kMinGap)) return 1;
  const int n = size();
  const Terms t = terms_at(p_, table_, y[0], y[1], true);
  const double force = t.F - B_ * history_integral(y + 2);
  std::fill(J, J + std::size_t(n) * std::size_t(n), 0.0);
  // Row 1 (dU/dt): d/dh, d/dU, d/dz_j; each dz_i/dt = dU/dt - z_i/tau_i repeats it.
  auto row = [&](int j) {
    if (j == 0) return t.dF_dh / t.m - force * t.dm_dh / (t.m * t.m);
    if (j == 1) return t.dF_dU / t.m;
    return -B_ * kernel_.w[j - 2] / t.m;
  };
  J[0 + n * 1] = 1.0;  // d(dh/dt)/dU
  for (int j = 0; j < n; ++j) {
    const double r = row(j);
    J[1 + n * j] = r;
    for (int i = 0; i < nz_; ++i) J[(2 + i) + n * j] = r;
  }
  for (int i = 0; i < nz_; ++i) J[(2 + i) + n * (2 + i)] -= 1.0 / kernel_.tau[i];
  return 0;
}

int SphereWallOde::rhs_gap(double x, const double* Y, double* F) const {
  if (!std::isfinite(Y[1]) || Y[1] > 700.0) return 1;  // a trial iterate out of range: recoverable
  const double h = std::exp(sigma_ * x), U = sigma_ * std::exp(Y[1]), r = h / std::abs(U);
  if (!(h > kMinGap)) return 1;
  const Terms t = terms_at(p_, table_, h, U, false, sigma_ * x);
  const double a = (t.F - B_ * history_integral(Y + 2)) / t.m;
  F[0] = r;
  F[1] = r * a / U;
  for (int i = 0; i < nz_; ++i) F[2 + i] = r * (a - Y[2 + i] / kernel_.tau[i]);
  return 0;
}

// With r = e^{sigma x - q} and U = sigma e^q: dr/dq = -r, dU/dq = U; a depends
// on q through U (da/dq = U da/dU) and on z_j (da/dz_j = -B w_j/m); t enters nothing.
int SphereWallOde::jacobian_gap(double x, const double* Y, double* J) const {
  if (!std::isfinite(Y[1]) || Y[1] > 700.0) return 1;
  const int n = size();
  const double h = std::exp(sigma_ * x), U = sigma_ * std::exp(Y[1]), r = h / std::abs(U);
  const Terms t = terms_at(p_, table_, h, U, true, sigma_ * x);
  const double a = (t.F - B_ * history_integral(Y + 2)) / t.m, a_U = t.dF_dU / t.m;
  std::fill(J, J + std::size_t(n) * std::size_t(n), 0.0);
  J[0 + n * 1] = -r;                      // d(dt/dx)/dq
  J[1 + n * 1] = r * (a_U - 2.0 * a / U);  // d(dq/dx)/dq
  for (int i = 0; i < nz_; ++i) J[(2 + i) + n * 1] = -r * (a - Y[2 + i] / kernel_.tau[i]) + r * U * a_U;
  for (int j = 0; j < nz_; ++j) {
    const double a_z = -B_ * kernel_.w[j] / t.m;
    J[1 + n * (2 + j)] = r * a_z / U;
    for (int i = 0; i < nz_; ++i) J[(2 + i) + n * (2 + j)] = r * a_z;
    J[(2 + j) + n * (2 + j)] -= r / kernel_.tau[j];
  }
  return 0;
}

// The error weights 1/(rtol |y_i| + atol_i), as CVodeSVtolerances forms them,
// with atol_i by phase (header).
int SphereWallOde::weights(const double* Y, double* w) const {
  const double rtol = p_.rtol;
  if (var_ == Variable::time) {
    w[0] = 1.0 / (rtol * std::abs(Y[0]) + atol_h_);
    w[1] = 1.0 / (rtol * std::abs(Y[1]) + atol_U_);
  } else {
    w[0] = 1.0 / (rtol * std::abs(Y[0]) + rtol);
    w[1] = 1.0 / rtol;
  }
  for (int i = 0; i < nz_; ++i) w[2 + i] = 1.0 / (rtol * std::abs(Y[2 + i]) + atol_U_);
  return 0;
}

}  // namespace bouncekit::reduced::detail
