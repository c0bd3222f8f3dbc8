#include "vortex_frames.hpp"

#include <cstdio>
#include <numbers>

#include "bouncekit/cfd/probe.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/version.hpp"

namespace bouncekit::verify {

VortexFrame take_frame(const cfd::StepView& s, double k, cfd::VtkSeries* series) {
  const cfd::ParticleState& p = s.particles.at(0);
  VortexFrame fr;
  fr.k = k;
  fr.t = s.state.t;
  fr.zc = p.c1;
  fr.u = p.u1;
  fr.omega = cfd::vorticity(s.grid, s.state.u, s.state.v);
  fr.phi = s.phi;
  if (series) {
    cfd::FlowFields ff;
    ff.u = &s.state.u;
    ff.v = &s.state.v;
    ff.p = &s.state.p;
    ff.extra.emplace_back("phi", &s.phi);
    series->write(s.grid, ff, s.state.t, version_string());
  }
  return fr;
}

void Streakline::advance(const cfd::StepView& s) {
  const double dt = s.state.t - t_;
  t_ = s.state.t;
  const cfd::Grid& g = s.grid;
  auto vel = [&](const std::array<double, 2>& x) {
    return std::array<double, 2>{cfd::probe_u(g, bc_, s.state.u, x[0], x[1]), cfd::probe_v(g, bc_, s.state.v, x[0], x[1])};
  };
  auto inside = [&](const std::array<double, 2>& x) {
    return x[0] >= g.x().lo() && x[0] <= g.x().hi() && x[1] >= g.y().lo() && x[1] <= g.y().hi();
  };
  std::vector<std::array<double, 2>> kept;
  kept.reserve(dye_.size() + 1);
  for (const auto& x : dye_) {
    const auto k1 = vel(x);
    const std::array<double, 2> x1{x[0] + dt * k1[0], x[1] + dt * k1[1]};
    if (!inside(x1)) continue;
    const auto k2 = vel(x1);
    std::array<double, 2> x2{x[0] + 0.5 * dt * (k1[0] + k2[0]), x[1] + 0.5 * dt * (k1[1] + k2[1])};
    if (bc_.axis_south()) x2[1] = std::abs(x2[1]);  // across the axis: the mirror point
    if (inside(x2)) kept.push_back(x2);
  }
  const cfd::ParticleState& p = s.particles.at(0);
  kept.push_back({p.c1 + dz_, p.c2 + dr_});
  dye_ = std::move(kept);
}

double primary_sign(const VortexGeometry& g, const VortexFrame& f) {
  auto above = [zc = f.zc](double z, double) { return z > zc; };
  return blob(g, f, -1, above).circulation > blob(g, f, +1, above).circulation ? -1.0 : 1.0;
}

std::string contour_block(const VortexGeometry& g, const VortexFrame& f, double scale, double r_hi, double z_hi,
                          bool left) {
  const double d = 2 * g.a, sign = left ? -1.0 : 1.0;
  const int nz = int(g.zf.size()) - 1, nr = int(g.rf.size()) - 1;
  std::string dat;
  char buf[160];
  for (int i = 0; i < nz; ++i) {
    const double z = 0.5 * (g.zf[i] + g.zf[i + 1]);
    if (z > z_hi * d) break;
    for (int j = 0; j < nr; ++j) {
      const double r = 0.5 * (g.rf[j] + g.rf[j + 1]);
      if (r > r_hi * d) break;
      std::snprintf(buf, sizeof buf, "%.5g %.5g %.5g\n", sign * r / d, z / d, f.omega(i, j) * scale);
      dat += buf;
    }
    dat += "\n";
  }
  return dat + "\n";
}

std::string outline_block(const VortexGeometry& g, const VortexFrame& f, bool left) {
  const double d = 2 * g.a, sign = left ? -1.0 : 1.0;
  std::string out;
  char buf[80];
  for (int q = 0; q <= 40; ++q) {
    const double th = std::numbers::pi * (-0.5 + q / 40.0);
    std::snprintf(buf, sizeof buf, "%.5g %.5g\n", sign * g.a * std::cos(th) / d, (f.zc + g.a * std::sin(th)) / d);
    out += buf;
  }
  return out + "\n\n";
}

std::string streak_block(const VortexGeometry& g, const VortexFrame& f, bool left) {
  const double d = 2 * g.a, sign = left ? -1.0 : 1.0;
  std::string out;
  char buf[80];
  for (const auto& x : f.streak) {
    std::snprintf(buf, sizeof buf, "%.5g %.5g\n", sign * x[1] / d, x[0] / d);
    out += buf;
  }
  return out + "\n\n";
}

std::string contour_preamble(const std::string& png, const std::string& size, double clip, double r_lo, double r_hi,
                             double z_hi, const std::string& cblabel) {
  return "set terminal pngcairo size " + size + " font ',10'\nset output '" + png +
         "'\n"
         "set palette defined (-1 '#2040c0', -0.1 '#b0c0ff', 0 'white', 0.1 '#ffb0b0', 1 '#c02020')\n"
         "set cbrange [" + fmt_g(-clip) + ":" + fmt_g(clip) + "]\n"
         "set view map\nset pm3d map corners2color c1\nset size ratio -1\nunset key\n"
         "set xrange [" + fmt_g(r_lo) + ":" + fmt_g(r_hi) + "]\nset yrange [0:" + fmt_g(z_hi) + "]\n"
         "set xlabel 'r / d'\nset ylabel 'z / d'\nset cblabel '" + cblabel + "'\n";
}

std::string contour_splot(const std::string& dat, const std::string& outline, const std::vector<int>& indices,
                          double clip, const std::string& streak) {
  const std::string c = fmt_g(clip);
  std::string gp = "splot ";
  for (std::size_t n = 0; n < indices.size(); ++n) {
    const std::string idx = std::to_string(indices[n]);
    gp += (n ? ", " : "") + ("'" + dat + "' index " + idx + " using 1:2:(($3 > " + c + ") ? " + c + " : ($3 < -" + c +
                             ") ? -" + c + " : $3) with pm3d, '" + outline + "' index " + idx +
                             " using 1:2:(0) with lines lc rgb 'black' lw 2");
    if (!streak.empty()) gp += ", '" + streak + "' index " + idx + " using 1:2:(0) with points pt 7 ps 0.15 lc rgb 'black'";
  }
  return gp + "\n";
}

}  // namespace bouncekit::verify
