#include "case_variant.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/toml_input.hpp"

namespace bouncekit::verify {
namespace fs = std::filesystem;

double as_written(double x, int digits) { return std::strtod(fmt_g(x, digits).c_str(), nullptr); }

CaseVariant& CaseVariant::edit(const std::string& path, Value v, bool add) {
  edits_.push_back({path, std::move(v), add});
  return *this;
}

CaseVariant& CaseVariant::set_fine_cell(double fine0, double fine) {
  fine0_ = fine0;
  fine_ = as_written(fine, 10);
  return *this;
}

CaseVariant& CaseVariant::scale_grid_and_step(double fine0, double dt0, double factor) {
  set_fine_cell(fine0, fine0 * factor);
  dt0_ = dt0;
  dt_ = as_written(dt0 * factor, 10);
  return *this;
}

namespace {

std::string describe(const CaseVariant::Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::string>) return "\"" + x + "\"";
        else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, double>) return fmt_g(x, 17);
        else return std::to_string(x);
      },
      v);
}

// Replaces the value at `path` (present, same type) in doc.
void set_value(toml::table& doc, const std::string& path, const CaseVariant::Value& v, const fs::path& file) {
  toml::node* n = doc.at_path(path).node();
  auto fail = [&](const std::string& why) {
    throw InputError(file.string() + ": the check sets '" + path + "' = " + describe(v) + ", but " + why);
  };
  if (!n) fail("the file has no such key");
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        auto* value = n->as<T>();
        if (!value) fail("the file's value has another type");
        value->get() = x;
      },
      v);
}

// Inserts the value at `path` (absent; its table present) into doc.
void add_value(toml::table& doc, const std::string& path, const CaseVariant::Value& v, const fs::path& file) {
  const auto dot = path.rfind('.');
  toml::table* parent = dot == std::string::npos ? &doc : doc.at_path(path.substr(0, dot)).as_table();
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  auto fail = [&](const std::string& why) {
    throw InputError(file.string() + ": the check adds '" + path + "' = " + describe(v) + ", but " + why);
  };
  if (!parent) fail("the file has no table for it");
  if (parent->contains(key)) fail("the file has it already");
  std::visit([&](const auto& x) { parent->insert(key, x); }, v);
}

// set_fine_cell: both axes' refined.fine, each the file's fine0.
void set_fine(toml::table& doc, double fine0, double fine, const fs::path& file) {
  int axes = 0;
  if (auto* grid = doc["grid"].as_table())
    for (auto& [axis, node] : *grid) {
      auto* refined = node.is_table() ? node.as_table()->get_as<toml::table>("refined") : nullptr;
      auto* f = refined ? refined->get_as<double>("fine") : nullptr;
      if (!f) continue;
      if (f->get() != fine0)
        throw InputError(file.string() + ": grid." + std::string(axis.str()) + ".refined.fine is " + fmt_g(f->get()) +
                         ", the check's recipe says " + fmt_g(fine0) + " (edit both together)");
      f->get() = fine;
      ++axes;
    }
  if (axes != 2)
    throw InputError(file.string() + ": the check refines both axes' refined grid; the file has " +
                     std::to_string(axes) + " refined axes");
}

// scale_grid_and_step: time.dt, the file's dt0.
void set_dt(toml::table& doc, double dt0, double dt, const fs::path& file) {
  auto* d = doc.at_path("time.dt").as_floating_point();
  if (!d || d->get() != dt0)
    throw InputError(file.string() + ": time.dt is not the check's recipe, " + fmt_g(dt0) + " (edit both together)");
  d->get() = dt;
}

}  // namespace

cfd::CfdCase CaseVariant::load(const fs::path& file, const fs::path& dir) const {
  toml::table doc = load_toml_file(file);
  std::string record = "# " + file.string() + ", as changed by a verify check:\n";
  if (!std::isnan(fine_)) {
    set_fine(doc, fine0_, fine_, file);
    record += "#   both axes' refined.fine = " + fmt_g(fine_, 10) + "\n";
  }
  if (!std::isnan(dt_)) {
    set_dt(doc, dt0_, dt_, file);
    record += "#   time.dt = " + fmt_g(dt_, 10) + "\n";
  }
  for (const Edit& e : edits_) {
    (e.add ? add_value : set_value)(doc, e.path, e.value, file);
    record += "#   " + e.path + " = " + describe(e.value) + "\n";
  }
  std::ostringstream text;
  text << record << "\n" << doc << "\n";
  ensure_directory(dir);
  write_file_atomic(dir / "case.toml", text.str());
  cfd::CfdCase c = cfd::load_case(dir / "case.toml");
  if (!std::isnan(t_end)) c.t_end = t_end;
  return c;
}

double run_loaded_case(const cfd::CfdCase& c, const fs::path& dir, std::function<void(const cfd::StepView&)> on_step) {
  cfd::RunOptions opt;
  opt.out = dir / "run";
  opt.quiet = true;
  opt.on_step = std::move(on_step);
  fs::remove_all(opt.out);
  const auto t0 = std::chrono::steady_clock::now();
  cfd::run_case(c, opt);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double run_case_variant(const fs::path& file, const CaseVariant& v, const fs::path& dir) {
  return run_loaded_case(v.load(file, dir), dir);
}

}  // namespace bouncekit::verify
