// Benchmark of the p' (pressure-correction) solvers on the grids the SIMPLE
// solver runs on. Not part of the library or the test suite: it exists to
// justify the backend choice documented in cfd/pressure.hpp (see bench/README.md).
//
// Backends measured:
//   ldlt          the library's "ldlt" (Eigen SimplicialLDLT), the reference
//   cg            the library's "cg" (Eigen CG + Jacobi preconditioner)
//   cg-ic         Eigen CG + IncompleteCholesky, natural ordering (bench only)
//   cg-ic-amd     Eigen CG + IncompleteCholesky, AMD ordering: Eigen's default (bench only)
//   pfmg          hypre Struct PCG preconditioned by one PFMG V-cycle (bench only;
//                 needs MPI, run as a singleton: no mpirun)
// For each: setup time (assembly + factorisation / preconditioner setup),
// the median solve time over several right-hand sides, iterations, the true
// relative residual ||b - A x|| / ||b|| and the error against LDLT.
//
// The periodic-axis case is not measured for PFMG (the bench grids all have
// walls or the axis all round): hypre's struct grid would need
// HYPRE_StructGridSetPeriodic, which PFMG supports only for power-of-two
// periods, and the main solver does not use hypre anyway.
#include <HYPRE_struct_ls.h>
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/pressure.hpp"
#include "bouncekit/error.hpp"

using namespace bouncekit::cfd;
using SpMat = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Geometric ratio q of `cells` cells over `length` whose first cell is `first`.
double ratio_for(double length, int cells, double first) {
  auto total = [&](double q) { return first * (std::pow(q, cells) - 1.0) / (q - 1.0); };
  double lo = 1.0 + 1e-12, hi = 2.0;
  for (int it = 0; it < 200; ++it) {
    const double q = 0.5 * (lo + hi);
    (total(q) < length ? lo : hi) = q;
  }
  return 0.5 * (lo + hi);
}

struct Case {
  std::string name;
  Grid grid;
  Boundary bc;
};

Boundary walls() { return Boundary::cavity(0.0); }

std::vector<Case> make_cases() {
  std::vector<Case> cases;
  {  // (a) paper §5.1: 100 x 570, dx = dy = 0.0075 in the band, y stretched to 12.5
    const double h = 0.0075;
    const int nb = 400, ns = 170;  // band 0 <= y <= 3.0 (400 cells), then 170 stretched cells to 12.5
    const double band = nb * h;
    const double q = ratio_for(12.5 - band, ns, h);  // continues the band's width, growing by q
    Axis x = make_axis(0.0, {{100 * h, 100, 1.0}});
    Axis y = make_axis(0.0, {{band, nb, 1.0}, {12.5 - band, ns, q}});
    cases.push_back({"paper5.1 100x570", Grid(std::move(x), std::move(y), Geometry::planar), walls()});
  }
  {  // (b) 300 x 300 on the unit square: a band of 0.001 cells in the middle, growing by 1.03 to 0.012
    auto ax = [] { return make_refined_axis(0.0, 1.0, 0.5, 0.12, 0.001, 0.012, 1.03); };
    cases.push_back({"stretched 300x300", Grid(ax(), ax(), Geometry::planar), walls()});
  }
  {  // (c) 128 x 128 uniform
    auto ax = [] { return make_axis(0.0, {{1.0, 128, 1.0}}); };
    cases.push_back({"uniform 128x128", Grid(ax(), ax(), Geometry::planar), walls()});
  }
  {  // (d) axisymmetric ~200 x 100: z uniform, r refined at the axis
    Axis z = make_axis(0.0, {{4.0, 200, 1.0}});
    Axis r = make_refined_axis(0.0, 2.0, 0.0, 0.2, 0.004, 0.05, 1.04);
    Boundary bc = walls();
    bc[Side::south].kind = BcKind::symmetry_axis;
    cases.push_back({"axisymmetric 200x" + std::to_string(r.cells()),
                     Grid(std::move(z), std::move(r), Geometry::axisymmetric), bc});
  }
  return cases;
}

