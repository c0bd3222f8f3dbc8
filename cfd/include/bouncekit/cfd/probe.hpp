#pragma once
// Point values of the velocity between grid locations: bilinear through the
// u-nodes (x-faces x cell-centre rows) or v-nodes (cell-centre columns x
// y-faces), with the wall values of the boundary conditions as the nodes on
// the walls. Second order, like the scheme.
#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"

namespace bouncekit::cfd {

double probe_u(const Grid& g, const Boundary& bc, const XFaceField& u, double x, double y);  // InputError outside
double probe_v(const Grid& g, const Boundary& bc, const YFaceField& v, double x, double y);

}  // namespace bouncekit::cfd
