// `bouncekit reduced`: one bounce run of the reduced model, nondimensional or
// from a case file (the drag correction alone: cmd_brenner.cpp).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/reduced/output.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace bouncekit::app {
using namespace bouncekit::reduced;
namespace fs = std::filesystem;

namespace {

struct ReducedOptions {
  std::optional<double> St, rho_ratio, hmin, edc, h0, camera_dt;
  std::optional<std::string> added_mass;
  std::optional<int> bounces;
  std::string case_file, csv, plot, uncertainty;
  bool json = false, gradient = false, history = false;
  double rtol = 1e-10;
  std::optional<double> history_tmin, history_tmax;
  int samples = 1000;
  std::uint64_t seed = 1;
  int jobs = 1;
};

// h(t) and U(t) in two panels, from the trajectory CSV beside the PNG.
void plot_trajectory(const fs::path& png, const fs::path& csv, const std::string& tunit, const std::string& hunit,
                     const std::string& Uunit) {
  Figure f;
  f.png = png;
  f.title = "Sphere bouncing on a wall: reduced model (eq 5.5)";
  f.xlabel = "t [" + tunit + "]";
  f.ylabel = "gap h [" + hunit + "]";
  f.ylabel2 = "U = dh/dt [" + Uunit + "]";
  f.multiplot_two_rows = true;
  f.size = "900,800";
  f.key = "top right";
  const std::string data = fs::relative(csv, png.parent_path().empty() ? "." : png.parent_path()).string();
  f.series = {{data, "1:2", "h(t)", "lines lw 2", ""}, {data, "1:3", "U(t)", "lines lw 2", ""}};
  f.panel_of = {0, 1};
  const PlotResult r = make_figure(f);
  if (!r.made) std::cerr << "bouncekit: note: no plot: " << r.message << "\n";
}

void print_table(const SphereWallResult& r, bool dimensional, double Vt, double T, const std::string& vunit) {
  std::printf("%-3s %12s %12s %10s %10s %10s %10s %12s %8s\n", "#", "V_inf", "V_impact", "eps", "eps/edc", "St",
              "St*", "t_contact", "rebound");
  int i = 0;
  for (const auto& b : r.bounces) {
    std::printf("%-3d %12.6g %12.6g %10.6f %10.6f %10.4g %10.4g %12.6g %8s\n", ++i, b.V_inf * Vt, b.V_impact * Vt,
                b.eps, b.eps_over_edc, b.St, b.St_star, b.t_contact * T, b.rebound ? "yes" : "no");
    if (dimensional && std::isfinite(b.e_camera)) std::printf("    e_dt (camera) = %.6f\n", b.e_camera);
  }
  std::printf("(velocities in %s%s)\n", vunit.c_str(), r.at_rest ? "; the sphere comes to rest at h_min" : "");
}

}  // namespace

