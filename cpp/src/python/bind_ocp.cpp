#include "bindings.hpp"

namespace crutchgait::python {

void bindOcp(pybind11::module_& /*m*/) {}

}  // namespace crutchgait::python