// The pinned p' matrix, assembled here independently of the library (the
// residual of the library's LDLT solution under this matrix checks both).
SpMat assemble(const Grid& g, const PoissonCoefficients& c) {
  const int nx = g.nx(), ny = g.ny(), n = nx * ny;
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = j * nx + i;
      if (k == 0) {
        t.emplace_back(0, 0, 1.0);
        continue;
      }
      const double w = c.cx(i, j), e = c.cx(i + 1, j), s = c.cy(i, j), no = c.cy(i, j + 1);
      t.emplace_back(k, k, w + e + s + no);
      auto link = [&](double cf, int k2) {
        if (cf != 0 && k2 != 0) t.emplace_back(k, k2, -cf);  // no link into the pinned cell
      };
      link(w, j * nx + (i - 1 + nx) % nx);  // wraps only across a periodic seam (cf = 0 on walls)
      link(e, j * nx + (i + 1) % nx);
      link(s, k - nx);
      link(no, k + nx);
    }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// One backend: setup once, then solve(b) -> x, returning iterations.
struct Backend {
  virtual ~Backend() = default;
  virtual void setup(const Grid& g, const PoissonCoefficients& c) = 0;
  virtual int solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
};

struct LibraryBackend final : Backend {
  std::unique_ptr<PressureSolver> s;
  const Grid* g = nullptr;
  LibraryBackend(const std::string& name, double tol) : s(make_pressure_solver(name, {tol, 0})) {}
  void setup(const Grid& grid, const PoissonCoefficients& c) override {
    g = &grid;
    s->factor(grid, c);
  }
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    CellField rhs(*g), out(*g);
    std::copy(b.data(), b.data() + b.size(), rhs.data().begin());
    s->solve(rhs, out);
    x = Eigen::Map<const Eigen::VectorXd>(out.data().data(), Eigen::Index(out.data().size()));
    return s->last_iterations();
  }
};

template <class Precond>
struct EigenCgBackend final : Backend {
  SpMat A;
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Precond> cg;
  explicit EigenCgBackend(double tol) { cg.setTolerance(tol); }
  void setup(const Grid& g, const PoissonCoefficients& c) override {
    A = assemble(g, c);
    cg.setMaxIterations(int(2 * A.rows()));
    cg.compute(A);
    if (cg.info() != Eigen::Success) throw bouncekit::NumericalError("bench: preconditioner setup failed");
  }
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    x = cg.solve(b);
    if (cg.info() != Eigen::Success)
      throw bouncekit::NumericalError("bench: CG did not converge (error " + std::to_string(cg.error()) + ")");
    return int(cg.iterations());
  }
};

// Non-convergence (HYPRE_ERROR_CONV) is checked from the final residual instead.
#define HYPRE_CHECK(call)                                                                          \
  do {                                                                                             \
    if (const HYPRE_Int hypre_err_ = (call); hypre_err_ != 0) {                                    \
      HYPRE_ClearAllErrors();                                                                      \
      if (hypre_err_ != HYPRE_ERROR_CONV)                                                          \
        throw bouncekit::NumericalError(std::string("hypre: ") + #call + " failed, error " +       \
                                        std::to_string(hypre_err_));                               \
    }                                                                                              \
  } while (0)

