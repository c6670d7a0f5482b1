#include "python/errors.h"

namespace ifl::python {

namespace {

bool IsInputError(ErrorCode code) {
  return code == ErrorCode::kInvalidArgument || code == ErrorCode::kParse ||
         code == ErrorCode::kNotFound;
}

}  // namespace

void RegisterErrors(py::module_& m) {
  // Created once per interpreter; kept alive by the module's attributes.
  static py::handle error_type;
  static py::handle input_error_type;
  py::object error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "instructflow.Error",
      "An instructflow operation failed. str(e) is the located one-line message; e.code names "
      "the kind (\"i/o error\", \"timeout\", \"unavailable\", \"sandbox\", ...) and e.where "
      "the location in the input, when there is one.",
      PyExc_RuntimeError, nullptr));
  if (!error) throw py::error_already_set();
  error.attr("code") = py::str("internal");
  error.attr("where") = py::str("");
  py::tuple bases = py::make_tuple(error, py::handle(PyExc_ValueError));
  py::object input_error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "instructflow.InputError",
      "Bad input: an unknown task or method, a malformed plan, scene or program, a missing "
      "file. Also a ValueError.",
      bases.ptr(), nullptr));
  if (!input_error) throw py::error_already_set();
  m.attr("Error") = error;
  m.attr("InputError") = input_error;
  error_type = error.release();
  input_error_type = input_error.release();

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ErrorException& e) {
      const Error& err = e.error();
      py::handle type = IsInputError(err.code) ? input_error_type : error_type;
      py::object instance = py::reinterpret_borrow<py::object>(type)(py::str(err.ToString()));
      instance.attr("code") = py::str(std::string(ToString(err.code)));
      instance.attr("where") = py::str(err.where);
      PyErr_SetObject(type.ptr(), instance.ptr());
    }
  });
}

}  // namespace ifl::python
