// The film issue's experiments (issue 24, item 5): bouncing and settling
// spheres whose measured trajectories the project holds (not the
// developers), run as their published parameters say, with the default film
// model, and judged against what the literature states about them.
//
// exp-gondret-st27 ... -st742: Gondret, Lance & Petit 2002 (Phys. Fluids
//   14:643), steel spheres bouncing on a glass wall in oils
//   (verify/cases/gondret-stNN.toml: waLBerla's inputSphereWallCollision.dat,
//   Biegert et al. 2017). Validation: e_out / e_dry (e_out the largest rebound
//   speed once the gap exceeds 0.1 a, over V_inf: Gondret et al.'s e, the
//   ratio of the velocities just outside the contact) against Legendre et
//   al.'s correlation exp(-35/St*) (eq 5.3, data/legendre2006_correlation.csv)
//   at the run's St* = (rho_p + rho_f/2) V_inf d / (9 mu) (eq 5.2), within
//   0.1 for St* >= 50 and 0.15 below: the experiments' scatter about the
//   correlation (issue 24; near the critical St, e rises steeply with St, so a
//   few per cent of uncertainty in the measured impact speed spreads e widely).
//   Reported: eps (eq 5.1), e_dt (1 ms), the apex and its time, and the same
//   with the paper's method (film "none") beside; --full adds "ehd" and the
//   grid twice as fine.
// exp-critical-st: the St 27 steel sphere's impact speed swept through the
//   oil's viscosity (as the experiments sweep it), set moving at its terminal
//   speed 8 d above the wall; the critical St is the middle of the bracket
//   between the last St that does not rebound (e_out = 0: the gap never
//   exceeds 0.1 a again) and the first that does.
//   Validation: between 5 and 15 (issue 24; experiments: about 10, Joseph et
//   al. 2001, Gondret et al. 2002).
// exp-tencate-e1 ... -e4: ten Cate et al. 2002 (Phys. Fluids 14:4012) Table 1,
//   a nylon sphere settling from rest onto the bottom of a box of silicone
//   oil, run axisymmetrically in a tube with the box's first-order wall
//   correction (verify/cases/tencate-eN.toml). Validation: the peak settling
//   Re = rho_f V_max d / mu within 8% of Table 1's (issue 24: the box holds it
//   a few % below u_inf); it comes to rest on the bottom (|U| below 1% of its
//   peak at the end). Invariant: it never passes h_min.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"
#include "film_runs.hpp"

