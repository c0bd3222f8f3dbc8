#include "bouncekit/cfd/case_grid.hpp"

#include <limits>

#include "bouncekit/error.hpp"

namespace bouncekit::cfd {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long long kMaxCells = 100'000;  // per axis

Axis read_axis(TomlReader axis) {
  const bool seg = axis.has("segments"), ref = axis.has("refined");
  if (seg == ref)
    throw InputError(axis.where(seg ? "segments" : "refined") + ": give exactly one of 'segments' or 'refined'");
  Axis a;
  if (seg) {
    const double origin = axis.real("origin", -kInf, kInf, 0.0);
    std::vector<Segment> segments;
    for (TomlReader s : axis.tables("segments")) {
      Segment g;
      g.length = s.real("length", std::numeric_limits<double>::min(), kInf);
      g.cells = int(s.integer("cells", 1, kMaxCells));
      g.ratio = s.real("ratio", 0.5, 2.0, 1.0);
      s.reject_unknown_keys();
      segments.push_back(g);
    }
    if (segments.empty()) throw InputError(axis.where("segments") + ": no segments");
    a = make_axis(origin, segments);
  } else {
    TomlReader r = axis.table("refined");
    const double lo = r.real("lo", -kInf, kInf), hi = r.real("hi", -kInf, kInf);
    const double focus = r.real("focus", lo, hi), band = r.real("band", 0.0, hi - lo);
    const double fine = r.real("fine", std::numeric_limits<double>::min(), hi - lo);
    const double coarse = r.real("coarse", fine, hi - lo), growth = r.real("growth", 1.0 + 1e-9, 2.0);
    r.reject_unknown_keys();
    a = make_refined_axis(lo, hi, focus, band, fine, coarse, growth);
  }
  axis.reject_unknown_keys();
  if (a.cells() > kMaxCells) throw InputError(axis.where(seg ? "segments" : "refined") + ": more than 100000 cells");
  return a;
}

}  // namespace

Grid read_grid(TomlReader grid) {
  const std::string geometry = grid.choice("geometry", {"planar", "axisymmetric"});
  const bool axi = geometry == "axisymmetric";
  const char* n1 = axi ? "z" : "x";
  const char* n2 = axi ? "r" : "y";
  for (const char* wrong : {axi ? "x" : "z", axi ? "y" : "r"})
    if (grid.has(wrong))
      throw InputError(grid.where(wrong) + ": a " + geometry + " grid names its axes '" + n1 + "' and '" + n2 + "'");
  Axis a1 = read_axis(grid.table(n1));
  Axis a2 = read_axis(grid.table(n2));
  grid.reject_unknown_keys();
  if (axi && a2.lo() != 0.0)
    throw InputError(grid.where("r") + ": the radial axis must start at r = 0 (the symmetry axis)");
  return Grid(std::move(a1), std::move(a2), axi ? Geometry::axisymmetric : Geometry::planar);
}

}  // namespace bouncekit::cfd