// hypre Struct PCG + PFMG on one box (one MPI rank).
struct PfmgBackend final : Backend {
  double tol;
  int nx = 0, ny = 0;
  HYPRE_StructGrid grid = nullptr;
  HYPRE_StructStencil stencil = nullptr;
  HYPRE_StructMatrix A = nullptr;
  HYPRE_StructVector bv = nullptr, xv = nullptr;
  HYPRE_StructSolver pcg = nullptr, pfmg = nullptr;
  explicit PfmgBackend(double t) : tol(t) {}
  ~PfmgBackend() override {
    if (pfmg) HYPRE_StructPFMGDestroy(pfmg);
    if (pcg) HYPRE_StructPCGDestroy(pcg);
    if (xv) HYPRE_StructVectorDestroy(xv);
    if (bv) HYPRE_StructVectorDestroy(bv);
    if (A) HYPRE_StructMatrixDestroy(A);
    if (stencil) HYPRE_StructStencilDestroy(stencil);
    if (grid) HYPRE_StructGridDestroy(grid);
  }
  void setup(const Grid& g, const PoissonCoefficients& c) override {
    if (c.periodic1) throw bouncekit::InputError("bench: pfmg is not set up for periodic grids");
    nx = g.nx();
    ny = g.ny();
    HYPRE_Int lo[2] = {0, 0}, hi[2] = {nx - 1, ny - 1};
    HYPRE_CHECK(HYPRE_StructGridCreate(MPI_COMM_WORLD, 2, &grid));
    HYPRE_CHECK(HYPRE_StructGridSetExtents(grid, lo, hi));
    HYPRE_CHECK(HYPRE_StructGridAssemble(grid));
    HYPRE_Int offs[5][2] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    HYPRE_CHECK(HYPRE_StructStencilCreate(2, 5, &stencil));
    for (HYPRE_Int e = 0; e < 5; ++e) HYPRE_CHECK(HYPRE_StructStencilSetElement(stencil, e, offs[e]));
    HYPRE_CHECK(HYPRE_StructMatrixCreate(MPI_COMM_WORLD, grid, stencil, &A));
    HYPRE_CHECK(HYPRE_StructMatrixInitialize(A));
    // Values in box order (i fastest), 5 per cell in stencil order; pinned
    // cell (0,0): identity row, and its neighbours' links to it dropped.
    std::vector<double> val(std::size_t(5) * nx * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double* v = &val[std::size_t(5) * (std::size_t(j) * nx + i)];
        const double w = c.cx(i, j), e = c.cx(i + 1, j), s = c.cy(i, j), n = c.cy(i, j + 1);
        v[0] = w + e + s + n;
        v[1] = i == 0 ? 0.0 : -w;  // walls: cf = 0 there already; zero out-of-box entries regardless
        v[2] = i == nx - 1 ? 0.0 : -e;
        v[3] = j == 0 ? 0.0 : -s;
        v[4] = j == ny - 1 ? 0.0 : -n;
        if (i == 0 && j == 0) v[0] = 1.0, v[1] = v[2] = v[3] = v[4] = 0.0;  // pinned, as in the library
        if (i == 1 && j == 0) v[1] = 0.0;                                      // no link into the pinned cell
        if (i == 0 && j == 1) v[3] = 0.0;
      }
    HYPRE_Int entries[5] = {0, 1, 2, 3, 4};
    HYPRE_CHECK(HYPRE_StructMatrixSetBoxValues(A, lo, hi, 5, entries, val.data()));
    HYPRE_CHECK(HYPRE_StructMatrixAssemble(A));
    for (HYPRE_StructVector* v : {&bv, &xv}) {
      HYPRE_CHECK(HYPRE_StructVectorCreate(MPI_COMM_WORLD, grid, v));
      HYPRE_CHECK(HYPRE_StructVectorInitialize(*v));
      HYPRE_CHECK(HYPRE_StructVectorAssemble(*v));
    }
    HYPRE_CHECK(HYPRE_StructPCGCreate(MPI_COMM_WORLD, &pcg));
    HYPRE_CHECK(HYPRE_StructPCGSetTol(pcg, tol));
    HYPRE_CHECK(HYPRE_StructPCGSetMaxIter(pcg, 1000));
    HYPRE_CHECK(HYPRE_StructPCGSetTwoNorm(pcg, 1));  // ||r||_2 / ||b||_2, as Eigen
    HYPRE_CHECK(HYPRE_StructPCGSetRelChange(pcg, 0));
    HYPRE_CHECK(HYPRE_StructPFMGCreate(MPI_COMM_WORLD, &pfmg));
    HYPRE_CHECK(HYPRE_StructPFMGSetMaxIter(pfmg, 1));
    HYPRE_CHECK(HYPRE_StructPFMGSetTol(pfmg, 0.0));
    HYPRE_CHECK(HYPRE_StructPFMGSetZeroGuess(pfmg));
    // Tried on these grids (iterations to 1e-10): Galerkin (RAP 0) with
    // symmetric red/black Gauss-Seidel, one sweep each way, relaxing on every
    // level (skip 0) was the fastest; weighted Jacobi (relax 1) and the
    // default skip 1 took 1.2-2.5x as many iterations, two sweeps halved the
    // iterations but not the time. Solving the singular (unpinned) system
    // instead did worse still (stalled near 1e-8 on the paper's grid).
    HYPRE_CHECK(HYPRE_StructPFMGSetRAPType(pfmg, 0));
    HYPRE_CHECK(HYPRE_StructPFMGSetRelaxType(pfmg, 2));
    HYPRE_CHECK(HYPRE_StructPFMGSetNumPreRelax(pfmg, 1));
    HYPRE_CHECK(HYPRE_StructPFMGSetNumPostRelax(pfmg, 1));
    HYPRE_CHECK(HYPRE_StructPFMGSetSkipRelax(pfmg, 0));
    HYPRE_CHECK(HYPRE_StructPCGSetPrecond(pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pfmg));
    HYPRE_CHECK(HYPRE_StructPCGSetup(pcg, A, bv, xv));
  }
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    HYPRE_Int lo[2] = {0, 0}, hi[2] = {nx - 1, ny - 1};
    std::vector<double> buf(b.data(), b.data() + b.size());
    HYPRE_CHECK(HYPRE_StructVectorSetBoxValues(bv, lo, hi, buf.data()));
    std::fill(buf.begin(), buf.end(), 0.0);
    HYPRE_CHECK(HYPRE_StructVectorSetBoxValues(xv, lo, hi, buf.data()));
    HYPRE_CHECK(HYPRE_StructPCGSolve(pcg, A, bv, xv));
    HYPRE_Int it = 0;
    double rel = 0;
    HYPRE_StructPCGGetNumIterations(pcg, &it);
    HYPRE_StructPCGGetFinalRelativeResidualNorm(pcg, &rel);
    if (!(rel <= tol)) throw bouncekit::NumericalError("bench: hypre PCG stopped at " + std::to_string(rel));
    HYPRE_CHECK(HYPRE_StructVectorGetBoxValues(xv, lo, hi, buf.data()));
    x = Eigen::Map<const Eigen::VectorXd>(buf.data(), Eigen::Index(buf.size()));
    return int(it);
  }
};

