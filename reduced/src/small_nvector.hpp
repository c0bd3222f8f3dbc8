#pragma once
// SUNDIALS' serial N_Vector with its arithmetic replaced, for lengths up to
// kSmallVectorMax, by loops of fixed length that the compiler unrolls.
//
// Why: for the two-state sphere–wall model CVODE's own work per step is a few
// dozen vector operations of length 2. The serial implementation pays, for
// each, a loop set-up and a dispatch over its special cases (VSum, VDiff,
// VLin1, ...) that cost more than the arithmetic itself: 54% of the
// instructions of a sweep before this (callgrind, docs/performance.md).
// The vector stays a serial vector (its ID, content and array pointer), so
// SUNDIALS' dense matrix and linear solver accept it; clones inherit the ops.
#include <nvector/nvector_serial.h>

namespace bouncekit::reduced {

inline constexpr int kSmallVectorMax = 8;

// Installs the fixed-length operations on a serial vector of length <= kSmallVectorMax
// (returns false and leaves the vector unchanged otherwise). Call before CVodeInit.
bool use_small_vector_ops(N_Vector v);

}  // namespace bouncekit::reduced
