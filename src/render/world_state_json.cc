#include "render/world_state_json.h"

#include <fmt/format.h>

#include <cmath>

namespace ifl::render {

Result<sim::WorldState> WorldStateFromJson(const Json& j, std::string_view where) {
  const auto bad = [&](const std::string& what, const std::string& at) {
    return MakeError(ErrorCode::kParse, what, fmt::format("{}{}", where, at));
  };
  if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array()) {
    return bad("expected a tabletop state {\"objects\": [...], \"held\": ...}", "");
  }
  sim::WorldState state;
  const Json& objects = j["objects"];
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Json& o = objects[i];
    const std::string at = fmt::format("/objects/{}", i);
    if (!o.is_object() || !o.contains("name") || !o["name"].is_string()) {
      return bad("an object needs a \"name\"", at);
    }
    if (!o.contains("pose") || !o["pose"].is_array() || o["pose"].size() != 6) {
      return bad("\"pose\" must be [x, y, z, roll, pitch, yaw]", at + "/pose");
    }
    double v[6];
    for (std::size_t k = 0; k < 6; ++k) {
      if (!o["pose"][k].is_number() || !std::isfinite(o["pose"][k].get<double>())) {
        return bad("\"pose\" must be 6 finite numbers", at + "/pose");
      }
      v[k] = o["pose"][k].get<double>();
    }
    state.objects.push_back(
        {o["name"].get<std::string>(), Pose::FromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5])});
  }
  if (j.contains("held") && j["held"].is_string()) state.held = j["held"].get<std::string>();
  return state;
}

}  // namespace ifl::render
