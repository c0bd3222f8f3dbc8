#pragma once
// Fields for ParaView: VTK XML RectilinearGrid files (.vtr), one per output
// time, and a .pvd collection that lists them with their times ("VTK File
// Formats", VTK User's Guide). The points are the grid's faces, the data
// live on the cells: p and phi as they are, the face velocities averaged to
// the centres, and the vorticity dv/dx1 - du/dx2 (the azimuthal vorticity in
// axisymmetric runs) from the face velocities at the corners, averaged to the centres.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bouncekit/cfd/grid.hpp"

namespace bouncekit::cfd {

struct FlowFields {
  const XFaceField* u = nullptr;  // axis-1 velocity on x-faces
  const YFaceField* v = nullptr;  // axis-2 velocity on y-faces
  const CellField* p = nullptr;
  std::vector<std::pair<std::string, const CellField*>> extra;  // e.g. {"phi", &phi}
};

// Cell-centred vorticity dv/dx1 - du/dx2 (exposed for tests and diagnostics).
CellField vorticity(const Grid& g, const XFaceField& u, const YFaceField& v);

// Writes one .vtr file atomically.
void write_vtr(const std::filesystem::path& file, const Grid& g, const FlowFields& f, double time,
               const std::string& code_version);

// A time series: dir/stem_000001.vtr ... and dir/stem.pvd, rewritten
// (atomically) after every frame so it is always complete.
class VtkSeries {
 public:
  VtkSeries(std::filesystem::path dir, std::string stem);
  std::filesystem::path write(const Grid& g, const FlowFields& f, double time, const std::string& code_version);
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
  // On --resume: the frames written before the checkpoint (the next one is numbered after them).
  void restore(std::vector<std::pair<double, std::string>> frames) { frames_ = std::move(frames); }

 private:
  std::filesystem::path dir_;
  std::string stem_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace bouncekit::cfd
