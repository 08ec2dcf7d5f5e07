#include "errors.h"

namespace inkwell::python {
namespace py = pybind11;
namespace {

// The classes, made once at import (module lifetime: the interpreter's).
PyObject* g_usage = nullptr;
PyObject* g_input = nullptr;
PyObject* g_internal = nullptr;

PyObject* new_class(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string qualified = std::string("inkwell.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));  // the module keeps a reference
  return cls;
}

void raise(PyObject* cls, const StatusError& e, const char* kind, int exit_code) {
  py::object err = py::reinterpret_borrow<py::object>(cls)(e.what());
  err.attr("kind") = kind;
  err.attr("exit_code") = exit_code;  // what the CLI exits with for the same error
  PyErr_SetObject(cls, err.ptr());
}

}  // namespace

void register_errors(py::module_& m) {
  PyObject* base = new_class(m, "Error", PyExc_RuntimeError,
                             "An inkwell error: str() is the CLI's one-line message; .kind is 'usage', 'input' or "
                             "'internal'; .exit_code is the CLI's exit code for it (2, 3, 4).");
  py::tuple usage_bases = py::make_tuple(py::handle(base), py::handle(PyExc_ValueError));
  py::tuple input_bases = py::make_tuple(py::handle(base), py::handle(PyExc_ValueError));
  g_usage = new_class(m, "UsageError", usage_bases.ptr(), "A bad call: unknown node, key, value or output (CLI exit 2).");
  g_input = new_class(m, "InputError", input_bases.ptr(),
                      "Bad input data: a missing or damaged file, a missing channel or plane (CLI exit 3).");
  g_internal = new_class(m, "InternalError", base, "A failure inside inkwell or its environment (CLI exit 4).");
  new_class(m, "Warning", PyExc_UserWarning,
            "A guess or an approximation the reader made (the CLI prints these on stderr).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const StatusError& e) {
      switch (e.kind()) {
        case ErrorKind::Usage: raise(g_usage, e, "usage", 2); break;
        case ErrorKind::Input: raise(g_input, e, "input", 3); break;
        default: raise(g_internal, e, "internal", 4); break;
      }
    }
  });
}

}  // namespace inkwell::python
