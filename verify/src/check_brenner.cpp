// Check `brenner`: Brenner's series for the wall drag, eq 5.6.
//
// Physics: lambda = F/(6 pi mu a U) for a sphere moving normal to a plane
// no-slip wall in Stokes flow, as a function of the gap h (units of a).
// References and expected results:
//   - the 40-digit summation in data/brenner1961_lambda_mp40.csv: relative
//     error <= 1e-10 over 1e-8 <= h <= 1e3 (the accuracy the model needs);
//   - the table data/brenner1961_lambda_table.csv, computed independently from
//     the same series and given to 6 digits: within half a unit of its last digit;
//   - lubrication limit (Cox & Brenner 1967): lambda = 1/h - (1/5) ln h + 0.97128 + O(h ln h);
//   - far field (method of reflections): lambda = 1 + (9/8)(a/l) + (9/8)^2 (a/l)^2 + O((a/l)^3),
//     l = a + h the centre distance.
#include <cmath>
#include <cstdio>

#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/reference_data.hpp"

namespace bouncekit::verify {
using namespace bouncekit::reduced;

namespace {
const double kSmallGaps[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
const double kLargeGaps[] = {1e2, 1e3, 1e4};

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

FigureRef figure(const CheckContext& ctx) {
  std::string dat = "# bouncekit: lambda(gap) from the series, the lubrication asymptote and the far field\n"
                    "# columns: gap/a, lambda, asymptote, far_field\n";
  for (int i = 0; i <= 220; ++i) {
    const double h = std::pow(10.0, -8.0 + 11.0 * i / 220.0);
    const auto v = brenner(h);
    char line[128];
    std::snprintf(line, sizeof line, "%.8g,%.12g,%.12g,%.12g\n", h, v.lambda, v.asymptote, brenner_far_field(h));
    dat += line;
  }
  Figure f;
  f.title = "Wall drag correction lambda(h), eq 5.6";
  f.xlabel = "gap h/a";
  f.ylabel = "lambda - 1";
  f.logx = f.logy = true;
  f.key = "top right";
  f.yrange = "[1e-4:1e9]";
  f.series = {{"brenner_lambda.dat", "1:($2-1)", "Brenner series", "lines lw 3", ""},
              {"brenner_lambda.dat", "1:($3-1)", "lubrication 1/h - ln(h)/5 + 0.97128", "lines lw 2 dt 2", ""},
              {"brenner_lambda.dat", "1:($4-1)", "far field 9/8 a/(a+h)", "lines lw 2 dt 3", ""}};
  f.series.push_back({std::filesystem::relative(ctx.data_dir / "brenner1961_lambda_mp40.csv", ctx.figure_dir()).string(),
                      "1:($2-1)", "40-digit reference (data/)", "points pt 6 ps 1.2", ""});
  return draw_figure(ctx, "brenner_lambda.dat", dat, "brenner_lambda.png", f,
                     "lambda - 1 against the gap: the series joins the lubrication limit below h ~ 0.01a and the "
                     "reflection result above h ~ 10a.");
}
}  // namespace

CheckResult check_brenner(const CheckContext& ctx) {
  CheckResult res;
  res.summary = "The series summed in double precision (scaled by e^{-(2n+1)alpha}, cancellation removed "
                "analytically) against a 40-digit summation, a printed table and its two asymptotic limits.";

  // 40-digit reference: the accuracy requirement, 1e-10 relative.
  {
    const Table t = read_table(ctx.data_dir / "brenner1961_lambda_mp40.csv");
    double worst = 0, where = 0;
    for (const auto& row : t.rows) {
      const double err = std::abs(brenner(row[0]).lambda - row[1]) / row[1];
      if (err > worst) worst = err, where = row[0];
    }
    res.items.push_back({.name = "max rel. error vs 40-digit sum (1e-8..1e3)",
                         .kind = Kind::validation,
                         .measured = worst,
                         .expected = 0.0,
                         .tolerance = 1e-10,
                         .source = "40-digit summation (data/); 1e-10: the accuracy the model requires",
                         .note = "worst at gap " + g(where)});
  }
  // The independently computed table: half a unit in its last digit.
  {
    const Table t = read_table(ctx.data_dir / "brenner1961_lambda_table.csv");
    const auto gi = t.index("eps_gap_over_a"), li = t.index("lambda_brenner");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const double tol = half_unit_last_digit(t.text[r][li]);
      res.items.push_back({.name = "table lambda at gap " + t.text[r][gi],
                           .kind = Kind::validation,
                           .measured = brenner(t.rows[r][gi]).lambda,
                           .expected = t.rows[r][li],
                           .tolerance = tol,
                           .source = "table computed independently to 6 digits (data/README.md): half a unit of the last"});
    }
  }
  // Lubrication limit: the next term is O(h ln h), i.e. O(h^2 ln h) relative to lambda ~ 1/h.
  for (double h : kSmallGaps) {
    const auto v = brenner(h);
    res.items.push_back({.name = "rel. gap to lubrication asymptote at h = " + g(h),
                         .kind = Kind::validation,
                         .measured = std::abs(v.lambda - v.asymptote) / v.lambda,
                         .expected = 0.0,
                         .tolerance = h * h * std::abs(std::log(h)),
                         .source = "Cox & Brenner 1967: the next term is O(h ln h), so h^2|ln h| relative"});
  }
  // Where the code switches to the asymptote (h < 1e-8) they must agree to round-off.
  {
    std::int64_t n = 0;
    const double s = brenner_series(BrennerTable::kLowest, &n);
    res.items.push_back({.name = "series vs asymptote at the switch h = 1e-8",
                         .kind = Kind::validation,
                         .measured = std::abs(s - brenner_asymptote(1e-8)) / s,
                         .expected = 0.0,
                         .tolerance = 1e-13,
                         .source = "below 1e-8 the asymptote is used: it must be as accurate there (its constant "
                                   "0.97128 is printed to 5 decimals: 5e-6/1e8)"});
  }
  // Far field: (lambda - 1 - 9/(8l)) / (9/(8l))^2 -> 1, with an O(a/l) correction.
  for (double h : kLargeGaps) {
    const double l = 1.0 + h, f1 = 9.0 / (8.0 * l);
    const double ratio = (brenner(h).lambda - brenner_far_field(h)) / (f1 * f1);
    res.items.push_back({.name = "far field: second reflection ratio at h = " + g(h),
                         .kind = Kind::validation,
                         .measured = ratio,
                         .expected = 1.0,
                         .tolerance = 1.0 / l,
                         .source = "method of reflections: lambda = 1 + 9/(8l) + (9/(8l))^2 (1 + O(a/l)); tolerance a/l"});
  }
  if (!ctx.report_dir.empty()) res.figures.push_back(figure(ctx));
  return res;
}

const CheckRegistration kBrenner{{
    .name = "brenner",
    .title = "Brenner's drag series (eq 5.6) against its limits and a table",
    .run = check_brenner,
    .cost_s = 1,
    .area = Area::reduced,
}};

}  // namespace bouncekit::verify
