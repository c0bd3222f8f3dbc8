// A roughness sweep of one parameter set from one approach (bounce_sweep.hpp).
#include "bounce_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/cfd/run.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/sphere_wall.hpp"
#include "case_text.hpp"
#include "run_once.hpp"

namespace bouncekit::verify {

namespace fs = std::filesystem;

// The reduced model's e_dt(1 ms), released from rest as the CFD's sphere.
double SetRuns::eps_model(double h_min) const {
  reduced::DimensionalCase c;
  c.rho_p = set.rho_p;
  c.rho_f = kBounceRhoF;
  c.mu = set.mu;
  c.d = kBounceD;
  c.g = kBounceG;
  c.h0 = 0.6 - 0.5 * kBounceD;
  c.h_min = h_min;
  c.e_dc = kBounceEdc;
  return reduced::simulate(c.nondimensional()).bounces.at(0).e_camera;
}

namespace {

constexpr double kBranchGap = 0.025;  // cm: > 77 um + 4 dt V + 4 windows (run.cpp) at dt 1e-4, V 30 cm/s

// The quick grid: cells 2x on both axes' segments (same lengths to 0.5%), dt 2x.
void set_quick_grid(CaseVariant& v) {
  const double z[][3] = {{0.2319, 45, 1.08}, {0.5931, 32, 0}, {3.175, 31, 1.1}};
  const double r[][3] = {{0.2266, 30, 1.08}, {0.07343, 4, 0}, {1.7, 25, 1.1}};
  for (int axis = 0; axis < 2; ++axis)
    for (int k = 0; k < 3; ++k) {
      const double* seg = axis == 0 ? z[k] : r[k];
      const std::string pre = std::string("grid.") + (axis == 0 ? "z" : "r") + ".segments[" + std::to_string(k) + "].";
      v.set(pre + "length", seg[0]).set(pre + "cells", int(seg[1]));
      if (seg[2] > 0) v.set(pre + "ratio", seg[2]);
    }
  v.set("time.dt", 1e-4);
}

cfd::CfdCase load_variant(const ParameterSet& p, double h_min, bool full, const fs::path& dir, double cutoff = 0,
                          bool free_jump = false) {
  CaseVariant v;
  if (!full) set_quick_grid(v);
  v.set("particle[0].density", as_written(p.rho_p, 8));
  v.set("fluid.viscosity", as_written(p.mu, 8));
  v.set("collision.h_min", as_written(h_min, 8));
  if (cutoff > 0) v.add("collision.lubrication_cutoff", as_written(cutoff, 8));
  if (free_jump) v.add("collision.jump", "free");
  v.t_end = 0.06;  // a bound: the runs stop 1.5 ms after their contact
  return v.load(fs::path(BOUNCEKIT_CASES_DIR) / "bounce-roughness.toml", dir);
}

// What a branch needs of its approach.
struct Approach {
  fs::path checkpoint;
  double seconds = 0, t_branch = 0;
};

// A failure names the set and the run (the solver's message says the step and time).
void run_named(const cfd::CfdCase& c, const cfd::RunOptions& o, const std::string& what) {
  try {
    cfd::run_case(c, o);
  } catch (const NumericalError& e) {
    throw NumericalError("bounce set " + what + " (" + o.out.string() + "): " + e.what());
  }
}

// The approach, stopped before any h_min's reach; its checkpoint is the branch point.
Approach run_approach(const ParameterSet& p, bool full, const fs::path& adir) {
  cfd::CfdCase a = load_variant(p, p.h_min.front(), full, adir);
  a.every_checkpoint = 1'000'000'000;  // written once, at the end
  cfd::RunOptions ao;
  ao.out = adir / "run";
  ao.quiet = true;
  ao.stop_after = [](const cfd::StepView& v) { return v.particles.at(0).gap < kBranchGap; };
  fs::remove_all(ao.out);
  const auto t0 = std::chrono::steady_clock::now();
  run_named(a, ao, p.tag + ", the approach");
  Approach r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.checkpoint = ao.out / "checkpoint.bkc";
  r.t_branch = read_csv_columns(ao.out / "timeseries.csv").at("t").back();
  return r;
}

// One h_min (with the film below `cutoff` if > 0) from the approach's checkpoint, to 1.5 ms after the contact.
BranchRun run_branch(const ParameterSet& p, bool full, const Approach& a, double h, double cutoff, bool free_jump,
                     const fs::path& dir) {
  const cfd::CfdCase c = load_variant(p, h, full, dir, cutoff, free_jump);
  cfd::RunOptions o;
  o.out = dir / "run";
  o.quiet = true;
  o.branch_from = a.checkpoint;
  double t_contact = NAN;
  o.stop_after = [&](const cfd::StepView& v) {
    if (std::isnan(t_contact) && v.particles.at(0).gap <= h * (1 + 2 * c.simple.collision.catch_fraction))
      t_contact = v.state.t;
    return v.state.t >= t_contact + 1.5e-3;
  };
  fs::remove_all(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  run_named(c, o, p.tag + ", h_min " + fmt_g(h));
  BranchRun b;
  b.h_min = h;
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto ts = read_csv_columns(o.out / "timeseries.csv");
  b.t = ts.at("t");
  b.v = ts.at("p1_u");
  const FirstContact fc = read_first_contact(o.out);
  b.contacts = fc.count;
  b.t_c = fc.t_start;
  b.gap_c = fc.gap;
  b.v_c = fc.approach_speed();
  if (b.contacts > 0) b.eps_1ms = interpolate_linear(b.t, b.v, b.t_c + 1e-3) / b.v_c;
  return b;
}

RunOnce<Approach> approaches;
RunOnce<BranchRun> branches;

}  // namespace

SetRuns run_bounce_set(const ParameterSet& p, bool full, const fs::path& base) {
  SetRuns s;
  s.set = p;
  // The same physics under the same output root is the same run, whichever
  // check asks (the roughness sweep's and the Stokes sweep's St 58 and 301).
  char key[160];
  std::snprintf(key, sizeof key, "rho_p %.17g mu %.17g full %d root ", p.rho_p, p.mu, int(full));
  const std::string set_key = key + base.parent_path().parent_path().string();
  bool ran = false;
  const Approach a = approaches.get(set_key, [&] { return run_approach(p, full, base / "approach"); }, &ran);
  s.approach_seconds = ran ? a.seconds : 0;
  s.approach_shared = !ran;
  s.t_branch = a.t_branch;
  s.lub_cutoff = p.lub_cells * bounce_wall_cell(full);
  struct Todo {
    double h, cutoff;
    bool free_jump;
  };
  std::vector<Todo> todo;
  for (double h : p.h_min) todo.push_back({h, 0.0, false});
  for (double h : p.lub_h_min) todo.push_back({h, s.lub_cutoff, false});
  for (double h : p.free_h_min) todo.push_back({h, 0.0, true});
  for (const Todo& d : todo) {
    char tag[48];
    std::snprintf(tag, sizeof tag, "h_min_%.3gum%s", d.h * 1e4,
                  d.cutoff > 0 ? "_lubricated" : d.free_jump ? "_free_jump" : "");
    std::snprintf(key, sizeof key, " h_min %.17g cutoff %.17g free %d", d.h, d.cutoff, int(d.free_jump));
    BranchRun b = branches.get(
        set_key + key, [&] { return run_branch(p, full, a, d.h, d.cutoff, d.free_jump, base / tag); }, &ran);
    b.shared = !ran;
    if (s.runs.empty()) {  // the approach is the same in every branch
      for (std::size_t k = 0; k < b.t.size() && !(b.t[k] > b.t_c); ++k) s.v_max = std::max(s.v_max, -b.v[k]);
    }
    (d.cutoff > 0 ? s.lub_runs : d.free_jump ? s.free_runs : s.runs).push_back(std::move(b));
  }
  s.re = kBounceRhoF * s.v_max * kBounceD / p.mu;
  s.st = p.rho_p * s.v_max * kBounceD / (9 * p.mu);
  s.st_star = (p.rho_p + kLegendreCm * kBounceRhoF) * s.v_max * kBounceD / (9 * p.mu);
  return s;
}

const BranchRun& SetRuns::at(double h_min) const {
  for (const BranchRun& b : runs)
    if (b.h_min == h_min) return b;
  throw std::logic_error("bounce set " + set.tag + ": no run at h_min " + fmt_g(h_min));
}

double SetRuns::worst_catch() const {
  double w = 0;
  for (const Branches& l : all_branches())
    for (const BranchRun& b : *l.runs)
      if (b.contacts > 0) w = std::max(w, std::abs(b.gap_c - b.h_min) / b.h_min);
  return w;
}

std::size_t SetRuns::missing() const {
  std::size_t n = 0;
  for (const Branches& l : all_branches())
    for (const BranchRun& b : *l.runs) n += b.contacts == 0;
  return n;
}

std::string SetRuns::timings() const {
  char buf[200];
  // A run another check of this process did (RunOnce) is not timed again here.
  auto seconds = [&](bool shared, double s) { return shared ? std::string("shared") : fmt_g(s, 3) + " s"; };
  std::snprintf(buf, sizeof buf, " %s: approach %s, branches at t = %.4f s,", set.tag.c_str(),
                seconds(approach_shared, approach_seconds).c_str(), t_branch);
  std::string out = buf;
  for (const Branches& l : all_branches())
    for (const BranchRun& b : *l.runs) {
      std::snprintf(buf, sizeof buf, " %.3g um%s %s;", b.h_min * 1e4, l.label, seconds(b.shared, b.seconds).c_str());
      out += buf;
    }
  return out;
}

void add_contact_items(const std::vector<SetRuns>& sets, CheckResult& res) {
  double worst_catch = 0;
  std::size_t missing = 0;
  for (const SetRuns& s : sets) {
    res.summary += s.timings();
    worst_catch = std::max(worst_catch, s.worst_catch());
    missing += s.missing();
  }
  res.items.push_back({.name = "runs without a contact",
                       .kind = Kind::invariant,
                       .measured = double(missing),
                       .expected = 0,
                       .compare = Compare::below,
                       .source = "every run bounces"});
  res.items.push_back({.name = "worst |gap when caught - h_min| / h_min",
                       .kind = Kind::invariant,
                       .measured = worst_catch,
                       .expected = 0.01,
                       .compare = Compare::below,
                       .source = "the catch window: within 1% of h_min (issue 4)"});
}

const char* bounce_film_note() {
  return "The film below a wall cell (3 um --full, 6 um quick) is not resolved. It is not the drained first cell "
         "layer (cfd particles.cpp) that keeps eps high: forcing it ([collision] drain_wall_layer = false) moved "
         "eps(1 ms) at St 58, 0.302 um from 0.825 to 0.826 on the --full grid (measured; 0.824 with SIMPLEC and the "
         "viscous pressure term). eps stays well above the paper's 0.5 there and Legendre's correlation at small St.";
}

double bounce_wall_cell(bool full) { return full ? 3e-4 : 6e-4; }

const char* bounce_grid_text(bool full) {
  return full ? "0.0003 x 0.001 cm at the contact, d/h 32 around the path, dt 5e-5 (the case file)"
              : "0.0006 x 0.002 cm at the contact, d/h 16 around the path, dt 1e-4";
}

}  // namespace bouncekit::verify
