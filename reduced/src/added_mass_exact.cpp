// The exact image series for the added mass of a sphere moving normal to a
// wall (see added_mass_exact.hpp for the derivation), its independent image
// recursion, and the table the ODE uses.
#include "bouncekit/reduced/added_mass_exact.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/gsl.hpp"

namespace bouncekit::reduced {
namespace {

void require_gap(double gap, const char* where) {
  if (!std::isfinite(gap) || gap < 0.0)
    throw InputError(std::string(where) + ": gap h/a must be finite and >= 0 (got " + std::to_string(gap) + ")");
}

// alpha = acosh(1 + gap) without the cancellation of 1 + gap near contact.
double alpha_of(double gap) { return std::log1p(gap + std::sqrt(gap * (gap + 2.0))); }

constexpr int kDirectTerms = 64;

}  // namespace

ExactAddedMass added_mass_exact(double gap) {
  require_gap(gap, "added_mass_exact");
  if (gap == 0.0) return {kExactAddedMassContact, -std::numeric_limits<double>::infinity(), 0};
  const double al = alpha_of(gap);
  const double sa = std::sinh(al), coth_a = 1.0 / std::tanh(al);
  // f(n) = (sinh a / sinh n a)^3 and g(n) = f(n) (coth a - n coth n a), whose
  // sums give C_M - 1/2 = 3/2 Σ f and dC_M/d alpha = 9/2 Σ g.
  double sum_f = 0.0, sum_g = 0.0;
  std::int64_t n = 2, direct = 0;
  bool converged = false;
  for (; n < 2 + kDirectTerms; ++n) {
    const double x = double(n) * al;
    if (x > 700.0) {  // sinh overflows; the term is below 1e-900 anyway
      converged = true;
      break;
    }
    const double r = sa / std::sinh(x);
    const double f = r * r * r;
    sum_f += f;
    sum_g += f * (coth_a - double(n) / std::tanh(x));
    ++direct;
    if (f < 1e-18 * sum_f) {  // exponential decay: the rest is below round-off
      converged = true;
      break;
    }
  }
  const double N = double(n);
  if (!converged) {
    // Euler-Maclaurin tail from N: Σ_{n>=N} f(n) = ∫_N^∞ f + f/2 - f'/12 + f'''/720 - ...
    // With u = a x, S = csch u, c = coth u, A = sinh^3 a: f = A S^3,
    // df/du = -3 A S^3 c, d^3f/du^3 = -3 A S^3 c (9 c^2 + 11 S^2).
    const double u = N * al, S = 1.0 / std::sinh(u), c = 1.0 / std::tanh(u), A = sa * sa * sa;
    const double S3 = S * S * S;
    const double I_csch3 = 0.5 * c * S + 0.5 * std::log(std::tanh(0.5 * u));  // ∫_u^∞ csch^3
    const double f = A * S3;
    const double f1 = -3.0 * A * S3 * c * al;
    const double f3 = -3.0 * A * S3 * c * (9.0 * c * c + 11.0 * S * S) * al * al * al;
    sum_f += A * I_csch3 / al + 0.5 * f - f1 / 12.0 + f3 / 720.0;
    // g = coth(a) f - x c f/A*A: ∫_N^∞ x coth(ax) csch^3(ax) dx = (N csch^3(u) + ∫_N^∞ csch^3(ax) dx)/(3a).
    const double I_f = A * I_csch3 / al;
    const double I_xcf = A * (N * S3 + I_csch3 / al) / (3.0 * al);
    const double g = coth_a * f - N * c * f;
    // dg/dx = coth(a) f' - c f - x a d(c S^3)/du A, d(cS^3)/du = -S^5 - 3 c^2 S^3.
    const double g1 = coth_a * f1 - c * f - N * al * A * (-S3 * S * S - 3.0 * c * c * S3);
    sum_g += coth_a * I_f - I_xcf + 0.5 * g - g1 / 12.0;
  }
  const double value = 0.5 + 1.5 * sum_f;
  const double slope = 4.5 * sum_g / sa;  // d alpha / d gap = 1/sinh(alpha)
  return {value, slope, direct};
}

double added_mass_images(double gap, double tol, std::int64_t max_images, std::int64_t* images) {
  require_gap(gap, "added_mass_images");
  const double d = 1.0 + gap;  // a = 1
  // Sum of the image strengths q_k = m_k/m_0 beyond q_0 = 1, compensated
  // (Kahan): near contact millions of terms of ~1/k^3 are added.
  double s = 0.0, q = 1.0, sum = 0.0, carry = 0.0;
  std::int64_t k = 0;
  while (k < max_images) {
    const double f = 2.0 * d - s;  // distance of B's k-th image from A's centre
    q *= 1.0 / (f * f * f);
    s = 1.0 / f;
    ++k;
    const double yk = q - carry, t = sum + yk;
    carry = (t - sum) - yk;
    sum = t;
    if (q < tol) break;
  }
  if (images) *images = k;
  return 0.5 + 1.5 * sum;
}

ImageField image_field_check(double gap, int images, int quadrature_points) {
  require_gap(gap, "image_field_check");
  const double d = 1.0 + gap;
  // Doublets (position z, moment m) on the axis: A's at d - s_k with m_k, B's mirrored.
  std::vector<double> z, m;
  double s = 0.0, mk = -0.5;  // m_0 = -V a^3/2
  for (int k = 0; k <= images; ++k) {
    z.push_back(d - s), m.push_back(mk);
    z.push_back(-(d - s)), m.push_back(-mk);
    const double f = 2.0 * d - s;
    mk *= 1.0 / (f * f * f);
    s = 1.0 / f;
  }
  auto potential_and_normal_velocity = [&](double mu, double& phi, double& un) {
    const double st = std::sqrt(std::max(0.0, 1.0 - mu * mu));
    const double x = st, zz = d + mu;  // point on A's surface
    phi = un = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      const double dz = zz - z[i], R2 = x * x + dz * dz, R = std::sqrt(R2), R3 = R2 * R, R5 = R3 * R2;
      phi += m[i] * dz / R3;
      const double ux = -3.0 * m[i] * dz * x / R5, uz = m[i] * (1.0 / R3 - 3.0 * dz * dz / R5);
      un += ux * st + uz * mu;  // outward normal of A: (sin theta, cos theta)
    }
  };
  ImageField out{0.0, 0.0, images};
  gsl::init();
  gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(quadrature_points);
  if (!t) throw NumericalError("gsl_integration_glfixed_table_alloc failed");
  double integral = 0.0;
  for (int i = 0; i < quadrature_points; ++i) {
    double mu = 0.0, w = 0.0;
    gsl_integration_glfixed_point(-1.0, 1.0, i, &mu, &w, t);
    double phi = 0.0, un = 0.0;
    potential_and_normal_velocity(mu, phi, un);
    integral += w * phi * mu;
    out.normal_velocity_residual = std::max(out.normal_velocity_residual, std::abs(un - mu));
  }
  gsl_integration_glfixed_table_free(t);
  // ∮ phi cos(theta) dS = 2 pi ∫ phi mu dmu;  C_M = -(3/(4 pi)) ∮ phi cos(theta) dS.
  out.C_M_energy = -(3.0 / (4.0 * M_PI)) * 2.0 * M_PI * integral;
  return out;
}

