#pragma once
// The code version (git describe at build time) and the versions of the
// libraries linked in; every output records them.
#include <string>
#include <utility>
#include <vector>

namespace bouncekit {

const char* version_string();  // defined in the generated bouncekit_version.cpp

// (name, version) for each dependency, as compiled against.
std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace bouncekit
