#include "bouncekit/cfd/pressure.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <vector>

#include "bouncekit/error.hpp"
#include "pressure_backends.hpp"

namespace bouncekit::cfd {

PoissonCoefficients poisson_coefficients(const Grid& g, const Boundary& bc, double rho) {
  // No boundary face carries a correction: walls, the axis and inflow fix the
  // normal velocity, and so does outflow during the p' solve (its velocity is
  // extrapolated before it, Patankar / Versteeg & Malalasekera): Neumann all
  // round, so the matrix does not depend on the boundary velocities.
  PoissonCoefficients c{XFaceField(g), YFaceField(g), bc.periodic1()};
  const int nx = g.nx(), ny = g.ny();
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i) c.cx(i, j) = g.xface_area(j) / (rho * g.x().centre_gap(i));
  if (c.periodic1) {
    const double seam = 0.5 * (g.x().width(nx - 1) + g.x().width(0));
    for (int j = 0; j < ny; ++j) c.cx(0, j) = c.cx(nx, j) = g.xface_area(j) / (rho * seam);
  }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) c.cy(i, j) = g.yface_area(i, j) / (rho * g.y().centre_gap(j));
  return c;
}

namespace {

// The pinned p' matrix, shared by the backends: row-major cell index k = j nx + i.
Eigen::SparseMatrix<double> assemble(const Grid& g, const PoissonCoefficients& c) {
  const int nx = g.nx(), ny = g.ny();
  const int n = nx * ny;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(std::size_t(5) * n);
  auto id = [&](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = id(i, j);
      if (k == 0) {  // pinned: p'(0,0) = 0
        t.emplace_back(k, k, 1.0);
        continue;
      }
      double diag = 0;
      auto link = [&](double cf, int i2, int j2) {
        diag += cf;
        const int k2 = id((i2 + nx) % nx, j2);  // wraps only across a periodic seam (cf = 0 on walls)
        if (cf != 0 && k2 != 0) t.emplace_back(k, k2, -cf);
      };
      link(c.cx(i, j), i - 1, j);
      link(c.cx(i + 1, j), i + 1, j);
      link(c.cy(i, j), i, j - 1);
      link(c.cy(i, j + 1), i, j + 1);
      if (!(diag > 0)) throw NumericalError("pressure: cell (" + std::to_string(i) + "," + std::to_string(j) +
                                            ") has no open face: singular p' equation");
      t.emplace_back(k, k, diag);
    }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// Copies rhs into b with the pinned row's entry zeroed.
void load_rhs(const CellField& rhs, Eigen::VectorXd& b) {
  for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = rhs.data()[std::size_t(k)];
  b[0] = 0.0;
}

class LdltSolver final : public PressureSolver {
 public:
  std::string name() const override { return "Eigen SimplicialLDLT"; }
  void factor(const Grid& g, const PoissonCoefficients& c) override {
    factored_ = false;
    const Eigen::SparseMatrix<double> A = assemble(g, c);
    ldlt_.compute(A);
    if (ldlt_.info() != Eigen::Success) throw NumericalError("pressure: SimplicialLDLT factorisation failed");
    factored_ = true;
    rhs_.resize(A.rows());
    sol_.resize(A.rows());
  }
  void solve(const CellField& rhs, CellField& x) override {
    if (!factored_) throw NumericalError("pressure: solve before factor");
    load_rhs(rhs, rhs_);
    sol_ = ldlt_.solve(rhs_);  // into the kept storage: no allocation per solve
    if (ldlt_.info() != Eigen::Success) throw NumericalError("pressure: SimplicialLDLT solve failed");
    for (Eigen::Index k = 0; k < sol_.size(); ++k) x.data()[std::size_t(k)] = sol_[k];
  }

 private:
  bool factored_ = false;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::VectorXd rhs_, sol_;
};

// Preconditioned CG from a zero initial guess (p' -> 0 as SIMPLE converges,
// so the previous p' is no better a start than 0). Stops at
// ||b - A x|| <= tolerance ||b|| (Eigen's criterion: the unpreconditioned
// residual, recomputed recursively).
class CgSolver final : public PressureSolver {
 public:
  explicit CgSolver(PressureSolverOptions o) : opt_(o) {
    if (!(opt_.tolerance > 0 && opt_.tolerance < 1)) throw InputError("pressure: cg tolerance must be in (0, 1)");
    if (opt_.max_iterations < 0) throw InputError("pressure: cg max_iterations must be >= 0");
  }
  std::string name() const override { return "Eigen ConjugateGradient + Jacobi"; }
  void factor(const Grid& g, const PoissonCoefficients& c) override {
    factored_ = false;
    A_ = assemble(g, c);
    cg_.setTolerance(opt_.tolerance);
    // Default cap: 2n, Eigen's own default, for a system with n unknowns.
    cg_.setMaxIterations(opt_.max_iterations > 0 ? opt_.max_iterations : int(2 * A_.rows()));
    cg_.compute(A_);
    if (cg_.info() != Eigen::Success)
      throw NumericalError("pressure: CG preconditioner setup failed (" + std::to_string(g.nx()) + "x" +
                           std::to_string(g.ny()) + " cells)");
    factored_ = true;
    rhs_.resize(A_.rows());
  }
  void solve(const CellField& rhs, CellField& x) override {
    if (!factored_) throw NumericalError("pressure: solve before factor");
    load_rhs(rhs, rhs_);
    const Eigen::VectorXd sol = cg_.solve(rhs_);
    if (cg_.info() != Eigen::Success || !std::isfinite(cg_.error()))
      throw NumericalError("pressure: ConjugateGradient did not converge: relative residual " +
                           std::to_string(cg_.error()) + " after " + std::to_string(cg_.iterations()) +
                           " iterations (tolerance " + std::to_string(opt_.tolerance) + ", " +
                           std::to_string(A_.rows()) + " unknowns)");
    last_iterations_ = int(cg_.iterations());
    for (Eigen::Index k = 0; k < sol.size(); ++k) x.data()[std::size_t(k)] = sol[k];
  }
  int last_iterations() const override { return last_iterations_; }

 private:
  PressureSolverOptions opt_;
  bool factored_ = false;
  int last_iterations_ = 0;
  Eigen::SparseMatrix<double> A_;  // CG keeps a reference to it
  // Jacobi, not IncompleteCholesky: on the bench grids (bench/README.md) IC
  // with natural ordering needs 2.5-4.5x fewer iterations but each costs more,
  // and was as fast or slower; IC with Eigen's default AMD ordering was 3-6x slower.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      cg_;
  Eigen::VectorXd rhs_;
};

// "auto": the separable solver where it is the cheaper (a uniform axis, or a
// short one: detail::separable_is_cheaper), LDLT otherwise. Both are exact
// direct solvers; they differ in round-off only.
class AutoSolver final : public PressureSolver {
 public:
  std::string name() const override { return impl_ ? impl_->name() : "auto (not factored)"; }
  void factor(const Grid& g, const PoissonCoefficients& c) override {
    impl_ = detail::separable_is_cheaper(g, c) ? detail::make_separable_solver() : std::make_unique<LdltSolver>();
    impl_->factor(g, c);
  }
  void solve(const CellField& rhs, CellField& x) override {
    if (!impl_) throw NumericalError("pressure: solve before factor");
    impl_->solve(rhs, x);
  }

 private:
  std::unique_ptr<PressureSolver> impl_;
};

}  // namespace

std::unique_ptr<PressureSolver> make_pressure_solver(const std::string& backend, const PressureSolverOptions& options) {
  if (backend == "auto") return std::make_unique<AutoSolver>();
  if (backend == "ldlt") return std::make_unique<LdltSolver>();
  if (backend == "separable") return detail::make_separable_solver();
  if (backend == "cg") return std::make_unique<CgSolver>(options);
  throw InputError("pressure: unknown backend '" + backend + "' (known: auto, ldlt, separable, cg)");
}

void mass_imbalance(const Grid& g, const XFaceField& u, const YFaceField& v, CellField& m) {
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      m(i, j) = (u(i + 1, j) - u(i, j)) * g.xface_area(j) + v(i, j + 1) * g.yface_area(i, j + 1) -
                v(i, j) * g.yface_area(i, j);
}

CellField mass_imbalance(const Grid& g, const XFaceField& u, const YFaceField& v) {
  CellField m(g);
  mass_imbalance(g, u, v, m);
  return m;
}

double continuity_residual(const Grid& g, const CellField& m, double u_ref) {
  double r = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double area = 2 * g.xface_area(j) + g.yface_area(i, j) + g.yface_area(i, j + 1);
      r = std::max(r, std::abs(m(i, j)) / (u_ref * area));
    }
  return r;
}

