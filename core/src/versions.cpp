#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <gsl/gsl_version.h>
#include <nlohmann/json.hpp>
#include <sundials/sundials_config.h>
#include <toml++/toml.h>

#include <string>

#include "bouncekit/version.hpp"

namespace bouncekit {

std::vector<std::pair<std::string, std::string>> library_versions() {
  auto v3 = [](int a, int b, int c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  return {
      {"compiler", std::string("g++ ") + __VERSION__},
      {"SUNDIALS", SUNDIALS_VERSION},
      {"GSL", GSL_VERSION},
      {"Eigen", v3(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"Boost", v3(BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100)},
      {"toml++", v3(TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH)},
      {"CLI11", CLI11_VERSION},
      {"nlohmann_json",
       v3(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
  };
}

}  // namespace bouncekit
