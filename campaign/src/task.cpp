// Running one campaign task, and all of them (run.hpp).
#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <optional>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/campaign/run.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/progress.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/version.hpp"
#include "campaign_internal.hpp"

extern char** environ;

namespace bouncekit::campaign {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// An exclusive, non-blocking flock on a file in the task's folder, held for
// this object's life. The kernel drops it when the process ends, however.
class TaskLock {
 public:
  explicit TaskLock(const fs::path& file) {
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw IoError(file.string() + ": cannot open the task's lock file");
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~TaskLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  TaskLock(const TaskLock&) = delete;
  TaskLock& operator=(const TaskLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

json task_header(const Campaign& c, std::size_t task, const std::string& hash) {
  const auto [first, last] = c.task_points(task);
  json j;
  j["code_version"] = version_string();
  j["campaign"] = c.file.string();
  j["kind"] = c.kind == Kind::cfd ? "cfd" : "reduced";
  j["task"] = task;
  j["tasks"] = c.tasks;
  j["inputs_hash"] = hash;
  j["points"] = {first, last};
  if (c.kind == Kind::cfd) {
    json axes;
    const auto pt = c.point(task);
    for (std::size_t i = 0; i < c.axes.size(); ++i)
      axes[c.axes[i].name] = pt[i].is_text ? json(pt[i].text) : json(pt[i].number);
    j["axes"] = axes;
  }
  return j;
}

// Reduced: the task's grid points, one row each: the axes, then the first bounce.
std::size_t run_reduced(const Campaign& c, std::size_t task, int jobs, const fs::path& dir) {
  const auto [first, last] = c.task_points(task);
  std::vector<reduced::SphereWallParams> params;
  std::vector<std::vector<Value>> points;
  for (std::size_t k = first; k < last; ++k) {
    points.push_back(c.point(k));
    params.push_back(c.reduced_params(points.back()));
  }
  const auto rows = reduced::run_points(params, jobs);
  AtomicFile f(dir / "results.csv");
  auto& o = f.stream();
  o << "# bouncekit " << version_string() << " campaign " << c.file.string() << ", task " << task << ": grid points "
    << first << " to " << last << " of " << c.points << "; the reduced model (eq 5.5), first bounce\n";
  o << "point";
  for (const Axis& a : c.axes) o << ',' << a.name;
  for (const auto& r : result_columns(Kind::reduced)) o << ',' << r;
  o << '\n';
  for (std::size_t i = 0; i < rows.size(); ++i) {
    o << first + i;
    for (const Value& v : points[i]) o << ',' << v.str();
    for (double x : detail::reduced_results(rows[i])) o << ',' << exact_g(x);
    o << '\n';
  }
  f.commit();
  return rows.size();
}

// CFD: the derived case, run to its end or resumed from its last checkpoint.
json run_cfd(const Campaign& c, std::size_t task, bool quiet, const fs::path& dir) {
  write_file_atomic(dir / "case.toml", c.cfd_case_text(task));
  const cfd::CfdCase cs = cfd::load_case(dir / "case.toml");
  cfd::RunOptions opt;
  opt.out = dir / "run";
  opt.resume = fs::exists(opt.out / "checkpoint.bkc");
  opt.quiet = quiet;
  if (!quiet) std::cerr << "campaign: task " << task << (opt.resume ? ": resuming from its checkpoint\n" : ": starting\n");
  (void)cfd::run_case(cs, opt);
  return detail::cfd_results(cs, opt.out);
}

}  // namespace

bool task_done(const Campaign& c, std::size_t task, json* summary) {
  const fs::path file = c.task_dir(task) / "summary.json";
  if (!fs::exists(file)) return false;
  json j;
  try {
    j = json::parse(std::ifstream(file));
  } catch (const json::exception&) {
    return false;  // unreadable: not a finished task (it is rewritten when run)
  }
  if (summary) *summary = j;
  return j.value("status", "") == "completed" && j.value("inputs_hash", "") == c.inputs_hash(task);
}

TaskOutcome run_task(const Campaign& c, std::size_t task, int jobs, bool quiet) {
  const auto t0 = Clock::now();
  const fs::path dir = c.task_dir(task);
  ensure_directory(dir);
  TaskLock lock(dir / "lock");
  if (!lock.held()) return {TaskStatus::busy, "another process holds its lock (running it)", 0};
  if (task_done(c, task)) return {TaskStatus::skipped, "completed earlier with the same inputs", 0};
  const std::string hash = c.inputs_hash(task);
  // Outputs of other inputs (the campaign file changed): not resumed, not kept.
  if (fs::exists(dir / "inputs.json")) {
    json old;
    try {
      old = json::parse(std::ifstream(dir / "inputs.json"));
    } catch (const json::exception&) {
    }
    if (old.value("inputs_hash", "") != hash) {
      std::error_code ec;
      for (const char* stale : {"run", "results.csv", "summary.json", "case.toml"}) fs::remove_all(dir / stale, ec);
    }
  }
  json summary = task_header(c, task, hash);
  write_file_atomic(dir / "inputs.json", summary.dump(2) + "\n");
  try {
    if (c.kind == Kind::reduced) summary["rows"] = run_reduced(c, task, jobs, dir);
    else summary["results"] = run_cfd(c, task, quiet, dir);
  } catch (const NumericalError& e) {
    summary["status"] = "failed";
    summary["message"] = e.what();
    summary["seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
    write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
    return {TaskStatus::failed, e.what(), summary["seconds"].get<double>()};
  }
  summary["status"] = "completed";
  summary["seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
  write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  return {TaskStatus::completed, "", summary["seconds"].get<double>()};
}

namespace {

void count(RunTotals& t, std::size_t task, const TaskOutcome& o) {
  switch (o.status) {
    case TaskStatus::completed: ++t.completed; break;
    case TaskStatus::skipped: ++t.skipped; break;
    case TaskStatus::busy: ++t.busy; break;
    case TaskStatus::failed:
      ++t.failed;
      t.failures.push_back("task " + std::to_string(task) + ": " + o.message);
      break;
  }
}

// `exe campaign run FILE --task K --quiet`, its output appended to the task's log.txt.
pid_t spawn_task(const Campaign& c, std::size_t task, const fs::path& exe) {
  const fs::path dir = c.task_dir(task);
  ensure_directory(dir);
  const std::string log = (dir / "log.txt").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  const std::string exe_s = exe.string(), file = fs::absolute(c.file).string(), k = std::to_string(task);
  std::vector<std::string> args{exe_s, "campaign", "run", file, "--task", k, "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe_s.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw IoError("cannot start " + exe_s + " for task " + k + ": " + std::strerror(rc));
  return pid;
}

RunTotals run_cfd_tasks(const Campaign& c, int jobs, const fs::path& exe, bool quiet) {
  RunTotals t;
  std::optional<Progress> progress;
  if (!quiet) progress.emplace("campaign " + c.name, c.tasks);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, finished = 0;
  auto reap = [&] {
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid <= 0) throw IoError("campaign: waiting for the task processes failed");
    const std::size_t task = running.at(pid);
    running.erase(pid);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    json s;
    if (task_done(c, task, &s)) count(t, task, {TaskStatus::completed, "", 0});
    else if (code == 0) count(t, task, {TaskStatus::busy, "", 0});  // its lock was held elsewhere
    else count(t, task, {TaskStatus::failed, "exit status " + std::to_string(code) + " (" +
                                                 s.value("message", "see " + (c.task_dir(task) / "log.txt").string()) + ")", 0});
    ++finished;
    if (progress) progress->update(finished);
  };
  while (next < c.tasks || !running.empty()) {
    if (next < c.tasks && int(running.size()) < jobs) {
      if (task_done(c, next)) {
        count(t, next, {TaskStatus::skipped, "", 0});
        ++finished;
        if (progress) progress->update(finished);
      } else {
        running[spawn_task(c, next, exe)] = next;
      }
      ++next;
      continue;
    }
    reap();
  }
  if (progress) progress->finish();
  return t;
}

// Reduced tasks `jobs` at a time, each on one thread: no task waits at its end
// for its slowest run (with the runs of one task on two threads that wait cost
// 8% of a 10^5-run campaign in 1000 tasks).
RunTotals run_reduced_tasks(const Campaign& c, int jobs, bool quiet) {
  RunTotals t;
  std::optional<Progress> progress;
  if (!quiet) progress.emplace("campaign " + c.name, c.points);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::size_t runs = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < c.tasks;) {
      try {
        const TaskOutcome o = run_task(c, k, 1, true);
        std::lock_guard lock(mutex);
        count(t, k, o);
        const auto [first, last] = c.task_points(k);
        runs += last - first;
        if (progress) progress->update(runs);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = c.tasks;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int i = 1; i < std::min<int>(jobs, int(c.tasks)); ++i) pool.emplace_back(worker);
    worker();
  }
  if (failure) std::rethrow_exception(failure);
  if (progress) progress->finish();
  return t;
}

}  // namespace

RunTotals run_all(const Campaign& c, int jobs, const fs::path& exe, bool quiet) {
  return c.kind == Kind::cfd ? run_cfd_tasks(c, jobs, exe, quiet) : run_reduced_tasks(c, jobs, quiet);
}

}  // namespace bouncekit::campaign
