// Check `cfd-bounce-roughness` (issue 4, case d; paper §5.3, Fig. 13 and the
// St 301 Reynolds comparison): the effective restitution eps = V(t_c + 1 ms)
// / V(t_c^-) of a sphere released from rest, its centre 0.6 cm above a wall
// (d = 0.3 cm, rho_f = 0.935, axisymmetric, e_dc = 0.97), against the
// roughness height h_min = 0.302, 1.2, 4.8, 19.2 and 77 um, for
//   St 58:  rho_p 7.8, mu 0.1 P (steel in oil; approach Re 62.7);
//   St 301: rho_p 15.635, mu 0.045665 P (Re 162), and at h_min = 77 um
//           rho_p 72.369, mu 0.228 P (Re 35).
// The paper gives neither rho_p nor mu for St 301: these keep the geometry
// and the release and set rho_p / rho_f = 9 St / Re, then mu so that the
// approach Re is the paper's (calibrated on the d/h = 16 grid of
// sphere-wall-bounce.toml: Re 162.1 / 34.96, St 301.2 / 300.6).
// The case file verify/cases/bounce-roughness.toml has the paper's near-wall
// grid (0.0003 x 0.001 cm at the contact, d/h 32 around the path; --full);
// the quick grid has 0.0006 x 0.002 cm and d/h 16, dt doubled. Each
// parameter set runs its approach once, stopped at a gap of 0.025 cm, and
// every h_min branches from it (RunOptions::branch_from: bit-identical to a
// run from the start, unit.cfd_collision).
// Items: every contact caught within 1% of h_min; the approach Re and St of
// each set within 5% of the paper's (the reading of printed values); and the
// paper's three findings:
//   - eps rises with h_min (Fig. 13): eps(77 um) > eps(0.302 um), both St;
//   - eps is larger at St 301 than at St 58, at every h_min (Fig. 13);
//   - Re has a smaller effect than St: |eps(Re 35)/eps(Re 162) - 1| at St 301
//     is below eps(St 301)/eps(St 58) - 1, both at 77 um (the paper: 4.5%).
// Reported: each eps, against the paper's ~0.5 at 0.302 um, the reduced
// model's e_dt(1 ms) (eq 5.5 at the same parameters; Re << 1, so it
// over-predicts the approach speed here) and Legendre's e_dc exp(-35/St*).
// Measured: in the header of the case file and in the closing note.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/verify/check.hpp"
#include "case_text.hpp"

