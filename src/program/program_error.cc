#include "program/program_error.h"

#include <fmt/format.h>

#include <array>
#include <utility>

namespace ifl::program {

namespace {

constexpr std::array<std::pair<ProgramErrorKind, std::string_view>, 10> kNames{{
    {ProgramErrorKind::kNoCode, "no_code"},
    {ProgramErrorKind::kSyntax, "syntax"},
    {ProgramErrorKind::kInvalid, "invalid"},
    {ProgramErrorKind::kException, "exception"},
    {ProgramErrorKind::kTimeout, "timeout"},
    {ProgramErrorKind::kMemory, "memory"},
    {ProgramErrorKind::kForbidden, "forbidden"},
    {ProgramErrorKind::kBadReturn, "bad_return"},
    {ProgramErrorKind::kCrashed, "crashed"},
    {ProgramErrorKind::kInternal, "internal"},
}};

ErrorCode CodeOf(ProgramErrorKind kind) {
  switch (kind) {
    case ProgramErrorKind::kNoCode:
    case ProgramErrorKind::kSyntax:
      return ErrorCode::kParse;
    case ProgramErrorKind::kInvalid:
    case ProgramErrorKind::kBadReturn:
      return ErrorCode::kInvalidArgument;
    case ProgramErrorKind::kTimeout:
      return ErrorCode::kTimeout;
    case ProgramErrorKind::kException:
    case ProgramErrorKind::kMemory:
    case ProgramErrorKind::kForbidden:
    case ProgramErrorKind::kCrashed:
      return ErrorCode::kSandbox;
    case ProgramErrorKind::kInternal:
      return ErrorCode::kUnavailable;
  }
  return ErrorCode::kInternal;
}

}  // namespace

std::string_view ToString(ProgramErrorKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "internal";
}

ProgramErrorKind ProgramErrorKindFromString(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (n == name) return k;
  }
  return ProgramErrorKind::kInternal;
}

std::string ProgramError::FeedbackText() const {
  if (traceback.empty()) return message;
  return traceback;
}

Error ProgramError::ToError() const {
  std::string where = line > 0 ? fmt::format("program[{}]:{}", ToString(kind), line)
                               : fmt::format("program[{}]", ToString(kind));
  return Error{CodeOf(kind), FeedbackText(), std::move(where)};
}

ProgramErrorKind KindOf(const Error& error) {
  constexpr std::string_view kPrefix = "program[";
  if (!error.where.starts_with(kPrefix)) return ProgramErrorKind::kInternal;
  const auto end = error.where.find(']');
  if (end == std::string::npos) return ProgramErrorKind::kInternal;
  return ProgramErrorKindFromString(
      std::string_view(error.where).substr(kPrefix.size(), end - kPrefix.size()));
}

}  // namespace ifl::program
