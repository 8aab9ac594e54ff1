// Exceptions: InputError -> rotorbeam.InputError (a ValueError with the key path and the
// position), SolverFailure -> rotorbeam.SolverError (a RuntimeError).

#include "rotorbeam/mbs/input_error.h"

#include "bindings.h"

namespace rotorbeam::python {
namespace {

// The exception classes live as long as the interpreter (owned by the module; never freed,
// as CPython's own exception types).
PyObject* g_input_error = nullptr;
PyObject* g_solver_error = nullptr;

PyObject* NewException(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("rotorbeam.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module holds a reference too
  return type;
}

py::object PositionOrNone(int value) {
  return value > 0 ? py::object(py::int_(value)) : py::object(py::none());
}

}  // namespace

void BadArgument(const std::string& name, const std::string& what_expected) {
  throw InputError("arguments", name, what_expected);
}

void RegisterErrors(py::module_& m) {
  g_input_error = NewException(
      m, "InputError", PyExc_ValueError,
      "Bad input: a malformed or physically invalid case (the CLI's exit status 2).\n\n"
      "str(error) is the CLI's message: file, line:column where known, the key path and what\n"
      "was expected. Attributes: key_path (e.g. 'blade.sections[3].GJ'; '' for the document),\n"
      "file (the file name, or '<dict>' for case_from_dict), line and column (1-based, or None\n"
      "where unknown).");
  g_solver_error = NewException(
      m, "SolverError", PyExc_RuntimeError,
      "A computation that failed (the CLI's exit status 1): no converged equilibrium (the\n"
      "message gives the residual), a failed eigen-analysis or time step. Attribute result:\n"
      "what was computed up to the failure (a partial Simulation for simulate), else None.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(g_input_error)(e.what());
      error.attr("key_path") = e.key_path();
      error.attr("file") = e.file();
      error.attr("line") = PositionOrNone(e.line());
      error.attr("column") = PositionOrNone(e.column());
      PyErr_SetObject(g_input_error, error.ptr());
    } catch (const SolverFailure& e) {
      py::object error = py::reinterpret_borrow<py::object>(g_solver_error)(e.message);
      error.attr("result") = e.result;
      PyErr_SetObject(g_solver_error, error.ptr());
    }
  });
}

}  // namespace rotorbeam::python
