// Between the C++ records and Python (convert.hpp).
#include "convert.hpp"

#include <pybind11/numpy.h>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/sweep.hpp"

namespace py = pybind11;

namespace bouncekit::python {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default: throw std::runtime_error("bouncekit: a JSON value of no Python type");
  }
}

std::vector<double> axis_values(const py::handle& values, const std::string& name) {
  if (py::isinstance<py::str>(values)) return reduced::parse_range(values.cast<std::string>(), name);
  std::vector<double> v;
  try {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    if (!a || a.ndim() > 1) throw py::cast_error();
    v.assign(a.data(), a.data() + a.size());
  } catch (const py::error_already_set&) {
    throw InputError(name + ": expected a range \"lo:hi:Nlog\" or \"lo:hi:Nlin\", a list \"a,b,c\", or a sequence of numbers");
  } catch (const py::cast_error&) {
    throw InputError(name + ": expected a range \"lo:hi:Nlog\" or \"lo:hi:Nlin\", a list \"a,b,c\", or a sequence of numbers");
  }
  if (v.empty()) throw InputError(name + ": no values");
  return v;
}

}  // namespace bouncekit::python