namespace bouncekit::verify {

namespace fs = std::filesystem;

namespace {

constexpr cfd::FilmModel kDefault = cfd::FilmModel::lubrication;  // the default film model (cfd/film.hpp)

// Each Gondret file's smallest cell (both axes) and step.
struct GondretCase {
  const char* name;  // gondret-stNN
  double fine0, dt0;
};

const GondretCase* gondret_case(const std::string& name) {
  static const GondretCase cases[] = {{"gondret-st27", 0.000375, 0.00018},
                                      {"gondret-st100", 0.00025, 0.000108},
                                      {"gondret-st152", 0.0001875, 8e-05},
                                      {"gondret-st192", 0.000375, 0.000126},
                                      {"gondret-st742", 0.0003125, 9.1e-05}};
  for (const GondretCase& c : cases)
    if (name == c.name) return &c;
  throw InputError("exp-gondret: no case " + name);
}

FilmRunSpec gondret_spec(const GondretCase& g, cfd::FilmModel model, double scale) {
  FilmRunSpec s;
  s.file = fs::path(BOUNCEKIT_CASES_DIR) / (std::string(g.name) + ".toml");
  s.model = model;
  s.scale = scale;
  s.fine0 = g.fine0;
  s.dt0 = g.dt0;
  return s;
}

std::string tag(const FilmRun& r) {
  return cfd::to_string(r.spec.model) + ", d/h " + std::to_string(r.per_d) + ": ";
}

void report_bounce(const FilmRun& r, CheckResult& res) {
  const reduced::BounceMeasures& b = r.first();
  const std::string t = tag(r);
  res.items.push_back({.name = t + "e_out / e_dry", .measured = r.e_out_over_e_dry(),
                       .expected = legendre_correlation(r.St_star()), .note = "Legendre's correlation beside it"});
  res.items.push_back({.name = t + "eps = U(t_c+) / V_inf (eq 5.1)", .measured = b.eps.value});
  res.items.push_back({.name = t + "e_dt = U(t_c + 1 ms) / |U(t_c - 1 ms)|", .measured = b.e_dt.value});
  res.items.push_back({.name = t + "St* at V_inf (eq 5.2)", .measured = r.St_star()});
  res.items.push_back({.name = t + "first rebound's apex / d", .measured = b.h_apex.value / (2 * r.a)});
  res.items.push_back({.name = t + "its time after the contact [ms]",
                       .measured = 1e3 * (b.t_apex.value - b.t_contact.value)});
  res.items.push_back({.name = t + "wall time [s]", .measured = r.seconds});
}

FigureRef draw_gondret_figure(const CheckContext& ctx, const std::string& name, const std::vector<const FilmRun*>& runs) {
  std::string dat = "# bouncekit verify exp-" + name + ": t [ms], gap [mm], U [m/s]; one block per run\n";
  char buf[160];
  for (const FilmRun* r : runs) {
    dat += "# " + r->label() + "\n";
    for (std::size_t k = 0; k < r->t.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.8g\n", 1e3 * r->t[k], 1e3 * r->gap[k], r->u[k]);
      dat += buf;
    }
    dat += "\n\n";
  }
  Figure f;
  f.title = "Gondret et al. 2002, " + name + ": the sphere's gap and velocity for each film model";
  f.xlabel = "t [ms]";
  f.ylabel = "gap [mm]";
  f.ylabel2 = "U [m/s]";
  f.multiplot_two_rows = true;
  f.size = "900,800";
  f.key = "top right";
  f.preamble = {"set datafile separator ','"};
  for (int panel = 0; panel < 2; ++panel)
    for (std::size_t k = 0; k < runs.size(); ++k) {
      f.series.push_back({"exp_" + name + ".dat", panel == 0 ? "1:2" : "1:3", runs[k]->label(), "lines lw 2",
                          "index " + std::to_string(k)});
      f.panel_of.push_back(panel);
    }
  return draw_figure(ctx, "exp_" + name + ".dat", dat, "exp_" + name + ".png", f,
                     "The gap h(t) and velocity U(t) of " + name + " through its first rebound, per film model.");
}

CheckResult check_gondret_experiment(const CheckContext& ctx, const std::string& name) {
  const GondretCase& g = *gondret_case(name);
  const fs::path base = ctx.run_root("exp-" + name);
  std::vector<FilmRun> runs;
  runs.push_back(run_film_case(gondret_spec(g, kDefault, 1.0), base / "default"));
  runs.push_back(run_film_case(gondret_spec(g, cfd::FilmModel::none, 1.0), base / "none"));
  if (ctx.full) {
    runs.push_back(run_film_case(gondret_spec(g, cfd::FilmModel::ehd, 1.0), base / "ehd"));
    for (cfd::FilmModel m : {kDefault, cfd::FilmModel::none, cfd::FilmModel::ehd})
      runs.push_back(run_film_case(gondret_spec(g, m, 0.5), base / ("fine_" + cfd::to_string(m))));
  }
  const FilmRun& r = runs.front();
  CheckResult res;
  res.run_dir = (base / "default" / "run").string();
  res.summary = "Gondret et al. 2002 (" + name + "): a steel sphere (d = " + fmt_g(2e3 * r.a, 3) + " mm, rho_p " +
                fmt_g(r.rho_p) + ", rho_f " + fmt_g(r.rho_f) + " kg/m3, mu " + fmt_g(r.mu) +
                " Pa s) set moving at its terminal speed 8 d above a glass wall, axisymmetric, h_min = 1e-4 a, e_dry = " +
                fmt_g(r.e_dc) + "; the default film model (" + cfd::to_string(kDefault) + ").";
  const double St = r.St_star(), leg = legendre_correlation(St);
  res.items.push_back({.name = "e_out / e_dry, the default film model (" + cfd::to_string(kDefault) + ")",
                       .kind = Kind::validation,
                       .measured = r.e_out_over_e_dry(),
                       .expected = leg,
                       .tolerance = legendre_band(St),
                       .source = "Legendre et al. 2006, exp(-35/St*) at St* " + fmt_g(St, 3) +
                                 " (eq 5.3); the experiments' scatter about it, " + fmt_g(legendre_band(St)) +
                                 " (issue 24)"});
  double worst_catch = 0, min_gap = INFINITY;
  for (const auto& b : r.bounces.bounces) worst_catch = std::max(worst_catch, b.contact_gap / r.h_min - 1);
  for (double h : r.gap) min_gap = std::min(min_gap, h);
  res.items.push_back({.name = "smallest gap / h_min",
                       .kind = Kind::invariant,
                       .measured = min_gap / r.h_min,
                       .expected = 0.99,
                       .compare = Compare::above,
                       .source = "the contact holds the gap at h_min: never below the catch window"});
  for (const FilmRun& q : runs) report_bounce(q, res);
  res.notes.push_back("e_out is measured from the run's trajectory by reduced/bounce_measures.hpp, the function "
                      "`bouncekit assess` uses on any code's or experiment's trajectory.");
  if (!ctx.report_dir.empty()) {
    std::vector<const FilmRun*> rs;
    for (const FilmRun& q : runs) rs.push_back(&q);
    res.figures.push_back(draw_gondret_figure(ctx, name, rs));
  }
  return res;
}

}  // namespace

CheckResult check_exp_gondret_st27(const CheckContext& ctx) { return check_gondret_experiment(ctx, "gondret-st27"); }

const CheckRegistration kExpGondretSt27{{
    .name = "exp-gondret-st27",
    .title = "Gondret et al. 2002, St 27: e_out/e_dry against Legendre's correlation, the default film model (issue 24)",
    .run = check_exp_gondret_st27,
    .cost_s = 30,
    .area = Area::experiments,
}};
CheckResult check_exp_gondret_st100(const CheckContext& ctx) { return check_gondret_experiment(ctx, "gondret-st100"); }

const CheckRegistration kExpGondretSt100{{
    .name = "exp-gondret-st100",
    .title = "Gondret et al. 2002, St 100: e_out/e_dry against Legendre's correlation, the default film model (issue 24)",
    .run = check_exp_gondret_st100,
    .cost_s = 30,
    .area = Area::experiments,
}};
CheckResult check_exp_gondret_st152(const CheckContext& ctx) { return check_gondret_experiment(ctx, "gondret-st152"); }

const CheckRegistration kExpGondretSt152{{
    .name = "exp-gondret-st152",
    .title = "Gondret et al. 2002, St 152: e_out/e_dry against Legendre's correlation, the default film model (issue 24)",
    .run = check_exp_gondret_st152,
    .cost_s = 35,
    .area = Area::experiments,
}};
CheckResult check_exp_gondret_st192(const CheckContext& ctx) { return check_gondret_experiment(ctx, "gondret-st192"); }

const CheckRegistration kExpGondretSt192{{
    .name = "exp-gondret-st192",
    .title = "Gondret et al. 2002, St 192: e_out/e_dry against Legendre's correlation, the default film model (issue 24)",
    .run = check_exp_gondret_st192,
    .cost_s = 35,
    .area = Area::experiments,
}};
CheckResult check_exp_gondret_st742(const CheckContext& ctx) { return check_gondret_experiment(ctx, "gondret-st742"); }

const CheckRegistration kExpGondretSt742{{
    .name = "exp-gondret-st742",
    .title = "Gondret et al. 2002, St 742: e_out/e_dry against Legendre's correlation, the default film model (issue 24)",
    .run = check_exp_gondret_st742,
    .cost_s = 40,
    .area = Area::experiments,
}};

namespace {

// The terminal speed of a sphere (radius a, densities rho_p, rho_f, viscosity
// mu, gravity g) by the Schiller-Naumann drag C_D = 24/Re (1 + 0.15 Re^0.687):
// the release speed of a swept case (an input, so its error only moves the
// St at which the sphere arrives, which is measured).
double terminal_speed(double a, double rho_p, double rho_f, double mu, double g) {
  double V = 2 * (rho_p - rho_f) * g * a * a / (9 * mu);  // Stokes
  for (int it = 0; it < 200; ++it) {
    const double Re = rho_f * V * 2 * a / mu;
    V = 2 * (rho_p - rho_f) * g * a * a / (9 * mu * (1 + 0.15 * std::pow(Re, 0.687)));
  }
  return V;
}

}  // namespace

CheckResult check_exp_critical_st(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("exp-critical-st");
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / "gondret-st27.toml";
  // The file's sphere (a 3 mm, rho_p 7800) and oil (rho_f 965), g 9.81: St is
  // swept with the viscosity as the experiments sweep it with their oils, the
  // sphere set moving at its terminal speed 8 d above the wall (the file's start).
  const double a = 0.003, rho_p = 7800, rho_f = 965, g = 9.81, u_file = 0.5181, dt_file = 0.00018;
  const std::vector<double> targets = ctx.full ? std::vector<double>{4, 6, 8, 10, 12, 14, 17, 21, 27}
                                               : std::vector<double>{5, 8, 11, 15, 21};
  struct Point {
    double St, e_out, mu;
    bool rebound;
  };
  std::vector<Point> pts;
  for (double St : targets) {
    // mu with St = rho_p V_t(mu) d / (9 mu): bisection in ln mu (St falls as mu grows).
    double lo = std::log(1e-3), hi = std::log(10.0);
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi), mu = std::exp(mid);
      (rho_p * terminal_speed(a, rho_p, rho_f, mu, g) * 2 * a / (9 * mu) > St ? lo : hi) = mid;
    }
    const double mu = std::exp(0.5 * (lo + hi)), V = terminal_speed(a, rho_p, rho_f, mu, g);
    CaseVariant v;
    v.set("fluid.viscosity", as_written(mu, 10)).set("particle[0].u", as_written(-V, 10));
    v.set("time.dt", as_written(dt_file * u_file / V, 6)).set("time.t_end", as_written(0.16 * u_file / V, 6));
    const fs::path dir = base / ("St_" + fmt_g(St));
    cfd::CfdCase c = v.load(file, dir);
    cfd::FilmSettings film;
    film.model = kDefault;
    cfd::set_film(c, film);
    run_loaded_case(c, dir);
    const auto ts = read_csv_columns(dir / "run" / "timeseries.csv");
    const std::vector<double>&h = ts.at("p1_gap"), &u = ts.at("p1_u");
    double vinf = 0, e = 0;
    std::size_t k = 0;
    for (; k + 1 < h.size() && !(h[k + 1] > h[k]); ++k) vinf = std::max(vinf, -u[k]);  // the approach
    for (; k < h.size(); ++k)
      if (h[k] >= 0.1 * a) e = std::max(e, u[k]);  // e_out's rebound speed
    pts.push_back({rho_p * vinf * 2 * a / (9 * mu), e / vinf, mu, e > 0});
  }
  double lo = NAN, hi = NAN;
  for (const Point& p : pts) {
    if (!p.rebound) lo = p.St;
    if (p.rebound && std::isnan(hi)) hi = p.St;
  }
  CheckResult res;
  res.run_dir = base.string();
  res.summary = "The steel sphere of gondret-st27.toml (d 6 mm, rho_p 7800, oil rho_f 965) set moving at its terminal "
                "speed 8 d above the wall, the oil's viscosity swept for St " + fmt_g(targets.front()) + " to " +
                fmt_g(targets.back()) + " (the release speed and mu are inputs), the default film model; a rebound is "
                "the gap growing past 0.1 a again.";
  for (const Point& p : pts)
    res.items.push_back({.name = "St " + fmt_g(p.St, 3) + " (at V_inf, mu " + fmt_g(p.mu, 3) + " Pa s): e_out",
                         .measured = p.e_out,
                         .note = p.rebound ? "rebounds" : "does not rebound"});
  const double crit = std::isnan(lo) || std::isnan(hi) ? NAN : 0.5 * (lo + hi);
  res.items.push_back({.name = "critical St (the middle of the bracket)",
                       .kind = Kind::validation,
                       .measured = crit,
                       .expected = 10,
                       .tolerance = 5,
                       .source = "between 5 and 15 (issue 24); experiments: about 10 (Joseph et al. 2001, Gondret "
                                 "et al. 2002)",
                       .note = "bracket [" + fmt_g(lo, 3) + ", " + fmt_g(hi, 3) + "]"});
  return res;
}

