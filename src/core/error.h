// Recoverable failures: an Error value and Result<T> = std::expected<T, Error>.
//
// Bugs abort (see check.h). Everything that can fail because of input (a file, a model reply,
// a server) returns Result<T>; `where` locates the problem in that input ("plan.json:3:14",
// "reply line 7", a JSON pointer) so the message can be shown to the user or sent back to a
// model as a diagnostic.
#pragma once

#include <expected>
#include <string>
#include <string_view>
#include <utility>

namespace ifl {

enum class ErrorCode {
  kInvalidArgument,  // a caller or user passed something unusable
  kParse,            // malformed text: JSON, code, a model reply
  kNotFound,         // a named file, task, object or key does not exist
  kIo,               // the file system failed
  kTimeout,          // a deadline passed
  kUnavailable,      // a server or worker could not be reached or died
  kSandbox,          // untrusted code was stopped or failed inside the sandbox
  kRejected,         // a remote peer refused the request (auth, bad request)
  kInternal,         // an invariant of a dependency failed (not our bug, but not the input's)
};

std::string_view ToString(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  std::string where;  // location in the input, empty when not applicable

  // "where: message" or just "message".
  std::string ToString() const;
  // Returns a copy whose message is prefixed with `context: `.
  Error WithContext(std::string_view context) const;
};

template <typename T>
using Result = std::expected<T, Error>;

// Status-only result.
using Status = std::expected<void, Error>;

// "<what>: <strerror(errno)>", for a failed system call.
std::string ErrnoMessage(const char* what);

inline std::unexpected<Error> MakeError(ErrorCode code, std::string message,
                                        std::string where = {}) {
  return std::unexpected<Error>(Error{code, std::move(message), std::move(where)});
}

}  // namespace ifl

// Returns the error of `expr` (a Result or Status) from the enclosing function.
#define IFL_TRY(expr)                                             \
  do {                                                            \
    auto ifl_try_result_ = (expr);                                \
    if (!ifl_try_result_) {                                       \
      return std::unexpected(std::move(ifl_try_result_).error()); \
    }                                                             \
  } while (false)

#define IFL_CONCAT_INNER_(a, b) a##b
#define IFL_CONCAT_(a, b) IFL_CONCAT_INNER_(a, b)

// `IFL_ASSIGN_OR_RETURN(auto x, MakeX());` declares x from the value, or returns the error.
#define IFL_ASSIGN_OR_RETURN(lhs, expr) \
  IFL_ASSIGN_OR_RETURN_IMPL_(IFL_CONCAT_(ifl_result_, __LINE__), lhs, expr)
#define IFL_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr)  \
  auto tmp = (expr);                                \
  if (!tmp) {                                       \
    return std::unexpected(std::move(tmp).error()); \
  }                                                 \
  lhs = std::move(*tmp)
