// A run's outputs (run_session.hpp): timeseries.csv and contacts.csv, the VTK
// frames, summary.json (with each bounce's restitution measured as the
// experiments measure it) and the two residual figures. Every file is written
// whole to a temporary and renamed.
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/bounce_measures.hpp"
#include "bouncekit/version.hpp"
#include "run_session.hpp"

namespace bouncekit::cfd::detail {

namespace fs = std::filesystem;

namespace {

// The restitution of every bounce of a sphere on the axis against an axial
// wall, measured the way the experiments measure it (reduced/bounce_measures.hpp,
// the function `bouncekit assess` uses): V_inf, V_impact, eps (eq 5.1),
// e_dt (1 ms), e_out (the largest rebound speed once the gap exceeds 0.1 a,
// over V_inf), the apex and its time. Empty for other runs, or when the
// record cannot be judged (its reason in "note").
nlohmann::json bounce_measures_json(const CfdCase& c, const TimeSeries& ts, const std::vector<Contact>& contacts) {
  nlohmann::json out = nlohmann::json::array();
  if (c.grid.geometry() != Geometry::axisymmetric || c.particles.size() != 1) return out;
  const auto& cols = ts.columns();
  auto col = [&](const std::string& name) {
    std::vector<double> v;
    const auto it = std::find(cols.begin(), cols.end(), name);
    if (it == cols.end()) return v;
    const std::size_t k = std::size_t(it - cols.begin()), n = cols.size();
    for (std::size_t r = 0; r < ts.rows(); ++r) v.push_back(ts.data()[r * n + k]);
    return v;
  };
  const std::vector<double> t = col("t"), gap = col("p1_gap");
  std::vector<double> u = col("p1_u");
  reduced::BounceMeasureSettings set;
  set.radius = c.particles[0].radius;
  set.h_min = c.simple.collision.h_min;
  set.e_dc = c.simple.collision.e_dc > 0 ? c.simple.collision.e_dc : 1.0;
  set.camera_dt = 1e-3;  // the paper's 1 ms (§5.3), in the case's seconds
  bool east = false;
  for (const Contact& k : contacts) {
    if (!is_wall(k.b) || (wall_side(k.b) != int(Side::west) && wall_side(k.b) != int(Side::east))) continue;
    east = wall_side(k.b) == int(Side::east);
    set.contacts.push_back({k.t_start, k.w_pre, k.w_jump});  // w = d gap/dt
  }
  if (east)
    for (double& x : u) x = -x;  // d gap/dt for the wall above
  try {
    const reduced::BounceAnalysis a = reduced::measure_bounces(t, gap, u, set);
    auto num = [](const reduced::Estimate& e) { return e.known() ? nlohmann::json(e.value) : nlohmann::json(nullptr); };
    for (const reduced::BounceMeasures& b : a.bounces)
      out.push_back({{"bounce", b.index}, {"t_contact", num(b.t_contact)}, {"V_inf", num(b.V_inf)},
                     {"V_impact", num(b.V_impact)}, {"eps", num(b.eps)}, {"e_dt", num(b.e_dt)},
                     {"e_out", num(b.e_out)}, {"h_apex", num(b.h_apex)}, {"t_apex", num(b.t_apex)},
                     {"rebound", b.rebound}, {"note", b.note}});
  } catch (const std::exception& e) {
    out.push_back({{"note", std::string("not measured: ") + e.what()}});
  }
  return out;
}

// summary.json's record of each contact.
nlohmann::json contacts_json(const std::vector<Contact>& contacts) {
  nlohmann::json cj = nlohmann::json::array();
  for (const Contact& k : contacts) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    cj.push_back({{"particle", k.a + 1},
                  {"other", is_wall(k.b) ? nlohmann::json(std::string("wall_") +
                                                          std::array{"west", "east", "south", "north"}[std::size_t(wall_side(k.b))])
                                         : nlohmann::json(k.b + 1)},
                  {"t_start", k.t_start}, {"t_end", num(k.t_end)}, {"gap_start", k.gap_start},
                  {"w_pre", k.w_pre}, {"w_jump", k.w_jump}, {"w_post", k.w_post}, {"w_end", num(k.w_end)},
                  {"N_max", k.N_max}, {"impulse", k.impulse}, {"active", k.active}});
  }
  return cj;
}

}  // namespace

void RunSession::write_frame() {
  const auto t0 = Clock::now();
  FlowFields f;
  f.u = &s_.u;
  f.v = &s_.v;
  f.p = &s_.p;
  if (np_ > 0) f.extra.emplace_back("phi", &solver_.particles().cell_fraction());
  vtk_.write(g_, f, s_.t, version_string());
  tot_.s_io += since(t0);
}

void RunSession::write_series() {
  const auto t0 = Clock::now();
  ts_.write(opt_.out / "timeseries.csv", comments_);
  if (collisions_) {
    std::vector<std::string> cc{comments_[0], comments_[1],
                                "one row per contact (paper §4): particle, the body it touches, contact start and "
                                "end time, gap when caught, relative normal velocity n.(U_b - U_a) before, "
                                "imposed by the jump (-e_dc w_pre), after the first contact step, at the end; "
                                "largest normal force N, impulse sum N dt, the normal n from a to b, still active"};
    write_file_atomic(opt_.out / "contacts.csv",
                      contacts_csv(solver_.particles().contacts(), {"west", "east", "south", "north"}, cc));
  }
  tot_.s_io += since(t0);
}

