#pragma once
// wheelsoil.Scenario (docs/python.md): a scenario read as the command line reads it.
#include <pybind11/pybind11.h>

namespace wheelsoil::python {

void bind_scenario(pybind11::module_& m);

}  // namespace wheelsoil::python
