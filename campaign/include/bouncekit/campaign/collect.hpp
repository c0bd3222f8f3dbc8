#pragma once
// `campaign collect`, `campaign plan`'s estimates and `campaign slurm`'s job
// script (campaign.hpp).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "bouncekit/campaign/campaign.hpp"

namespace bouncekit::campaign {

struct Missing {
  std::size_t task;
  std::string reason;  // not started | no summary (running, or killed) | failed: ... | inputs changed since it ran
};

struct Collected {
  std::filesystem::path csv, figure;  // figure: the PNG, empty when not made
  std::string figure_note;            // why not, when not made
  std::size_t finished = 0, rows = 0;
  std::vector<Missing> missing;
};

// One CSV of every finished task (reduced: one row per grid point; cfd: one
// per task), the axes then the results, and a figure of y against x per value
// of a series ([collect], or St_impact, eps and the first other axis). Throws
// InputError, listing what is missing, when no task has finished.
Collected collect(const Campaign& c);

// "3,7-9,12": tasks for sbatch --array.
std::string array_list(const std::vector<std::size_t>& tasks);

struct Estimate {
  double seconds = 0;    // one core
  double memory_mb = 0;  // peak resident
};
struct Estimates {
  std::vector<Estimate> tasks;
  std::string basis;  // how they were made
};

// From a short pilot, made in a scratch folder outside the campaign's: reduced,
// up to 32 grid points run on one core; cfd, a few steps of task 0's case,
// scaled by each task's cells and steps.
Estimates estimate(const Campaign& c);

struct SlurmOptions {
  std::string partition, time, mem;  // empty: none, or from the estimates
  int max_running = 0;               // %N throttle of the array; 0: none
  int cpus = 1;                      // per array element (the reduced tasks' threads)
};

// Writes out/slurm/<name>.sbatch: a job array over the tasks, one per element,
// each `exe campaign run FILE --task $SLURM_ARRAY_TASK_ID`. Returns its path.
std::filesystem::path write_slurm_script(const Campaign& c, const SlurmOptions& o, const Estimates& e,
                                         const std::filesystem::path& exe);

}  // namespace bouncekit::campaign
