#pragma once
// A campaign: many runs of the reduced model (eq 5.5) or of a CFD case file,
// described in one TOML file, split into tasks that run on this machine or as
// a Slurm job array, each into its own folder, resumable and collected into
// one CSV. Docs: docs/campaign.md.
//
//   [campaign]
//   kind = "reduced"            # or "cfd"
//   out = "runs/e-vs-St"        # output folder, relative to this file's folder
//   combine = "cross"           # every combination of the axes (the last fastest), or "zip" (element by element)
//   runs_per_task = 10000       # reduced: a task is this many grid points (a shard of the grid)
//   case = "bounce.toml"        # cfd: the base case file (relative to this file); one task per grid point
//   checkpoint = 200            # cfd: steps between each task's checkpoints (a killed task resumes from the last)
//   [reduced]                   # reduced: the other parameters, as `bouncekit reduced`
//   rho_ratio = 8.342
//   edc = 0.97
//   [axes]                      # name = values: a list, "lo:hi:Nlog" / "lo:hi:Nlin", or one number
//   St = "10:1000:20log"        # reduced: St, rho_ratio, hmin, edc, h0, added_mass, bounces, rtol
//   hmin = [1e-5, 1e-4]
//   "collision.h_min" = [3e-5, 1e-4]   # cfd: a key of the case file; array elements by 1-based index, particle.1.density
//   [collect]                   # the figure of `campaign collect` (optional): y against x, one line per value of series
//   x = "St_impact"             # (default; St_impact is the impact Stokes number rho_p V_inf d/(9 mu))
//   y = "eps"                   # (default)
//   series = "hmin"             # (default: the first axis other than x with more than one value)
//
// Every task has an inputs hash: a task whose summary.json says completed with
// the same hash is skipped, so a campaign can be run again, extended, or
// resubmitted after a kill; a lock file keeps one process per task.
#include <cstddef>
#include <filesystem>
#include <string>
#include <toml++/toml.h>
#include <utility>
#include <vector>

#include "bouncekit/reduced/sphere_wall.hpp"

namespace bouncekit::campaign {

enum class Kind { reduced, cfd };

// More CFD tasks than this are refused: each is a run of minutes to hours.
inline constexpr std::size_t kMaxCfdTasks = 1'000'000;

// One value of an axis: a number, or a string (added_mass = ["fit", "exact"]).
struct Value {
  double number = 0;
  std::string text;
  bool is_text = false;
  std::string str() const;  // the text, or the number's shortest exact text
};

struct Axis {
  std::string name;
  std::vector<Value> values;
  std::string where;  // file:line:column of its key
};

struct Campaign {
  std::filesystem::path file, dir, out;  // the file (canonical), its folder, the output folder
  std::string name;                      // the file's stem
  Kind kind = Kind::reduced;
  bool zip = false;
  std::vector<Axis> axes;
  std::size_t points = 0, tasks = 0;
  // reduced
  reduced::SphereWallParams base;
  std::size_t runs_per_task = 10000;
  // cfd
  std::filesystem::path case_file;
  std::string case_where;  // the campaign's file:line:column of `case`
  toml::table case_table;
  long checkpoint_every = 200;
  // collect's figure
  std::string fig_x, fig_y, fig_series;

  std::vector<Value> point(std::size_t k) const;  // the axes' values at grid point k
  std::pair<std::size_t, std::size_t> task_points(std::size_t task) const;  // [first, last)
  std::filesystem::path task_dir(std::size_t task) const;
  reduced::SphereWallParams reduced_params(const std::vector<Value>& point) const;
  toml::table cfd_case(const std::vector<Value>& point) const;  // the base case with the point's keys set
  std::string cfd_case_body(std::size_t task) const;            // that case as TOML
  std::string cfd_case_text(std::size_t task) const;            // the same after a header naming its origin
  std::string inputs_hash(std::size_t task) const;
  void check_task(long long task) const;  // InputError unless 0 <= task < tasks
};

// Reads and checks the whole campaign before anything is written: unknown
// keys, empty axes, bad ranges, values each parameter refuses, a base case that
// fails validation (its message after the campaign's file:line), too many
// CFD tasks. Throws InputError.
Campaign load_campaign(const std::filesystem::path& file);

// The value at `path` ("collision.h_min", "particle.1.density") set in `table`:
// an existing key keeps its type (an integer stays an integer), a new key is
// added to an existing table. InputError naming `where` otherwise.
void set_case_key(toml::table& table, const std::string& path, const Value& v, const std::string& where);

}  // namespace bouncekit::campaign
