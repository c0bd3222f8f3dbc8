// Check `added-mass-exact`: the exact potential-flow added mass of a sphere
// moving normal to a wall against the fit of eq 5.4 and Milne-Thomson's
// leading image term, and the effect of the added-mass gradient force on eps.
//
// Physics (reduced/added_mass_exact.hpp): the image system of a doublet in the
// sphere and in the wall gives C_M = 1/2 + 3/2 Σ_{n>=2} (sinh a/sinh n a)^3,
// cosh a = 1 + h/a. Two summation strategies are compared: the closed-form
// series with an Euler-Maclaurin tail, and the image recursion (positions and
// strengths of the successive images, summed plainly). The image construction
// itself is checked by its boundary condition on the sphere and by the
// kinetic-energy surface integral. At contact the terms are 1/n^3, so
// C_M(0) = 1/2 + 3/2 (zeta(3) - 1) = 0.8030853547.
// Expected: the two strategies agree to 1e-10 (the recursion's plain-sum tail
// is ~ 1/(2K^2) at contact: 1.3e-13 for K = 2e6 images); the far field tends
// to 1/2 + (3/16)(a/(a+h))^3; the fit of eq 5.4 is 30% low at contact.
#include <cmath>
#include <cstdio>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/reduced/added_mass_exact.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

