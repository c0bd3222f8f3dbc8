#pragma once
// The p' backends of pressure.cpp that live in their own files (internal to cfd/).
#include <memory>

#include "bouncekit/cfd/pressure.hpp"

namespace bouncekit::cfd::detail {

// Separation of variables (pressure_separable.cpp): exact, for any grid whose
// p' coefficients are separable (InputError from factor() otherwise).
std::unique_ptr<PressureSolver> make_separable_solver();

// The shorter axis' length up to which the dense-eigenvector transform is
// used by "auto" on a grid with no uniform axis. An estimate, not a
// measurement: the two dense products cost 4 n_a flops a cell, against ~540
// instructions a cell for an LDLT solve on the §5.1 grid (callgrind,
// docs/performance.md), so the break-even is near n_a = 128; half of it
// leaves room for the cache misses of the larger products.
constexpr int kDenseSeparableMax = 64;

// Whether "auto" takes the separable backend on this grid: a uniform axis
// (the DCT), or a short one (dense, up to kDenseSeparableMax cells).
bool separable_is_cheaper(const Grid& g, const PoissonCoefficients& c);

}  // namespace bouncekit::cfd::detail
