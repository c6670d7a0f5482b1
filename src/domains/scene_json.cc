#include "domains/scene_json.h"

#include <fmt/format.h>

#include <set>

#include "domains/blocks/colors.h"

namespace ifl::domains {

namespace {

OrderedJson PoseToJson(const Pose& pose) {
  const auto e = pose.Euler();
  return OrderedJson::array(
      {pose.position.x(), pose.position.y(), pose.position.z(), e[0], e[1], e[2]});
}

OrderedJson RgbaToJson(const sim::Rgba& c) { return OrderedJson::array({c[0], c[1], c[2], c[3]}); }

Result<std::vector<double>> Numbers(const Json& j, std::string_view key, std::size_t n,
                                    const std::string& where) {
  auto it = j.find(key);
  if (it == j.end()) {
    return MakeError(ErrorCode::kParse, fmt::format("missing field '{}'", key), where);
  }
  const std::string at = fmt::format("{}.{}", where, key);
  if (!it->is_array() || it->size() != n) {
    return MakeError(ErrorCode::kParse, fmt::format("expected an array of {} numbers", n), at);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(*it)[i].is_number()) {
      return MakeError(ErrorCode::kParse, "expected a number", fmt::format("{}[{}]", at, i));
    }
    out.push_back((*it)[i].get<double>());
  }
  return out;
}

Result<Pose> PoseField(const Json& j, const std::string& where) {
  IFL_ASSIGN_OR_RETURN(auto v, Numbers(j, "pose", 6, where));
  return Pose::FromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
}

Result<sim::Rgba> RgbaField(const Json& j, const std::string& where) {
  IFL_ASSIGN_OR_RETURN(auto v, Numbers(j, "rgba", 4, where));
  return sim::Rgba{v[0], v[1], v[2], v[3]};
}

Result<sim::SceneObject> ObjectFromJson(const Json& j, const std::string& where) {
  sim::SceneObject o;
  IFL_ASSIGN_OR_RETURN(o.name, Field<std::string>(j, "name", where));
  IFL_ASSIGN_OR_RETURN(std::string category, Field<std::string>(j, "category", where));
  if (auto kind = sim::ObjectKindFromName(category)) {
    o.kind = *kind;
  } else {
    return MakeError(ErrorCode::kParse,
                     fmt::format("unknown category '{}' (expected block, bowl, banana, "
                                 "strawberry, potted_meat_can, apple, pear or power_drill)",
                                 category),
                     where + ".category");
  }
  IFL_ASSIGN_OR_RETURN(o.color, Field<std::string>(j, "color", where));
  if (j.contains("rgba")) {
    IFL_ASSIGN_OR_RETURN(o.rgba, RgbaField(j, where));
  } else if (auto rgba = blocks::ColorRgba(o.color)) {
    o.rgba = *rgba;
  } else {
    return MakeError(ErrorCode::kParse,
                     fmt::format("unknown colour '{}' and no 'rgba' given", o.color),
                     where + ".color");
  }
  IFL_ASSIGN_OR_RETURN(o.pose, PoseField(j, where));
  return o;
}

Result<sim::Fixture> FixtureFromJson(const Json& j, const std::string& where) {
  sim::Fixture f;
  IFL_ASSIGN_OR_RETURN(f.name, Field<std::string>(j, "name", where));
  IFL_ASSIGN_OR_RETURN(f.pose, PoseField(j, where));
  IFL_ASSIGN_OR_RETURN(auto h, Numbers(j, "half_extents", 3, where));
  f.half_extents = Vec3(h[0], h[1], h[2]);
  if (j.contains("rgba")) {
    IFL_ASSIGN_OR_RETURN(f.rgba, RgbaField(j, where));
  }
  if (j.contains("collides")) {
    IFL_ASSIGN_OR_RETURN(f.collides, Field<bool>(j, "collides", where));
  }
  return f;
}

}  // namespace

OrderedJson SceneToJson(const sim::Scene& scene) {
  OrderedJson objects = OrderedJson::array();
  for (const sim::SceneObject& o : scene.objects) {
    OrderedJson j;
    j["name"] = o.name;
    j["category"] = sim::ObjectKindName(o.kind);
    j["color"] = o.color;
    j["rgba"] = RgbaToJson(o.rgba);
    j["pose"] = PoseToJson(o.pose);
    objects.push_back(std::move(j));
  }
  OrderedJson fixtures = OrderedJson::array();
  for (const sim::Fixture& f : scene.fixtures) {
    OrderedJson j;
    j["name"] = f.name;
    j["pose"] = PoseToJson(f.pose);
    j["half_extents"] =
        OrderedJson::array({f.half_extents.x(), f.half_extents.y(), f.half_extents.z()});
    j["rgba"] = RgbaToJson(f.rgba);
    j["collides"] = f.collides;
    fixtures.push_back(std::move(j));
  }
  OrderedJson out;
  out["objects"] = std::move(objects);
  out["fixtures"] = std::move(fixtures);
  // The YCB objects' geometry source (sim::Scene::ycb_mesh_dir), only when it is not the
  // primitive compounds.
  if (!scene.ycb_mesh_dir.empty()) out["ycb_mesh_dir"] = scene.ycb_mesh_dir;
  return out;
}

Result<sim::Scene> SceneFromJson(const Json& j, std::string_view source) {
  const std::string root(source);
  if (!j.is_object()) return MakeError(ErrorCode::kParse, "expected a JSON object", root);
  auto objects = j.find("objects");
  if (objects == j.end() || !objects->is_array()) {
    return MakeError(ErrorCode::kParse, "missing array field 'objects'", root);
  }
  sim::Scene scene;
  std::set<std::string> names;
  for (std::size_t i = 0; i < objects->size(); ++i) {
    const std::string where = fmt::format("{}:objects[{}]", root, i);
    IFL_ASSIGN_OR_RETURN(sim::SceneObject o, ObjectFromJson((*objects)[i], where));
    if (!names.insert(o.name).second) {
      return MakeError(ErrorCode::kParse, fmt::format("duplicate object name '{}'", o.name),
                       where + ".name");
    }
    scene.objects.push_back(std::move(o));
  }
  if (auto fixtures = j.find("fixtures"); fixtures != j.end()) {
    if (!fixtures->is_array()) {
      return MakeError(ErrorCode::kParse, "'fixtures' must be an array", root + ":fixtures");
    }
    for (std::size_t i = 0; i < fixtures->size(); ++i) {
      const std::string where = fmt::format("{}:fixtures[{}]", root, i);
      IFL_ASSIGN_OR_RETURN(sim::Fixture f, FixtureFromJson((*fixtures)[i], where));
      scene.fixtures.push_back(std::move(f));
    }
  }
  if (auto dir = j.find("ycb_mesh_dir"); dir != j.end()) {
    if (!dir->is_string()) {
      return MakeError(ErrorCode::kParse, "'ycb_mesh_dir' must be a string",
                       root + ":ycb_mesh_dir");
    }
    scene.ycb_mesh_dir = dir->get<std::string>();
  }
  return scene;
}

Result<sim::Scene> LoadSceneFile(const std::filesystem::path& path) {
  IFL_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  IFL_ASSIGN_OR_RETURN(Json j, ParseJson(text, path.string()));
  return SceneFromJson(j, path.string());
}

}  // namespace ifl::domains
