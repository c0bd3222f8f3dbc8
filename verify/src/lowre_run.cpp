// The low-Re sphere-wall runs (lowre_run.hpp).
#include "lowre_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "case_text.hpp"
#include "run_once.hpp"

namespace bouncekit::verify {
namespace fs = std::filesystem;

namespace {
// V(t_c + dt) / |V(t_c - dt)| from a trajectory.
double camera_coefficient(const std::vector<double>& t, const std::vector<double>& U, double t_c, double dt) {
  return interpolate_linear(t, U, t_c + dt) / std::abs(interpolate_linear(t, U, t_c - dt));
}
}  // namespace

LowReBounce model_bounce(const LowReRun& r, double h_min) {
  reduced::SphereWallParams q;
  q.St_t = r.St_t;
  q.rho_ratio = r.rho_ratio;
  q.h_min = h_min;
  q.e_dc = r.e_dc;
  q.h0 = r.h_start;
  q.U0 = r.U_start;
  q.camera_dt = 1.0;
  q.record_trajectory = true;
  q.validate();
  const reduced::SphereWallResult out = reduced::simulate(q);
  const reduced::Bounce& b = out.bounces.at(0);
  LowReBounce M;
  M.St = b.St;
  M.St_star = b.St_star;
  M.V_inf = b.V_inf;
  M.V_c = b.V_impact;
  // The jump over V_inf, as for the CFD: the model's b.eps is 0 when the apex
  // stays within h_min of the contact (its rest rule), which the CFD has not.
  M.eps = b.V_rebound / b.V_inf;
  M.e_camera = b.e_camera;
  M.h_apex = b.h_apex;
  M.t_c = b.t_contact;
  for (const auto& pt : out.trajectory) {
    M.t.push_back(pt.t);
    M.h.push_back(pt.h);
    M.U.push_back(pt.U);
  }
  return M;
}

LowReRun run_lowre_variant(const LowReVariant& w, const fs::path& dir) {
  const int per_a = w.per_a, max_outer = w.max_outer;
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "vs-reduced-lowre.toml";
  CaseVariant v;
  v.scale_grid_and_step(0.0625, 0.05, 16.0 / per_a).set("simple.max_outer", max_outer);
  v.t_end = w.t_end;
  if (!std::isnan(w.h_min)) v.set("collision.h_min", as_written(w.h_min, 10));
  if (!std::isnan(w.rho_p)) {
    // V_t = 2 (rho_p - rho_f) g a^2 / (9 mu) = 1 with a = 1, mu = 5, rho_f = 1.
    v.set("particle[0].density", as_written(w.rho_p, 10));
    v.set("gravity.z", -45.0 / (2 * (w.rho_p - 1)));  // %.17g: exact
  }
  LowReRun r;
  r.per_a = per_a;
  r.max_outer = max_outer;
  if (w.film.model == cfd::FilmModel::none) {
    r.seconds = run_case_variant(file, v, dir);
  } else {
    cfd::CfdCase with = v.load(file, dir);
    cfd::set_film(with, w.film);
    r.seconds = run_loaded_case(with, dir);
  }
  const cfd::CfdCase c = cfd::load_case(dir / "case.toml");
  const auto& p = c.particles.at(0);
  const double a = p.radius, mu = c.viscosity, rho_f = c.density, g = std::abs(c.gravity1);
  const double V_t = 2 * (p.density - rho_f) * g * a * a / (9 * mu);
  r.dt = *c.dt;
  r.St_t = p.density * V_t * 2 * a / (9 * mu);
  r.rho_ratio = p.density / rho_f;
  r.h_min = c.simple.collision.h_min / a;
  r.e_dc = c.simple.collision.e_dc;

  // The CFD run, in units of a and V_t.
  auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
  const FirstContact fc = read_first_contact(dir / "run");
  if (fc.count == 0) throw NumericalError("cfd-vs-reduced-lowre: no contact in " + (dir / "run").string());
  const std::vector<double>&T = ts.at("t"), &H = ts.at("p1_gap"), &U = ts.at("p1_u");
  std::size_t k0 = 0;
  while (k0 < H.size() && H[k0] > kStartGap * a) ++k0;
  if (k0 == 0 || k0 == H.size()) throw NumericalError("cfd-vs-reduced-lowre: the gap never crosses 3 a");
  r.t_start = T[k0];
  r.h_start = H[k0] / a;
  r.U_start = U[k0] / V_t;
  const double t_c = fc.t_start;
  r.gap_c = fc.gap / a;
  LowReBounce& m = r.cfd;
  m.V_c = fc.approach_speed() / V_t;
  m.V_inf = 0;
  for (std::size_t k = k0; k < T.size(); ++k) {
    const double tt = (T[k] - r.t_start) * V_t / a;
    m.t.push_back(tt);
    m.h.push_back(H[k] / a);
    m.U.push_back(U[k] / V_t);
    if (T[k] < t_c) m.V_inf = std::max(m.V_inf, -U[k] / V_t);
    if (T[k] > t_c) m.h_apex = std::isnan(m.h_apex) ? H[k] / a : std::max(m.h_apex, H[k] / a);
  }
  m.t_c = (t_c - r.t_start) * V_t / a;
  m.eps = r.e_dc * m.V_c / m.V_inf;
  m.St = r.St_t * m.V_inf;
  m.St_star = r.St_t * (1 + 0.5 / r.rho_ratio) * m.V_inf;  // eq 5.2 with C_M = 1/2
  m.e_camera = camera_coefficient(m.t, m.U, m.t_c, 1.0);
  r.Re = rho_f * m.V_inf * V_t * 2 * a / mu;

  r.model = model_bounce(r, r.h_min);
  return r;
}

// The sweeps of cfd-roughness-slope (h_min) and cfd-legendre-beta (rho_p)
// both hold the case file's run (h_min 0.25 a, rho_p 180): one process runs
// it once (RunOnce), under the root dir/../.. of the report or the temp dir.
// A shared run's seconds are 0: its time is the other check's.
LowReRun run_lowre(const LowReVariant& w, const fs::path& dir) {
  static RunOnce<LowReRun> runs;
  char key[200];
  std::snprintf(key, sizeof key, "a/h %d outer %d h_min %.17g rho_p %.17g t_end %.17g film %s %.17g %.17g root ",
                w.per_a, w.max_outer, std::isnan(w.h_min) ? 0.25 : w.h_min, std::isnan(w.rho_p) ? 180.0 : w.rho_p,
                w.t_end, cfd::to_string(w.film.model).c_str(), w.film.particle.E, w.film.h_f);
  bool ran = false;
  LowReRun r = runs.get(key + dir.parent_path().parent_path().string(), [&] { return run_lowre_variant(w, dir); }, &ran);
  if (!ran) r.seconds = 0;
  return r;
}

}  // namespace bouncekit::verify
