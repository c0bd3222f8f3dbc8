// Inflow and outflow boundaries (cfd/boundary.hpp).
//
// (a) Planar channel, height H = 1, length 8 H, Re = U H / nu = 10: uniform
//     inflow U on the west, zero-gradient outflow on the east, walls south and
//     north. The entrance length is ~0.05 Re H = 0.5 H, so the exit profile is
//     fully developed: u = 6 U y (1 - y) / H^2 (mean U).
// (b) The same as a pipe (axisymmetric, axis south, wall north at R = 1/2,
//     Re = U 2R / nu = 10): Hagen-Poiseuille u = 2 U (1 - r^2 / R^2).
//     For both the exit error must fall at second order over 3 grids (the
//     wall closure's O(h^2), as in test_cfd_poiseuille), the outflow must carry
//     the inflow flux to round-off and continuity must hold to round-off.
// (c) A vertical channel, inflow on the south, outflow on the north, the walls
//     sliding at the inflow speed: uniform flow is an exact discrete solution
//     (axis-2 paths of the inflow and outflow code).
// (d) set_boundary: a new inflow speed, the flow follows it to the steady
//     state of a fresh run at that speed; a change of kind is refused.
// (e) Validation errors.
#define BOOST_TEST_MODULE cfd_inflow_outflow
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "bouncekit/cfd/steady.hpp"
#include "bouncekit/error.hpp"

using namespace bouncekit;
using namespace bouncekit::cfd;

