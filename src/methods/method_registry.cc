#include "methods/method_registry.h"

#include <fmt/core.h>

#include <cstdlib>

namespace ifl::methods {

std::vector<std::string> MethodNames() { return {"instructflow"}; }

Result<std::unique_ptr<Method>> MakeMethod(std::string_view name, const MethodOptions& options) {
  if (name == "instructflow") {
    return std::unique_ptr<Method>(std::make_unique<InstructFlowMethod>(options.instructflow));
  }
  std::string known;
  for (const auto& n : MethodNames()) known += (known.empty() ? "" : ", ") + n;
  return MakeError(
      ErrorCode::kNotFound,
      fmt::format("unknown or not yet implemented method \"{}\" (available: {})", name, known));
}

std::vector<std::string> DataDirectories() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("IFL_DATA_DIR"); env != nullptr && *env != '\0') {
    dirs.emplace_back(env);
  }
  dirs.emplace_back("data");
  dirs.emplace_back(std::string(IFL_SOURCE_DIR) + "/data");
  return dirs;
}

}  // namespace ifl::methods
