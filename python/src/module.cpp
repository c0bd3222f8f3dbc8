// The Python module `bouncekit._bouncekit` (docs/python.md): the reduced
// models of the CLI, each returning the record the CLI's --json prints (as
// json.loads gives it) or NumPy arrays. Bad arguments raise ValueError with the
// CLI's exit-2 message; numerical failures raise ArithmeticError. Every
// computation releases the GIL; sweep and uncertainty use the C++ threads.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <thread>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
#include "bouncekit/reduced/added_mass.hpp"
#include "bouncekit/reduced/brenner.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/reduced/ehd.hpp"
#include "bouncekit/reduced/inverse.hpp"
#include "bouncekit/reduced/output.hpp"
#include "bouncekit/reduced/sweep.hpp"
#include "bouncekit/version.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using namespace bouncekit::reduced;

namespace bouncekit::python {
namespace {

int default_jobs() { return int(std::max(1u, std::thread::hardware_concurrency())); }

// The parameters every nondimensional entry point shares, as the CLI sets them.
struct Model {
  double rho_ratio = NAN, e_dc = NAN, h0 = 20.0, rtol = 1e-10;
  std::string added_mass = "fit";
  bool gradient = false, history = false;
  SphereWallParams params(double St, double h_min) const {
    SphereWallParams p;
    p.St_t = St;
    p.h_min = h_min;
    p.rho_ratio = rho_ratio;
    p.e_dc = e_dc;
    p.h0 = h0;
    p.rtol = rtol;
    p.added_mass.model = parse_added_mass(added_mass);
    p.added_mass_gradient = gradient;
    p.history.enabled = history;
    return p;
  }
};

py::dict reduced_run(double St, double rho_ratio, double h_min, double e_dc, double h0, const std::string& added_mass,
                     int bounces, double rtol, bool gradient, bool history, std::optional<double> history_tmin,
                     std::optional<double> history_tmax) {
  if ((history_tmin || history_tmax) && !history) throw InputError("--history-tmin/--history-tmax need --history");
  SphereWallParams p = Model{rho_ratio, e_dc, h0, rtol, added_mass, gradient, history}.params(St, h_min);
  p.bounces = bounces;
  if (history_tmin) p.history.t_min = *history_tmin;
  if (history_tmax) p.history.t_max = *history_tmax;
  p.validate();
  nlohmann::json j;
  {
    py::gil_scoped_release free;
    j = result_json(p, simulate(p));
  }
  return to_python(j);
}

py::dict reduced_case(const std::string& file, double rtol) {
  nlohmann::json j;
  {
    py::gil_scoped_release free;
    const DimensionalCase dc = load_case(file);
    const SphereWallParams p = dc.nondimensional(rtol);
    p.validate();
    j = result_json(dc, p, simulate(p));
  }
  return to_python(j);
}

// The sweep's columns (sweep_columns()) as NumPy arrays, St-major.
py::dict sweep(const py::object& St, const py::object& h_min, const Model& m, int jobs, const std::string& shard_spec,
               long long max_runs) {
  const auto St_v = axis_values(St, "--St"), h_v = axis_values(h_min, "--hmin");
  const Shard shard = shard_spec.empty() ? Shard{} : parse_shard(shard_spec, "--shard");
  check_sweep_size(St_v.size(), h_v.size(), shard, max_runs);
  if (jobs < 1 || jobs > 256) throw InputError("--jobs: " + std::to_string(jobs) + " not in [1, 256]");
  SphereWallParams base = m.params(1.0, 1e-3);  // St and h_min replaced per run, as the CLI's sweep
  std::vector<SweepRow> rows;
  {
    py::gil_scoped_release free;
    rows = run_sweep(St_v, h_v, base, jobs, {}, shard);
  }
  const auto& names = sweep_columns();
  std::vector<py::array_t<double>> cols;
  std::vector<double*> out;
  for (std::size_t c = 0; c < names.size(); ++c) {
    cols.emplace_back(py::ssize_t(rows.size()));
    out.push_back(cols.back().mutable_data());
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::vector<double> v = sweep_values(rows[k], base);
    for (std::size_t c = 0; c < v.size(); ++c) out[c][k] = v[c];
  }
  py::dict d;
  for (std::size_t c = 0; c < names.size(); ++c) d[py::str(names[c])] = cols[c];
  return d;
}

py::dict ehd(double St, double epsilon, int n, double rho_max, double rtol) {
  EhdParams p;
  p.St = St;
  p.epsilon = epsilon;
  p.grid.n = n;
  p.grid.rho_max = rho_max;
  p.rtol = rtol;
  p.validate();
  nlohmann::json j;
  {
    py::gil_scoped_release free;
    j = ehd_json(p, simulate_ehd(p));
  }
  return to_python(j);
}

py::dict roughness(double eps, std::optional<double> St, std::optional<double> St_impact, const Model& m) {
  if (!St && !St_impact) throw InputError("infer-roughness: give --St (St_t) or --St-impact");
  if (St && St_impact) throw InputError("--St excludes --St-impact");
  SphereWallParams p = m.params(St ? *St : terminal_stokes(*St_impact, m.h0), 1e-3);  // h_min: the search's
  p.validate();
  nlohmann::json j;
  {
    py::gil_scoped_release free;
    j = roughness_json(p, eps, infer_roughness(p, eps));
  }
  return to_python(j);
}

py::dict uncertainty(const std::string& spec, double St, double h_min, const Model& m, int samples,
                     std::uint64_t seed, int jobs) {
  if (jobs < 1 || jobs > 256) throw InputError("--jobs: " + std::to_string(jobs) + " not in [1, 256]");
  const SphereWallParams p = m.params(St, h_min);
  p.validate();
  const auto inputs = parse_uncertainty(spec);
  UncertaintyResult u;
  {
    py::gil_scoped_release free;
    u = propagate(p, inputs, samples, seed, jobs);
  }
  py::dict d = to_python(uncertainty_json(spec, seed, u));
  d["eps_samples"] = py::array_t<double>(py::ssize_t(u.eps_samples.size()), u.eps_samples.data());
  return d;
}

py::object added_mass(const py::object& h, const std::string& kind) {
  const AddedMass form{parse_added_mass(kind)};
  return py::vectorize([&form](double x) {
    if (!(std::isfinite(x) && x >= 0.0)) throw InputError("h/a must be a finite number >= 0 (got " + fmt_g(x) + ")");
    return form.value(x);
  })(h);
}

}  // namespace
}  // namespace bouncekit::python

