// The pybind11 module crutchgait._core.
#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "crutchgait C++ engine";
  m.attr("__version__") = CRUTCHGAIT_VERSION;
}
