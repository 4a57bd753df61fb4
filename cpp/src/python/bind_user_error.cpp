// Python view of crutchgait::UserError: one exception class, crutchgait._core.UserError (a ValueError, also
// named ConfigError), with the C++ fields as attributes `file`, `key`, `value` and `expected`.
#include "bindings.hpp"
#include "crutchgait/user_error.hpp"

namespace py = pybind11;

namespace crutchgait::python {

void bindUserError(py::module_& m) {
  // The class lives as long as the interpreter: the translator below may run until it exits.
  static const py::handle user_error = py::exception<UserError>(m, "UserError", PyExc_ValueError).release();
  m.attr("UserError").attr("__doc__") =
      "A mistake of the user (configuration, file, option, environment variable); the message names the "
      "file, the key, the value and what was expected, which are also the attributes file, key, value and "
      "expected (empty when not known).";
  m.attr("ConfigError") = m.attr("UserError");
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const UserError& e) {
      py::object error = py::reinterpret_borrow<py::object>(user_error)(e.what());
      error.attr("file") = e.file();
      error.attr("key") = e.key();
      error.attr("value") = e.value();
      error.attr("expected") = e.expected();
      PyErr_SetObject(user_error.ptr(), error.ptr());
    }
  });
}

}  // namespace crutchgait::python
