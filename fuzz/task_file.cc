// The task-file loader (`--task FILE.toml`, docs/own-tasks.md): TOML, the keys, the scene
// (inline or a file next to it), the predicates in the constraint notation.
#include "methods/task_file.h"

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ifl::fuzz::WriteScratch("task.toml", ifl::fuzz::AsText(data, size));
  if (auto task = ifl::methods::LoadTaskFile(path)) {
    (void)task->ToJson().dump();
  } else {
    (void)task.error().ToString();
  }
  return 0;
}
