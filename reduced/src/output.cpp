#include "bouncekit/reduced/output.hpp"

#include <cmath>
#include <cstdio>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::reduced {
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json to_json(const SphereWallParams& p) {
  return {{"St_t", p.St_t},
          {"rho_ratio", p.rho_ratio},
          {"h_min", p.h_min},
          {"e_dc", p.e_dc},
          {"h0", p.h0},
          {"U0", p.initial_velocity()},
          {"added_mass", to_string(p.added_mass.model)},
          {"bounces", p.bounces},
          {"rtol", p.rtol},
          {"added_mass_gradient", p.added_mass_gradient},
          {"history", p.history.enabled}};
}

json to_json(const Bounce& b) {
  return {{"V_inf", b.V_inf},
          {"V_impact", b.V_impact},
          {"V_rebound", b.V_rebound},
          {"eps", b.eps},
          {"eps_over_edc", b.eps_over_edc},
          {"St", b.St},
          {"St_star", b.St_star},
          {"t_contact", b.t_contact},
          {"t_apex", number_or_null(b.t_apex)},
          {"h_apex", number_or_null(b.h_apex)},
          {"rebound", b.rebound}};
}

json result_json(const SphereWallParams& p, const SphereWallResult& r) {
  json j;
  j["code_version"] = version_string();
  j["mode"] = "nondimensional";
  j["units"] = "lengths / a, velocities / V_t, time / (a / V_t)";
  j["parameters"] = to_json(p);
  j["St_t"] = p.St_t;
  if (!r.bounces.empty()) {
    const json first = to_json(r.bounces.front());  // a named object: items() must not outlive it
    for (auto& [k, v] : first.items()) j[k] = v;
  }
  j["at_rest"] = r.at_rest;
  j["bounces"] = json::array();
  for (const auto& x : r.bounces) j["bounces"].push_back(to_json(x));
  j["cvode_steps"] = r.steps;
  if (r.history.used)
    j["history"] = {{"terms", r.history.terms},
                    {"coefficient_B", r.history.coefficient},
                    {"kernel_t_min", r.history.t_min},
                    {"kernel_t_max", r.history.t_max},
                    {"kernel_max_rel_error_fit_range", r.history.kernel_error_fit},
                    {"kernel_max_rel_error_run", r.history.kernel_error_run},
                    {"t_final", r.t_final},
                    {"note", kHistoryWallNote}};
  return j;
}

json result_json(const DimensionalCase& c, const SphereWallParams& p, const SphereWallResult& r) {
  const auto u = labels(c.units);
  const double a = c.radius(), Vt = c.terminal_velocity(), T = c.time_scale();
  json j;
  j["code_version"] = version_string();
  j["mode"] = "dimensional";
  j["case_file"] = c.file.string();
  j["units"] = {{"system", c.units == Units::SI ? "SI" : "CGS"}, {"length", u.length},
                {"velocity", u.velocity}, {"time", u.time}};
  j["parameters"] = {{"rho_p", c.rho_p}, {"rho_f", c.rho_f}, {"mu", c.mu}, {"d", c.d}, {"g", c.g},
                     {"h0", c.h0}, {"U0", c.U0}, {"h_min", c.h_min}, {"e_dc", c.e_dc},
                     {"camera_dt", c.camera_dt}, {"added_mass", to_string(c.added_mass)},
                     {"bounces", c.bounces}};
  j["V_t"] = Vt;
  j["St_t"] = p.St_t;
  auto dim = [&](const Bounce& b) {
    json o = to_json(b);
    o["V_inf"] = b.V_inf * Vt;
    o["V_impact"] = b.V_impact * Vt;
    o["V_rebound"] = b.V_rebound * Vt;
    o["t_contact"] = b.t_contact * T;
    o["t_apex"] = number_or_null(b.t_apex * T);
    o["h_apex"] = number_or_null(b.h_apex * a);
    o["e_camera"] = number_or_null(b.e_camera);
    o["Re"] = c.rho_f * b.V_inf * Vt * c.d / c.mu;
    return o;
  };
  if (!r.bounces.empty()) {
    const json first = dim(r.bounces.front());
    for (auto& [k, v] : first.items()) j[k] = v;
  }
  j["at_rest"] = r.at_rest;
  j["bounces"] = json::array();
  for (const auto& x : r.bounces) j["bounces"].push_back(dim(x));
  j["nondimensional"] = result_json(p, r);
  j["nondimensional"].erase("code_version");
  return j;
}

void write_trajectory_csv(const std::filesystem::path& file, const SphereWallResult& r, const std::string& header,
                          double st, double sh, double sU) {
  AtomicFile f(file);
  auto& o = f.stream();
  o << "# bouncekit " << version_string() << "\n";
  o << header;
  o << "t,h,U,dUdt\n";
  for (const auto& p : r.trajectory)
    o << exact_g(p.t * st) << ',' << exact_g(p.h * sh) << ',' << exact_g(p.U * sU) << ',' << exact_g(p.dUdt * sU / st) << '\n';
  f.commit();
}

const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> c{"St_t",   "h_min", "rho_ratio", "e_dc",     "V_inf", "V_impact",
                                          "eps",    "eps_over_edc", "St", "St_star", "t_contact", "h_apex",
                                          "rebound", "steps"};
  return c;
}

std::vector<double> sweep_values(const SweepRow& r, const SphereWallParams& base) {
  const Bounce& b = r.bounce;
  return {r.St_t, r.h_min, base.rho_ratio, base.e_dc, b.V_inf,     b.V_impact, b.eps,
          b.eps_over_edc, b.St, b.St_star, b.t_contact, b.h_apex, b.rebound ? 1.0 : 0.0, double(r.steps)};
}

void write_sweep_csv(const std::filesystem::path& file, const std::vector<SweepRow>& rows,
                     const SphereWallParams& base, const std::string& command_line) {
  AtomicFile f(file);
  auto& o = f.stream();
  o << "# bouncekit " << version_string() << " reduced sphere-wall sweep (paper eqs 5.1-5.6)\n";
  o << "# command: " << command_line << "\n";
  o << "# parameters: " << to_json(base).dump() << "\n";
  o << "# units: lengths / a, velocities / V_t, time / (a/V_t); St_t = rho_p V_t d/(9 mu)\n";
  if (base.history.enabled) o << "# note: " << kHistoryWallNote << "\n";
  bool bands = false;
  for (const auto& r : rows) bands = bands || std::isfinite(r.band_median);
  for (std::size_t i = 0; i < sweep_columns().size(); ++i) o << (i ? "," : "") << sweep_columns()[i];
  if (bands) o << ",band_lo,band_median,band_hi";
  o << '\n';
  for (const auto& r : rows) {
    const std::vector<double> v = sweep_values(r, base);
    for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << exact_g(v[i]);
    if (bands) o << ',' << exact_g(r.band_lo) << ',' << exact_g(r.band_median) << ',' << exact_g(r.band_hi);
    o << '\n';
  }
  f.commit();
}

}  // namespace bouncekit::reduced
