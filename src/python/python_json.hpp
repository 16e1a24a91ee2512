#pragma once
// JSON values (summary.json, the scenario's inputs) as Python objects and back, through Python's
// own json module: dicts, lists, floats, ints, strings, booleans and None.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace wheelsoil::python {

inline pybind11::object to_python(const nlohmann::json& value) {
  return pybind11::module_::import("json").attr("loads")(value.dump());
}

inline nlohmann::json from_python(const pybind11::handle& value) {
  return nlohmann::json::parse(pybind11::module_::import("json").attr("dumps")(value).cast<std::string>());
}

}  // namespace wheelsoil::python
