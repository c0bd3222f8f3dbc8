#include "bouncekit/reduced/cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <sundials/sundials_context.hpp>

#include "bouncekit/error.hpp"
#include "small_nvector.hpp"

namespace bouncekit::reduced {

namespace {
// A SUNLinearSolver (direct, matrix-based) over Eigen's PartialPivLU of the dense SUNMatrix.
struct EigenLu {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
};
SUNLinearSolver_Type eigen_lu_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID eigen_lu_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int eigen_lu_setup(SUNLinearSolver S, SUNMatrix A) {
  auto* c = static_cast<EigenLu*>(S->content);
  const auto n = SUNDenseMatrix_Rows(A);
  c->lu.compute(Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(A), n, n));  // column-major, as SUNDIALS
  const auto d = c->lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (d[i] == 0.0 || !std::isfinite(d[i])) return SUNLS_LUFACT_FAIL;  // > 0: recoverable, CVODE retries
  return SUNLS_SUCCESS;
}
int eigen_lu_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  auto* c = static_cast<EigenLu*>(S->content);
  const auto n = N_VGetLength(b);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(x), n) =
      c->lu.solve(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), n));
  return SUNLS_SUCCESS;
}
int eigen_lu_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<EigenLu*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}
SUNLinearSolver make_eigen_lu(SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = eigen_lu_type;
  S->ops->getid = eigen_lu_id;
  S->ops->setup = eigen_lu_setup;
  S->ops->solve = eigen_lu_solve;
  S->ops->free = eigen_lu_free;
  S->content = new EigenLu;
  return S;
}
}  // namespace

struct Cvode::Impl {
  int n;
  Method method = Method::bdf;
  Rhs rhs;
  Jacobian jac;
  Roots roots;
  Weights weights;
  int nroots = 0;
  sundials::Context ctx;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  double t = 0.0;
  std::string last_message;  // from CVODE's error handler

  explicit Impl(int n_) : n(n_) {}
  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
  }

  void check(int flag, const char* call) const {
    if (flag >= 0) return;
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    std::ostringstream s;
    s << call << " failed at t = " << t << " with " << (name ? name : "?") << " (" << flag << ")";
    std::free(name);
    if (!last_message.empty()) s << ": " << last_message;
    throw NumericalError(s.str());
  }

  static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
    auto* I = static_cast<Impl*>(self);
    return I->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  }
  static int jac_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* self, N_Vector, N_Vector,
                    N_Vector) {
    auto* I = static_cast<Impl*>(self);
    return I->jac(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), SUNDenseMatrix_Data(J));
  }
  static int root_cb(sunrealtype t, N_Vector y, sunrealtype* g, void* self) {
    auto* I = static_cast<Impl*>(self);
    return I->roots(t, N_VGetArrayPointer(y), g);
  }
  static int ewt_cb(N_Vector y, N_Vector w, void* self) {
    auto* I = static_cast<Impl*>(self);
    return I->weights(N_VGetArrayPointer(y), N_VGetArrayPointer(w));
  }
  static void err_cb(int, const char*, const char* function, char* msg, void* self) {
    auto* I = static_cast<Impl*>(self);
    I->last_message = std::string(function) + ": " + msg;
  }
};

Cvode::Cvode(int n, Rhs rhs, double t0, std::span<const double> y0, DenseSolver solver, Method method)
    : impl_(std::make_unique<Impl>(n)) {
  auto& I = *impl_;
  I.rhs = std::move(rhs);
  I.method = method;
  I.t = t0;
  if (static_cast<SUNContext>(I.ctx) == nullptr) throw NumericalError("SUNContext_Create failed");
  if (y0.size() != std::size_t(n)) throw NumericalError("Cvode: initial state has the wrong size");
  I.y = N_VNew_Serial(n, I.ctx);
  if (!I.y) throw NumericalError("N_VNew_Serial failed");
  use_small_vector_ops(I.y);  // the model sizes: fixed-length arithmetic (small_nvector.hpp)
  for (int i = 0; i < n; ++i) NV_Ith_S(I.y, i) = y0[i];
  I.mem = CVodeCreate(method == Method::adams ? CV_ADAMS : CV_BDF, I.ctx);
  if (!I.mem) throw NumericalError("CVodeCreate failed");
  I.check(CVodeSetErrHandlerFn(I.mem, &Impl::err_cb, &I), "CVodeSetErrHandlerFn");
  I.check(CVodeInit(I.mem, &Impl::rhs_cb, t0, I.y), "CVodeInit");
  I.check(CVodeSetUserData(I.mem, &I), "CVodeSetUserData");
  I.A = SUNDenseMatrix(n, n, I.ctx);
  if (!I.A) throw NumericalError("SUNDenseMatrix failed");
  I.LS = solver == DenseSolver::eigen_lu ? make_eigen_lu(I.ctx) : SUNLinSol_Dense(I.y, I.A, I.ctx);
  if (!I.LS) throw NumericalError("SUNLinSol_Dense failed");
  I.check(CVodeSetLinearSolver(I.mem, I.LS, I.A), "CVodeSetLinearSolver");
}

