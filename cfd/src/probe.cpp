#include "bouncekit/cfd/probe.hpp"

#include <algorithm>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::cfd {
namespace {

// Index k with pos[k] <= x <= pos[k+1] and the weight of pos[k+1].
std::pair<int, double> bracket(const std::vector<double>& pos, double x) {
  const auto it = std::upper_bound(pos.begin(), pos.end(), x);
  int k = int(it - pos.begin()) - 1;
  k = std::clamp(k, 0, int(pos.size()) - 2);
  return {k, (x - pos[k]) / (pos[k + 1] - pos[k])};
}

std::vector<double> with_walls(const Axis& a) {
  std::vector<double> p{a.lo()};
  p.insert(p.end(), a.centre.begin(), a.centre.end());
  p.push_back(a.hi());
  return p;
}

void inside(const Grid& g, double x, double y) {
  if (!(x >= g.x().lo() && x <= g.x().hi() && y >= g.y().lo() && y <= g.y().hi()))
    throw InputError("probe: point (" + fmt_g(x) + ", " + fmt_g(y) + ") outside the domain");
}

}  // namespace

double probe_u(const Grid& g, const Boundary& bc, const XFaceField& u, double x, double y) {
  inside(g, x, y);
  const auto py = with_walls(g.y());
  const int ny = g.ny();
  auto val = [&](int i, int m) {
    return m == 0 ? bc[Side::south].tangential : m == ny + 1 ? bc[Side::north].tangential : u(i, m - 1);
  };
  const auto [i, wx] = bracket(g.x().face, x);
  const auto [m, wy] = bracket(py, y);
  return (1 - wx) * ((1 - wy) * val(i, m) + wy * val(i, m + 1)) + wx * ((1 - wy) * val(i + 1, m) + wy * val(i + 1, m + 1));
}

double probe_v(const Grid& g, const Boundary& bc, const YFaceField& v, double x, double y) {
  inside(g, x, y);
  const auto px = with_walls(g.x());
  const int nx = g.nx();
  auto val = [&](int m, int j) {
    return m == 0 ? bc[Side::west].tangential : m == nx + 1 ? bc[Side::east].tangential : v(m - 1, j);
  };
  const auto [m, wx] = bracket(px, x);
  const auto [j, wy] = bracket(g.y().face, y);
  return (1 - wx) * ((1 - wy) * val(m, j) + wy * val(m, j + 1)) + wx * ((1 - wy) * val(m + 1, j) + wy * val(m + 1, j + 1));
}

}  // namespace bouncekit::cfd
