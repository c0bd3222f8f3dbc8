#pragma once
// The particle-resolved CFD solver (finite-volume DLM with SIMPLE, paper §2-3).
// Not implemented yet: `bouncekit cfd` reports that and exits with status 1.
#include <string>

namespace bouncekit::cfd {

bool available();
std::string status();

}  // namespace bouncekit::cfd
