#pragma once
// The module's exception classes (docs/python.md, "Errors"): InputError (bad input: the command
// line's message, with file, line, key, expected and found; exit status 2 there), CheckpointError
// (a checkpoint that cannot be continued) and InvertedElementError (a run stopped by an element
// that turned inside out; the simulation's stop_reason says where).
#include <pybind11/pybind11.h>

namespace wheelsoil::python {

void bind_errors(pybind11::module_& m);

}  // namespace wheelsoil::python
