// A run's checkpoint (run_session.hpp): written every [output] checkpoint
// steps and at the end, read back by --resume (the same case) and by
// --branch-from (the same approach, other contact parameters). What a
// checkpoint must hold before any of it is read: run_checkpoint.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/version.hpp"
#include "run_session.hpp"

namespace bouncekit::cfd::detail {

namespace fs = std::filesystem;

namespace {

// A particle's dynamic state in a checkpoint.
constexpr std::size_t kParticleFields = kParticleCheckpointFields;
void pack(const ParticleState& p, double* a) {
  const double v[kParticleFields] = {p.c1, p.c2, p.angle, p.u1, p.u2, p.omega, p.f1, p.f2,
                                     p.torque, p.hold1, p.hold2, p.hold_torque, p.gap};
  std::copy(v, v + kParticleFields, a);
}
void unpack(const double* a, ParticleState& p) {
  double* v[kParticleFields] = {&p.c1, &p.c2, &p.angle, &p.u1, &p.u2, &p.omega, &p.f1, &p.f2,
                                &p.torque, &p.hold1, &p.hold2, &p.hold_torque, &p.gap};
  for (std::size_t n = 0; n < kParticleFields; ++n) *v[n] = a[n];
}

// The checkpoint entries of Totals: one table drives both save and restore
// (the file's entries are sorted by name, so its bytes do not depend on the
// order here). Optional: added after the first checkpoints were written; a
// file without it (an older bouncekit) keeps the default on restore.
struct TotalsEntry {
  const char* name;
  double Totals::*real = nullptr;
  long Totals::*integer = nullptr;
  bool optional = false;
};
constexpr TotalsEntry kTotalsEntries[] = {
    {"dt", &Totals::last_dt},
    {"outer_total", nullptr, &Totals::outer},
    {"unconverged_steps", nullptr, &Totals::unconverged},
    {"sweeps_total", nullptr, &Totals::sweeps, true},
    {"max_continuity", &Totals::max_continuity},
    {"continuity", &Totals::continuity},
    {"rate", &Totals::rate},
    {"seconds_momentum", &Totals::s_momentum},
    {"seconds_pressure", &Totals::s_pressure},
    {"seconds_rigidity", &Totals::s_rigidity},
    {"seconds_mix", &Totals::s_mix, nullptr, true},
    {"seconds_io", &Totals::s_io},
    {"seconds_step", &Totals::s_step},
    {"min_gap", &Totals::min_gap, nullptr, true},
    {"max_speed", &Totals::max_speed, nullptr, true},
};

void save_totals(const Totals& t, Checkpoint& k) {
  for (const TotalsEntry& e : kTotalsEntries) {
    if (e.real) k.set(e.name, t.*e.real);
    else k.set(e.name, std::int64_t(t.*e.integer));
  }
  k.set("converged", std::int64_t(t.converged));
}

void restore_totals(const Checkpoint& k, Totals& t) {
  for (const TotalsEntry& e : kTotalsEntries) {
    if (e.optional && !k.has(e.name)) continue;
    if (e.real) t.*e.real = k.real(e.name);
    else t.*e.integer = long(k.integer(e.name));
  }
  t.converged = k.integer("converged") != 0;
}

}  // namespace

// The state, totals and series of a checkpoint (of this run, or of the run branched from).
void RunSession::restore(const Checkpoint& k, const fs::path& file) {
  check_checkpoint(k, c_, ts_.columns().size(), file);
  const auto& u = k.array("u");
  const auto& v = k.array("v");
  const auto& p = k.array("p");
  if (u.size() != s_.u.data().size() || v.size() != s_.v.data().size() || p.size() != s_.p.data().size())
    throw InputError(file.string() + ": field sizes do not match the grid");
  s_.u.data() = u;
  s_.v.data() = v;
  s_.p.data() = p;
  s_.fx.data() = k.array("fx");
  s_.fy.data() = k.array("fy");
  if (np_ > 0) {
    const auto& a = k.array("particles");
    if (a.size() != np_ * kParticleFields) throw InputError(file.string() + ": particle state of the wrong size");
    std::vector<ParticleState> ps(solver_.particles().particles());
    for (std::size_t q = 0; q < np_; ++q) unpack(a.data() + q * kParticleFields, ps[q]);
    // Sub-grid lubrication's film gap (collision.hpp); without it restore_particles derives it.
    const std::vector<double> lub = k.has("lub_gaps") ? k.array("lub_gaps") : std::vector<double>(np_, 0.0);
    for (std::size_t q = 0; q < np_ && q < lub.size(); ++q) ps[q].lub_gap = lub[q];
    solver_.restore_particles(ps, collisions_ ? unpack_contacts(k.array("contacts")) : std::vector<Contact>{});
    if (c_.simple.film.model == FilmModel::ehd)
      solver_.restore_film_state(k.has("ehd_film") ? k.array("ehd_film") : std::vector<double>{});
  }
  if (frame_.enabled()) {
    const auto& a = k.array("frame");
    if (a.size() != 2) throw InputError(file.string() + ": no moving-frame state");
    frame_.restore(a[0], a[1]);
  }
  s_.t = k.real("t");
  s_.step = long(k.integer("step"));
  restore_totals(k, tot_);
  ts_.restore(k.array("timeseries"));
}

// --resume: this run's own checkpoint, its VTK frames included.
void RunSession::resume() {
  if (!fs::exists(ckpt_file_)) throw InputError(ckpt_file_.string() + ": no checkpoint to resume from");
  const Checkpoint k = Checkpoint::load(ckpt_file_, ckpt_bytes_);
  if (k.text("case_hash") != c_.physics_hash)
    throw InputError(ckpt_file_.string() + ": written for another case (physics hash " + k.text("case_hash") +
                     ", this case file " + c_.physics_hash + "); only t_end and max_steps may change on --resume");
  restore(k, ckpt_file_);
  const auto& ft = k.array("vtk_times");
  std::vector<std::pair<double, std::string>> frames;
  std::istringstream names(k.text("vtk_files"));
  std::string name;
  for (double t : ft) {
    std::getline(names, name);
    frames.emplace_back(t, name);
  }
  vtk_.restore(std::move(frames));
  resumed_from_ = s_.step;
}

// A branch: the parent's approach, then this case's contact parameters. Its
// VTK frames stay in the parent's directory; this run's start at the branch.
void RunSession::branch() {
  const fs::path& from = opt_.branch_from;
  if (!fs::exists(from)) throw InputError(from.string() + ": no checkpoint to branch from");
  std::error_code ec;
  if (fs::equivalent(from.parent_path().empty() ? fs::path(".") : from.parent_path(), opt_.out, ec))
    throw InputError(from.string() + ": a branch writes to another directory than its parent's (--out)");
  const Checkpoint k = Checkpoint::load(from, ckpt_bytes_);
  if (!k.has("branch_hash"))
    throw InputError(from.string() + ": written by an older bouncekit (no branch hash); rerun the parent");
  if (k.text("branch_hash") != c_.branch_hash)
    throw InputError(from.string() + ": written for another case; a branch may change only collision.h_min, "
                     "collision.e_dc, collision.lubrication_cutoff and [output] (branch hash " + k.text("branch_hash") +
                     ", this case file " + c_.branch_hash + ")");
  if (!collisions_) throw InputError(from.string() + ": a branch changes the contact parameters: the case has no [collision]");
  if (!k.array("contacts").empty())
    throw InputError(from.string() + ": the parent run had a contact before its checkpoint; a branch must start "
                     "before the first contact");
  restore(k, from);
  // Away from contact the step does not depend on h_min: contact_near and
  // contact_time_step act within 2 dt of the largest speed plus two windows
  // of h_min (particles.cpp). Twice that is kept, for the old and new h_min.
  const CollisionSettings& col = c_.simple.collision;
  double r_min = std::numeric_limits<double>::infinity();
  for (const auto& q : c_.particles) r_min = std::min(r_min, q.radius);
  CollisionSettings old = col;
  old.h_min = k.real("h_min");
  // Sub-grid lubrication acts below its cutoff: that gap counts as h_min does.
  const double h_old = std::max(old.h_min, k.has("lubrication_cutoff") ? k.real("lubrication_cutoff") : 0.0),
               h_new = std::max(col.h_min, col.lubrication_cutoff);
  const double reach =
      4 * (c_.dt ? *c_.dt : c_.dt_max) * tot_.max_speed + 4 * std::max(old.window(r_min), col.window(r_min));
  if (!(tot_.min_gap - std::max(h_old, h_new) > reach))
    throw InputError(from.string() + ": branched too late: the smallest gap so far, " + fmt_g(tot_.min_gap) +
                     ", is within " + fmt_g(reach) +
                     " (4 dt x the largest speed + 4 catch windows) of h_min or the lubrication cutoff " +
                     fmt_g(std::max(h_old, h_new)) + "; take the parent's checkpoint earlier");
  branched_ = from.string() + " (step " + std::to_string(s_.step) + ", t = " + fmt_g(s_.t) + ", h_min " +
              fmt_g(old.h_min) + ", e_dc " + fmt_g(k.real("e_dc")) + ", physics hash " + k.text("case_hash") + ")";
}

void RunSession::save_checkpoint() {
  const auto t0 = Clock::now();
  Checkpoint k;
  k.set("case_hash", c_.physics_hash);
  k.set("branch_hash", c_.branch_hash);
  k.set("h_min", c_.simple.collision.h_min);
  k.set("e_dc", c_.simple.collision.e_dc);
  k.set("lubrication_cutoff", c_.simple.collision.lubrication_cutoff);
  k.set("code_version", std::string(version_string()));
  k.set("u", s_.u.data());
  k.set("v", s_.v.data());
  k.set("p", s_.p.data());
  k.set("fx", s_.fx.data());  // F* of the next step: needed for a bit-identical resume
  k.set("fy", s_.fy.data());
  if (np_ > 0) {
    const auto& ps = solver_.particles().particles();
    std::vector<double> a(np_ * kParticleFields);
    for (std::size_t q = 0; q < np_; ++q) pack(ps[q], a.data() + q * kParticleFields);
    k.set("particles", a);
    std::vector<double> lub(np_);
    for (std::size_t q = 0; q < np_; ++q) lub[q] = ps[q].lub_gap;
    k.set("lub_gaps", lub);
    if (c_.simple.film.model == FilmModel::ehd) k.set("ehd_film", solver_.particles().film_state());
  }
  if (collisions_) k.set("contacts", pack_contacts(solver_.particles().contacts()));
  if (frame_.enabled()) k.set("frame", std::vector<double>{frame_.offset(), frame_.velocity()});
  k.set("t", s_.t);
  k.set("step", std::int64_t(s_.step));
  save_totals(tot_, k);
  k.set("timeseries", ts_.data());
  std::vector<double> ft;
  std::string names;
  for (const auto& [t, n] : vtk_.frames()) {
    ft.push_back(t);
    names += n + "\n";
  }
  k.set("vtk_times", ft);
  k.set("vtk_files", names);
  k.save(ckpt_file_);
  last_ckpt_ = s_.step;
  tot_.s_io += since(t0);
}

}  // namespace bouncekit::cfd::detail
