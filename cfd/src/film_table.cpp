// The film models' settings and the lambda_grid table (film.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "bouncekit/cfd/film.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/number.hpp"
#include "bouncekit/quadrature.hpp"
#include "bouncekit/reduced/brenner.hpp"

namespace bouncekit::cfd {

std::string to_string(FilmModel m) {
  switch (m) {
    case FilmModel::none: return "none";
    case FilmModel::lubrication: return "lubrication";
    case FilmModel::ehd: return "ehd";
  }
  return "?";
}

double ElasticSolid::compliance() const { return std::isinf(E) ? 0.0 : (1.0 - nu * nu) / (std::numbers::pi * E); }

void FilmSettings::validate() const {
  for (const ElasticSolid* s : {&particle, &wall}) {
    if (!(s->E > 0)) throw InputError("film: Young's modulus must be > 0");
    if (!(s->nu >= 0 && s->nu < 0.5)) throw InputError("film: the Poisson ratio must be in [0, 0.5)");
  }
  if (!(h_f >= 0) || !std::isfinite(h_f)) throw InputError("film: h_f must be >= 0");
}

std::filesystem::path default_materials_file() {
  if (const char* d = std::getenv("BOUNCEKIT_DATA"); d && *d) return std::filesystem::path(d) / "materials.csv";
  return std::filesystem::path(BOUNCEKIT_DATA_DIR) / "materials.csv";
}

std::vector<MaterialData> load_materials(const std::filesystem::path& file) {
  // The table is a few kB; $BOUNCEKIT_DATA may point anywhere, so its size is bounded before it is read.
  constexpr std::uintmax_t kMaxBytes = 1 << 20;
  std::error_code ec;
  if (const auto size = std::filesystem::file_size(file, ec); !ec && size > kMaxBytes)
    throw InputError(file.string() + ": " + std::to_string(size) + " bytes, larger than a materials table can be (" +
                     std::to_string(kMaxBytes) + " bytes)");
  std::ifstream in(file);
  if (!in || std::filesystem::is_directory(file, ec)) throw InputError(file.string() + ": cannot read the materials table");
  std::vector<MaterialData> out;
  std::string line;
  int n = 0, iname = -1, iE = -1, inu = -1, irho = -1, isrc = -1;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (!header) {
      for (int k = 0; k < int(f.size()); ++k) {
        const std::string& h = f[std::size_t(k)];
        if (h == "material") iname = k;
        if (h == "E_Pa") iE = k;
        if (h == "nu") inu = k;
        if (h == "density_kg_m3") irho = k;
        if (h == "source") isrc = k;
      }
      if (iname < 0 || iE < 0 || inu < 0)
        throw InputError(file.string() + ":" + std::to_string(n) + ": the header needs material, E_Pa and nu");
      header = true;
      continue;
    }
    const int need = std::max({iname, iE, inu});
    if (int(f.size()) <= need) throw InputError(file.string() + ":" + std::to_string(n) + ": too few columns");
    // A number of the table: a plain decimal (number.hpp) in [lo, hi], or "nan" where no source gives it.
    auto number = [&](int col, const char* name, bool ok(double), const char* range) {
      if (f[std::size_t(col)] == "nan") return double(NAN);
      std::string why;
      const auto v = parse_decimal(f[std::size_t(col)], &why);
      if (!v || !ok(*v))
        throw InputError(file.string() + ":" + std::to_string(n) + ": " + name + " '" + f[std::size_t(col)] + "' " +
                         (v ? std::string("is outside the accepted range ") + range : why));
      return *v;
    };
    MaterialData m;
    m.name = f[std::size_t(iname)];
    // E from a gel's 1e3 Pa to above diamond's 1.2e12 Pa; nu of an elastic solid; density up to osmium's 22.6e3.
    m.E_Pa = number(iE, "E_Pa", [](double x) { return x >= 1e3 && x <= 1e13; }, "[1e3, 1e13] Pa");
    m.nu = number(inu, "nu", [](double x) { return x >= 0 && x < 0.5; }, "[0, 0.5)");
    if (irho >= 0 && irho < int(f.size()))
      m.density = number(irho, "density_kg_m3", [](double x) { return x > 0 && x <= 1e5; }, "(0, 1e5] kg/m^3");
    if (isrc >= 0 && isrc < int(f.size())) m.source = f[std::size_t(isrc)];
    out.push_back(m);
  }
  return out;
}