Cvode::~Cvode() = default;
Cvode::Cvode(Cvode&&) noexcept = default;
Cvode& Cvode::operator=(Cvode&&) noexcept = default;

void Cvode::set_tolerances(double rtol, std::span<const double> atol) {
  auto& I = *impl_;
  if (atol.size() != std::size_t(I.n)) throw NumericalError("Cvode: atol has the wrong size");
  N_Vector a = N_VClone(I.y);
  if (!a) throw NumericalError("N_VClone failed");
  for (int i = 0; i < I.n; ++i) NV_Ith_S(a, i) = atol[i];
  const int flag = CVodeSVtolerances(I.mem, rtol, a);  // copies atol
  N_VDestroy(a);
  I.check(flag, "CVodeSVtolerances");
}

void Cvode::set_rhs(Rhs rhs) { impl_->rhs = std::move(rhs); }

void Cvode::set_error_weights(Weights w) {
  impl_->weights = std::move(w);
  impl_->check(CVodeWFtolerances(impl_->mem, &Impl::ewt_cb), "CVodeWFtolerances");
}

void Cvode::set_jacobian(Jacobian jac) {
  impl_->jac = std::move(jac);
  impl_->check(CVodeSetJacFn(impl_->mem, &Impl::jac_cb), "CVodeSetJacFn");
}

void Cvode::set_roots(int count, Roots g, std::span<const int> directions) {
  auto& I = *impl_;
  I.roots = std::move(g);
  I.nroots = count;
  I.check(CVodeRootInit(I.mem, count, count > 0 ? &Impl::root_cb : nullptr), "CVodeRootInit");
  if (count == 0) return;
  std::vector<int> dir(directions.begin(), directions.end());
  dir.resize(count, 0);
  I.check(CVodeSetRootDirection(I.mem, dir.data()), "CVodeSetRootDirection");
  I.check(CVodeSetNoInactiveRootWarn(I.mem), "CVodeSetNoInactiveRootWarn");
}

void Cvode::set_max_steps(long steps) { impl_->check(CVodeSetMaxNumSteps(impl_->mem, steps), "CVodeSetMaxNumSteps"); }

void Cvode::set_stop_time(double t_stop) { impl_->check(CVodeSetStopTime(impl_->mem, t_stop), "CVodeSetStopTime"); }

Cvode::Status Cvode::step(double tout) {
  auto& I = *impl_;
  sunrealtype tret = I.t;
  const int flag = CVode(I.mem, tout, I.y, &tret, CV_ONE_STEP);
  I.check(flag, "CVode");
  I.t = tret;
  if (flag == CV_ROOT_RETURN) return Status::root;
  if (flag == CV_TSTOP_RETURN) return Status::stop_time;
  return Status::step;
}

std::vector<int> Cvode::root_info() const {
  std::vector<int> info(impl_->nroots, 0);
  if (info.empty()) return info;
  impl_->check(CVodeGetRootInfo(impl_->mem, info.data()), "CVodeGetRootInfo");
  return info;
}

void Cvode::reinit(double t0, std::span<const double> y0) {
  auto& I = *impl_;
  for (int i = 0; i < I.n; ++i) NV_Ith_S(I.y, i) = y0[i];
  I.t = t0;
  I.check(CVodeReInit(I.mem, t0, I.y), "CVodeReInit");
}

int Cvode::size() const { return impl_->n; }

Cvode::Method Cvode::method() const { return impl_->method; }

double Cvode::t() const { return impl_->t; }

std::span<const double> Cvode::y() const { return {N_VGetArrayPointer(impl_->y), std::size_t(impl_->n)}; }

void Cvode::dky(double t, int k, std::span<double> out) const {
  auto& I = *impl_;
  N_Vector d = N_VClone(I.y);
  if (!d) throw NumericalError("N_VClone failed");
  const int flag = CVodeGetDky(I.mem, t, k, d);
  for (int i = 0; i < I.n && flag >= 0; ++i) out[i] = NV_Ith_S(d, i);
  N_VDestroy(d);
  I.check(flag, "CVodeGetDky");
}

long Cvode::num_steps() const {
  long v = 0;
  impl_->check(CVodeGetNumSteps(impl_->mem, &v), "CVodeGetNumSteps");
  return v;
}

long Cvode::num_rhs_evals() const {
  long v = 0;
  impl_->check(CVodeGetNumRhsEvals(impl_->mem, &v), "CVodeGetNumRhsEvals");
  return v;
}

}  // namespace bouncekit::reduced
