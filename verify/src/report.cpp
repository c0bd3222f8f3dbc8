#include "bouncekit/verify/report.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/gnuplot.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/verify/check.hpp"
#include "bouncekit/verify/figures.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::verify {
namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "—";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '|') ? std::string("\\|") : std::string(1, c);
  return o;
}

// One section: a heading, a paragraph, a table, figures. Both renderings are
// made from it, so index.md and index.html always say the same thing.
struct Section {
  std::string heading, text;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> bullets;
  std::vector<FigureRef> figures;
};

void render(const std::vector<Section>& secs, const std::string& title, std::ostream& md, std::ostream& html) {
  md << "# " << title << "\n\n";
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(title)
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
          "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;font-size:90%}"
          "th{background:#eee}.PASS{color:#070;font-weight:bold}.FAIL{color:#b00;font-weight:bold}.OPEN{color:#a60;font-weight:bold}"
          "img{max-width:100%}figure{margin:1em 0}figcaption{font-size:90%;color:#333}</style></head><body>\n"
       << "<h1>" << html_escape(title) << "</h1>\n";
  for (const auto& s : secs) {
    md << "## " << s.heading << "\n\n";
    html << "<h2>" << html_escape(s.heading) << "</h2>\n";
    if (!s.text.empty()) {
      md << s.text << "\n\n";
      html << "<p>" << html_escape(s.text) << "</p>\n";
    }
    if (!s.header.empty()) {
      md << "|";
      for (const auto& h : s.header) md << " " << md_cell(h) << " |";
      md << "\n|";
      for (std::size_t i = 0; i < s.header.size(); ++i) md << "---|";
      md << "\n";
      html << "<table><tr>";
      for (const auto& h : s.header) html << "<th>" << html_escape(h) << "</th>";
      html << "</tr>\n";
      for (const auto& r : s.rows) {
        md << "|";
        html << "<tr>";
        for (const auto& c : r) {
          md << " " << md_cell(c) << " |";
          const bool verdict = c == "PASS" || c == "FAIL" || c == "met" || c == "missed" || c == "FAILED" ||
                               c == "held" || c == "BROKEN";
          html << "<td" << (verdict ? " class=\"" + c + "\"" : "") << ">" << html_escape(c) << "</td>";
        }
        md << "\n";
        html << "</tr>\n";
      }
      md << "\n";
      html << "</table>\n";
    }
    if (!s.bullets.empty()) {
      html << "<ul>\n";
      for (const auto& b : s.bullets) {
        md << "- " << b << "\n";
        html << "<li>" << html_escape(b) << "</li>\n";
      }
      md << "\n";
      html << "</ul>\n";
    }
    for (const auto& f : s.figures) {
      const std::string stem = fs::path(f.png).replace_extension("").string();
      if (f.made) {
        md << "![" << f.caption << "](" << f.png << ")\n\n*" << f.caption << "* Data: `" << stem << ".dat`-style files and `"
           << stem << ".gp` beside the image.\n\n";
        html << "<figure><img src=\"" << html_escape(f.png) << "\" alt=\"" << html_escape(f.caption) << "\"><figcaption>"
             << html_escape(f.caption) << " Script: <code>" << html_escape(stem) << ".gp</code></figcaption></figure>\n";
      } else {
        md << "> **Figure not drawn** (" << f.message << "): " << f.caption << " Script: `" << stem << ".gp`.\n\n";
        html << "<p><em>Figure not drawn (" << html_escape(f.message) << "): " << html_escape(f.caption)
             << " Script: <code>" << html_escape(stem) << ".gp</code></em></p>\n";
      }
    }
  }
  html << "</body></html>\n";
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return b;
}