std::unique_ptr<Backend> make_backend(const std::string& name, double tol) {
  if (name == "ldlt" || name == "cg") return std::make_unique<LibraryBackend>(name, tol);
  if (name == "cg-ic")
    return std::make_unique<EigenCgBackend<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>>(tol);
  if (name == "cg-ic-amd")
    return std::make_unique<EigenCgBackend<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>>(tol);
  if (name == "pfmg") return std::make_unique<PfmgBackend>(tol);
  throw bouncekit::InputError("bench: unknown backend '" + name + "'");
}

// A p' right-hand side like SIMPLE's: a mass imbalance, cell volume times a
// smooth field plus noise, summing to zero over the (closed) domain.
Eigen::VectorXd make_rhs(const Grid& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  const int nx = g.nx(), ny = g.ny();
  Eigen::VectorXd b(Eigen::Index(nx) * ny);
  const double ph = 0.1 * seed;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double sx = (g.x().centre[i] - g.x().lo()) / (g.x().hi() - g.x().lo());
      const double sy = (g.y().centre[j] - g.y().lo()) / (g.y().hi() - g.y().lo());
      b[Eigen::Index(j) * nx + i] =
          g.cell_volume(i, j) * (std::sin(6.3 * sx + ph) * std::cos(9.4 * sy - ph) + noise(rng));
    }
  b.array() -= b.mean();  // zero sum: a closed domain
  b[0] = 0.0;             // the pinned row
  return b;
}

struct Result {
  std::string grid, backend;
  long cells = 0;
  double setup_s = 0, solve_s = 0, residual = 0, err_vs_ldlt = 0;
  int iterations = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_pressure: p' solver backends on the SIMPLE solver's grids"};
  std::string json_path;
  int repeats = 5;
  double tol = 1e-10;
  std::vector<std::string> backends{"ldlt", "cg", "cg-ic", "cg-ic-amd", "pfmg"};
  app.add_option("--json", json_path, "write the results to this JSON file");
  app.add_option("--repeats", repeats, "solves per backend and grid (median reported)")->check(CLI::PositiveNumber);
  app.add_option("--tol", tol, "relative residual of the iterative solvers");
  app.add_option("--backends", backends, "subset of: ldlt cg cg-ic cg-ic-amd pfmg");
  CLI11_PARSE(app, argc, argv);

