// Checks `cfd-mms-planar` and `cfd-mms-axi`: the spatial order of accuracy of
// the cfd/ core (MAC finite volume, SIMPLEC, time-marched to steady state)
// with manufactured steady Stokes solutions (issue 3, verification item 1):
// a channel periodic in x with walls at y = 0, 1, and a pipe periodic in z
// with the symmetry axis and the hoop term; the solutions, sources and error
// norms are derived in verify/include/bouncekit/verify/mms.hpp.
//
// Grids: uniform n x n, n = 8, 16, 32 (quick), plus 64 with --full. The
// observed order of each L2 error is log2(e_n / e_2n) on the finest pair;
// the bars are >= 1.9 for both velocity components and >= 1.8 for
// the pressure (mean removed). The coarser pairs are reported.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/convergence.hpp"
#include "bouncekit/verify/mms.hpp"

namespace bouncekit::verify {
namespace {

CheckResult mms_check(const CheckContext& ctx, MmsGeometry geo) {
  const bool is_axi = geo == MmsGeometry::axisymmetric;
  std::vector<int> ns{8, 16, 32};
  if (ctx.full) ns.push_back(64);
  std::vector<MmsResult> r;
  for (int n : ns) r.push_back(run_mms(geo, n));
  CheckResult res;
  const char* cu = is_axi ? "u_z" : "u_x";
  const char* cv = is_axi ? "u_r" : "u_y";
  std::string s = is_axi ? "Manufactured axisymmetric Stokes flow in a periodic pipe, psi = r^2 (1 - r^2)^2 sin 2 pi z, "
                           "p = cos 2 pi z cos pi r"
                         : "Manufactured planar Stokes flow in a channel periodic in x, psi = y^2 (1 - y)^2 sin 2 pi x, "
                           "p = cos 2 pi x cos pi y";
  s += "; uniform grids, SIMPLEC, steady state. L2 errors / amplitude:";
  char buf[300];
  for (const MmsResult& m : r) {
    std::snprintf(buf, sizeof buf, " n = %d: %s %.3e, %s %.3e, p %.3e (%ld steps);", m.n, cu, m.e_u, cv, m.e_v, m.e_p,
                  m.steps);
    s += buf;
  }
  res.summary = s;
  // One table per error norm: the finest pair judged (the bars), the coarser pairs reported.
  struct Norm {
    std::string label;
    double MmsResult::*e;
    double bar;
    const char* source;
  };
  const Norm norms[] = {{cu, &MmsResult::e_u, 1.9, "issue 3: spatial order >= 1.9 in L2 for u"},
                        {cv, &MmsResult::e_v, 1.9, "issue 3: spatial order >= 1.9 in L2 for u"},
                        {"p", &MmsResult::e_p, 1.8, "issue 3: spatial order >= 1.8 in L2 for p"}};
  std::vector<ConvergenceTable> tables(3);
  for (std::size_t j = 0; j < 3; ++j)
    for (const MmsResult& m : r) tables[j].add(m.n, m.*norms[j].e);
  const std::size_t last = r.size() - 1;
  auto pair = [&](std::size_t k) { return "n = " + std::to_string(r[k - 1].n) + " / " + std::to_string(r[k].n); };
  for (std::size_t k = 1; k < last; ++k)
    for (std::size_t j = 0; j < 3; ++j)
      res.items.push_back(tables[j].report_order("observed order of " + norms[j].label + ", " + pair(k), k, "coarser pair"));
  for (std::size_t j = 0; j < 3; ++j) {
    const std::string what = j == 2 ? "p (mean removed)" : norms[j].label;
    res.items.push_back(tables[j].require_order("observed order of " + what + ", " + pair(last), last, norms[j].bar,
                                                norms[j].source));
  }
  double worst = 0;
  bool all_converged = true;
  for (const MmsResult& m : r) {
    worst = std::max(worst, m.continuity);
    all_converged = all_converged && m.converged;
  }
  res.items.push_back({.name = "grids not marched to steady state",
                       .kind = Kind::invariant,
                       .measured = all_converged ? 0.0 : 1.0,
                       .expected = 0.0,
                       .compare = Compare::below,
                       .source = "steady when the change per unit time is below 1e-8 of the amplitude"});
  res.items.push_back({.name = "largest final continuity residual (relative to the amplitude)",
                       .kind = Kind::invariant,
                       .measured = worst,
                       .expected = 1e-12,
                       .compare = Compare::below,
                       .source = "direct p' solve: round-off"});
  return res;
}

}  // namespace

CheckResult check_cfd_mms_planar(const CheckContext& ctx) { return mms_check(ctx, MmsGeometry::planar); }

const CheckRegistration kCfdMmsPlanar{{
    .name = "cfd-mms-planar",
    .title = "Order of accuracy, manufactured planar Stokes flow in a periodic channel (CFD core)",
    .run = check_cfd_mms_planar,
    .cost_s = 1,
    .area = Area::cfd_core,
}};
CheckResult check_cfd_mms_axi(const CheckContext& ctx) { return mms_check(ctx, MmsGeometry::axisymmetric); }

const CheckRegistration kCfdMmsAxi{{
    .name = "cfd-mms-axi",
    .title = "Order of accuracy, manufactured axisymmetric Stokes flow in a periodic pipe (CFD core)",
    .run = check_cfd_mms_axi,
    .cost_s = 1,
    .area = Area::cfd_core,
}};

}  // namespace bouncekit::verify
