// The pybind11 module crutchgait._core.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "crutchgait C++ engine";
  m.attr("__version__") = CRUTCHGAIT_VERSION;
  crutchgait::python::bindUserError(m);
  crutchgait::python::bindMultibody(m);
  crutchgait::python::bindOcp(m);
  crutchgait::python::bindGait(m);
  crutchgait::python::bindDiagnosis(m);
  crutchgait::python::bindIo(m);
}
