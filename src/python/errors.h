// How library errors reach Python: an ifl::Error becomes `instructflow.Error` (a
// RuntimeError) or, for bad input (invalid argument, parse error, not found),
// `instructflow.InputError` (also a ValueError). The exception's text is the located message
// (Error::ToString()); its `code` and `where` attributes carry the parts.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.h"

namespace ifl::python {

namespace py = pybind11;

// Thrown by the binding code; translated into the Python exceptions above.
class ErrorException : public std::runtime_error {
 public:
  explicit ErrorException(Error error)
      : std::runtime_error(error.ToString()), error_(std::move(error)) {}
  const Error& error() const { return error_; }

 private:
  Error error_;
};

// Creates instructflow._core.Error and InputError and registers the translator.
void RegisterErrors(py::module_& m);

[[noreturn]] inline void Raise(Error error) { throw ErrorException(std::move(error)); }
// Bad input from the caller: raises InputError.
[[noreturn]] inline void RaiseInvalid(std::string message) {
  Raise(Error{ErrorCode::kInvalidArgument, std::move(message), {}});
}

template <typename T>
T Unwrap(Result<T> result) {
  if (!result) Raise(std::move(result).error());
  return std::move(*result);
}

inline void Unwrap(Status status) {
  if (!status) Raise(std::move(status).error());
}

}  // namespace ifl::python
