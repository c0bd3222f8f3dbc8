#pragma once
// The figures of a reduced-model sweep: eps/e_dc against St and St* with
// Legendre's correlation (paper Figs. 19/20), and eps against ln h_min for
// each St (Fig. 23). Data (.dat) and script (.gp) sit beside each PNG.
#include <filesystem>
#include <string>
#include <vector>

#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {

struct FigureOut {
  std::string png;  // path as written
  std::string caption;
  bool made = false;
  std::string message;
};

// `theory` curves (data files in `dir`, columns St, e/e_dc) are drawn on the
// eps/e_dc-against-St figure, e.g. the EHD theory of Davis et al. (1986).
std::vector<FigureOut> sweep_figures(const std::vector<reduced::SweepRow>& rows, const reduced::SphereWallParams& base,
                                     const std::filesystem::path& dir, const std::string& stem = "sweep",
                                     const std::vector<Series>& theory = {});

FigureRef to_ref(const FigureOut& f, const std::filesystem::path& report_dir);

}  // namespace bouncekit::verify
