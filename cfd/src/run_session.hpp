#pragma once
// One invocation of `bouncekit cfd` (run_case, run.hpp): the solver, its state
// and every output, with the run's loop one step per function,
//   choose_dt -> advance -> record -> write_outputs -> observe   (run_step.cpp)
// and around it the checkpoint (run_restart.cpp: save, resume, branch) and
// the outputs (run_outputs.cpp: time series, contacts, frames, summary.json).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bouncekit/cfd/moving_frame.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/cfd/simple.hpp"
#include "bouncekit/cfd/state.hpp"
#include "bouncekit/cfd/vtk.hpp"
#include "bouncekit/checkpoint.hpp"
#include "bouncekit/progress.hpp"

namespace bouncekit::cfd::detail {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The most numbers the in-memory time series may hold (1.6 GB).
inline constexpr double kMaxSeriesValues = 2e8;

// Accumulated over the whole run (kept in the checkpoint, so a resumed run's summary covers it all).
struct Totals {
  long outer = 0, unconverged = 0;
  long sweeps = 0;  // ADI sweeps of the momentum predictor, u and v
  double max_continuity = 0, continuity = 0, rate = 0, last_dt = 0;
  double outer_change = 0;  // the last outer iteration's velocity change / U_ref
  double s_momentum = 0, s_pressure = 0, s_rigidity = 0, s_mix = 0, s_io = 0, s_step = 0;
  bool converged = false;
  // Over every step so far: the smallest gap and the largest particle speed
  // (whether a run may branch with another h_min, RunOptions::branch_from).
  double min_gap = std::numeric_limits<double>::infinity(), max_speed = 0;
};

class RunSession {
 public:
  RunSession(const CfdCase& c, const RunOptions& opt);
  RunResult run();

 private:
  // run.cpp: the time series' columns and its bound, the outputs' header lines.
  void add_series_columns();
  void check_series_bound();
  void make_comments();
  // run_restart.cpp
  void restore(const Checkpoint& k, const std::filesystem::path& file);
  void resume();
  void branch();
  void save_checkpoint();
  // run_step.cpp
  bool done() const;
  double choose_dt(double& dt_free);
  StepReport advance(double& dt, double dt_free);
  void record(const StepReport& sr, double dt, double seconds);
  void write_outputs();
  void observe();
  void start_progress();
  // run_outputs.cpp
  void write_frame();
  void write_series();
  void write_summary(const std::string& status, const std::string& message);
  void plot() const;

  const CfdCase& c_;
  const RunOptions& opt_;
  const Clock::time_point t_run_;
  const std::filesystem::path ckpt_file_;
  const Grid& g_;
  SimpleSolver solver_;
  FlowState s_;
  MovingFrame frame_;
  TimeSeries ts_;
  const bool collisions_;
  const std::size_t np_;
  std::uintmax_t ckpt_bytes_ = 0;
  VtkSeries vtk_;
  Totals tot_;
  std::vector<double> step_seconds_;  // this invocation's steps, for the median cost per step
  long resumed_from_ = -1, last_ckpt_ = -1;
  std::string branched_;  // the parent of a branch, for the outputs
  std::vector<std::string> comments_;
  double h_ = 0, u_bc_ = 0, dt_nominal_ = 0;
  bool stopped_ = false;  // by opt.stop_after
  // The progress line.
  std::unique_ptr<Progress> progress_;
  bool by_steps_ = false;
  double rate0_ = 0;
  std::size_t shown_ = 0;
  std::vector<double> last_row_;  // the last step's row, recorded at the end if the interval missed it
};

}  // namespace bouncekit::cfd::detail
