#pragma once
// The library's parameter studies (study/sweep_plan.hpp, study/sweep_table.hpp) for
// wheelsoil.sweep (python/wheelsoil/study.py): the plan, its validation, resumption, outcomes and
// tables, so that the command line's sweep and Python's share one implementation.
#include <pybind11/pybind11.h>

namespace wheelsoil::python {

void bind_study(pybind11::module_& m);

}  // namespace wheelsoil::python