const CheckRegistration kExpCriticalSt{{
    .name = "exp-critical-st",
    .title = "The steel sphere's critical St for rebound, its impact speed swept, against 5-15 (issue 24)",
    .run = check_exp_critical_st,
    .cost_s = 25,
    .area = Area::experiments,
}};

namespace {

struct TenCate {
  const char* name;
  double Re;  // Table 1
};

CheckResult check_tencate(const CheckContext& ctx, const TenCate& tc) {
  const fs::path base = ctx.run_root("exp-" + std::string(tc.name));
  const fs::path file = fs::path(BOUNCEKIT_CASES_DIR) / (std::string(tc.name) + ".toml");
  cfd::CfdCase c = CaseVariant{}.load(file, base);
  cfd::FilmSettings film;
  film.model = kDefault;
  cfd::set_film(c, film);
  const double seconds = run_loaded_case(c, base);
  const auto ts = read_csv_columns(base / "run" / "timeseries.csv");
  const std::vector<double>&t = ts.at("t"), &h = ts.at("p1_gap"), &u = ts.at("p1_u");
  const double a = c.particles[0].radius, h_min = c.simple.collision.h_min;
  double vmax = 0, min_gap = INFINITY;
  for (std::size_t k = 0; k < u.size(); ++k) vmax = std::max(vmax, -u[k]), min_gap = std::min(min_gap, h[k]);
  const FirstContact fc = read_first_contact(base / "run");
  CheckResult res;
  res.run_dir = (base / "run").string();
  res.summary = "ten Cate et al. 2002, " + std::string(tc.name) + ": a sphere d = " + fmt_g(2e3 * a, 3) +
                " mm, rho_p " + fmt_g(c.particles[0].density) + ", in oil rho_f " + fmt_g(c.density) + " kg/m3, mu " +
                fmt_g(c.viscosity) + " Pa s, released from rest 8 d above the bottom of a tube with the box's wall "
                "correction; the default film model; " + fmt_g(seconds, 3) + " s.";
  res.items.push_back({.name = "peak settling Re = rho_f V_max d / mu",
                       .kind = Kind::validation,
                       .measured = c.density * vmax * 2 * a / c.viscosity,
                       .expected = tc.Re,
                       .tolerance = 0.08,
                       .compare = Compare::rel,
                       .source = "ten Cate et al. 2002 Table 1 (built on u_inf); 8%: issue 24 (the box holds the "
                                 "sphere a few per cent below u_inf)"});
  res.items.push_back({.name = "smallest gap / h_min",
                       .kind = Kind::invariant,
                       .measured = min_gap / h_min,
                       .expected = 0.99,
                       .compare = Compare::above,
                       .source = "the contact holds the gap at h_min: never below the catch window"});
  res.items.push_back({.name = "|U| at the end / V_max",
                       .kind = Kind::validation,
                       .measured = std::abs(u.back()) / vmax,
                       .expected = 0.01,
                       .compare = Compare::below,
                       .source = "ten Cate et al. 2002: the sphere comes to rest on the bottom; 1% of its peak speed "
                                 "is rest"});
  res.items.push_back({.name = "in contact at the end (1) or resting on its film (0)",
                       .measured = fc.count > 0 ? fc.active : 0.0});
  res.items.push_back({.name = "gap at the end / h_min", .measured = h.back() / h_min});
  res.items.push_back({.name = "time of the contact [s]", .measured = fc.t_start});
  if (!ctx.report_dir.empty()) {
    std::vector<double> gap_mm;
    for (double x : h) gap_mm.push_back(1e3 * x);
    res.figures.push_back(draw_time_series(
        ctx,
        {.stem = "exp_" + std::string(tc.name),
         .title = std::string("ten Cate et al. 2002, ") + tc.name + ": settling onto the bottom",
         .header = "exp-" + std::string(tc.name) + ": t [s], gap [mm], U [m/s]",
         .xlabel = "t [s]",
         .ylabels = {"gap [mm]", "U [m/s]"}},
        {{"CFD", t, {gap_mm, u}}},
        "The gap and the velocity of the settling sphere (ten Cate et al.'s u(t), gap(t))."));
  }
  return res;
}

}  // namespace

