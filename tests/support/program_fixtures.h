// Shared by the tests that run plan programs in the real sandbox: reading a program from
// tests/data/programs/ (the target defines IFL_SOURCE_DIR) and runtime limits generous enough
// for a loaded shared machine (a slow worker start is not what these tests check).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "core/check.h"
#include "core/json.h"
#include "program/python_program.h"

namespace ifl::testing {

inline std::string ProgramFixture(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::path(IFL_SOURCE_DIR) / "tests" / "data" / "programs" / name;
  auto text = ReadFile(p.string());
  IFL_CHECK(text.has_value(), "cannot read {}", p.string());
  return *text;
}

inline program::RuntimeOptions LoadedMachineOptions() {
  program::RuntimeOptions o;
  o.limits.start_timeout = std::chrono::milliseconds(60'000);
  o.limits.load_timeout = std::chrono::milliseconds(20'000);
  o.limits.call_timeout = std::chrono::milliseconds(10'000);
  return o;
}

}  // namespace ifl::testing
