// The scene JSON loader (`--scene FILE`, task files): JSON text, then every field validated
// (domains/scene_json.h), and an accepted scene written back and read again.
#include "domains/scene_json.h"

#include <cstddef>
#include <cstdint>

#include "core/json.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ifl::fuzz::AsText(data, size);
  auto json = ifl::ParseJson(text, "scene.json");
  if (!json) return 0;
  auto scene = ifl::domains::SceneFromJson(*json, "scene.json");
  if (scene) {
    const ifl::Json again = ifl::domains::SceneToJson(*scene);
    (void)ifl::domains::SceneFromJson(again, "again");
  } else {
    (void)scene.error().ToString();
  }
  return 0;
}
