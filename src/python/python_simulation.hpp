#pragma once
// wheelsoil.Simulation (docs/python.md): a run stepped from Python (run/stepped_run.hpp) or run
// whole with the command line's files (Simulation::run). The GIL is released while it steps;
// Python's signals are checked every kSignalCheckPeriod, so that Ctrl-C (KeyboardInterrupt) stops
// it between two steps.
#include <pybind11/pybind11.h>

namespace wheelsoil::python {

void bind_simulation(pybind11::module_& m);

}  // namespace wheelsoil::python
