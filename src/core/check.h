// Always-on invariant checks for programmer errors. A failed check prints the condition,
// the location and a message, then aborts: bugs are loud. Never use for input validation.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

namespace ifl::internal {
[[noreturn]] inline void CheckFailed(const char* cond, const char* file, int line,
                                     const std::string& msg) {
  std::fprintf(stderr, "%s:%d: check failed: %s %s\n", file, line, cond, msg.c_str());
  std::fflush(stderr);
  std::abort();
}
}  // namespace ifl::internal

// IFL_CHECK(cond) or IFL_CHECK(cond, "fmt {}", args...)
#define IFL_CHECK(cond, ...)                                                          \
  do {                                                                                \
    if (!(cond)) {                                                                    \
      ::ifl::internal::CheckFailed(#cond, __FILE__, __LINE__,                         \
                                   ::fmt::format("" __VA_ARGS__));                     \
    }                                                                                 \
  } while (false)
