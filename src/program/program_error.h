// Structured failures of a model-written program: what went wrong (kind), a one-line message,
// and the traceback text whose line numbers refer to the model's own code. `FeedbackText()` is
// what the repair loop sends back to the model.
#pragma once

#include <string>
#include <string_view>

#include "core/error.h"

namespace ifl::program {

enum class ProgramErrorKind {
  kNoCode,     // the reply holds no code block
  kSyntax,     // the code does not compile
  kInvalid,    // gen_plan / gen_domain missing or not matching (validation at load)
  kException,  // the code raised (at load, in gen_domain or in gen_plan)
  kTimeout,    // the wall-clock limit of a load or call passed; the worker was replaced
  kMemory,     // MemoryError (the address-space limit)
  kForbidden,  // the sandbox refused something (file, network, process, import)
  kBadReturn,  // gen_plan/gen_domain returned something of the wrong type
  kCrashed,    // the worker died (signal, exit, stack overflow); it was replaced
  kInternal,   // the worker could not be started or broke the protocol
};

std::string_view ToString(ProgramErrorKind kind);
// Inverse of ToString; kInternal for an unknown name.
ProgramErrorKind ProgramErrorKindFromString(std::string_view name);

struct ProgramError {
  ProgramErrorKind kind = ProgramErrorKind::kInternal;
  std::string message;    // "ZeroDivisionError: division by zero"
  std::string traceback;  // Python's format, frames in "<program>" only; may be empty
  int line = 0;           // line in the program code (1-based), 0 when unknown

  // The traceback if there is one, else the message; what a model should read.
  std::string FeedbackText() const;
  // As an ifl::Error: code kSandbox/kTimeout/kParse/..., message = FeedbackText(), where =
  // "program:<line>" when the line is known.
  Error ToError() const;
};

// The ProgramErrorKind an Error made by ProgramError::ToError() came from (by its code and
// the kind tag ToError() puts in front of the location).
ProgramErrorKind KindOf(const Error& error);

}  // namespace ifl::program
