#pragma once
// Running a campaign's tasks (campaign.hpp). A task's folder holds
//   lock           flock'ed while a process runs the task (released by the kernel if it dies)
//   inputs.json    what the task runs and its inputs hash, written when it starts
//   summary.json   status (completed | failed), the inputs hash, the results or the failure, written last
//   results.csv    reduced: one row per grid point, the axes then the results (%.17g)
//   case.toml, run/   cfd: the derived case and its `bouncekit cfd` outputs (checkpoints, timeseries, summary)
// Every file through a temporary name and a rename. A task completed with the
// same inputs hash is skipped; a CFD task killed after a checkpoint resumes from it.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bouncekit/campaign/campaign.hpp"

namespace bouncekit::campaign {

enum class TaskStatus { completed, skipped, busy, failed };

struct TaskOutcome {
  TaskStatus status = TaskStatus::failed;
  std::string message;
  double seconds = 0;
};

// The result columns after the axes: per grid point (reduced), per task (cfd).
const std::vector<std::string>& result_columns(Kind kind);

// Runs task `task` here (reduced: on `jobs` threads). A numerical failure
// is recorded in summary.json and returned as failed; bad input and output
// errors are thrown.
TaskOutcome run_task(const Campaign& c, std::size_t task, int jobs, bool quiet);

// True when the task's summary.json says completed with the current inputs hash.
bool task_done(const Campaign& c, std::size_t task, nlohmann::json* summary = nullptr);

struct RunTotals {
  std::size_t completed = 0, skipped = 0, busy = 0, failed = 0;
  std::vector<std::string> failures;  // "task N: message"
};

// Every task on this machine, `jobs` at a time: reduced tasks on one thread
// each; cfd tasks as `exe campaign run FILE --task K` child processes, each
// logging to its folder's log.txt.
RunTotals run_all(const Campaign& c, int jobs, const std::filesystem::path& exe, bool quiet = false);

}  // namespace bouncekit::campaign