void RunSession::write_summary(const std::string& status, const std::string& message) {
  nlohmann::json j;
  j["code_version"] = version_string();
  nlohmann::json libs;
  for (const auto& [n, v] : library_versions()) libs[n] = v;
  j["libraries"] = libs;
  j["case_file"] = c_.file.string();
  j["case_physics_hash"] = c_.physics_hash;
  nlohmann::json par;
  for (const auto& [k, v] : c_.parameters) par[k] = v;
  j["parameters"] = par;
  j["status"] = status;
  if (!message.empty()) j["message"] = message;
  j["steady"] = c_.steady;
  j["converged"] = tot_.converged;
  j["steps"] = s_.step;
  j["t"] = s_.t;
  j["last_dt"] = tot_.last_dt;
  j["final_rate_max_du_dt"] = tot_.rate;
  j["final_outer_velocity_change"] = tot_.outer_change;
  j["final_continuity"] = tot_.continuity;
  j["max_continuity"] = tot_.max_continuity;
  j["outer_iterations_total"] = tot_.outer;
  j["unconverged_steps"] = tot_.unconverged;
  j["momentum_sweeps_per_solve"] = tot_.outer > 0 ? double(tot_.sweeps) / (2.0 * double(tot_.outer)) : 0.0;
  j["cells"] = g_.cells();
  j["resumed_from_step"] = resumed_from_;
  if (!branched_.empty()) j["branched_from"] = branched_;
  j["last_checkpoint_step"] = last_ckpt_;
  j["timings_s"] = {{"momentum", tot_.s_momentum},
                    {"pressure", tot_.s_pressure},
                    {"pressure_factorisation", solver_.seconds_factor()},
                    {"rigidity", tot_.s_rigidity},
                    {"anderson", tot_.s_mix},
                    {"steps_total", tot_.s_step},
                    {"io", tot_.s_io},
                    {"this_invocation_wall", since(t_run_)}};
  if (!step_seconds_.empty()) {
    std::vector<double> t = step_seconds_;
    std::nth_element(t.begin(), t.begin() + long(t.size() / 2), t.end());
    j["median_step_seconds"] = t[t.size() / 2];
  }
  j["us_per_cell_per_outer_iteration"] =
      tot_.outer > 0 ? 1e6 * tot_.s_step / (double(g_.cells()) * double(tot_.outer)) : 0.0;
  j["vtk_frames"] = vtk_.frames().size();
  nlohmann::json parts = nlohmann::json::array();
  for (const ParticleState& qm : solver_.particles().particles()) {
    const ParticleState q = frame_.to_lab(qm);  // lab frame
    parts.push_back({{g_.name1(), q.c1}, {g_.name2(), q.c2}, {"u", q.u1}, {"v", q.u2}, {"omega", q.omega},
                     {std::string("f") + g_.name1(), q.f1}, {std::string("f") + g_.name2(), q.f2},
                     {"torque", q.torque}, {"gap", q.gap}, {"mass", q.mass}, {"radius", q.spec.radius},
                     {"motion", to_string(q.spec.motion)}});
  }
  j["particles"] = parts;
  if (collisions_) {
    const CollisionSettings& col = c_.simple.collision;
    j["collision"] = {{"h_min", col.h_min}, {"e_dc", col.e_dc}, {"catch_fraction", col.catch_fraction},
                      {"contacts", contacts_json(solver_.particles().contacts())}};
    j["bounces"] = bounce_measures_json(c_, ts_, solver_.particles().contacts());
  }
  if (frame_.enabled())
    j["frame"] = {{"axis", c_.frame.axis == 1 ? g_.name1() : g_.name2()},
                  {"follow", c_.frame.follow + 1},
                  {"offset", frame_.offset()},
                  {"velocity", frame_.velocity()},
                  {"note", "particle positions and velocities above are lab-frame (mesh + offset, mesh + velocity "
                           "along the axis)"}};
  write_file_atomic(opt_.out / "summary.json", j.dump(2) + "\n");
}

void RunSession::plot() const {
  const fs::path& dir = opt_.out;
  const std::string& units = c_.units;
  const std::string tu = units == "nondimensional" ? "" : (units == "SI" ? " [s]" : " [s] (CGS)");
  Figure r;
  r.png = dir / "timeseries_residuals.png";
  r.title = "CFD run: residuals per time step";
  r.xlabel = "t" + tu;
  r.ylabel = "residual";
  r.logy = true;
  r.key = "top right";
  r.preamble = {"set datafile separator ','"};
  r.series = {{"timeseries.csv", "1:4", "mass residual (last predictor)", "lines lw 2", "every ::1"},
              {"timeseries.csv", "1:5", "continuity after the step", "lines lw 2", "every ::1"},
              {"timeseries.csv", "1:6", "max |du|/dt", "lines lw 2", "every ::1"}};
  Figure s;
  s.png = dir / "timeseries_steps.png";
  s.title = "CFD run: time step and SIMPLE outer iterations";
  s.xlabel = "t" + tu;
  s.ylabel = "dt" + tu;
  s.ylabel2 = "outer iterations";
  s.multiplot_two_rows = true;
  s.size = "900,800";
  s.key = "top right";
  s.preamble = {"set datafile separator ','"};
  s.series = {{"timeseries.csv", "1:2", "dt", "lines lw 2", "every ::1"},
              {"timeseries.csv", "1:3", "outer iterations", "lines lw 2", "every ::1"}};
  s.panel_of = {0, 1};
  for (const Figure* f : {&r, &s}) {
    const PlotResult p = make_figure(*f);
    if (!p.made) std::cerr << "bouncekit cfd: note: no plot " << f->png.filename().string() << ": " << p.message << "\n";
  }
}

}  // namespace bouncekit::cfd::detail
