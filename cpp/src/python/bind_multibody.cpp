#include "bindings.hpp"

namespace crutchgait::python {

void bindMultibody(pybind11::module_& /*m*/) {}

}  // namespace crutchgait::python