// The overview table and, before every check's own section, every miss with its reason.
void add_overview(const std::vector<CheckResult>& results, const Tally& tally, const ReportOptions& o,
                  std::vector<Section>& secs) {
  Section overview{"Summary", "", {"check", "what", "verdict", "met", "missed", "held", "time [s]"}, {}, {}, {}};
  for (const auto& r : results)
    overview.rows.push_back({r.name, r.title, r.pass() ? "PASS" : "FAIL", std::to_string(r.count(Verdict::met)),
                             std::to_string(r.count(Verdict::missed)), std::to_string(r.count(Verdict::held)),
                             num(r.seconds)});
  // Every miss first: what was measured, what was expected, by which
  // tolerance, and why (a failed item first of all: it fails the report).
  Section misses{"Validation items that miss their reference", "",
                 {"check", "item", "verdict", "measured", "expected", "criterion", "tolerance source", "why"}, {}, {}, {}};
  for (const Verdict v : {Verdict::failed, Verdict::broken, Verdict::missed})
    for (const auto& r : results)
      for (const auto& m : r.items)
        if (m.verdict() == v)
          misses.rows.push_back({r.name, m.name, m.verdict_text(), num(m.measured), num(m.expected), m.criterion(),
                                 m.source,
                                 m.accepted ? m.accepted->reason + " (accepted " + num(m.accepted->value) + " ± " +
                                                  num(m.accepted->band) + ": " + m.accepted->band_source + ")"
                                            : m.failure()});
  overview.text = std::string("Generated ") + now_utc() + " by bouncekit " + version_string() + " (" +
                  (o.full ? "--full" : "quick") + "). " + tally.sentence() +
                  (misses.rows.empty() ? "" : " The misses are listed in the next table, with their reasons.");
  secs.push_back(overview);
  if (!misses.rows.empty()) secs.push_back(misses);

}

// One section per check: every item with its kind, criterion, verdict and sources.
void add_check_sections(const std::vector<CheckResult>& results, std::vector<Section>& secs) {
  for (const auto& r : results) {
    Section s{"Check `" + r.name + "`: " + r.title, r.summary,
              {"item", "kind", "measured", "expected", "criterion", "verdict", "tolerance source / note"}, {}, r.notes,
              r.figures};
    for (const auto& m : r.items) {
      std::string why = m.source;
      if (!m.note.empty()) why += (why.empty() ? "" : "; ") + m.note;
      if (m.accepted) why += " ACCEPTED MISS: " + m.accepted->reason;
      if (!m.failure().empty()) why += " FAILS: " + m.failure();
      s.rows.push_back({m.name, to_string(m.kind), num(m.measured), num(m.expected), m.criterion(), m.verdict_text(),
                        why});
    }
    secs.push_back(s);
  }

}

// The film issue's figure: e/e_dry against St* for the Gondret cases, each
// film model's CFD points with Legendre's correlation and its band, the
// reduced model (eq 5.5, steel in oil, h_min 1e-4 a) and the EHD theory.
Section film_section(const std::vector<CheckResult>& results, const reduced::SphereWallParams& base,
                     const std::vector<Series>& theory, const fs::path& figdir, const ReportOptions& o) {
  std::string dat = "# bouncekit report: e_out/e_dry against St* of the exp-gondret-* checks\n"
                    "# blocks: none, lubrication, ehd (each: St*, e_out/e_dry)\n";
  char buf[96];
  for (const char* model : {"none", "lubrication", "ehd"}) {
    for (const auto& r : results) {
      if (!r.name.starts_with("exp-gondret-")) continue;
      double St = NAN, e = NAN;
      for (const auto& m : r.items) {
        const std::string head = std::string(model) + ", d/h ";
        if (!m.name.starts_with(head) || m.name.find(", d/h 16: ") == std::string::npos) continue;
        if (m.name.ends_with("St* at V_inf (eq 5.2)")) St = m.measured;
        if (m.name.ends_with("e_out / e_dry")) e = m.measured;
      }
      if (std::isfinite(St) && std::isfinite(e)) {
        std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", St, e);
        dat += buf;
      }
    }
    dat += "\n\n";
  }
  reduced::SphereWallParams steel = base;
  steel.h_min = 1e-4;
  const auto model_rows = reduced::run_sweep(reduced::parse_range("5:2000:40log", "St"), {1e-4}, steel, o.jobs);
  dat += "# the reduced model, eq 5.5, h_min 1e-4 a: St*, eps/e_dc\n";
  for (const auto& row : model_rows) {
    std::snprintf(buf, sizeof buf, "%.6g,%.6g\n", row.bounce.St_star, row.bounce.eps_over_edc);
    dat += buf;
  }
  write_file_atomic(figdir / "film_e_St.dat", dat);
  Figure f;
  f.png = figdir / "film_e_St.png";
  f.title = "e/e_dry against St*: the Gondret cases with each film model, Legendre's correlation (+-its band)";
  f.xlabel = "St* = (rho_p + rho_f/2) V_inf d / (9 mu)";
  f.ylabel = "e / e_dry";
  f.logx = true;
  f.xrange = "[5:2000]";
  f.yrange = "[0:1.05]";
  f.key = "bottom right";
  f.preamble = {"set datafile separator ','"};
  f.series = {{"", "exp(-35/x)", "Legendre et al. 2006, exp(-35/St*)", "lines lw 2 lc rgb 'black'", ""},
              {"", "exp(-35/x) + (x < 50 ? 0.15 : 0.1)", "its band (issue 24)", "lines lw 1 dt 2 lc rgb 'black'", ""},
              {"", "exp(-35/x) - (x < 50 ? 0.15 : 0.1)", "", "lines lw 1 dt 2 lc rgb 'black'", ""},
              {"film_e_St.dat", "1:2", "CFD, film none (the paper's method)", "points pt 4 ps 1.5", "index 0"},
              {"film_e_St.dat", "1:2", "CFD, film lubrication (the default)", "points pt 7 ps 1.5", "index 1"},
              {"film_e_St.dat", "1:2", "CFD, film ehd", "points pt 9 ps 1.5", "index 2"},
              {"film_e_St.dat", "1:2", "reduced model (eq 5.5), h_min 1e-4 a", "lines lw 2 dt 3", "index 3"}};
  for (const Series& th : theory) f.series.push_back(th);
  const PlotResult pr = make_figure(f);
  Section s{"The film issue: restitution against St*", "e_out/e_dry of the five Gondret et al. 2002 cases "
            "(exp-gondret-*) with each film model on the quick grid (ehd with --full), beside Legendre's "
            "correlation and its band, the reduced model and the EHD theory. e_out is the rebound speed once the gap "
            "exceeds 0.1 a over V_inf: Gondret et al.'s e, the ratio of the velocities just outside the contact.",
            {}, {}, {}, {}};
  s.figures.push_back({fs::relative(f.png, o.out).string(), "e/e_dry against St*.", pr.made, pr.message});
  return s;
}

