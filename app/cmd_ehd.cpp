// `bouncekit ehd`: one elastohydrodynamic collision (Davis, Serayssol & Hinch
// 1986), or with --sweep the theory curve e(St) at fixed eps (paper Fig. 19).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {
using namespace bouncekit::reduced;
namespace fs = std::filesystem;

namespace {

struct EhdOptions {
  std::optional<double> St;
  double epsilon = NAN;
  int n = EhdGrid{}.n;
  double rho_max = EhdGrid{}.rho_max;
  double rtol = EhdParams{}.rtol;
  std::string sweep, plot_dir;
  bool json = false, critical = false;
  int jobs = 1;
};

void write_plots(const fs::path& dir, const EhdParams& p, const EhdResult& r) {
  ensure_directory(dir);
  {
    AtomicFile f(dir / "ehd_profiles.dat");
    auto& o = f.stream();
    o.precision(9);
    o << "# EHD film profiles, St = " << p.St << ", eps = " << p.epsilon
      << "; one block per snapshot\n# columns: rho/(R x0)^1/2 h/x0 p/(mu V R/x0^2) w/x0\n";
    for (const auto& s : r.snapshots) {
      o << "# t = " << s.t << " X = " << s.x << " V = " << s.v << "\n";
      for (std::size_t i = 0; i < r.rho.size(); ++i)
        o << r.rho[i] << "," << s.h[i] << "," << s.p[i] << "," << s.w[i] << "\n";
      o << "\n\n";
    }
    f.commit();
  }
  {
    AtomicFile f(dir / "ehd_trace.dat");
    auto& o = f.stream();
    o.precision(9);
    o << "# EHD trajectory, St = " << p.St << ", eps = " << p.epsilon
      << "\n# columns: t X V force h_min p_max elastic dissipated\n";
    for (const auto& q : r.trace)
      o << q.t << "," << q.x << "," << q.v << "," << q.force << "," << q.h_min << "," << q.p_max << "," << q.elastic
        << "," << q.dissipated << "\n";
    f.commit();
  }
  char title[160];
  std::snprintf(title, sizeof title, "EHD collision, St = %g, eps = %g: film thickness (top) and pressure (bottom)",
                p.St, p.epsilon);
  Figure f;
  f.png = dir / "ehd_profiles.png";
  f.title = title;
  f.xlabel = "r / (R x0)^{1/2}";
  f.ylabel = "h / x0";
  f.ylabel2 = "p / (mu V R / x0^2)";
  f.multiplot_two_rows = true;
  f.size = "900,900";
  f.key = "top right";
  f.xrange = "[0:1]";  // the contact region; the film is parabolic beyond
  for (int panel = 0; panel < 2; ++panel)
    for (std::size_t s = 0; s < r.snapshots.size(); ++s) {
      char t[64];
      std::snprintf(t, sizeof t, "t = %.3g", r.snapshots[s].t);
      f.series.push_back({"ehd_profiles.dat", panel == 0 ? "1:2" : "1:3", panel == 0 ? t : "", "lines lw 2",
                          "index " + std::to_string(s)});
      f.panel_of.push_back(panel);
    }
  const PlotResult pr = make_figure(f);
  if (!pr.made) std::cerr << "bouncekit: note: no plot: " << pr.message << "\n";

  Figure g;
  g.png = dir / "ehd_trace.png";
  std::snprintf(title, sizeof title, "EHD collision, St = %g, eps = %g: gap X(t) (top), force (bottom)", p.St,
                p.epsilon);
  g.title = title;
  g.xlabel = "t / (x0/V)";
  g.ylabel = "X, dX/dt";
  g.ylabel2 = "force / (6 pi mu R^2 V/x0)";
  g.multiplot_two_rows = true;
  g.size = "900,800";
  g.key = "top right";
  g.series = {{"ehd_trace.dat", "1:2", "X", "lines lw 2", ""},
              {"ehd_trace.dat", "1:3", "dX/dt", "lines lw 2", ""},
              {"ehd_trace.dat", "1:4", "force", "lines lw 2", ""}};
  g.panel_of = {0, 0, 1};
  const PlotResult gr = make_figure(g);
  if (!gr.made) std::cerr << "bouncekit: note: no plot: " << gr.message << "\n";
}

void plot_curve(const fs::path& dir, double epsilon) {
  Figure f;
  f.png = dir / "ehd_curve.png";
  char t[128];
  std::snprintf(t, sizeof t, "EHD theory (Davis, Serayssol & Hinch 1986): e(St), eps = %g", epsilon);
  f.title = t;
  f.xlabel = "St = m V / (6 pi mu R^2)";
  f.ylabel = "e";
  f.logx = true;
  f.yrange = "[0:1]";
  f.series = {{"ehd_curve.dat", "1:2", "EHD model", "linespoints lw 2 pt 7 ps 0.5", ""}};
  const PlotResult r = make_figure(f);
  if (!r.made) std::cerr << "bouncekit: note: no plot: " << r.message << "\n";
}

}  // namespace

