#include "bouncekit/cfd/vtk.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"

namespace bouncekit::cfd {
namespace {

void array(std::ostream& o, const std::string& name, int components, const std::vector<double>& values) {
  o << "        <DataArray type=\"Float64\" Name=\"" << name << "\"";
  if (components > 1) o << " NumberOfComponents=\"" << components << "\"";
  o << " format=\"ascii\">\n";
  char buf[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.9g", values[k]);
    o << (k % 6 == 0 ? "          " : " ") << buf << (k % 6 == 5 || k + 1 == values.size() ? "\n" : "");
  }
  o << "        </DataArray>\n";
}

}  // namespace

CellField vorticity(const Grid& g, const XFaceField& u, const YFaceField& v) {
  // Corner (i, j) sits at (face1[i], face2[j]); there dv/dx1 uses the v on
  // either side (cell centres i-1, i) and du/dx2 the u below and above. On the
  // boundary the one-sided value is used (zero-gradient extrapolation).
  const int nx = g.nx(), ny = g.ny();
  std::vector<double> wc(std::size_t(nx + 1) * (ny + 1), 0.0);
  const auto& X = g.x();
  const auto& Y = g.y();
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int il = std::max(i - 1, 0), ir = std::min(i, nx - 1);
      const int jb = std::max(j - 1, 0), jt = std::min(j, ny - 1);
      const double dvdx = il == ir ? 0.0 : (v(ir, j) - v(il, j)) / (X.centre[ir] - X.centre[il]);
      const double dudy = jb == jt ? 0.0 : (u(i, jt) - u(i, jb)) / (Y.centre[jt] - Y.centre[jb]);
      wc[std::size_t(j) * (nx + 1) + i] = dvdx - dudy;
    }
  CellField w(g);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto c = [&](int a, int b) { return wc[std::size_t(b) * (nx + 1) + a]; };
      w(i, j) = 0.25 * (c(i, j) + c(i + 1, j) + c(i, j + 1) + c(i + 1, j + 1));
    }
  return w;
}

void write_vtr(const std::filesystem::path& file, const Grid& g, const FlowFields& f, double time,
               const std::string& code_version) {
  const int nx = g.nx(), ny = g.ny();
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n<!-- bouncekit " << code_version << ", " << to_string(g.geometry())
    << " grid, axes " << g.name1() << "," << g.name2() << ", t = " << time << " -->\n"
    << "<VTKFile type=\"RectilinearGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <RectilinearGrid WholeExtent=\"0 " << nx << " 0 " << ny << " 0 0\">\n"
    << "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
    << time << "</DataArray>\n    </FieldData>\n"
    << "    <Piece Extent=\"0 " << nx << " 0 " << ny << " 0 0\">\n"
    << "      <CellData Scalars=\"p\" Vectors=\"velocity\">\n";
  const std::size_t n = std::size_t(nx) * ny;
  if (f.p) array(o, "p", 1, f.p->data());
  if (f.u && f.v) {
    std::vector<double> vel(3 * n, 0.0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t k = std::size_t(j) * nx + i;
        vel[3 * k] = 0.5 * ((*f.u)(i, j) + (*f.u)(i + 1, j));
        vel[3 * k + 1] = 0.5 * ((*f.v)(i, j) + (*f.v)(i, j + 1));
      }
    array(o, "velocity", 3, vel);
    array(o, "vorticity", 1, vorticity(g, *f.u, *f.v).data());
  }
  for (const auto& [name, field] : f.extra) {
    if (!field || field->data().size() != n) throw NumericalError("write_vtr: field '" + name + "' has the wrong size");
    array(o, name, 1, field->data());
  }
  o << "      </CellData>\n      <Coordinates>\n";
  array(o, g.name1(), 1, g.x().face);
  array(o, g.name2(), 1, g.y().face);
  array(o, "third", 1, {0.0});
  o << "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n</VTKFile>\n";
  write_file_atomic(file, o.str());
}

VtkSeries::VtkSeries(std::filesystem::path dir, std::string stem) : dir_(std::move(dir)), stem_(std::move(stem)) {
  ensure_directory(dir_);
}

std::filesystem::path VtkSeries::write(const Grid& g, const FlowFields& f, double time,
                                       const std::string& code_version) {
  char name[64];
  std::snprintf(name, sizeof name, "_%06zu.vtr", frames_.size() + 1);
  const std::string file = stem_ + name;
  write_vtr(dir_ / file, g, f, time, code_version);
  frames_.emplace_back(time, file);
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [t, fname] : frames_)
    o << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << fname << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(dir_ / (stem_ + ".pvd"), o.str());
  return dir_ / file;
}

}  // namespace bouncekit::cfd