namespace {

constexpr double kU = 1.0, kLength = 8.0;

Boundary channel_bc(Geometry geo, double U) {
  Boundary bc;
  bc[Side::west] = {BcKind::inflow, U, 0.0};
  bc[Side::east].kind = BcKind::outflow;
  if (geo == Geometry::axisymmetric) bc[Side::south].kind = BcKind::symmetry_axis;
  return bc;
}

// n cells across, 8 n along; the channel is y in [0, 1], the pipe r in [0, 1/2].
Grid channel_grid(Geometry geo, int n) {
  const double width = geo == Geometry::planar ? 1.0 : 0.5;
  return Grid(make_axis(0.0, {{kLength, 8 * n, 1.0}}), make_axis(0.0, {{width, n, 1.0}}), geo);
}

double developed(Geometry geo, double y) {
  if (geo == Geometry::planar) return 6.0 * kU * y * (1.0 - y);
  const double r = y / 0.5;
  return 2.0 * kU * (1.0 - r * r);
}

SimpleSettings settings() {
  SimpleSettings ss;
  // mu dt / (rho h^2) reaches 4 (channel) and 6 (pipe) on the finest grids.
  // Measured with SIMPLE instead: the n = 32 channel and the n = 16, 32 pipes
  // do not converge at this CFL (the error grows at the outlet, up to 50 U
  // with 20 outer iterations per step); at CFL 0.5 they do. SIMPLEC converges.
  ss.simplec = true;
  ss.tol_mass = 1e-13;
  ss.tol_velocity = 1e-13;
  // Two outer iterations per step: the march is then a fixed-point iteration
  // whose fixed point is still the steady discrete solution; 2 to 5 and CFL
  // 1 to 20 were tried, this was the fastest (and gave the same errors to 5 digits).
  ss.max_outer = 2;
  return ss;
}

SteadySettings steady_settings() {
  SteadySettings st;
  st.cfl = 2.0;
  st.dt_max = 1.0;
  // Steady when max |du/dt| < 1e-7 U^2/H: the slowest transient (the first
  // zero-flux Stokes mode across the channel) decays at ~8 nu/H^2, so the
  // remainder is ~1e-8 U, far below the 1e-3 discretisation error (measured:
  // tol 1e-8 changes the errors in the 6th digit).
  st.tol = 1e-7;
  st.max_steps = 3000;
  return st;
}

struct Channel {
  double err_exit = 0;     // max |u - developed| / U at the outlet face
  double err_mid = 0;      // the same at x = 6 H (inside the domain)
  double flux_in = 0, flux_out = 0, continuity = 0;
  long steps = 0, outer = 0;
  double seconds = 0;
  bool converged = false;
};

Channel measure(const Grid& g, const Boundary& bc, const FlowState& s, const SteadyReport& rep) {
  Channel r;
  r.steps = rep.steps;
  r.outer = rep.outer_total;
  r.seconds = rep.seconds;
  r.converged = rep.converged;
  r.continuity = rep.continuity;
  r.flux_in = -side_outflux(g, bc, Side::west, s.u, s.v);
  r.flux_out = side_outflux(g, bc, Side::east, s.u, s.v);
  const int i_mid = g.nx() * 6 / 8;
  for (int j = 0; j < g.ny(); ++j) {
    const double ue = developed(g.geometry(), g.y().centre[j]);
    r.err_exit = std::max(r.err_exit, std::abs(s.u(g.nx(), j) - ue) / kU);
    r.err_mid = std::max(r.err_mid, std::abs(s.u(i_mid, j) - ue) / kU);
  }
  return r;
}

Channel run_channel(Geometry geo, int n) {
  const Grid g = channel_grid(geo, n);
  const Boundary bc = channel_bc(geo, kU);
  // Re = rho U H / mu = 10 (H = 1, or the diameter 2 R = 1).
  SimpleSolver solver(g, bc, Material(g, 1.0, 0.1), settings(), kU);
  FlowState s(g);
  const SteadyReport rep = march_to_steady(solver, s, steady_settings());
  return measure(g, bc, s, rep);
}

void check_channel(const char* name, Geometry geo) {
  const int ns[3] = {8, 16, 32};
  double e[3];
  for (int k = 0; k < 3; ++k) {
    const Channel r = run_channel(geo, ns[k]);
    e[k] = r.err_exit;
    BOOST_TEST_MESSAGE(name << " n = " << ns[k] << ": exit |u - developed| / U " << r.err_exit << ", at x = 6 "
                            << r.err_mid << ", flux in " << r.flux_in << ", out " << r.flux_out << ", balance "
                            << std::abs(r.flux_out - r.flux_in) / r.flux_in << ", continuity " << r.continuity
                            << ", steps " << r.steps << ", outer " << r.outer << ", s " << r.seconds);
    BOOST_TEST(r.converged);
    // The outflow shift balances the fluxes exactly: a sum of 8..256 terms of O(1), round-off (measured <= 3e-16).
    BOOST_TEST(std::abs(r.flux_out - r.flux_in) <= 1e-13 * r.flux_in);
    // Continuity after the step: the LDLT solve's round-off (measured <= 1e-14, relative to U times the cell's faces).
    BOOST_TEST(r.continuity < 1e-12);
    // Developed at x = 6 H already: the same column profile (the entrance length is 0.5 H).
    BOOST_TEST(std::abs(r.err_mid - r.err_exit) < 1e-6);
  }
  const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
  BOOST_TEST_MESSAGE(name << ": observed order " << p1 << ", " << p2);
  // Second order (the wall closure's O(h^2), as in the periodic Poiseuille
  // test): measured 1.93, 1.98 (channel) and 1.98, 1.99 (pipe); the bar is 1.9.
  BOOST_TEST(p1 >= 1.9);
  BOOST_TEST(p2 >= 1.9);
  // The finest grid's error, measured 1.459e-3 (channel) and 1.463e-3 (pipe): 10% above it.
  BOOST_TEST(e[2] < 1.6e-3);
}

}  // namespace

BOOST_AUTO_TEST_CASE(planar_channel_develops_to_poiseuille) { check_channel("channel", Geometry::planar); }
BOOST_AUTO_TEST_CASE(pipe_develops_to_hagen_poiseuille) { check_channel("pipe", Geometry::axisymmetric); }

// (c) Vertical channel on a stretched grid: inflow v = U on the south, outflow
// on the north, the west and east walls sliding at U. Uniform v = U, u = 0,
// p uniform is an exact discrete solution: started from it, it must stay to
// round-off; started from rest, the march must reach it.
namespace {
constexpr double kV = 1.5;
Grid vertical_grid() { return Grid(make_axis(0.0, {{1.0, 8, 1.2}}), make_axis(0.0, {{4.0, 32, 1.05}}), Geometry::planar); }
Boundary vertical_bc(double V) {
  Boundary bc;
  bc[Side::south] = {BcKind::inflow, V, 0.0};
  bc[Side::north].kind = BcKind::outflow;
  bc[Side::west].tangential = bc[Side::east].tangential = V;
  return bc;
}
double max_dev(const FlowState& s, double V) {
  double d = 0;
  for (double x : s.u.data()) d = std::max(d, std::abs(x));
  for (double x : s.v.data()) d = std::max(d, std::abs(x - V));
  return d;
}
}  // namespace

