#include "methods/task_inputs.h"

#include <fmt/core.h>

#include "agents/prompt_library.h"
#include "methods/scene_pictures.h"
#include "render/scene_renderer.h"

namespace ifl::methods {

Result<agents::TaskInputs> MakeTaskInputs(const domains::TaskInstance& instance,
                                          const domains::ProgramApi& api, bool vision) {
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
  if (vision) {
    if (inputs.scene == nullptr) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("--vision: task {} (domain {}) has no tabletop scene to draw",
                                   instance.info().name, instance.info().domain));
    }
    const sim::WorldState initial[] = {render::InitialState(*inputs.scene)};
    auto pictures = ScenePictures(*inputs.scene, initial);
    if (!pictures) {
      return std::unexpected(pictures.error().WithContext("--vision: the initial-scene pictures"));
    }
    inputs.scene_pictures = std::move(*pictures);
  }
  return inputs;
}

}  // namespace ifl::methods