Runner add_ehd(CLI::App& app) {
  auto o = std::make_shared<EhdOptions>();
  auto* cmd = app.add_subcommand(
      "ehd", "elastohydrodynamic sphere-wall collision (Davis, Serayssol & Hinch 1986): e(St, eps)");
  cmd->add_option("--St", o->St, "Stokes number m V/(6 pi mu R^2), (0, 1e6]; not with --sweep")
      ->check(real_in(0, 1e6, true));
  cmd->add_option("--epsilon", o->epsilon, "elasticity 4 theta mu V R^{3/2}/x0^{5/2}, [0, 1] (0: rigid)")
      ->required()->check(real_in(0.0, 1.0));
  cmd->add_option("--sweep", o->sweep, "St_lo:St_hi:N (log-spaced): the curve e(St) -> ehd_curve.dat/.png");
  cmd->add_flag("--critical", o->critical, "also find the critical St (bisection to 0.5%) in [0.5, 1000]");
  cmd->add_option("--n", o->n, "radial grid nodes, [8, 4000]")->check(integer_in(8, 4000))->capture_default_str();
  cmd->add_option("--rho-max", o->rho_max, "outer radius / (R x0)^{1/2}, (1, 1e4]")
      ->check(real_in(1.0001, 1e4))->capture_default_str();
  cmd->add_option("--rtol", o->rtol, "CVODE relative tolerance, [1e-12, 1e-3]")
      ->check(real_in(1e-12, 1e-3))->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "threads for --sweep")->check(integer_in(1, 256))->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object on stdout");
  cmd->add_option("--plot-dir", o->plot_dir, "write profiles, trajectory (or the curve) as .dat + gnuplot PNG here")
      ->check(non_empty_path());

  return [o] {
    if (!o->plot_dir.empty()) check_output_dir(o->plot_dir, "--plot-dir");
    EhdParams p;
    p.epsilon = o->epsilon;
    p.grid.n = o->n;
    p.grid.rho_max = o->rho_max;
    p.rtol = o->rtol;
    if (!o->sweep.empty()) {
      if (o->St) throw InputError("ehd: give either --St (one collision) or --sweep St_lo:St_hi:N, not both");
      // St_lo:St_hi:N, log-spaced (the form parse_range reads as "lo:hi:Nlog").
      std::string spec = o->sweep;
      if (spec.size() > 3 && spec.compare(spec.size() - 3, 3, "log") == 0) spec.resize(spec.size() - 3);
      const auto St = parse_range(spec + "log", "--sweep");
      if (St.size() < 2 || !(St.front() > 0.0))
        throw InputError("--sweep needs St_lo:St_hi:N with 0 < St_lo < St_hi and N >= 2 (got '" + o->sweep + "')");
      const fs::path dir = o->plot_dir.empty() ? fs::path(".") : fs::path(o->plot_dir);
      ensure_directory(dir);
      p.St = St.front();
      const auto t0 = std::chrono::steady_clock::now();
      const auto pts = write_ehd_curve_dat(dir / "ehd_curve.dat", p.epsilon, St.front(), St.back(), int(St.size()),
                                           o->jobs, p);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      plot_curve(dir, p.epsilon);
      if (o->json) {
        nlohmann::json j{{"epsilon", p.epsilon}, {"seconds", secs}, {"jobs", o->jobs}, {"points", nlohmann::json::array()}};
        for (const auto& q : pts)
          j["points"].push_back({{"St", q.St}, {"e", q.r.e}, {"returned", q.r.returned}, {"h_min", number_or_null(q.r.h_min)},
                                 {"p_max", number_or_null(q.r.p_max)}, {"t_contact", number_or_null(q.r.t_contact)}});
        std::cout << j.dump(2) << "\n";
      } else {
        std::printf("%12s %10s %12s %12s %12s\n", "St", "e", "h_min/x0", "p_max", "t_contact");
        for (const auto& q : pts)
          std::printf("%12.5g %10.6f %12.5g %12.5g %12.5g\n", q.St, q.r.e, q.r.h_min, q.r.p_max, q.r.t_contact);
      }
      std::fprintf(stderr, "ehd sweep: %zu collisions in %.2f s (%.3f s each, %d thread(s)) -> %s\n", pts.size(), secs,
                   secs * o->jobs / double(pts.size()), o->jobs, (dir / "ehd_curve.dat").c_str());
      return 0;
    }
    if (!o->St) throw InputError("ehd: missing --St (or give --sweep St_lo:St_hi:N)");
    p.St = *o->St;
    p.record_profiles = !o->plot_dir.empty();
    p.validate();
    const EhdResult r = simulate_ehd(p);
    double St_c = NAN;
    if (o->critical) St_c = ehd_critical_stokes(p, 0.5, 1000.0, 5e-3);
    if (!o->plot_dir.empty()) write_plots(o->plot_dir, p, r);
    if (o->json) {
      auto j = ehd_json(p, r);
      if (o->critical) j["St_critical"] = St_c;
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("EHD collision (Davis, Serayssol & Hinch 1986): St = %g, eps = %g, grid n = %d, rho_max = %g\n",
                  p.St, p.epsilon, p.grid.n, p.grid.rho_max);
      std::printf("  e (rebound velocity at x0 / approach velocity) = %.6f%s\n", r.e,
                  r.returned ? "" : "  (the sphere does not return to x0)");
      std::printf("  largest rebound velocity                       = %.6f\n", r.v_rebound_max);
      std::printf("  min film thickness h_min/x0 (compression)      = %.6g\n", r.h_min);
      std::printf("  peak pressure p/(mu V R/x0^2) (compression)    = %.6g\n", r.p_max);
      std::printf("  min film thickness on rebound (pinch, grid-dependent) = %.3g; most negative p = %.4g\n",
                  r.h_min_rebound, r.p_min);
      std::printf("  peak force / (6 pi mu R^2 V/x0)                = %.6g\n", r.force_max);
      std::printf("  contact time (force FWHM) t V/x0               = %.6g\n", r.t_contact);
      std::printf("  turn at t = %.6g (X = %.6g); back at x0 at t = %.6g\n", r.t_turn, r.x_min, r.t_return);
      std::printf("  energy / (m V^2): in %.6f = out %.6f + dissipated %.6f + elastic %.3g; balance error %.2e\n",
                  r.ke_in, r.ke_out, r.dissipated, r.elastic_end, r.energy_error);
      if (o->critical) std::printf("  critical St (returns to x0 above it)          = %.4g\n", St_c);
      std::printf("  CVODE: %ld steps, %ld RHS, %ld Jacobians; %.3f s\n", r.steps, r.rhs_evals, r.jac_evals,
                  r.seconds);
    }
    return 0;
  };
}

}  // namespace bouncekit::app