namespace bouncekit::verify {
namespace {

namespace fs = std::filesystem;

constexpr double kRhoF = 0.935, kD = 0.3, kG = 981.0, kEdc = 0.97;
constexpr double kEpsPaper = 0.5, kHminPaper = 3.02e-5;  // Fig. 13, St 58
constexpr double kReEffectPaper = 0.045;                 // eps(Re 35) / eps(Re 162) - 1 at St 301, 77 um
constexpr double kBranchGap = 0.025;  // cm: > 77 um + 4 dt V + 4 windows (run.cpp) at dt 1e-4, V 30 cm/s
constexpr double kBeta = 35.0, kCm = 0.5;  // Legendre et al. 2006 (eqs 5.2-5.3)

struct ParameterSet {
  std::string tag;
  double rho_p, mu, re_paper, st_paper;
  std::vector<double> h_min;  // cm
};

struct BranchRun {
  double h_min = 0, t_c = NAN, gap_c = NAN, v_c = NAN, eps_1ms = NAN, seconds = 0;
  std::size_t contacts = 0;
  std::vector<double> t, v;
};

struct SetRuns {
  ParameterSet set;
  double v_max = 0, re = 0, st = 0, st_star = 0, approach_seconds = 0, t_branch = 0;
  std::vector<BranchRun> runs;
  double eps_model(double h_min) const;
};

// The reduced model's e_dt(1 ms), released from rest as the CFD's sphere.
double SetRuns::eps_model(double h_min) const {
  reduced::DimensionalCase c;
  c.rho_p = set.rho_p;
  c.rho_f = kRhoF;
  c.mu = set.mu;
  c.d = kD;
  c.g = kG;
  c.h0 = 0.6 - 0.5 * kD;
  c.h_min = h_min;
  c.e_dc = kEdc;
  return reduced::simulate(c.nondimensional()).bounces.at(0).e_camera;
}

// The grid lines of the case file and the quick grid (cells 2x, dt 2x).
const std::vector<std::pair<std::string, std::string>> kQuickGrid = {
    {"segments = [{length = 0.2291, cells = 88, ratio = 1.04}, {length = 0.5959, cells = 63}, {length = 3.175, "
     "cells = 38, ratio = 1.1}]",
     "segments = [{length = 0.2319, cells = 45, ratio = 1.08}, {length = 0.5931, cells = 32}, {length = 3.175, "
     "cells = 31, ratio = 1.1}]"},
    {"segments = [{length = 0.2181, cells = 58, ratio = 1.04}, {length = 0.08185, cells = 9}, {length = 1.7, "
     "cells = 31, ratio = 1.1}]",
     "segments = [{length = 0.2266, cells = 30, ratio = 1.08}, {length = 0.07343, cells = 4}, {length = 1.7, "
     "cells = 25, ratio = 1.1}]"},
    {"\ndt = 5e-5\n", "\ndt = 1e-4\n"}};

cfd::CfdCase load_variant(const ParameterSet& p, double h_min, bool full, const fs::path& dir) {
  CaseVariant v;
  if (!full) v.replace = kQuickGrid;
  v.replace.push_back({"\ndensity = 7.8\n", "\ndensity = " + fmt_g(p.rho_p, 8) + "\n"});
  v.replace.push_back({"\nviscosity = 0.1\n", "\nviscosity = " + fmt_g(p.mu, 8) + "\n"});
  v.replace.push_back({"\nh_min = 3.02e-5\n", "\nh_min = " + fmt_g(h_min, 8) + "\n"});
  v.t_end = 0.06;  // a bound: the runs stop 1.5 ms after their contact
  return load_case_variant(fs::path(BOUNCEKIT_CASES_DIR) / "bounce-roughness.toml", v, dir);
}

SetRuns run_series(const ParameterSet& p, bool full, const fs::path& base) {
  SetRuns s;
  s.set = p;
  const auto clock = [] { return std::chrono::steady_clock::now(); };
  // The approach, stopped before any h_min's reach; its checkpoint is the branch point.
  const fs::path adir = base / "approach";
  cfd::CfdCase a = load_variant(p, p.h_min.front(), full, adir);
  a.every_checkpoint = 1'000'000'000;  // written once, at the end
  cfd::RunOptions ao;
  ao.out = adir / "run";
  ao.quiet = true;
  ao.stop_after = [](const cfd::StepView& v) { return v.particles.at(0).gap < kBranchGap; };
  fs::remove_all(ao.out);
  auto t0 = clock();
  cfd::run_case(a, ao);
  s.approach_seconds = std::chrono::duration<double>(clock() - t0).count();
  for (double h : p.h_min) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "h_min_%.3gum", h * 1e4);
    const fs::path dir = base / tag;
    const cfd::CfdCase c = load_variant(p, h, full, dir);
    cfd::RunOptions o;
    o.out = dir / "run";
    o.quiet = true;
    o.branch_from = ao.out / "checkpoint.bkc";
    double t_contact = NAN;
    o.stop_after = [&](const cfd::StepView& v) {
      if (std::isnan(t_contact) && v.particles.at(0).gap <= h * (1 + 2 * c.simple.collision.catch_fraction))
        t_contact = v.state.t;
      return v.state.t >= t_contact + 1.5e-3;
    };
    fs::remove_all(o.out);
    t0 = clock();
    cfd::run_case(c, o);
    BranchRun b;
    b.h_min = h;
    b.seconds = std::chrono::duration<double>(clock() - t0).count();
    auto ts = read_csv_columns(o.out / "timeseries.csv");
    b.t = ts.at("t");
    b.v = ts.at("p1_u");
    auto cs = read_csv_columns(o.out / "contacts.csv");
    b.contacts = cs["t_start"].size();
    if (b.contacts > 0) {
      b.t_c = cs.at("t_start")[0];
      b.gap_c = cs.at("gap_start")[0];
      b.v_c = -cs.at("w_pre")[0];  // the wall is below: w = n.(0 - U), n = -z
      b.eps_1ms = interpolate_linear(b.t, b.v, b.t_c + 1e-3) / b.v_c;
    }
    if (s.runs.empty()) {  // the approach is the same in every branch
      for (std::size_t k = 0; k < b.t.size() && !(b.t[k] > b.t_c); ++k) s.v_max = std::max(s.v_max, -b.v[k]);
      s.t_branch = read_csv_columns(ao.out / "timeseries.csv").at("t").back();
    }
    s.runs.push_back(std::move(b));
  }
  s.re = kRhoF * s.v_max * kD / p.mu;
  s.st = p.rho_p * s.v_max * kD / (9 * p.mu);
  s.st_star = (p.rho_p + kCm * kRhoF) * s.v_max * kD / (9 * p.mu);
  return s;
}