MaterialData find_material(const std::string& name, const std::string& where) {
  const std::vector<MaterialData> all = load_materials(default_materials_file());
  std::string known;
  for (const MaterialData& m : all) {
    if (m.name == name) {
      if (std::isnan(m.E_Pa) || std::isnan(m.nu))
        throw InputError(where + ": material \"" + name + "\" has no " +
                         (std::isnan(m.E_Pa) ? "Young's modulus" : "Poisson ratio") + " in " +
                         default_materials_file().string() + " (no source gives it); give its _E and _nu instead");
      return m;
    }
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw InputError(where + ": unknown material \"" + name + "\" (known: " + known + "; data/materials.csv)");
}


FilmTable::FilmTable(std::string key, double radius, std::vector<double> h, std::vector<double> lambda_grid)
    : key_(std::move(key)), a_(radius), h_(std::move(h)), lg_(std::move(lambda_grid)) {
  if (h_.size() != lg_.size() || h_.size() < 2) throw NumericalError("film table: fewer than two samples");
  for (std::size_t i = 1; i < h_.size(); ++i)
    if (!(h_[i] > h_[i - 1])) throw NumericalError("film table: the gaps are not increasing");
  off_ = lambda_exact(h_.back()) - lg_.back();
  // G(h_top) = 0; each interval adds int dlambda, lambda_grid linear in it.
  G_.assign(h_.size(), 0.0);
  for (std::size_t i = h_.size() - 1; i-- > 0;) {
    const double dh = h_[i + 1] - h_[i];
    const double grid = 0.5 * (lg_[i] + lg_[i + 1]) * dh;
    G_[i] = G_[i + 1] - (exact_integral(h_[i], h_[i + 1]) - grid - off_ * dh);
  }
}

double FilmTable::lambda_exact(double h) const {
  return reduced::BrennerTable::instance().lambda(std::max(h / a_, reduced::kMinGap));
}

double FilmTable::exact_integral(double h0, double h1) const {
  // int lambda dh = int lambda(e^x) e^x dx: smooth in x = ln h (lambda h ~ a near the wall).
  const double x0 = std::log(h0), x1 = std::log(h1), half = 0.5 * (x1 - x0), mid = 0.5 * (x1 + x0);
  double s = 0;
  for (std::size_t q = 0; q < kGauss8X.size(); ++q) {
    const double h = std::exp(mid + half * kGauss8X[q]);
    s += kGauss8W[q] * lambda_exact(h) * h;
  }
  return s * half;
}

double FilmTable::lambda_grid_at(double h) const {
  if (h <= h_.front()) return lg_.front();
  if (h >= h_.back()) return lg_.back();
  const auto it = std::upper_bound(h_.begin(), h_.end(), h);
  const std::size_t i = std::size_t(it - h_.begin()) - 1;
  const double f = (h - h_[i]) / (h_[i + 1] - h_[i]);
  return lg_[i] + f * (lg_[i + 1] - lg_[i]);
}

double FilmTable::correction(double h) const {
  if (h >= h_top()) return 0.0;
  return lambda_exact(h) - lambda_grid_at(h) - off_;
}

double FilmTable::integral(double h) const {
  if (h >= h_top()) return 0.0;
  // The sample at or below h (the first one when h is below the table: lambda_grid held there).
  std::size_t i = 0;
  if (h > h_.front()) i = std::size_t(std::upper_bound(h_.begin(), h_.end(), h) - h_.begin()) - 1;
  const double grid = 0.5 * (lg_[i] + lambda_grid_at(h)) * (h - h_[i]);
  return G_[i] + (h >= h_[i] ? 1.0 : -1.0) * exact_integral(std::min(h, h_[i]), std::max(h, h_[i])) - grid -
         off_ * (h - h_[i]);
}

std::string FilmTable::to_csv(const std::string& comments) const {
  std::ostringstream o;
  o << comments << "# key: " << key_ << "\n# radius: " << fmt_g(a_, 17) << "\nh,lambda_grid\n";
  char buf[96];
  for (std::size_t i = 0; i < h_.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", h_[i], lg_[i]);
    o << buf;
  }
  o << "# end\n";
  return o.str();
}

FilmTable FilmTable::from_csv(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line, file_key;
  double radius = NAN;
  bool header = false, end = false;
  std::vector<double> h, lg;
  try {
    while (std::getline(in, line)) {
      if (line.rfind("# key: ", 0) == 0) file_key = line.substr(7);
      else if (line.rfind("# radius: ", 0) == 0) radius = parse_decimal(line.substr(10)).value_or(NAN);
      else if (line == "# end") end = true;
      else if (line == "h,lambda_grid") header = true;
      else if (header && !line.empty() && line[0] != '#') {
        const auto comma = line.find(',');
        if (comma == std::string::npos) return {};
        const auto hv = parse_decimal(line.substr(0, comma)), lv = parse_decimal(line.substr(comma + 1));
        if (!hv || !lv) return {};
        h.push_back(*hv);
        lg.push_back(*lv);
      }
    }
    if (file_key != key || !end || !(radius > 0) || h.size() < 2) return {};
    for (std::size_t i = 0; i < h.size(); ++i)
      if (!std::isfinite(h[i]) || !std::isfinite(lg[i]) || (i > 0 && !(h[i] > h[i - 1]))) return {};
    return FilmTable(key, radius, std::move(h), std::move(lg));
  } catch (const std::exception&) {
    return {};  // a corrupt cache is rebuilt, never trusted
  }
}

}  // namespace bouncekit::cfd