struct ExactAddedMassTable::Impl {
  double s0 = 0, ds = 0;
  std::vector<double> C, dCds;  // at s_i = s0 + i ds, s = ln(gap)

  // Cubic Hermite piece: value, d/ds and d2/ds2 at s.
  void eval(double s, double& v, double& d1, double& d2) const {
    const double pos = (s - s0) / ds;
    std::size_t i = std::size_t(std::clamp(pos, 0.0, double(C.size() - 2)));
    if (i > C.size() - 2) i = C.size() - 2;
    const double t = pos - double(i);
    const double p0 = C[i], p1 = C[i + 1], m0 = dCds[i] * ds, m1 = dCds[i + 1] * ds;
    const double t2 = t * t, t3 = t2 * t;
    v = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
    d1 = ((6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1 + (3 * t2 - 2 * t) * m1) / ds;
    d2 = ((12 * t - 6) * p0 + (6 * t - 4) * m0 + (-12 * t + 6) * p1 + (6 * t - 2) * m1) / (ds * ds);
  }
};

ExactAddedMassTable::ExactAddedMassTable(int nodes_per_decade) : impl_(std::make_unique<Impl>()) {
  if (nodes_per_decade < 4 || nodes_per_decade > 10000)
    throw InputError("exact added-mass table: nodes per decade must be in [4, 10000]");
  const double lo = std::log(kLowest), hi = std::log(kHighest);
  const int n = int(std::lround(std::log10(kHighest / kLowest) * nodes_per_decade)) + 1;
  impl_->s0 = lo;
  impl_->ds = (hi - lo) / double(n - 1);
  impl_->C.resize(n);
  impl_->dCds.resize(n);
  for (int i = 0; i < n; ++i) {
    const double gap = std::exp(lo + i * impl_->ds);
    const ExactAddedMass e = added_mass_exact(gap);
    impl_->C[i] = e.value;
    impl_->dCds[i] = e.slope * gap;
  }
}

ExactAddedMassTable::~ExactAddedMassTable() = default;

const ExactAddedMassTable& ExactAddedMassTable::instance() {
  static const ExactAddedMassTable table;
  return table;
}

double ExactAddedMassTable::value(double gap) const {
  if (!(gap >= kLowest && gap <= kHighest)) return added_mass_exact(gap).value;
  double v, d1, d2;
  impl_->eval(std::log(gap), v, d1, d2);
  return v;
}

double ExactAddedMassTable::slope(double gap) const {
  if (!(gap >= kLowest && gap <= kHighest)) return added_mass_exact(gap).slope;
  double v, d1, d2;
  impl_->eval(std::log(gap), v, d1, d2);
  return d1 / gap;
}

double ExactAddedMassTable::curvature(double gap) const {
  if (!(gap >= kLowest && gap <= kHighest)) {
    // Central difference of the exact slope (Jacobian use only).
    const double dh = 1e-4 * gap;
    return (added_mass_exact(gap + dh).slope - added_mass_exact(gap - dh).slope) / (2.0 * dh);
  }
  double v, d1, d2;
  impl_->eval(std::log(gap), v, d1, d2);
  return (d2 - d1) / (gap * gap);
}

}  // namespace bouncekit::reduced
