#include "python/runtime_options.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

namespace ifl::python {

namespace {
// An object of this library, for dladdr to name the file it was loaded from.
const int kAnchor = 0;
}  // namespace

std::filesystem::path PackagedWorker() {
  if (const char* env = std::getenv("IFL_WORKER"); env != nullptr && *env != '\0') return {};
  Dl_info info{};
  if (dladdr(&kAnchor, &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  const std::filesystem::path module = std::filesystem::canonical(info.dli_fname, ec);
  if (ec) return {};
  const std::filesystem::path beside = module.parent_path() / "instructflow-worker";
  if (access(beside.c_str(), X_OK) == 0) return beside;
  return {};
}

program::RuntimeOptions PythonRuntimeOptions() {
  program::RuntimeOptions options;
  options.worker = PackagedWorker();
  return options;
}

}  // namespace ifl::python
