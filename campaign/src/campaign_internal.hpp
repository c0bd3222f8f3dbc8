#pragma once
// Shared inside campaign/: the result columns of a task, as numbers.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/reduced/sweep.hpp"

namespace bouncekit::campaign::detail {

// A grid point's first bounce, in the order of result_columns(Kind::reduced).
std::vector<double> reduced_results(const reduced::SweepRow& r);

// A finished CFD run's results (result_columns(Kind::cfd)), from its
// summary.json (its first bounce); JSON null where a run has no particle or no bounce.
nlohmann::json cfd_results(const cfd::CfdCase& c, const std::filesystem::path& run);

}  // namespace bouncekit::campaign::detail
