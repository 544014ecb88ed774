// PYBIND11_MODULE of handy._handy. Bad input files raise ValueError with the message the CLI
// prints after "handy: error: " (io::InputError's text; ConfigError is std::invalid_argument,
// which pybind11 already maps to ValueError).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "handy/io/input_error.h"

namespace py = pybind11;

PYBIND11_MODULE(_handy, m) {
  m.doc() =
      "handy: model-based kinematic guidance (the Handy matrix) for underactuated AUVs "
      "(Degorre, Fossen, Chocron, Delaleau). Arrays are numpy float64; every returned array "
      "is a copy.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const handy::io::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  handy::python::BindGuidance(m);
  handy::python::BindKinematics(m);
  handy::python::BindModel(m);
  handy::python::BindControl(m);
  handy::python::BindIo(m);
}
