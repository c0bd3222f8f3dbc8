#include "bouncekit/verify/cavity.hpp"

#include <cmath>
#include <string>

#include "bouncekit/cfd/probe.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/verify/reference_data.hpp"

namespace bouncekit::verify {

CavityResult run_cavity(int n, double re, const std::filesystem::path& data_dir, const CavityMarch& march) {
  if (n < 4) throw InputError("cavity: need n >= 4");
  if (re != 100 && re != 400 && re != 1000) throw InputError("cavity: Ghia's tables have Re 100, 400, 1000 only");
  const std::string col = std::to_string(int(re));
  const Table tu = read_table(data_dir / "ghia1982_u_vertical_centerline.csv");
  const Table tv = read_table(data_dir / "ghia1982_v_horizontal_centerline.csv");

  using namespace cfd;
  Grid g(make_axis(0.0, {{1.0, n, 1.0}}), make_axis(0.0, {{1.0, n, 1.0}}), Geometry::planar);
  const Boundary bc = Boundary::cavity(1.0);
  SimpleSettings ss;  // defaults: alpha_u = alpha_p = 0.8, tolerances 1e-6
  ss.momentum.theta = march.theta;
  ss.max_outer = march.max_outer;
  ss.momentum.max_sweeps = march.max_sweeps;
  SimpleSolver solver(g, bc, Material(g, 1.0, 1.0 / re), ss, 1.0);
  FlowState s(g);
  SteadySettings st;
  st.cfl = march.cfl;
  st.tol = march.steady_tol;
  st.outer_tol = ss.tol_velocity;  // a pseudo-time step's oscillation must not pass for a steady state
  st.dt_max = 1.0;
  st.max_time = 500.0;
  CavityResult r;
  r.n = n;
  r.re = re;
  r.cells = g.cells();
  r.steady = march_to_steady(solver, s, st);
  if (!r.steady.converged)
    throw NumericalError("cavity Re " + col + ", " + std::to_string(n) + "^2: no steady state by t = " +
                         fmt_g(r.steady.t) + " (rate " + fmt_g(r.steady.rate) + ")");
  const auto yu = tu.column("y"), ug = tu.column("u_Re" + col);
  for (std::size_t k = 0; k < yu.size(); ++k) {
    if (!std::isfinite(ug[k])) continue;
    r.y.push_back(yu[k]);
    r.u.push_back(probe_u(g, bc, s.u, 0.5, yu[k]));
    r.u_ghia.push_back(ug[k]);
    r.dev_u = std::max(r.dev_u, std::abs(r.u.back() - ug[k]));
  }
  const auto xv = tv.column("x"), vg = tv.column("v_Re" + col);
  for (std::size_t k = 0; k < xv.size(); ++k) {
    if (!std::isfinite(vg[k])) continue;  // the left-out misprint
    r.x.push_back(xv[k]);
    r.v.push_back(probe_v(g, bc, s.v, xv[k], 0.5));
    r.v_ghia.push_back(vg[k]);
    r.dev_v = std::max(r.dev_v, std::abs(r.v.back() - vg[k]));
  }
  return r;
}

}  // namespace bouncekit::verify
