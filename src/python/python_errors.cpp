#include "python/python_errors.hpp"

#include "output/output_files.hpp"
#include "run/checkpoint.hpp"
#include "scenario/input_error.hpp"
#include "solver/soil_model.hpp"

namespace wheelsoil::python {

namespace py = pybind11;

void bind_errors(py::module_& m) {
  // InputError is a ValueError, CheckpointError an OSError-like failure to continue: both are
  // what Python code expects of bad arguments and unreadable files.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<CheckpointError> checkpoint_error(m, "CheckpointError", PyExc_RuntimeError);
  static py::exception<InvertedElementError> inverted(m, "InvertedElementError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const OutputDirectoryInUse& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const CheckpointError& e) {
      PyErr_SetString(checkpoint_error.ptr(), e.what());
    } catch (const InvertedElementError& e) {
      PyErr_SetString(inverted.ptr(), e.what());
    }
  });
}

}  // namespace wheelsoil::python