BOOST_AUTO_TEST_CASE(vertical_channel_keeps_uniform_flow) {
  const Grid g = vertical_grid();
  SimpleSolver solver(g, vertical_bc(kV), Material(g, 1.0, 0.05), settings(), kV);
  FlowState s(g);
  for (double& x : s.v.data()) x = kV;
  double worst = 0, cont = 0;
  for (int n = 0; n < 20; ++n) {
    const StepReport r = solver.step(s, 0.05);
    worst = std::max(worst, max_dev(s, kV));
    cont = std::max(cont, r.continuity);
  }
  BOOST_TEST_MESSAGE("vertical channel from uniform: max |u|, |v - V| over 20 steps " << worst << ", continuity "
                                                                                      << cont);
  // Every term balances exactly for a constant field (QUICK and upwind of a constant, zero diffusion): round-off of O(V).
  BOOST_TEST(worst < 1e-13);
  BOOST_TEST(cont < 1e-13);  // round-off, as above

  FlowState r(g);  // from rest: the inflow and the sliding walls set it moving
  SteadySettings st = steady_settings();
  const SteadyReport rep = march_to_steady(solver, r, st);
  const double dev = max_dev(r, kV);
  const double q_in = -side_outflux(g, solver.boundary(), Side::south, r.u, r.v);
  const double q_out = side_outflux(g, solver.boundary(), Side::north, r.u, r.v);
  BOOST_TEST_MESSAGE("vertical channel from rest: steps " << rep.steps << ", max |u|, |v - V| " << dev
                                                          << ", flux in " << q_in << ", out " << q_out);
  BOOST_TEST(rep.converged);
  // The steady remainder: rate tol 1e-7 over decay rates of O(1) (measured 1e-9 or less).
  BOOST_TEST(dev < 1e-6);
  BOOST_TEST(std::abs(q_out - q_in) <= 1e-13 * q_in);  // the outflow shift: round-off
}

// (d) set_boundary: the inflow speed doubles on a running solver; the march
// must reach the steady state of a fresh solver started at the new speed.
BOOST_AUTO_TEST_CASE(set_boundary_changes_the_inflow) {
  const Geometry geo = Geometry::planar;
  const Grid g = channel_grid(geo, 8);
  const Material mat(g, 1.0, 0.1);
  SimpleSolver solver(g, channel_bc(geo, kU), mat, settings(), kU);
  FlowState s(g);
  BOOST_REQUIRE(march_to_steady(solver, s, steady_settings()).converged);
  solver.set_boundary(channel_bc(geo, 2 * kU));
  BOOST_TEST(solver.boundary()[Side::west].normal == 2 * kU);
  BOOST_REQUIRE(march_to_steady(solver, s, steady_settings()).converged);

  SimpleSolver fresh(g, channel_bc(geo, 2 * kU), mat, settings(), kU);
  FlowState f(g);
  BOOST_REQUIRE(march_to_steady(fresh, f, steady_settings()).converged);
  double d = 0;
  for (std::size_t k = 0; k < s.u.data().size(); ++k) d = std::max(d, std::abs(s.u.data()[k] - f.u.data()[k]));
  for (std::size_t k = 0; k < s.v.data().size(); ++k) d = std::max(d, std::abs(s.v.data()[k] - f.v.data()[k]));
  const double q_out = side_outflux(g, solver.boundary(), Side::east, s.u, s.v);
  BOOST_TEST_MESSAGE("set_boundary: max |u - u_fresh| " << d << ", outflow " << q_out);
  // Both are the steady solution to the march's remainder (~1e-8 U each, see steady_settings).
  BOOST_TEST(d < 1e-6);
  BOOST_TEST(std::abs(q_out - 2 * kU) < 1e-13);  // inflow 2 U over H = 1: the outflow shift, round-off

  Boundary kind = channel_bc(geo, kU);
  kind[Side::east].kind = BcKind::wall;
  BOOST_CHECK_THROW(solver.set_boundary(kind), InputError);
  Boundary leaving = channel_bc(geo, -kU);
  BOOST_CHECK_THROW(solver.set_boundary(leaving), InputError);
  BOOST_TEST(solver.boundary()[Side::west].normal == 2 * kU);  // unchanged by the refused calls
}

