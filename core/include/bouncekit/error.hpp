#pragma once
// The three ways a run can fail, each with its own exit status (see app/main.cpp).
#include <stdexcept>
#include <string>

namespace bouncekit {

// Bad input: a flag, a value out of range, a missing or malformed file. Exit status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Numerical trouble: NaN, divergence, a solver failure. The message says where and when. Exit 3.
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The file system refused: cannot create, write or rename an output. Exit 4.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace bouncekit