  MPI_Init(&argc, &argv);
  HYPRE_Init();
  int status = 0;
  std::vector<Result> results;
  try {
    for (const Case& cs : make_cases()) {
      const Grid& g = cs.grid;
      const PoissonCoefficients c = poisson_coefficients(g, cs.bc, 1000.0);
      const SpMat A = assemble(g, c);
      std::vector<Eigen::VectorXd> rhs, ref;
      for (int r = 0; r < repeats; ++r) rhs.push_back(make_rhs(g, unsigned(r + 1)));
      std::printf("\n%s: %d x %d = %ld cells, max neighbour ratio %.4g (x) %.4g (y)\n", cs.name.c_str(), g.nx(), g.ny(),
                  g.cells(), g.x().max_ratio(), g.y().max_ratio());
      std::printf("  %-10s %10s %10s %6s %11s %11s\n", "backend", "setup ms", "solve ms", "iters", "rel resid",
                  "err/ldlt");
      std::vector<std::string> order = backends;  // ldlt first: the reference
      std::stable_partition(order.begin(), order.end(), [](const std::string& b) { return b == "ldlt"; });
      if (order.empty() || order.front() != "ldlt") order.insert(order.begin(), "ldlt");
      for (const std::string& name : order) {
        Result res{cs.name, name, g.cells()};
        auto be = make_backend(name, tol);
        const auto t0 = Clock::now();
        be->setup(g, c);
        res.setup_s = seconds_since(t0);
        std::vector<double> times;
        for (int r = 0; r < repeats; ++r) {
          Eigen::VectorXd x;
          const auto t1 = Clock::now();
          res.iterations = std::max(res.iterations, be->solve(rhs[r], x));
          times.push_back(seconds_since(t1));
          res.residual = std::max(res.residual, (rhs[r] - A * x).norm() / rhs[r].norm());
          if (name == "ldlt")
            ref.push_back(x);
          else
            res.err_vs_ldlt = std::max(res.err_vs_ldlt, (x - ref[r]).lpNorm<Eigen::Infinity>() /
                                                            ref[r].lpNorm<Eigen::Infinity>());
        }
        res.solve_s = median(times);
        const bool listed = std::find(backends.begin(), backends.end(), name) != backends.end();
        if (!listed) continue;
        std::printf("  %-10s %10.2f %10.2f %6d %11.2e %11.2e\n", name.c_str(), 1e3 * res.setup_s, 1e3 * res.solve_s,
                    res.iterations, res.residual, res.err_vs_ldlt);
        std::fflush(stdout);
        results.push_back(res);
      }
    }
    std::printf("\nsetup: assembly + factorisation or preconditioner setup, once per run; solve: median of %d"
                " right-hand sides; iters, rel resid = ||b-Ax||/||b||, err/ldlt = max|x-x_ldlt|/max|x_ldlt|:"
                " worst of them\n",
                repeats);
    if (!json_path.empty()) {
      nlohmann::json j;
      j["tolerance"] = tol;
      j["repeats"] = repeats;
      for (const Result& r : results)
        j["results"].push_back({{"grid", r.grid},
                                {"backend", r.backend},
                                {"cells", r.cells},
                                {"setup_s", r.setup_s},
                                {"solve_median_s", r.solve_s},
                                {"iterations", r.iterations},
                                {"relative_residual", r.residual},
                                {"error_vs_ldlt", r.err_vs_ldlt}});
      std::ofstream f(json_path);
      f << j.dump(2) << "\n";
      if (!f) throw bouncekit::IoError("bench: cannot write " + json_path);
      std::printf("wrote %s\n", json_path.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pressure: %s\n", e.what());
    status = 1;
  }
  HYPRE_Finalize();
  MPI_Finalize();
  return status;
}