PYBIND11_MODULE(_bouncekit, m) {
  using namespace bouncekit::python;
  m.doc() = "bouncekit's reduced models (docs/python.md)";
  m.attr("__version__") = bouncekit::version_string();
  // The CLI's exit statuses 2 and 3 as Python exceptions; the message is the CLI's.
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const bouncekit::InputError& x) {
      PyErr_SetString(PyExc_ValueError, x.what());
    } catch (const bouncekit::NumericalError& x) {
      PyErr_SetString(PyExc_ArithmeticError, x.what());
    } catch (const bouncekit::IoError& x) {
      PyErr_SetString(PyExc_OSError, x.what());
    }
  });
  py::class_<Model>(m, "_Model")
      .def(py::init<double, double, double, double, std::string, bool, bool>(), "rho_ratio"_a, "e_dc"_a, "h0"_a,
           "rtol"_a, "added_mass"_a, "added_mass_gradient"_a, "history"_a);
  m.def("_reduced", &reduced_run, "St"_a, "rho_ratio"_a, "h_min"_a, "e_dc"_a, "h0"_a, "added_mass"_a, "bounces"_a,
        "rtol"_a, "added_mass_gradient"_a, "history"_a, "history_tmin"_a, "history_tmax"_a);
  m.def("_reduced_case", &reduced_case, "case"_a, "rtol"_a);
  m.def("_sweep", &sweep, "St"_a, "h_min"_a, "model"_a, "jobs"_a, "shard"_a, "max_runs"_a);
  m.def("_ehd", &ehd, "St"_a, "epsilon"_a, "n"_a, "rho_max"_a, "rtol"_a);
  m.def("_infer_roughness", &roughness, "eps"_a, "St"_a, "St_impact"_a, "model"_a);
  m.def("_uncertainty", &uncertainty, "spec"_a, "St"_a, "h_min"_a, "model"_a, "samples"_a, "seed"_a, "jobs"_a);
  m.def("brenner_lambda", py::vectorize([](double h) { return bouncekit::reduced::brenner(h).lambda; }), "h"_a,
        "Brenner's drag correction lambda(h/a) of a sphere moving normal to a wall (eq 5.6), elementwise");
  m.def("brenner", [](double gap) { return to_python(bouncekit::reduced::brenner_json(gap)); }, "gap"_a,
        "the record of `bouncekit brenner --gap GAP --json`");
  m.def("_added_mass", &added_mass, "h"_a, "kind"_a);
  m.attr("_default_jobs") = default_jobs();
  m.attr("_ehd_defaults") = py::dict("n"_a = EhdGrid{}.n, "rho_max"_a = EhdGrid{}.rho_max, "rtol"_a = EhdParams{}.rtol);
  m.attr("sweep_columns") = bouncekit::reduced::sweep_columns();
}