double continuity_residual(const Grid& g, const XFaceField& u, const YFaceField& v, double u_ref) {
  return continuity_residual(g, mass_imbalance(g, u, v), u_ref);
}

PressureCorrection correct_pressure(const Grid& g, const PoissonCoefficients& c, PressureSolver& solver, double tau,
                                    double alpha_p, double u_ref, FlowState& s, double visc) {
  PressureWorkspace w(g);
  return correct_pressure(g, c, solver, tau, alpha_p, u_ref, s, visc, w);
}

PressureCorrection correct_pressure(const Grid& g, const PoissonCoefficients& c, PressureSolver& solver, double tau,
                                    double alpha_p, double u_ref, FlowState& s, double visc, PressureWorkspace& w) {
  PressureCorrection out;
  CellField& rhs = w.rhs;
  CellField& pc = w.pc;
  mass_imbalance(g, s.u, s.v, rhs);
  out.mass_residual = continuity_residual(g, rhs, u_ref);
  for (double& x : rhs.data()) x = -x / tau;
  solver.solve(rhs, pc);
  const int nx = g.nx(), ny = g.ny();
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i) s.u(i, j) += tau * c.cx(i, j) * (pc(i - 1, j) - pc(i, j)) / g.xface_area(j);
  if (c.periodic1)
    for (int j = 0; j < ny; ++j) {
      s.u(0, j) += tau * c.cx(0, j) * (pc(nx - 1, j) - pc(0, j)) / g.xface_area(j);
      s.u(nx, j) = s.u(0, j);
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.v(i, j) += tau * c.cy(i, j) * (pc(i, j - 1) - pc(i, j)) / g.yface_area(i, j);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // rhs = -m / tau, so div u* = m / V = -tau rhs / V.
      const double div = visc != 0 ? -tau * rhs(i, j) / g.cell_volume(i, j) : 0.0;
      s.p(i, j) += alpha_p * (pc(i, j) - visc * div);
    }
  return out;
}

}  // namespace bouncekit::cfd
