#include "python/python_scenario.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/python_json.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil::python {

namespace py = pybind11;

namespace {

// The overrides as --set assignments: a list of "KEY=VALUE" as given, or a dict whose values are
// written as TOML values (wheelsoil/_overrides.py: a str as the command line takes it, so that
// "30 in" is a length).
std::vector<std::string> assignments(const py::object& overrides) {
  if (overrides.is_none()) return {};
  return py::module_::import("wheelsoil._overrides").attr("assignments")(overrides).cast<std::vector<std::string>>();
}

Scenario load(const std::optional<std::filesystem::path>& path, const py::object& overrides) {
  return load_scenario(path, assignments(overrides));
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A scenario read as `wheelsoil run` reads it: the file (or the built-in reference landing) "
                       "with its overrides, every value checked and converted to SI.")
      .def_static("load", &load, py::arg("path") = py::none(), py::arg("overrides") = py::none(),
                  "Reads the scenario file `path` (None: the built-in reference landing of docs/model.md 8) and "
                  "applies `overrides`, a dict {\"wheel.radius\": \"30 in\"} or a list [\"wheel.radius=30 in\"]. "
                  "Raises InputError for bad input.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("title", [](const Scenario& s) { return s.title; })
      .def_property_readonly("file", [](const Scenario& s) { return s.file; })
      .def_property_readonly("overrides", [](const Scenario& s) { return s.overrides; },
                             "The --set assignments applied, in order.")
      .def_property_readonly("inputs", [](const Scenario& s) { return to_python(s.inputs); },
                             "Every value in SI, as in summary.json `inputs` (a new dict at each call).")
      .def_property_readonly("input_units", [](const Scenario& s) { return s.input_units; },
                             "The SI unit of each quantity of `inputs`, by its dotted key (\"wheel.radius\": \"m\").")
      .def_property_readonly("warnings", [](const Scenario& s) { return s.warnings; },
                             "Values accepted but unusual, as the command line prints them.")
      .def("__repr__", [](const Scenario& s) {
        return "<wheelsoil.Scenario " + s.name + (s.overrides.empty() ? "" : " with " +
                                                  std::to_string(s.overrides.size()) + " overrides") + ">";
      });
}

}  // namespace wheelsoil::python
