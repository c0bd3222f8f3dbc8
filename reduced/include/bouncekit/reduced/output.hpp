#pragma once
// Result records of the reduced model: JSON objects and CSV tables, with the
// code version and the case parameters in every file.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "bouncekit/reduced/sweep.hpp"

namespace bouncekit::reduced {

nlohmann::json number_or_null(double v);  // null where not finite (JSON has no NaN)
nlohmann::json to_json(const SphereWallParams& p);
nlohmann::json to_json(const Bounce& b);

// Nondimensional run: top-level keys of the first bounce plus a `bounces` array.
nlohmann::json result_json(const SphereWallParams& p, const SphereWallResult& r);
// Dimensional run: values in the case file's units, and the nondimensional record beside them.
nlohmann::json result_json(const DimensionalCase& c, const SphereWallParams& p, const SphereWallResult& r);

// Trajectory h(t), U(t), dU/dt(t); `scale_*` convert to the wanted units.
void write_trajectory_csv(const std::filesystem::path& file, const SphereWallResult& r, const std::string& header,
                          double scale_t = 1, double scale_h = 1, double scale_U = 1);

// One row per run; columns named in the header line, provenance in # lines.
void write_sweep_csv(const std::filesystem::path& file, const std::vector<SweepRow>& rows,
                     const SphereWallParams& base, const std::string& command_line);
const std::vector<std::string>& sweep_columns();
// One row's values in the order of sweep_columns() (rebound 0/1, steps as doubles).
std::vector<double> sweep_values(const SweepRow& r, const SphereWallParams& base);

// The records `bouncekit brenner|infer-roughness|ehd|reduced --uncertainty --json`
// print and the Python module returns (records.cpp): one function for both.
nlohmann::json brenner_json(double gap);
nlohmann::json roughness_json(const SphereWallParams& p, double eps_target, const RoughnessEstimate& r);
nlohmann::json band_json(const Band& b);
nlohmann::json uncertainty_json(const std::string& spec, std::uint64_t seed, const UncertaintyResult& u);
nlohmann::json ehd_json(const EhdParams& p, const EhdResult& r);

}  // namespace bouncekit::reduced