// With no inflow at all the outflow carries zero net flux (fluid may leave
// and re-enter): the lid-driven cavity with its east side open.
BOOST_AUTO_TEST_CASE(outflow_without_inflow_has_zero_net_flux) {
  const Grid g(make_axis(0.0, {{1.0, 16, 1.0}}), make_axis(0.0, {{1.0, 16, 1.0}}), Geometry::planar);
  Boundary bc = Boundary::cavity(1.0);
  bc[Side::east].kind = BcKind::outflow;
  SimpleSolver solver(g, bc, Material(g, 1.0, 0.01), SimpleSettings{}, 1.0);
  FlowState s(g);
  double cont = 0;
  for (int n = 0; n < 20; ++n) cont = std::max(cont, solver.step(s, 0.02).continuity);
  double q = 0, umax = 0;
  for (int j = 0; j < g.ny(); ++j) umax = std::max(umax, std::abs(s.u(g.nx(), j)));
  q = side_outflux(g, bc, Side::east, s.u, s.v);
  BOOST_TEST_MESSAGE("open cavity: net outflow " << q << ", max |u| on the open side " << umax << ", continuity "
                                                 << cont);
  BOOST_TEST(umax > 1e-3);                // the side is open: the flow crosses it both ways
  BOOST_TEST(std::abs(q) < 1e-15);        // zero net flux: round-off of a 16-term sum of O(1e-2 / 16)
  BOOST_TEST(cont < 1e-12);               // the p' solve's round-off
}

// (e) Validation.
BOOST_AUTO_TEST_CASE(bad_inflow_outflow_input) {
  const Grid g(make_axis(0.0, {{1.0, 8, 1.0}}), make_axis(0.0, {{1.0, 8, 1.0}}), Geometry::planar);
  auto with = [](Side s, SideBc b) {
    Boundary bc;
    bc[s] = b;
    return bc;
  };
  BOOST_CHECK_THROW(with(Side::west, {BcKind::inflow, 0.0, 0.0}).validate(g), InputError);   // nothing enters
  BOOST_CHECK_THROW(with(Side::west, {BcKind::inflow, -1.0, 0.0}).validate(g), InputError);  // leaves
  BOOST_CHECK_THROW(with(Side::south, {BcKind::inflow, -1.0, 0.0}).validate(g), InputError);
  BOOST_CHECK_THROW(with(Side::east, {BcKind::inflow, 1.0, 0.0}).validate(g), InputError);
  BOOST_CHECK_THROW(with(Side::north, {BcKind::inflow, 1.0, 0.0}).validate(g), InputError);
  BOOST_CHECK_NO_THROW(with(Side::north, {BcKind::inflow, -1.0, 0.5}).validate(g));
  BOOST_CHECK_NO_THROW(with(Side::east, {BcKind::inflow, -1.0, 0.5}).validate(g));
  BOOST_CHECK_THROW(with(Side::east, {BcKind::outflow, 0.0, 1.0}).validate(g), InputError);  // takes no velocity
  BOOST_CHECK_THROW(with(Side::west, {BcKind::wall, 1.0, 0.0}).validate(g), InputError);     // walls do not move normally
  try {
    with(Side::east, {BcKind::inflow, 2.0, 0.0}).validate(g);
    BOOST_ERROR("no error for an inflow leaving the domain");
  } catch (const InputError& e) {
    const std::string m = e.what();
    BOOST_TEST(m.find("east") != std::string::npos, m);
    BOOST_TEST(m.find("enter") != std::string::npos, m);
  }
  // On an axisymmetric grid the south side is the axis.
  const Grid ga(make_axis(0.0, {{1.0, 8, 1.0}}), make_axis(0.0, {{1.0, 8, 1.0}}), Geometry::axisymmetric);
  BOOST_CHECK_THROW(with(Side::south, {BcKind::outflow, 0.0, 0.0}).validate(ga), InputError);
  BOOST_CHECK_THROW(with(Side::south, {BcKind::inflow, 1.0, 0.0}).validate(ga), InputError);
  BOOST_CHECK_THROW(Boundary::check_kind(ga, Side::south, BcKind::outflow), InputError);
  BOOST_CHECK_NO_THROW(Boundary::check_kind(ga, Side::north, BcKind::outflow));
  // The solver refuses them too.
  BOOST_CHECK_THROW(SimpleSolver(g, with(Side::west, {BcKind::inflow, 0.0, 0.0}), Material(g, 1.0, 0.01),
                                 SimpleSettings{}, 1.0),
                    InputError);
}