Runner add_reduced(CLI::App& app) {
  auto o = std::make_shared<ReducedOptions>();
  auto* cmd = app.add_subcommand("reduced", "coefficient of restitution from the reduced Re<<1 sphere-wall model (eqs 5.1-5.6)");
  auto* st = cmd->add_option("--St", o->St, "terminal-velocity Stokes number St_t = rho_p V_t d/(9 mu), > 0")
                 ->check(real_number());
  auto* rr = cmd->add_option("--rho-ratio", o->rho_ratio, "density ratio rho_p/rho_f, > 1")->check(real_number());
  auto* hm = cmd->add_option("--hmin", o->hmin, "roughness height (contact gap) in units of a, in [1e-10, h0)")
                 ->check(real_number());
  auto* ed = cmd->add_option("--edc", o->edc, "dry coefficient of restitution, [0, 1]")->check(real_number());
  auto* h0 = cmd->add_option("--h0", o->h0, "initial gap in units of a, (0, 1e6] (default 20)")
                 ->check(real_in(0, 1e6, true));
  auto* cs = cmd->add_option("--case", o->case_file, "dimensional case file (TOML, SI or CGS)")->check(non_empty_path());
  cmd->add_option("--added-mass", o->added_mass,
                  "added-mass form: fit (eq 5.4, default) | milne-thomson | constant | exact (image series)")
      ->check(CLI::IsMember(added_mass_names()));
  cmd->add_flag("--added-mass-gradient", o->gradient,
                "include the -1/2 m_f C_M'(h) U^2 force of the position-dependent added mass");
  cmd->add_flag("--history", o->history,
                "include the isolated-sphere Basset history force (its wall correction is unknown)");
  cmd->add_option("--history-tmin", o->history_tmin, "shortest lag of the fitted history kernel, a/V_t (default 0.1 hmin)")
      ->check(real_in(1e-14, 1e6));
  cmd->add_option("--history-tmax", o->history_tmax, "longest lag of the fitted history kernel, a/V_t (default: run length estimate)")
      ->check(real_in(1e-12, 1e9));
  cmd->add_option("--bounces", o->bounces, "number of bounces to follow (default 1)")->check(integer_in(1, 1000));
  cmd->add_option("--camera-dt", o->camera_dt, "dimensional mode: camera interval for e_dt, seconds (default 1e-3)")
      ->check(real_in(1e-9, 1e3));
  cmd->add_option("--rtol", o->rtol, "CVODE relative tolerance (default 1e-10)")->check(real_in(1e-14, 1e-3));
  cmd->add_flag("--json", o->json, "print one JSON object on stdout");
  cmd->add_option("--uncertainty", o->uncertainty,
                  "Monte-Carlo band on eps, e.g. 'edc=0.97+-0.02,hmin=1e-4*[0.5,2]' (normal X+-s or X+-s%, "
                  "log-uniform X*[a,b], uniform [a,b]; names St, rho-ratio, hmin, edc)");
  cmd->add_option("--samples", o->samples, "Monte-Carlo samples for --uncertainty (default 1000)")
      ->check(integer_in(10, 10'000'000));
  cmd->add_option("--seed", o->seed, "random seed for --uncertainty (default 1: reproducible)")
      ->check(integer_in(0, std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--jobs", o->jobs, "worker threads for --uncertainty")->check(integer_in(1, 256));
  cmd->add_option("--csv", o->csv, "write the trajectory t, h, U, dU/dt to this CSV file")->check(non_empty_path());
  cmd->add_option("--plot", o->plot, "write h(t), U(t) to this PNG (gnuplot; .dat/.gp beside it)")->check(non_empty_path());
  for (auto* opt : {st, rr, hm, ed, h0}) cs->excludes(opt);

  return [o] {
    if (!o->csv.empty()) check_output_file(o->csv, "--csv");
    if (!o->plot.empty()) check_output_file(o->plot, "--plot");
    SphereWallParams p;
    std::optional<DimensionalCase> dc;
    if (!o->case_file.empty()) {
      dc = load_case(o->case_file);
      if (o->added_mass) dc->added_mass = parse_added_mass(*o->added_mass);
      if (o->bounces) dc->bounces = *o->bounces;
      if (o->camera_dt) dc->camera_dt = *o->camera_dt;
      p = dc->nondimensional(o->rtol);
    } else {
      if (o->camera_dt) throw InputError("--camera-dt applies to dimensional runs (--case FILE) only");
      std::string missing;
      if (!o->St) missing += " --St";
      if (!o->rho_ratio) missing += " --rho-ratio";
      if (!o->hmin) missing += " --hmin";
      if (!o->edc) missing += " --edc";
      if (!missing.empty())
        throw InputError("reduced: missing" + missing + " (nondimensional mode needs --St, --rho-ratio, --hmin, --edc; or give --case FILE)");
      p.St_t = *o->St;
      p.rho_ratio = *o->rho_ratio;
      p.h_min = *o->hmin;
      p.e_dc = *o->edc;
      if (o->h0) p.h0 = *o->h0;
      if (o->added_mass) p.added_mass.model = parse_added_mass(*o->added_mass);
      if (o->bounces) p.bounces = *o->bounces;
      p.rtol = o->rtol;
      p.record_trajectory = !o->csv.empty() || !o->plot.empty();
    }
    if ((o->history_tmin || o->history_tmax) && !o->history)
      throw InputError("--history-tmin/--history-tmax need --history");
    p.added_mass_gradient = o->gradient;
    p.history.enabled = o->history;
    if (o->history_tmin) p.history.t_min = *o->history_tmin;
    if (o->history_tmax) p.history.t_max = *o->history_tmax;
    p.validate();
    const SphereWallResult r = simulate(p);
    std::optional<UncertaintyResult> band;
    if (!o->uncertainty.empty()) {
      if (dc) throw InputError("--uncertainty applies to the nondimensional mode (--St ...), not to --case");
      band = propagate(p, parse_uncertainty(o->uncertainty), o->samples, o->seed, o->jobs);
    }

    // Scales from model units to output units.
    const double a = dc ? dc->radius() : 1.0, Vt = dc ? dc->terminal_velocity() : 1.0, T = dc ? dc->time_scale() : 1.0;
    const auto u = dc ? labels(dc->units) : UnitLabels{"a", "V_t", "a/V_t", "", "", ""};
    std::string header = "# parameters: " + (dc ? result_json(*dc, p, r)["parameters"].dump() : to_json(p).dump()) +
                         "\n# units: t [" + u.time + "], h [" + u.length + "], U [" + u.velocity + "]\n";
    fs::path csv = o->csv;
    if (csv.empty() && !o->plot.empty()) csv = fs::path(o->plot).replace_extension(".dat");
    if (!csv.empty()) write_trajectory_csv(csv, r, header, T, a, Vt);
    if (!o->plot.empty()) plot_trajectory(o->plot, csv, u.time, u.length, u.velocity);

    if (o->json) {
      nlohmann::json j = dc ? result_json(*dc, p, r) : result_json(p, r);
      if (band) j["uncertainty"] = uncertainty_json(o->uncertainty, o->seed, *band);
      std::cout << j.dump(2) << "\n";
    } else {
      print_table(r, bool(dc), Vt, T, u.velocity);
      if (p.added_mass_gradient) std::printf("added-mass gradient term -1/2 m_f C_M'(h) U^2: included\n");
      if (r.history.used)
        std::printf("history force: %d exponentials, B = %.6g, kernel fitted on lags [%.3g, %.3g] a/V_t, max rel. "
                    "error %.2g there and %.2g over this run's lags [%.3g, %.3g]\nnote: %s\n",
                    r.history.terms, r.history.coefficient, r.history.t_min, r.history.t_max,
                    r.history.kernel_error_fit, r.history.kernel_error_run, r.history.t_min, r.t_final,
                    kHistoryWallNote);
      if (band)
        std::printf("uncertainty (%s, %d samples): eps median %.6f, 95%% interval [%.6f, %.6f]\n",
                    o->uncertainty.c_str(), band->eps.samples, band->eps.median, band->eps.lo, band->eps.hi);
    }
    return 0;
  };
}

}  // namespace bouncekit::app
