// Each layer binds itself into the one module crutchgait._core.
#pragma once

#include <pybind11/pybind11.h>

namespace crutchgait::python {
void bindUserError(pybind11::module_& m);
void bindMultibody(pybind11::module_& m);
void bindOcp(pybind11::module_& m);
void bindGait(pybind11::module_& m);
void bindDiagnosis(pybind11::module_& m);
void bindIo(pybind11::module_& m);
}  // namespace crutchgait::python
