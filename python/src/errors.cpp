// C++ exceptions as the Python exceptions of hamilton._errors: the message
// is the one line the command line prints; a ModelFileError carries the
// file, line, column, field and reason as attributes.

#include "hamilton/errors.hpp"

#include <exception>

#include "bindings.hpp"

namespace hamilton_python {

namespace {

void raise(const char* name, const py::tuple& args) {
  const py::object cls = py::module_::import("hamilton._errors").attr(name);
  const py::object exc = cls(*args);
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hamilton::ModelFileError& e) {
      raise("ModelFileError",
            py::make_tuple(e.what(), e.file(), e.line(), e.column(), e.field(), e.reason()));
    } catch (const hamilton::ModelError& e) {
      raise("ModelError", py::make_tuple(e.what()));
    } catch (const hamilton::OutputError& e) {
      raise("OutputError", py::make_tuple(e.what()));
    }
  });
}

}  // namespace hamilton_python
