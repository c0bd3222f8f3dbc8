#pragma once
// Between the C++ records and Python (module.cpp): a JSON record as the dict
// json.loads would give for the CLI's --json output, with every double the
// same to the last bit.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bouncekit::python {

pybind11::object to_python(const nlohmann::json& j);

// A grid axis: a spec string ("10:1000:20log", "1,2,3") through the CLI's
// parser, or a sequence of numbers. InputError naming `name` otherwise.
std::vector<double> axis_values(const pybind11::handle& values, const std::string& name);

}  // namespace bouncekit::python
