#include "bouncekit/cfd/cfd.hpp"

namespace bouncekit::cfd {

bool available() { return false; }

std::string status() {
  return "the CFD solver (DLM/SIMPLE, paper §2-3) is not implemented yet; it is the next issue (CFD core)";
}

}  // namespace bouncekit::cfd
