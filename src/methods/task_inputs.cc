#include "methods/task_inputs.h"

#include <fmt/core.h>

#include "agents/prompt_library.h"

namespace ifl::methods {

Result<agents::TaskInputs> MakeTaskInputs(const domains::TaskInstance& instance,
                                          const domains::ProgramApi& api) {
  agents::TaskInputs inputs;
  inputs.goal = instance.info().goal;
  inputs.state_text = instance.StateText();
  inputs.scene = instance.ObservedTabletopScene();
  auto preamble = agents::SharedPreamble(instance.info().domain, api.python_source);
  if (!preamble) {
    return std::unexpected(preamble.error().WithContext(
        fmt::format("task {} (domain {})", instance.info().name, instance.info().domain)));
  }
  inputs.preamble = std::move(*preamble);
  return inputs;
}

}  // namespace ifl::methods