CheckResult check_exp_tencate_e1(const CheckContext& ctx) { return check_tencate(ctx, {"tencate-e1", 1.5}); }

const CheckRegistration kExpTencateE1{{
    .name = "exp-tencate-e1",
    .title = "ten Cate et al. 2002 E1 (Re 1.5): peak settling Re against Table 1, at rest on the bottom",
    .run = check_exp_tencate_e1,
    .cost_s = 10,
    .area = Area::experiments,
}};
CheckResult check_exp_tencate_e2(const CheckContext& ctx) { return check_tencate(ctx, {"tencate-e2", 4.1}); }

const CheckRegistration kExpTencateE2{{
    .name = "exp-tencate-e2",
    .title = "ten Cate et al. 2002 E2 (Re 4.1): peak settling Re against Table 1, at rest on the bottom",
    .run = check_exp_tencate_e2,
    .cost_s = 10,
    .area = Area::experiments,
}};
CheckResult check_exp_tencate_e3(const CheckContext& ctx) { return check_tencate(ctx, {"tencate-e3", 11.6}); }

const CheckRegistration kExpTencateE3{{
    .name = "exp-tencate-e3",
    .title = "ten Cate et al. 2002 E3 (Re 11.6): peak settling Re against Table 1, at rest on the bottom",
    .run = check_exp_tencate_e3,
    .cost_s = 10,
    .area = Area::experiments,
}};
CheckResult check_exp_tencate_e4(const CheckContext& ctx) { return check_tencate(ctx, {"tencate-e4", 31.9}); }

