#include "commands.hpp"

#include <malloc.h>

int main(int argc, char** argv) {
  // Keep freed large blocks in the heap. The CFD step allocates a few dozen
  // grid-sized fields per outer iteration; above glibc's default threshold
  // (128 kB, adapting up to 32 MB) each is a fresh mmap the kernel must fault
  // in and zero. Measured on the §5.1 grid (58,300 cells, bench-cfd): 1.03
  // -> 0.38 us per cell per outer iteration, system time 3.8 s -> 0.15 s.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return bouncekit::app::run(argc, argv);
}