// A single dimensional run, the analogue of the paper's Fig. 12.
Section steel_oil_section(const fs::path& figdir, const ReportOptions& o) {
  const fs::path case_file = fs::path(BOUNCEKIT_CASES_DIR) / "reduced-steel-oil.toml";
  const reduced::DimensionalCase c = reduced::load_case(case_file);
  const reduced::SphereWallParams p = c.nondimensional();
  const reduced::SphereWallResult r = reduced::simulate(p);
  const auto u = reduced::labels(c.units);
  reduced::write_trajectory_csv(figdir / "trajectory_steel_oil.dat", r,
                                "# case: verify/cases/reduced-steel-oil.toml\n# units: t [s], h [cm], U [cm/s]\n",
                                c.time_scale(), c.radius(), c.terminal_velocity());
  Figure f;
  f.png = figdir / "trajectory_steel_oil.png";
  f.title = "Steel sphere in oil, released 0.6 cm above the wall (cf. paper Fig. 12)";
  f.xlabel = "t [s]";
  f.ylabel = "gap h [cm]";
  f.ylabel2 = "U [cm/s]";
  f.multiplot_two_rows = true;
  f.size = "900,800";
  f.key = "top right";
  f.series = {{"trajectory_steel_oil.dat", "1:2", "h(t)", "lines lw 2", ""},
              {"trajectory_steel_oil.dat", "1:3", "U(t)", "lines lw 2", ""}};
  f.panel_of = {0, 1};
  const PlotResult pr = make_figure(f);
  Section s{"Reduced model: one dimensional run", "Case file verify/cases/reduced-steel-oil.toml (d = 0.3 cm, "
            "rho_p = 7.8, rho_f = 0.935, mu = 0.1 P, h_min = 1.2 um, e_dc = 0.97, released from rest).",
            {"bounce", "V_inf [cm/s]", "V_impact [cm/s]", "eps", "St", "St*", "Re", "e_dt (1 ms)", "t_c [s]"},
            {}, {}, {}};
  int k = 0;
  for (const auto& b : r.bounces)
    s.rows.push_back({std::to_string(++k), num(b.V_inf * c.terminal_velocity()),
                      num(b.V_impact * c.terminal_velocity()), num(b.eps), num(b.St), num(b.St_star),
                      num(c.rho_f * b.V_inf * c.terminal_velocity() * c.d / c.mu), num(b.e_camera),
                      num(b.t_contact * c.time_scale())});
  s.bullets.push_back(std::string("velocities in ") + u.velocity +
                      "; the model has Stokes drag only, so at this Re (~80) it overestimates the approach speed "
                      "that the CFD (paper: Re 63, St 58) finds.");
  s.figures.push_back({fs::relative(f.png, o.out).string(), "h(t) and U(t) of the reduced model.", pr.made, pr.message});
  return s;
}

