// Reading a campaign file (campaign.hpp): every check made before anything is written.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bouncekit/campaign/campaign.hpp"
#include "bouncekit/cfd/case.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/hash.hpp"
#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/toml_input.hpp"
#include "campaign_internal.hpp"

namespace bouncekit::campaign {
namespace fs = std::filesystem;

std::string Value::str() const { return is_text ? text : exact_g(number); }

namespace {

std::string position(const fs::path& file, const toml::node& n) {
  const auto& b = n.source().begin;
  return file.string() + (b.line > 0 ? ":" + std::to_string(b.line) + ":" + std::to_string(b.column) : "");
}

const std::vector<std::string>& reduced_names() {
  static const std::vector<std::string> n{"St", "rho_ratio", "hmin", "edc", "h0", "added_mass", "bounces", "rtol"};
  return n;
}

// One reduced-model parameter set from a value (the names of reduced_names()).
void apply(reduced::SphereWallParams& p, const std::string& name, const Value& v) {
  if (name == "added_mass") {
    if (!v.is_text) throw InputError("added_mass takes a string: one of fit, milne-thomson, constant, exact");
    p.added_mass.model = reduced::parse_added_mass(v.text);
    return;
  }
  if (v.is_text) throw InputError(name + " takes a number (got \"" + v.text + "\")");
  const double x = v.number;
  if (name == "St") p.St_t = x;
  else if (name == "rho_ratio") p.rho_ratio = x;
  else if (name == "hmin") p.h_min = x;
  else if (name == "edc") p.e_dc = x;
  else if (name == "h0") p.h0 = x;
  else if (name == "rtol") p.rtol = x;
  else if (name == "bounces") {
    if (x != std::floor(x) || !(std::abs(x) < 1e9)) throw InputError("bounces takes an integer (got " + fmt_g(x) + ")");
    p.bounces = int(x);
  }
}

// An axis: a list of numbers or strings, a range "lo:hi:Nlog" / "lo:hi:Nlin", or one number.
Axis read_axis(const fs::path& file, const std::string& name, const toml::node& n) {
  Axis a{name, {}, position(file, n)};
  const std::string at = a.where + ": axis '" + name + "'";
  if (const auto* arr = n.as_array()) {
    if (arr->empty()) throw InputError(at + ": empty axis (give at least one value)");
    for (const auto& e : *arr) {
      if (auto s = e.value_exact<std::string>()) a.values.push_back({0, *s, true});
      else if (auto d = e.value<double>()) a.values.push_back({*d, "", false});
      else throw InputError(at + ": elements must be numbers or strings");
      if (!a.values.back().is_text && !std::isfinite(a.values.back().number))
        throw InputError(at + ": values must be finite numbers");
    }
  } else if (auto s = n.value_exact<std::string>()) {
    std::vector<double> v;
    try {
      v = reduced::parse_range(*s, "axis '" + name + "'");
    } catch (const InputError& e) {
      throw InputError(a.where + ": " + e.what());
    }
    if (v.empty()) throw InputError(at + ": empty axis");
    for (double x : v) a.values.push_back({x, "", false});
  } else if (auto d = n.value<double>()) {
    if (!std::isfinite(*d)) throw InputError(at + ": values must be finite numbers");
    a.values.push_back({*d, "", false});
  } else {
    throw InputError(at + ": expected a list [..], a range \"lo:hi:Nlog\" or \"lo:hi:Nlin\", or a number");
  }
  return a;
}

// The grid's size, refusing more points than fit in the indices.
std::size_t grid_size(const Campaign& c, const fs::path& file) {
  if (c.axes.empty()) throw InputError(file.string() + ": [axes] is empty: a campaign varies at least one parameter");
  std::size_t n = 1;
  for (const Axis& a : c.axes) {
    if (c.zip) {
      if (a.values.size() != c.axes.front().values.size())
        throw InputError(a.where + ": axis '" + a.name + "' has " + std::to_string(a.values.size()) +
                         " values; combine = \"zip\" needs as many as '" + c.axes.front().name + "' (" +
                         std::to_string(c.axes.front().values.size()) + ")");
      n = a.values.size();
    } else {
      if (n > (std::size_t(1) << 40) / a.values.size())
        throw InputError(a.where + ": more than 2^40 grid points");
      n *= a.values.size();
    }
  }
  return n;
}

// Each axis value with the other axes at their first values, given to
// `check`: what a parameter refuses is named by its axis.
template <class Check>
void check_each_axis_value(const Campaign& c, const Check& check) {
  std::vector<Value> first;
  for (const Axis& a : c.axes) first.push_back(a.values.front());
  for (std::size_t i = 0; i < c.axes.size(); ++i)
    for (const Value& v : c.axes[i].values) {
      std::vector<Value> pt = first;
      pt[i] = v;
      try {
        check(pt);
      } catch (const InputError& e) {
        throw InputError(c.axes[i].where + ": axis '" + c.axes[i].name + "' = " + v.str() + ": " + e.what());
      }
    }
}

void read_reduced(Campaign& c, TomlReader& root) {
  auto t = root.optional_table("reduced");
  reduced::SphereWallParams& p = c.base;
  p.St_t = p.rho_ratio = p.h_min = p.e_dc = NAN;
  auto given = [&](const std::string& name) {
    for (const Axis& a : c.axes)
      if (a.name == name) return true;
    return t && t->has(name);
  };
  if (t) {
    for (const std::string& name : reduced_names()) {
      if (!t->has(name)) continue;
      if (name == "added_mass") p.added_mass.model = reduced::parse_added_mass(t->choice(name, reduced::added_mass_names()));
      else if (name == "bounces") p.bounces = int(t->integer(name, 1, 1000));
      else apply(p, name, {t->real(name, -1e300, 1e300), "", false});
    }
    p.added_mass_gradient = t->boolean("added_mass_gradient", false);
    p.history.enabled = t->boolean("history", false);
    t->reject_unknown_keys();
  }
  for (const char* name : {"St", "rho_ratio", "hmin", "edc"})
    if (!given(name))
      throw InputError(c.file.string() + ": the reduced model needs '" + name + "': in [reduced] or as an axis");
  for (const Axis& a : c.axes) {
    bool known = false;
    for (const auto& n : reduced_names()) known = known || n == a.name;
    if (!known)
      throw InputError(a.where + ": axis '" + a.name + "' is not a reduced-model parameter (St, rho_ratio, hmin, edc, "
                       "h0, added_mass, bounces, rtol)");
    if (t && t->has(a.name)) throw InputError(a.where + ": '" + a.name + "' is both an axis and in [reduced]");
  }
  check_each_axis_value(c, [&](const std::vector<Value>& pt) { c.reduced_params(pt).validate(); });
}

void check_case(const fs::path& file, const std::string& context) {
  try {
    (void)cfd::load_case(file);
  } catch (const InputError& e) {
    throw InputError(context + e.what());
  }
}

// The base case checked as it is and with each axis value on its own (the
// derived files in a scratch folder): a refused value is named by its axis.
void read_cfd(Campaign& c, TomlReader& cam) {
  const std::string rel = cam.text("case");
  c.case_where = cam.where("case");
  c.case_file = c.dir / rel;
  c.checkpoint_every = long(cam.integer("checkpoint", 0, 1'000'000'000, 200));
  cam.reject_unknown_keys();
  if (c.points > kMaxCfdTasks)
    throw InputError(c.axes.back().where + ": " + std::to_string(c.points) + " CFD tasks (at most " +
                     std::to_string(kMaxCfdTasks) + ": each is a CFD run)");
  c.tasks = c.points;
  const std::string context = c.case_where + ": ";
  try {
    c.case_table = load_toml_file(c.case_file);
  } catch (const InputError& e) {
    throw InputError(context + e.what());
  }
  check_case(c.case_file, context);
  check_each_axis_value(c, [&](const std::vector<Value>& pt) {
    std::ostringstream text;
    text << c.cfd_case(pt) << "\n";
    (void)cfd::load_case_text(text.str(), "(the derived case)");
  });
}

}  // namespace

std::vector<Value> Campaign::point(std::size_t k) const {
  std::vector<Value> v(axes.size());
  for (std::size_t i = axes.size(); i-- > 0;) {
    const auto& vals = axes[i].values;
    v[i] = vals[zip ? k : k % vals.size()];
    if (!zip) k /= vals.size();
  }
  return v;
}

std::pair<std::size_t, std::size_t> Campaign::task_points(std::size_t task) const {
  if (kind == Kind::cfd) return {task, task + 1};
  return reduced::shard_range(points, {task, tasks});
}

fs::path Campaign::task_dir(std::size_t task) const {
  char b[32];
  std::snprintf(b, sizeof b, "task-%06zu", task);
  return out / "tasks" / b;
}

reduced::SphereWallParams Campaign::reduced_params(const std::vector<Value>& pt) const {
  reduced::SphereWallParams p = base;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    try {
      apply(p, axes[i].name, pt[i]);
    } catch (const InputError& e) {
      throw InputError(axes[i].where + ": axis '" + axes[i].name + "': " + e.what());
    }
  }
  return p;
}

toml::table Campaign::cfd_case(const std::vector<Value>& pt) const {
  toml::table t = case_table;
  for (std::size_t i = 0; i < axes.size(); ++i) set_case_key(t, axes[i].name, pt[i], axes[i].where);
  if (checkpoint_every > 0) {
    if (!t.contains("output")) t.insert("output", toml::table{});
    toml::table* o = t["output"].as_table();
    if (!o) throw InputError(case_file.string() + ": [output] is not a table");
    o->insert_or_assign("checkpoint", std::int64_t(checkpoint_every));
  }
  return t;
}

std::string Campaign::cfd_case_body(std::size_t task) const {
  std::ostringstream s;
  s << cfd_case(point(task)) << "\n";
  return s.str();
}

std::string Campaign::cfd_case_text(std::size_t task) const {
  const auto pt = point(task);
  std::ostringstream s;
  s << "# bouncekit campaign " << file.string() << ", task " << task << ": the case " << case_file.string();
  for (std::size_t i = 0; i < axes.size(); ++i) s << (i ? ", " : " with ") << axes[i].name << " = " << pt[i].str();
  if (checkpoint_every > 0) s << " (and output.checkpoint = " << checkpoint_every << ")";
  s << "\n" << cfd_case_body(task);
  return s.str();
}

std::string Campaign::inputs_hash(std::size_t task) const {
  if (kind == Kind::cfd) return fnv1a_hex(cfd_case_body(task));  // not the header: the folder may move
  // The parameters of every point of the task, in order.
  std::string s = reduced::to_json(base).dump();
  const auto [first, last] = task_points(task);
  for (std::size_t k = first; k < last; ++k) {
    s += '\n';
    for (const Value& v : point(k)) s += v.str() + ',';
  }
  return fnv1a_hex(s);
}

void Campaign::check_task(long long task) const {
  if (task < 0 || std::size_t(task) >= tasks)
    throw InputError("--task " + std::to_string(task) + " outside [0, " + std::to_string(tasks - 1) + "]: " +
                     file.string() + " has " + std::to_string(tasks) + " task(s)");
}

void set_case_key(toml::table& table, const std::string& path, const Value& v, const std::string& where) {
  const std::string at = where + ": key '" + path + "'";
  toml::node* parent = &table;
  std::string rest = path;
  while (true) {
    const auto dot = rest.find('.');
    const std::string part = rest.substr(0, dot);
    const bool last = dot == std::string::npos;
    toml::node* child = nullptr;
    if (auto* t = parent->as_table()) {
      child = t->get(part);
      if (!child && last) {
        if (v.is_text) t->insert(part, v.text);
        else t->insert(part, v.number);
        return;
      }
    } else if (auto* a = parent->as_array()) {
      char* end = nullptr;
      const long i = std::strtol(part.c_str(), &end, 10);
      if (part.empty() || *end || i < 1 || std::size_t(i) > a->size())
        throw InputError(at + ": '" + part + "' is not an element of the array (1 to " + std::to_string(a->size()) + ")");
      child = a->get(std::size_t(i - 1));
    }
    if (!child) throw InputError(at + ": the case file has no '" + part + "' there");
    if (last) {
      if (v.is_text) {
        if (!child->is_string()) throw InputError(at + ": the case file's value is not a string");
        *child->as_string() = v.text;
      } else if (child->is_integer()) {
        if (v.number != std::floor(v.number) || !(std::abs(v.number) < 9e15))
          throw InputError(at + ": takes an integer (got " + fmt_g(v.number, 17) + ")");
        *child->as_integer() = std::int64_t(v.number);
      } else if (child->is_floating_point()) {
        *child->as_floating_point() = v.number;
      } else {
        throw InputError(at + ": the case file's value there is not a number");
      }
      return;
    }
    parent = child;
    rest = rest.substr(dot + 1);
  }
}

Campaign load_campaign(const fs::path& file) {
  const toml::table doc = load_toml_file(file);
  TomlReader root(doc, file);
  Campaign c;  // messages name the file as given; the outputs, its canonical path
  c.file = fs::weakly_canonical(fs::absolute(file));  // the same in every process, however it was named
  c.dir = c.file.parent_path();
  c.name = file.stem().string();
  TomlReader cam = root.table("campaign");
  c.kind = cam.choice("kind", {"reduced", "cfd"}) == "cfd" ? Kind::cfd : Kind::reduced;
  c.zip = cam.choice("combine", {"cross", "zip"}, std::string("cross")) == "zip";
  c.out = c.dir / cam.text("out");
  if (root.has("axes")) {
    (void)root.optional_table("axes");  // its keys are the axes' names: any name
    // In the file's order (toml++ keeps a table's keys sorted): the last axis varies fastest.
    std::vector<std::pair<toml::source_position, Axis>> axes;
    for (const auto& [k, n] : *doc["axes"].as_table()) axes.push_back({n.source().begin, read_axis(file, std::string(k.str()), n)});
    std::stable_sort(axes.begin(), axes.end(), [](const auto& a, const auto& b) {
      return a.first.line != b.first.line ? a.first.line < b.first.line : a.first.column < b.first.column;
    });
    for (auto& a : axes) c.axes.push_back(std::move(a.second));
  }
  if (auto col = root.optional_table("collect")) {
    for (auto [key, field] : {std::pair{"x", &c.fig_x}, {"y", &c.fig_y}, {"series", &c.fig_series}})
      if (col->has(key)) *field = col->text(key);
    col->reject_unknown_keys();
  }
  c.points = grid_size(c, file);
  if (c.kind == Kind::reduced) {
    // A task's rows are held in memory: at most a sweep's default --max-runs of them.
    c.runs_per_task = std::size_t(cam.integer("runs_per_task", 1, 1'000'000, 10000));
    c.tasks = (c.points + c.runs_per_task - 1) / c.runs_per_task;
    cam.reject_unknown_keys();
    read_reduced(c, root);
  } else {
    read_cfd(c, cam);
  }
  root.reject_unknown_keys();
  return c;
}

}  // namespace bouncekit::campaign
