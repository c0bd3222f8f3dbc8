// The results a task records (run.hpp, campaign_internal.hpp).
#include <cmath>
#include <fstream>

#include "bouncekit/campaign/run.hpp"
#include "bouncekit/error.hpp"
#include "campaign_internal.hpp"

namespace bouncekit::campaign {
namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& result_columns(Kind kind) {
  // reduced: the first bounce (sphere_wall.hpp); cfd: the run's first bounce (summary.json "bounces").
  static const std::vector<std::string> reduced{"V_inf",   "V_impact",  "V_rebound", "eps",    "eps_over_edc",
                                                "St_impact", "St_star",   "t_contact", "t_apex", "h_apex",
                                                "rebound", "at_rest",   "steps"};
  static const std::vector<std::string> cfd{"steps",  "t",    "contacts", "t_contact", "V_inf",     "V_impact",
                                            "eps",    "e_dt", "e_out",    "h_apex",    "St_impact", "Re"};
  return kind == Kind::cfd ? cfd : reduced;
}

namespace detail {

std::vector<double> reduced_results(const reduced::SweepRow& r) {
  const reduced::Bounce& b = r.bounce;
  return {b.V_inf, b.V_impact, b.V_rebound, b.eps,    b.eps_over_edc,   b.St,          b.St_star,
          b.t_contact, b.t_apex, b.h_apex, double(b.rebound), double(r.at_rest), double(r.steps)};
}

json cfd_results(const cfd::CfdCase& c, const fs::path& run) {
  const json s = json::parse(std::ifstream(run / "summary.json"));
  json out;
  out["run_status"] = s.value("status", "");
  out["steps"] = s.value("steps", 0L);
  out["t"] = s.contains("t") ? s["t"] : json(nullptr);
  out["contacts"] = s.contains("collision") ? s["collision"]["contacts"].size() : 0;
  // The first bounce as the run measured it (reduced/bounce_measures.hpp, docs/film.md).
  const json none = json::object();
  const json& b = s.contains("bounces") && !s["bounces"].empty() ? s["bounces"][0] : none;
  for (const char* key : {"t_contact", "V_inf", "V_impact", "eps", "e_dt", "e_out", "h_apex"})
    out[key] = b.contains(key) ? b[key] : json(nullptr);
  const bool v_known = out["V_inf"].is_number() && !c.particles.empty();
  const double v_inf = v_known ? out["V_inf"].get<double>() : 0.0, d = v_known ? 2.0 * c.particles.front().radius : 0.0;
  out["St_impact"] = v_known ? json(c.particles.front().density * v_inf * d / (9.0 * c.viscosity)) : json(nullptr);
  out["Re"] = v_known ? json(c.density * v_inf * d / c.viscosity) : json(nullptr);
  return out;
}

}  // namespace detail
}  // namespace bouncekit::campaign
