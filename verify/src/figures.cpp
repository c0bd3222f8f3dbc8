#include "bouncekit/verify/figures.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::verify {
namespace fs = std::filesystem;
using reduced::SweepRow;

namespace {
std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}
std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Rows grouped by one key, as gnuplot index blocks (two blank lines apart).
template <class Key>
std::string blocks(const std::vector<SweepRow>& rows, Key key, const std::string& header,
                   const std::function<std::string(const SweepRow&)>& line, std::vector<double>& keys) {
  std::map<double, std::vector<const SweepRow*>> groups;
  for (const auto& r : rows) groups[key(r)].push_back(&r);
  std::ostringstream s;
  s << "# bouncekit " << version_string() << "\n" << header;
  for (const auto& [k, list] : groups) {
    keys.push_back(k);
    s << "# block " << keys.size() - 1 << ": " << g(k) << "\n";
    for (const auto* r : list) s << line(*r) << "\n";
    s << "\n\n";
  }
  return s.str();
}
}  // namespace

FigureRef to_ref(const FigureOut& f, const fs::path& report_dir) {
  return {fs::relative(f.png, report_dir).string(), f.caption, f.made, f.message};
}

std::vector<FigureOut> sweep_figures(const std::vector<SweepRow>& rows, const reduced::SphereWallParams& base,
                                     const fs::path& dir, const std::string& stem,
                                     const std::vector<Series>& theory) {
  ensure_directory(dir);
  std::vector<FigureOut> out;
  const std::string params = "# rho_p/rho_f = " + g(base.rho_ratio) + ", e_dc = " + g(base.e_dc) +
                             ", added mass " + reduced::to_string(base.added_mass.model) +
                             (base.added_mass_gradient ? " with its gradient force" : "") + "\n" +
                             (base.history.enabled ? std::string("# note: ") + reduced::kHistoryWallNote + "\n" : "");

  // Figs. 19/20: eps/e_dc against St and St*, one curve per h_min.
  std::vector<double> hmins;
  const std::string by_h = stem + "_eps_vs_St.dat";
  write_file_atomic(dir / by_h,
                    blocks(rows, [](const SweepRow& r) { return r.h_min; },
                           params + "# columns: St, St_star, eps_over_edc, St_t, band_lo, band_hi (95% band of "
                                    "eps/e_dc, nan without --uncertainty); one block per h_min/a\n",
                           [](const SweepRow& r) {
                             return g(r.bounce.St) + "," + g(r.bounce.St_star) + "," + g(r.bounce.eps_over_edc) +
                                    "," + g(r.St_t) + "," + g(r.band_lo) + "," + g(r.band_hi);
                           },
                           hmins));
  for (int which = 0; which < 2; ++which) {
    Figure f;
    f.png = dir / (stem + (which == 0 ? "_eps_vs_St.png" : "_eps_vs_Ststar.png"));
    f.title = which == 0 ? "eps/e_dc against the impact Stokes number (cf. paper Fig. 19)"
                         : "eps/e_dc against St* with Legendre's correlation (cf. paper Fig. 20)";
    f.xlabel = which == 0 ? "St = rho_p V_inf d / (9 mu)" : "St* = (rho_p + rho_f/2) V_inf d / (9 mu)";
    f.ylabel = "eps / e_dc";
    f.logx = true;
    f.yrange = "[0:1.05]";
    f.key = "bottom right";
    bool bands = false;
    for (const auto& r : rows) bands = bands || std::isfinite(r.band_median);
    // Each curve and its band share a colour: linetype k + 1.
    for (std::size_t k = 0; bands && k < hmins.size(); ++k)
      f.series.push_back({by_h, which == 0 ? "1:5:6" : "2:5:6", "",
                          "filledcurves fs transparent solid 0.2 noborder lt " + std::to_string(k + 1),
                          "index " + std::to_string(k)});
    for (std::size_t k = 0; k < hmins.size(); ++k)
      f.series.push_back({by_h, which == 0 ? "1:3" : "2:3", "h_min/a = " + label(hmins[k]),
                          "linespoints lw 2 pt 7 ps 0.6 lt " + std::to_string(k + 1), "index " + std::to_string(k)});
    f.series.push_back({"", "exp(-35/x)", "Legendre et al. 2006, beta = 35", "lines lw 2 dt 2 lc rgb 'black'", ""});
    if (which == 0) f.series.insert(f.series.end(), theory.begin(), theory.end());
    const PlotResult r = make_figure(f);
    out.push_back({f.png.string(),
                   which == 0 ? "Reduced model: eps/e_dc against St for each roughness height (compare Fig. 19)."
                              : "Reduced model against Legendre's correlation eq 5.3 with beta = 35 (compare Fig. 20).",
                   r.made, r.message});
  }

  // Fig. 23: eps against h_min for each St_t (log axis: the relation is linear in ln h_min).
  std::vector<double> sts;
  const std::string by_st = stem + "_eps_vs_hmin.dat";
  write_file_atomic(dir / by_st,
                    blocks(rows, [](const SweepRow& r) { return r.St_t; },
                           params + "# columns: h_min/a, eps, St; one block per St_t\n",
                           [](const SweepRow& r) { return g(r.h_min) + "," + g(r.bounce.eps) + "," + g(r.bounce.St); },
                           sts));
  Figure f;
  f.png = dir / (stem + "_eps_vs_hmin.png");
  f.title = "Effective restitution against roughness height, Re << 1 (cf. paper Fig. 23)";
  f.xlabel = "h_min / a";
  f.ylabel = "eps";
  f.logx = true;
  f.key = "outside right";
  f.size = "1000,600";
  const std::size_t stride = sts.size() > 8 ? (sts.size() + 7) / 8 : 1;  // at most ~8 curves stay readable
  for (std::size_t k = 0; k < sts.size(); k += stride)
    f.series.push_back({by_st, "1:2", "St_t = " + label(sts[k]), "linespoints lw 2 pt 7 ps 0.6",
                        "index " + std::to_string(k)});
  const PlotResult r = make_figure(f);
  out.push_back({f.png.string(), "Reduced model: eps against h_min/a (log axis) for several St_t (compare Fig. 23).",
                 r.made, r.message});
  return out;
}

}  // namespace bouncekit::verify