Section versions_section() {
  Section versions{"Versions", "The code and the libraries it was built against.", {"component", "version"}, {}, {}, {}};
  versions.rows.push_back({"bouncekit", version_string()});
  for (const auto& [k, v] : library_versions()) versions.rows.push_back({k, v});
  versions.rows.push_back({"gnuplot", gnuplot_version().value_or("not installed (figures are replaced by notes)")});
  return versions;

}

}  // namespace

Tally write_report(const ReportOptions& o) {
  ensure_directory(o.out);
  const fs::path figdir = o.out / "figures";
  ensure_directory(figdir);
  const auto t0 = std::chrono::steady_clock::now();

  CheckContext ctx;
  ctx.report_dir = o.out;
  ctx.data_dir = default_data_dir();
  ctx.jobs = o.jobs;
  ctx.full = o.full;
  const std::vector<CheckResult> results = run_checks(std::vector<std::string>{}, ctx);

  std::vector<Section> secs;
  const Tally tally = tally_results(results);
  add_overview(results, tally, o, secs);
  add_check_sections(results, secs);
  // The sweep behind Figs. 19/20/23: steel in oil (rho_p/rho_f = 7.8/0.935), e_dc = 0.97.
  reduced::SphereWallParams base;
  base.rho_ratio = 7.8 / 0.935;
  base.e_dc = 0.97;
  base.St_t = 1.0;
  base.h_min = 1e-3;
  const auto St = reduced::parse_range(o.full ? "5:2000:60log" : "5:2000:30log", "St");
  const auto hmin = reduced::parse_range(o.full ? "1e-6:1e-1:21log" : "1e-5:1e-2:7log", "hmin");
  const auto rows = reduced::run_sweep(St, hmin, base, o.jobs);
  reduced::write_sweep_csv(o.out / "sweep.csv", rows, base, "bouncekit report");
  // The EHD theory of Davis, Serayssol & Hinch (1986) for the Fig. 19 comparison:
  // e(St) of an elastic sphere through a thin film (e_dc = 1 in that model).
  std::vector<Series> theory;
  for (double eps : {1e-4, 1e-6}) {
    char name[64], title[96];
    std::snprintf(name, sizeof name, "ehd_curve_eps%g.dat", eps);
    std::snprintf(title, sizeof title, "EHD theory (Davis et al. 1986), epsilon = %g", eps);
    reduced::write_ehd_curve_dat(figdir / name, eps, 5.0, 2000.0, o.full ? 100 : 16, o.jobs);
    theory.push_back({name, "1:2", title, "lines lw 3 lc rgb 'gray30' dt " + std::string(eps > 1e-5 ? "1" : "4"), ""});
  }
  secs.push_back(film_section(results, base, theory, figdir, o));
  Section sweep{"Reduced-model sweep (St_t × h_min)",
                "rho_p/rho_f = 8.342 (steel in oil, §5.3), e_dc = 0.97, added mass from the fit eq 5.4, h0 = 20a. " +
                    std::to_string(rows.size()) + " runs; the table is sweep.csv.",
                {}, {}, {}, {}};
  for (const auto& f : sweep_figures(rows, base, figdir, "sweep", theory)) sweep.figures.push_back(to_ref(f, o.out));
  secs.push_back(sweep);

  secs.push_back(steel_oil_section(figdir, o));
  secs.push_back(versions_section());
  std::ostringstream md, html;
  render(secs, "bouncekit validation report", md, html);
  write_file_atomic(o.out / "index.md", md.str());
  write_file_atomic(o.out / "index.html", html.str());

  nlohmann::json summary{{"code_version", version_string()}, {"generated", now_utc()}, {"all_pass", tally.ok()},
                         {"full", o.full}, {"counts", tally.to_json()},
                         {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
  summary["checks"] = nlohmann::json::array();
  for (const auto& r : results) summary["checks"].push_back(r.to_json());
  write_file_atomic(o.out / "summary.json", summary.dump(2) + "\n");
  return tally;
}

}  // namespace bouncekit::verify
