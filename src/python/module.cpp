// The compiled part of `import wheelsoil` (python/wheelsoil/__init__.py; docs/python.md).
#include <pybind11/pybind11.h>

#include "python/python_errors.hpp"
#include "python/python_scenario.hpp"
#include "python/python_simulation.hpp"
#include "python/python_study.hpp"
#include "wheelsoil/version.hpp"

PYBIND11_MODULE(_wheelsoil, m) {
  m.doc() = "wheelsoil: transient wheel-soil interaction (the compiled core; import wheelsoil)";
  m.attr("__version__") = wheelsoil::kVersion;
  wheelsoil::python::bind_errors(m);
  wheelsoil::python::bind_scenario(m);
  wheelsoil::python::bind_simulation(m);
  wheelsoil::python::bind_study(m);
}