CheckResult check_added_mass_exact(const CheckContext& ctx) {
  CheckResult res;
  res.summary = "Exact image-series C_M(h) (two summation strategies, boundary condition and energy of the image "
                "system) against eq 5.4 and Milne-Thomson's O((a/(a+h))^3) form; effect of the added-mass gradient "
                "force on eps (steel in oil, e_dc = 0.97, h_min = 1e-4 a).";
  const AddedMass fit{AddedMassModel::fit}, mt{AddedMassModel::milne_thomson};

  // Contact value, three ways.
  std::int64_t images = 0;
  const double rec0 = added_mass_images(0.0, 0.0, 2'000'000, &images);
  res.items.push_back({.name = "C_M(0), image recursion, 2e6 images",
                       .kind = Kind::validation,
                       .measured = rec0,
                       .expected = kExactAddedMassContact,
                       .tolerance = 1e-12,
                       .source = "the closed form 1/2 + 3/2 (zeta(3) - 1); the plain sum misses its tail 3/2 * 1/(2K^2) = 1.9e-13"});
  res.items.push_back({.name = "C_M(1e-14 a), series + Euler-Maclaurin",
                       .kind = Kind::validation,
                       .measured = added_mass_exact(1e-14).value,
                       .expected = kExactAddedMassContact,
                       .tolerance = 1e-12,
                       .source = "the closed form at contact; C_M(h) - C_M(0) ~ (3/4) h ln h = 2.4e-13 at h = 1e-14 a"});

  // The two strategies over 1e-8 <= h/a <= 10.
  double worst = 0, where = 0;
  for (int i = 0; i <= 90; ++i) {
    const double h = std::pow(10.0, -8.0 + 9.0 * i / 90.0);
    const double d = std::abs(added_mass_exact(h).value - added_mass_images(h, 1e-17, 2'000'000));
    if (d > worst) worst = d, where = h;
  }
  res.items.push_back({.name = "max |series - image recursion|, 1e-8 <= h/a <= 10",
                       .kind = Kind::validation,
                       .measured = worst,
                       .expected = 0.0,
                       .tolerance = 1e-10,
                       .source = "two independent summations (series + Euler-Maclaurin, image recursion); the recursion's tail is below 1e-11",
                       .note = fmt("worst at h/a = %.3g", where)});

  // The image construction itself.
  for (double h : {0.1, 1.0}) {
    const ImageField f = image_field_check(h, 80, 64);
    res.items.push_back({.name = fmt("h/a = %g: max |u.n - V cos theta| on the sphere, 80 images", h),
                         .kind = Kind::validation,
                         .measured = f.normal_velocity_residual,
                         .expected = 0.0,
                         .tolerance = 1e-12,
                         .source = "no-penetration on the sphere (the wall holds by symmetry); truncation e^{-240 alpha}"});
    res.items.push_back({.name = fmt("h/a = %g: C_M from the energy surface integral", h),
                         .kind = Kind::validation,
                         .measured = f.C_M_energy,
                         .expected = added_mass_exact(h).value,
                         .tolerance = 1e-12,
                         .source = "-(3/4pi) ∮ phi cos(theta) dS, 64-point Gauss-Legendre, against the series"});
  }

  // Far field.
  const double r100 = 1.0 / 101.0;
  res.items.push_back({.name = "h/a = 100: (C_M - 1/2) / ((3/16)(a/(a+h))^3)",
                       .kind = Kind::validation,
                       .measured = (added_mass_exact(100.0).value - 0.5) /
                                                                              (3.0 / 16.0 * r100 * r100 * r100),
                       .expected = 1.0,
                       .tolerance = 1e-5,
                       .source = "leading image term; the next is O((a/2d)^3) = 1.2e-7 relative"});

  // Table used by the ODE.
  double tab = 0;
  const auto& T = ExactAddedMassTable::instance();
  for (int i = 0; i <= 4000; ++i) {
    const double h = std::pow(10.0, -10.0 + 13.0 * i / 4000.0);
    tab = std::max(tab, std::abs(T.value(h) - added_mass_exact(h).value));
  }
  res.items.push_back({.name = "max |table - series|, 1e-10 <= h/a <= 1e3",
                       .kind = Kind::invariant,
                       .measured = tab,
                       .expected = 0.0,
                       .tolerance = 1e-9,
                       .source = "the ODE's table reproduces the series it tabulates: cubic Hermite in ln h, 100 nodes/decade, O(ds^4/384) ~ 1e-10"});

  // The fit and Milne-Thomson against the exact values.
  double wf = 0, wf_at = 0, wm = 0, wm_at = 0;
  std::string dat = "# bouncekit: added-mass coefficient of a sphere moving normal to a wall (cf. paper Fig. 22)\n"
                    "# columns: h/a, exact (image series), fit (eq 5.4), Milne-Thomson 1/2{1+3/8(a/(a+h))^3}\n";
  for (int i = 0; i <= 10000; ++i) {
    const double h = 10.0 * i / 10000.0;
    const double ex = added_mass_exact(h).value;
    const double df = std::abs(fit.value(h) - ex), dm = std::abs(mt.value(h) - ex);
    if (df > wf) wf = df, wf_at = h;
    if (dm > wm) wm = dm, wm_at = h;
    if (i % 10 == 0 || i < 100) dat += fmt("%.6g,%.12g,%.12g,", h, ex, fit.value(h)) + fmt("%.12g\n", mt.value(h));
  }
  const double ex0 = kExactAddedMassContact;
  res.items.push_back({.name = "max |fit eq 5.4 - exact|, 0 <= h/a <= 10",
                       .measured = wf,
                       .note = fmt("at h/a = %.4g: fit %.4f vs exact %.4f", wf_at, fit.value(wf_at), added_mass_exact(wf_at).value)});
  res.items.push_back({.name = "fit C_M(0) relative to exact",
                       .measured = fit.value(0.0) / ex0 - 1.0,
                       .note = fmt("fit 0.5634 vs exact %.10f: %.1f%% low", ex0, 100.0 * (1.0 - fit.value(0.0) / ex0))});
  res.items.push_back({.name = "Milne-Thomson C_M(0) relative to exact",
                       .measured = mt.value(0.0) / ex0 - 1.0,
                       .note = fmt("0.6875 vs %.10f: %.1f%% low (the leading image only)", ex0, 100.0 * (1.0 - 0.6875 / ex0))});
  res.items.push_back({.name = "max |Milne-Thomson - exact|, 0 <= h/a <= 10",
                       .measured = wm,
                       .note = fmt("at h/a = %.4g", wm_at)});
  res.items.push_back({.name = "exact C_M(0) lies above both forms",
                       .kind = Kind::invariant,
                       .measured = ex0 - std::max(fit.value(0.0), mt.value(0.0)),
                       .expected = 0.0,
                       .compare = Compare::above,
                       .source = "constants: every image adds a positive term, so the truncation 0.6875 is a lower bound"});

  // Effect of the gradient term on eps.
  for (AddedMassModel model : {AddedMassModel::exact, AddedMassModel::fit}) {
    for (double St : {30.0, 100.0, 1000.0}) {
      SphereWallParams p;
      p.St_t = St;
      p.rho_ratio = 7.8 / 0.935;
      p.e_dc = 0.97;
      p.h_min = 1e-4;
      p.added_mass.model = model;
      const double e0 = simulate(p).bounces.front().eps;
      p.added_mass_gradient = true;
      const double e1 = simulate(p).bounces.front().eps;
      res.items.push_back({.name = "C_M " + to_string(model) + fmt(", St_t = %g: eps(gradient) - eps", St),
                           .measured = e1 - e0,
                           .note = fmt("eps %.6f -> %.6f (%.2f%%)", e0, e1, 100.0 * (e1 / e0 - 1.0))});
    }
  }
  res.notes.push_back(fmt("Contact value settled: exact C_M(0) = 1/2 + 3/2 (zeta(3) - 1) = %.10f. The fit of eq 5.4 "
                          "(0.5634) is %.1f%% low and the leading image term (0.6875) %.1f%% low.",
                          ex0, 100.0 * (1.0 - fit.value(0.0) / ex0), 100.0 * (1.0 - 0.6875 / ex0)));
  res.notes.push_back("dC_M/dh diverges like (3/4) ln(h/a) at contact, so the gradient force -1/2 m_f C_M' U^2 is "
                      "largest just before contact, and larger for the exact C_M than for the fit.");

  if (!ctx.report_dir.empty()) {
    Figure f;
    f.title = "Added mass of a sphere moving normal to a wall (cf. paper Fig. 22)";
    f.xlabel = "h/a";
    f.ylabel = "C_M";
    f.xrange = "[0:4]";
    f.key = "top right";
    f.series = {{"added_mass_exact.dat", "1:2", "exact image series", "lines lw 3", ""},
                {"added_mass_exact.dat", "1:3", "fit, eq 5.4", "lines lw 2 dt 2", ""},
                {"added_mass_exact.dat", "1:4", "Milne-Thomson, leading image", "lines lw 2 dt 3", ""}};
    res.figures.push_back(draw_figure(ctx, "added_mass_exact.dat", dat, "added_mass_exact.png", f,
                                      "C_M(h): exact image series against eq 5.4 and the leading image term."));
  }
  return res;
}

const CheckRegistration kAddedMassExact{{
    .name = "added-mass-exact",
    .title = "Exact image-series added mass against the fit (eq 5.4) and Milne-Thomson",
    .run = check_added_mass_exact,
    .cost_s = 1,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
