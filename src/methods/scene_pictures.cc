#include "methods/scene_pictures.h"

#include "render/scene_renderer.h"

namespace ifl::methods {

Result<std::vector<llm::Image>> ScenePictures(const sim::Scene& scene,
                                              std::span<const sim::WorldState> states) {
  IFL_ASSIGN_OR_RETURN(
      auto renderer,
      render::SceneRenderer::Create(scene, {.width = kPictureWidth, .height = kPictureHeight}));
  std::vector<llm::Image> out;
  for (const sim::WorldState& state : states) {
    for (render::View view : render::kViews) {
      IFL_ASSIGN_OR_RETURN(render::Image image, renderer->Render(state, view));
      IFL_ASSIGN_OR_RETURN(std::string png, render::EncodePng(image));
      out.push_back(llm::Image{"image/png", llm::EncodeBase64(png)});
    }
  }
  return out;
}

}  // namespace ifl::methods
