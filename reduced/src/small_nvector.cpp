#include "small_nvector.hpp"

#include <cmath>
#include <utility>

namespace bouncekit::reduced {
namespace {

// Each operation gives, element by element, the same floating-point result
// as N_VSerial's (with its fused operations off, SUNDIALS' default), so
// swapping the implementation changes no result, bit for bit:
//  * N_VLinearSum_Serial forms a (x + y) when a == b and a (x - y) when
//    a == -b (VScaleSum, VScaleDiff); its other special cases (VSum, VDiff,
//    VLin1, VLin2, Vaxpy) equal a x + b y exactly;
//  * without fused operations N_VLinearCombination is a scale, then one
//    z += c_i X_i per further vector, and N_VScaleAddMulti one a_i x + Y_i each.
template <int N>
struct Ops {
  static double* d(N_Vector v) { return NV_DATA_S(v); }

  static void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
    const double *xd = d(x), *yd = d(y);
    double* zd = d(z);
    if (a == b) {
      for (int i = 0; i < N; ++i) zd[i] = a * (xd[i] + yd[i]);
    } else if (a == -b) {
      for (int i = 0; i < N; ++i) zd[i] = a * (xd[i] - yd[i]);
    } else {
      for (int i = 0; i < N; ++i) zd[i] = a * xd[i] + b * yd[i];
    }
  }
  static void constant(sunrealtype c, N_Vector z) {
    double* zd = d(z);
    for (int i = 0; i < N; ++i) zd[i] = c;
  }
  static void prod(N_Vector x, N_Vector y, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = d(x)[i] * d(y)[i];
  }
  static void div(N_Vector x, N_Vector y, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = d(x)[i] / d(y)[i];
  }
  static void scale(sunrealtype c, N_Vector x, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = c * d(x)[i];
  }
  static void abs(N_Vector x, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = std::abs(d(x)[i]);
  }
  static void inv(N_Vector x, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = 1.0 / d(x)[i];
  }
  static void add_const(N_Vector x, sunrealtype b, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = d(x)[i] + b;
  }
  static sunrealtype dot(N_Vector x, N_Vector y) {
    double s = 0.0;
    for (int i = 0; i < N; ++i) s += d(x)[i] * d(y)[i];
    return s;
  }
  static sunrealtype max_norm(N_Vector x) {
    double m = 0.0;
    for (int i = 0; i < N; ++i) m = std::abs(d(x)[i]) > m ? std::abs(d(x)[i]) : m;
    return m;
  }
  static sunrealtype wsqr_sum(N_Vector x, N_Vector w) {
    double s = 0.0;
    for (int i = 0; i < N; ++i) {
      const double p = d(x)[i] * d(w)[i];
      s += p * p;
    }
    return s;
  }
  static sunrealtype wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(wsqr_sum(x, w) / N); }
  static sunrealtype min(N_Vector x) {
    double m = d(x)[0];
    for (int i = 1; i < N; ++i) m = d(x)[i] < m ? d(x)[i] : m;
    return m;
  }
  static void compare(sunrealtype c, N_Vector x, N_Vector z) {
    for (int i = 0; i < N; ++i) d(z)[i] = std::abs(d(x)[i]) >= c ? 1.0 : 0.0;
  }
  static int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
    double* zd = d(z);
    for (int i = 0; i < N; ++i) zd[i] = c[0] * d(X[0])[i];
    for (int k = 1; k < nvec; ++k) {
      const double* xd = d(X[k]);
      for (int i = 0; i < N; ++i) zd[i] += c[k] * xd[i];
    }
    return 0;
  }
  static int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
    const double* xd = d(x);
    for (int k = 0; k < nvec; ++k) {
      const double* yd = d(Y[k]);
      double* zd = d(Z[k]);
      for (int i = 0; i < N; ++i) zd[i] = a[k] * xd[i] + yd[i];
    }
    return 0;
  }

  static void install(N_Vector v) {
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = linear_sum;
    o->nvconst = constant;
    o->nvprod = prod;
    o->nvdiv = div;
    o->nvscale = scale;
    o->nvabs = abs;
    o->nvinv = inv;
    o->nvaddconst = add_const;
    o->nvdotprod = dot;
    o->nvmaxnorm = max_norm;
    o->nvwrmsnorm = wrms_norm;
    o->nvwsqrsumlocal = wsqr_sum;
    o->nvmin = min;
    o->nvcompare = compare;
    o->nvlinearcombination = linear_combination;
    o->nvscaleaddmulti = scale_add_multi;
  }
};

template <int... N>
bool install_for(int n, N_Vector v, std::integer_sequence<int, N...>) {
  return ((n == N + 1 ? (Ops<N + 1>::install(v), true) : false) || ...);
}

}  // namespace

bool use_small_vector_ops(N_Vector v) {
  const auto n = N_VGetLength_Serial(v);
  if (n < 1 || n > kSmallVectorMax) return false;
  return install_for(int(n), v, std::make_integer_sequence<int, kSmallVectorMax>{});
}

}  // namespace bouncekit::reduced