const CheckRegistration kExpTencateE4{{
    .name = "exp-tencate-e4",
    .title = "ten Cate et al. 2002 E4 (Re 31.9): peak settling Re against Table 1, at rest on the bottom",
    .run = check_exp_tencate_e4,
    .cost_s = 10,
    .area = Area::experiments,
}};

// Check `film-mesh` (issue 24, item 5: the point of a sub-grid model): e_out
// of Gondret's St 27 with the default film model on grids d/h 16 and 24
// (quick) or 16, 32, 64 (--full, and St 152 as well), within 3% of each other
// (the issue); the paper's method ("none") reported beside (--full).
CheckResult check_film_mesh(const CheckContext& ctx) {
  const fs::path base = ctx.run_root("film-mesh");
  const std::vector<double> scales = ctx.full ? std::vector<double>{1.0, 0.5, 0.25} : std::vector<double>{1.0, 2.0 / 3.0};
  const std::vector<std::string> names = ctx.full ? std::vector<std::string>{"gondret-st27", "gondret-st152"}
                                                  : std::vector<std::string>{"gondret-st27"};
  CheckResult res;
  res.run_dir = base.string();
  res.summary = "e_out of Gondret et al.'s spheres with the default film model (" + cfd::to_string(kDefault) +
                ") on grids refined together with the step (u dt / h fixed).";
  for (const std::string& name : names) {
    const GondretCase& g = *gondret_case(name);
    std::vector<FilmRun> runs, none;
    for (double sc : scales) {
      runs.push_back(run_film_case(gondret_spec(g, kDefault, sc), base / name / ("scale_" + fmt_g(sc, 3))));
      if (ctx.full)
        none.push_back(run_film_case(gondret_spec(g, cfd::FilmModel::none, sc), base / name / ("none_" + fmt_g(sc, 3))));
    }
    double lo = INFINITY, hi = 0;
    std::string grids;
    for (const FilmRun& r : runs) {
      const double e = r.first().e_out.value;
      lo = std::min(lo, e);
      hi = std::max(hi, e);
      grids += (grids.empty() ? "" : ", ") + std::to_string(r.per_d);
      res.items.push_back({.name = name + ", " + tag(r) + "e_out", .measured = e,
                           .note = fmt_g(r.seconds, 3) + " s"});
    }
    for (const FilmRun& r : none)
      res.items.push_back({.name = name + ", " + tag(r) + "e_out", .measured = r.first().e_out.value,
                           .note = "the paper's method, beside"});
    res.items.push_back({.name = name + ": largest e_out over smallest - 1, d/h " + grids,
                         .kind = Kind::validation,
                         .measured = hi / lo - 1,
                         .expected = 0,
                         .tolerance = 0.03,
                         .source = "mesh independence of the sub-grid film model: 3% (issue 24)"});
  }
  return res;
}

const CheckRegistration kFilmMesh{{
    .name = "film-mesh",
    .title = "The default film model's e_out independent of the mesh: Gondret St 27 (and St 152 with --full) within 3% (issue 24)",
    .run = check_film_mesh,
    .cost_s = 60,
    .area = Area::film,
}};

}  // namespace bouncekit::verify