const BranchRun& at_h(const SetRuns& s, double h) {
  for (const BranchRun& b : s.runs)
    if (b.h_min == h) return b;
  throw std::logic_error("cfd-bounce-roughness: no run at h_min " + fmt_g(h));
}

}  // namespace

CheckResult check_cfd_bounce_roughness(const CheckContext& ctx) {
  const fs::path base = ctx.report_dir.empty() ? fs::temp_directory_path() / "bouncekit-verify-bounce-roughness"
                                               : ctx.report_dir / "runs" / "cfd-bounce-roughness";
  const std::vector<double> sweep{3.02e-5, 1.2e-4, 4.8e-4, 1.92e-3, 7.7e-3};
  const double h_re = 7.7e-3;  // the paper's Re comparison
  const std::vector<ParameterSet> sets{{"St58", 7.8, 0.1, 62.7, 58, sweep},
                                       {"St301_Re162", 15.635, 0.045665, 162, 301, sweep},
                                       {"St301_Re35", 72.369, 0.228, 35, 301, {h_re}}};
  std::vector<SetRuns> series;
  for (const ParameterSet& p : sets) series.push_back(run_series(p, ctx.full, base / p.tag));
  const SetRuns &s58 = series[0], &s162 = series[1], &s35 = series[2];

  CheckResult res;
  res.run_dir = base.string();
  res.summary = std::string("Sphere (d = 0.3 cm) released from rest 0.6 cm above a wall (centre), rho_f 0.935, "
                            "e_dc 0.97, axisymmetric; eps = V(t_c + 1 ms)/V(t_c-) against h_min (paper §5.3, "
                            "Fig. 13). Grid: ") +
                (ctx.full ? "0.0003 x 0.001 cm at the contact, d/h 32 around the path, dt 5e-5 (the case file)"
                          : "0.0006 x 0.002 cm at the contact, d/h 16 around the path, dt 1e-4") +
                "; each set's approach runs once and every h_min branches from it at a gap of 0.025 cm.";
  double worst_catch = 0;
  std::size_t missing = 0;
  for (const SetRuns& s : series) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " %s: approach %.1f s, branches at t = %.4f s,", s.set.tag.c_str(),
                  s.approach_seconds, s.t_branch);
    res.summary += buf;
    for (const BranchRun& b : s.runs) {
      std::snprintf(buf, sizeof buf, " %.3g um %.1f s;", b.h_min * 1e4, b.seconds);
      res.summary += buf;
      if (b.contacts == 0) ++missing;
      else worst_catch = std::max(worst_catch, std::abs(b.gap_c - b.h_min) / b.h_min);
    }
  }
  res.items.push_back({"runs without a contact", double(missing), 0, 0, Compare::below, "every run bounces"});
  res.items.push_back({"worst |gap when caught - h_min| / h_min", worst_catch, 0.01, 0, Compare::below,
                       "the catch window: within 1% of h_min (issue 4)"});
  for (const SetRuns& s : series) {
    res.items.push_back({s.set.tag + ": approach Re = rho_f V d / mu", s.re, s.set.re_paper, 0.05, Compare::rel,
                         "the paper's; 5%: the reading of printed values (and our calibration of mu)"});
    res.items.push_back({s.set.tag + ": impact St = rho_p V d / (9 mu)", s.st, s.set.st_paper, 0.05, Compare::rel,
                         "the paper's"});
  }
  for (const SetRuns* s : {&s58, &s162})
    for (const BranchRun& b : s->runs) {
      char name[120];
      std::snprintf(name, sizeof name, "%s: eps(1 ms) at h_min %.3g um", s->set.tag.c_str(), b.h_min * 1e4);
      const bool paper = s == &s58 && b.h_min == kHminPaper;
      res.items.push_back({name, b.eps_1ms, paper ? kEpsPaper : NAN, NAN, Compare::report,
                           paper ? "the paper's ~0.5 (Fig. 13)"
                                 : "reduced model " + fmt_g(s->eps_model(b.h_min), 3) + " (Re << 1)"});
    }
  for (const SetRuns* s : {&s58, &s162})
    res.items.push_back({s->set.tag + ": eps(77 um) - eps(0.302 um)",
                         at_h(*s, h_re).eps_1ms - at_h(*s, kHminPaper).eps_1ms, 0, NAN, Compare::above,
                         "Fig. 13: rougher spheres rebound more"});
  double worst_st = INFINITY;
  for (double h : sweep) worst_st = std::min(worst_st, at_h(s162, h).eps_1ms - at_h(s58, h).eps_1ms);
  res.items.push_back({"smallest eps(St 301) - eps(St 58) over h_min", worst_st, 0, NAN, Compare::above,
                       "Fig. 13: more inertia, more rebound, at every roughness"});
  const double re_effect = at_h(s35, h_re).eps_1ms / at_h(s162, h_re).eps_1ms - 1;
  const double st_effect = at_h(s162, h_re).eps_1ms / at_h(s58, h_re).eps_1ms - 1;
  res.items.push_back({"St 301, 77 um: eps(Re 35) / eps(Re 162) - 1", re_effect, kReEffectPaper, NAN,
                       Compare::report, "the paper: +4.5%"});
  res.items.push_back({"77 um: |Re effect| - St effect (eps(St 301) / eps(St 58) - 1 = " + fmt_g(st_effect, 3) + ")",
                       std::abs(re_effect) - st_effect, 0, NAN, Compare::below,
                       "the paper: Re has a smaller effect on eps than St"});
  res.items.push_back({"St 58: Legendre e_dc exp(-35/St*) at St* " + fmt_g(s58.st_star, 3),
                       kEdc * std::exp(-kBeta / s58.st_star), NAN, NAN, Compare::report,
                       "the correlation (eq 5.3), no h_min dependence"});
  res.notes.push_back("Below a cell the film is not resolved: with [collision] a wall's first cell layer stays fluid "
                      "along the wall (cfd particles.cpp), so the squeeze is that of a film of one cell. eps(1 ms) "
                      "therefore changes little with h_min, most where h_min reaches the wall cell (3 um --full, 6 um "
                      "quick) and above, and stays well above the paper's 0.5 at 0.302 um.");
  if (!ctx.report_dir.empty()) {
    std::string dat = "# bouncekit verify cfd-bounce-roughness: h_min [um], eps = V(t_c + 1 ms)/V(t_c-); blocks: CFD "
                      "St 58, CFD St 301 Re 162, CFD St 301 Re 35, model St 58, model St 301, the paper's point\n";
    char buf[120];
    for (const SetRuns& s : series) {
      for (const BranchRun& b : s.runs) {
        std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", b.h_min * 1e4, b.eps_1ms);
        dat += buf;
      }
      dat += "\n\n";
    }
    for (const SetRuns* s : {&s58, &s162}) {
      for (double lh = std::log(2e-5); lh <= std::log(1.2e-2); lh += 0.25) {
        std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", std::exp(lh) * 1e4, s->eps_model(std::exp(lh)));
        dat += buf;
      }
      dat += "\n\n";
    }
    std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", kHminPaper * 1e4, kEpsPaper);
    dat += buf;
    Figure f;
    f.title = "Effective restitution against roughness (cf. paper Fig. 13)";
    f.xlabel = "h_min [um]";
    f.ylabel = "eps = V(t_c + 1 ms) / V(t_c-)";
    f.logx = true;
    f.key = "bottom right";
    f.yrange = "[0.3:1]";
    std::snprintf(buf, sizeof buf, "%.4g", kEdc * std::exp(-kBeta / s58.st_star));
    const std::string leg58 = buf;
    std::snprintf(buf, sizeof buf, "%.4g", kEdc * std::exp(-kBeta / s162.st_star));
    f.series = {{"cfd_bounce_roughness.dat", "1:2", "CFD, St 58 (Re 63)", "linespoints lw 2 pt 7", "index 0"},
                {"cfd_bounce_roughness.dat", "1:2", "CFD, St 301 (Re 162)", "linespoints lw 2 pt 5", "index 1"},
                {"cfd_bounce_roughness.dat", "1:2", "CFD, St 301 (Re 35)", "points pt 9 ps 2", "index 2"},
                {"cfd_bounce_roughness.dat", "1:2", "reduced model, St 58 parameters", "lines dt 2 lw 2", "index 3"},
                {"cfd_bounce_roughness.dat", "1:2", "reduced model, St 301 parameters", "lines dt 2 lw 2", "index 4"},
                {"cfd_bounce_roughness.dat", "1:2", "the paper, St 58", "points pt 3 ps 2", "index 5"},
                {"", leg58, "Legendre et al. 2006, St 58", "lines dt 3 lw 1", ""},
                {"", buf, "Legendre et al. 2006, St 301", "lines dt 3 lw 1", ""}};
    res.figures.push_back(draw_figure(ctx, "cfd_bounce_roughness.dat", dat, "cfd_bounce_roughness.png", f,
                                      "eps(1 ms) against h_min: CFD at St 58 and St 301 (Re 162 and Re 35), the "
                                      "reduced model at the same parameters, Legendre's correlation and the "
                                      "paper's 0.5 at 0.302 um (Fig. 13)."));
  }
  return res;
}

}  // namespace bouncekit::verify
