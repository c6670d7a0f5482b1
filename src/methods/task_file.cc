#include "methods/task_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <cmath>
#include <set>

#include "core/check.h"
#include "domains/blocks/blocks_instance.h"
#include "domains/blocks/colors.h"
#include "domains/blocks/scene_generators.h"
#include "domains/drawing/drawing_instance.h"
#include "domains/drawing/drawing_task.h"
#include "domains/drawing/turtle_state.h"
#include "domains/scene_json.h"
#include "domains/scene_validation.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"

namespace ifl::methods {

namespace {

std::string At(const std::string& path, const toml::node* node) {
  if (node == nullptr) return path;
  const toml::source_region& r = node->source();
  return fmt::format("{}:{}:{}", path, r.begin.line, r.begin.column);
}

Error FileError(const std::string& where, std::string message) {
  return Error{ErrorCode::kParse, std::move(message), where};
}

Status KnownKeys(const toml::table& t, const std::string& path, std::string_view table,
                 std::initializer_list<std::string_view> keys) {
  for (const auto& [k, v] : t) {
    const std::string_view key = k.str();
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      return std::unexpected(FileError(
          At(path, &v),
          fmt::format("unknown key '{}' in {} (known: {})", key, table, fmt::join(keys, ", "))));
    }
  }
  return {};
}

Result<std::string> StringKey(const toml::table& t, std::string_view key, const std::string& path,
                              bool required, const toml::node* parent) {
  const toml::node* n = t.get(key);
  if (n == nullptr) {
    if (!required) return std::string();
    return std::unexpected(FileError(At(path, parent), fmt::format("missing key '{}'", key)));
  }
  if (!n->is_string()) {
    return std::unexpected(FileError(At(path, n), fmt::format("'{}' must be a string", key)));
  }
  return std::string(*n->value<std::string>());
}

Result<double> NumberNode(const toml::node& n, const std::string& path, std::string_view what) {
  std::optional<double> v = n.value<double>();
  if (!v || !(n.is_floating_point() || n.is_integer())) {
    return std::unexpected(FileError(At(path, &n), fmt::format("{} must be a number", what)));
  }
  if (!std::isfinite(*v)) {
    return std::unexpected(
        FileError(At(path, &n), fmt::format("{} must be finite, got {}", what, *v)));
  }
  return *v;
}

Result<std::vector<std::string>> StringList(const toml::table& t, std::string_view key,
                                            const std::string& path) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  if (a == nullptr) {
    return std::unexpected(
        FileError(At(path, n), fmt::format("'{}' must be an array of strings", key)));
  }
  for (const toml::node& e : *a) {
    if (!e.is_string()) {
      return std::unexpected(FileError(At(path, &e), fmt::format("'{}' must hold strings", key)));
    }
    out.push_back(*e.value<std::string>());
  }
  return out;
}

// An inline [[scene.objects]] entry as scene-JSON (scene_json.h): name, category, color, and
// either pose = [x, y, z, roll, pitch, yaw] or position = [x, y, z] with optional yaw.
Result<Json> ObjectJson(const toml::table& o, const std::string& path) {
  IFL_TRY(KnownKeys(o, path, "scene.objects",
                    {"name", "category", "color", "pose", "position", "yaw"}));
  Json j;
  IFL_ASSIGN_OR_RETURN(std::string name, StringKey(o, "name", path, true, &o));
  IFL_ASSIGN_OR_RETURN(std::string category, StringKey(o, "category", path, true, &o));
  IFL_ASSIGN_OR_RETURN(std::string color, StringKey(o, "color", path, true, &o));
  if (!sim::ObjectKindFromName(category)) {
    return std::unexpected(FileError(
        At(path, o.get("category")),
        fmt::format("unknown category '{}' (block, bowl, banana, strawberry, potted_meat_can, "
                    "apple, pear, power_drill)",
                    category)));
  }
  if (!blocks::ColorRgba(color)) {
    return std::unexpected(
        FileError(At(path, o.get("color")), fmt::format("unknown colour '{}' (known: {})", color,
                                                        fmt::join(blocks::ColorNames(), ", "))));
  }
  std::vector<double> pose;
  const toml::node* pn = o.get("pose");
  const toml::node* xn = o.get("position");
  if ((pn == nullptr) == (xn == nullptr)) {
    return std::unexpected(FileError(
        At(path, &o),
        fmt::format(
            "{}: give exactly one of pose = [x, y, z, roll, pitch, yaw] or position = [x, y, z]",
            name)));
  }
  const toml::node* arr = pn != nullptr ? pn : xn;
  const std::size_t want = pn != nullptr ? 6 : 3;
  const toml::array* a = arr->as_array();
  if (a == nullptr || a->size() != want) {
    return std::unexpected(
        FileError(At(path, arr), fmt::format("{}: expected an array of {} numbers", name, want)));
  }
  for (const toml::node& e : *a) {
    IFL_ASSIGN_OR_RETURN(double v, NumberNode(e, path, fmt::format("{} pose value", name)));
    pose.push_back(v);
  }
  if (want == 3) {
    double yaw = 0.0;
    if (const toml::node* y = o.get("yaw")) {
      IFL_ASSIGN_OR_RETURN(yaw, NumberNode(*y, path, "yaw"));
    }
    pose.insert(pose.end(), {0.0, 0.0, yaw});
  }
  j["name"] = name;
  j["category"] = category;
  j["color"] = color;
  j["pose"] = pose;
  return j;
}

Result<Json> ObstacleJson(const toml::table& o, const std::string& path) {
  IFL_TRY(KnownKeys(o, path, "scene.obstacles", {"name", "x", "y", "radius", "color"}));
  Json j;
  IFL_ASSIGN_OR_RETURN(std::string name, StringKey(o, "name", path, true, &o));
  IFL_ASSIGN_OR_RETURN(std::string color, StringKey(o, "color", path, true, &o));
  j["name"] = name;
  j["color"] = color;
  for (auto [key, out] : {std::pair{"x", "x_pos"}, {"y", "y_pos"}, {"radius", "radius"}}) {
    const toml::node* n = o.get(key);
    if (n == nullptr)
      return std::unexpected(
          FileError(At(path, &o), fmt::format("{}: missing key '{}'", name, key)));
    IFL_ASSIGN_OR_RETURN(double v, NumberNode(*n, path, fmt::format("{} {}", name, key)));
    j[out] = v;
  }
  return j;
}

Result<SceneGenerator> GeneratorSpec(const toml::table& g, const std::string& path) {
  IFL_TRY(KnownKeys(g, path, "scene.generate", {"bowls", "blocks", "stacks", "spacing"}));
  SceneGenerator spec;
  IFL_ASSIGN_OR_RETURN(spec.bowls, StringList(g, "bowls", path));
  IFL_ASSIGN_OR_RETURN(spec.blocks, StringList(g, "blocks", path));
  for (const auto* list : {&spec.bowls, &spec.blocks}) {
    for (const std::string& c : *list) {
      if (!blocks::ColorRgba(c)) {
        return std::unexpected(
            FileError(At(path, &g), fmt::format("unknown colour '{}' (known: {})", c,
                                                fmt::join(blocks::ColorNames(), ", "))));
      }
    }
  }
  if (const toml::node* s = g.get("stacks")) {
    const toml::array* a = s->as_array();
    if (a == nullptr)
      return std::unexpected(FileError(At(path, s), "'stacks' must be an array of heights"));
    int total = 0;
    for (const toml::node& e : *a) {
      std::optional<std::int64_t> h = e.value<std::int64_t>();
      if (!e.is_integer() || !h || *h < 1 || *h > 6) {
        return std::unexpected(FileError(At(path, &e), "a stack height is an integer from 1 to 6"));
      }
      spec.stacks.push_back(int(*h));
      total += int(*h);
    }
    if (total > int(spec.blocks.size())) {
      return std::unexpected(FileError(
          At(path, s),
          fmt::format("the stacks need {} blocks; 'blocks' lists {}", total, spec.blocks.size())));
    }
  }
  if (const toml::node* s = g.get("spacing")) {
    IFL_ASSIGN_OR_RETURN(spec.spacing, NumberNode(*s, path, "spacing"));
    if (spec.spacing < 0.05 || spec.spacing > 0.3) {
      return std::unexpected(FileError(At(path, s), "spacing must be between 0.05 and 0.3 m"));
    }
  }
  const std::size_t n = spec.bowls.size() + spec.blocks.size();
  if (n == 0)
    return std::unexpected(
        FileError(At(path, &g), "the generator makes no objects (give bowls or blocks)"));
  if (int(n) > domains::kMaxSceneObjects) {
    return std::unexpected(FileError(
        At(path, &g),
        fmt::format("{} objects; a scene holds at most {}", n, domains::kMaxSceneObjects)));
  }
  return spec;
}

std::string DefaultBase(std::string_view domain) {
  if (domain == "drawing") return "star";
  if (domain == "ycb") return "ycb-packing";
  return "unstack";
}

}  // namespace

Result<sim::Scene> GenerateScene(const SceneGenerator& spec, std::uint64_t seed) {
  std::vector<blocks::ObjectSpec> specs;
  for (const std::string& c : spec.bowls) specs.push_back({c, sim::ObjectKind::kBowl});
  // Stacked blocks share their site: only the bottom of each stack takes a spawn site.
  std::vector<std::string> singles;
  std::size_t next = 0;
  std::vector<std::vector<std::string>> stacks;
  for (int h : spec.stacks) {
    stacks.emplace_back(spec.blocks.begin() + std::ptrdiff_t(next),
                        spec.blocks.begin() + std::ptrdiff_t(next + std::size_t(h)));
    next += std::size_t(h);
  }
  for (const auto& s : stacks) specs.push_back({s[0], sim::ObjectKind::kBlock});
  for (std::size_t i = next; i < spec.blocks.size(); ++i)
    specs.push_back({spec.blocks[i], sim::ObjectKind::kBlock});
  Rng rng(seed);
  IFL_ASSIGN_OR_RETURN(sim::Scene scene, blocks::GenerateSpreadScene(specs, spec.spacing, rng));
  int index = int(scene.objects.size());
  for (std::size_t s = 0; s < stacks.size(); ++s) {
    // The bottom's position by value: push_back below may move scene.objects.
    const Vec3 bottom = scene.objects[spec.bowls.size() + s].pose.position;
    for (std::size_t k = 1; k < stacks[s].size(); ++k) {
      scene.objects.push_back(
          blocks::MakeObject(index++, {stacks[s][k], sim::ObjectKind::kBlock}, bottom.x(),
                             bottom.y(), blocks::kBlockRestZ + sim::kBlockSize * double(k)));
    }
  }
  return scene;
}

Json TaskFile::ToJson() const {
  Json j{{"path", path},
         {"name", name},
         {"domain", domain},
         {"goal", goal},
         {"base", base},
         {"budget", {{"samples", budget.paper_samples}, {"max_env_steps", budget.max_env_steps}}},
         {"stability_check", stability_check}};
  Json preds = Json::array();
  for (const constraints::Formula& f : predicates) preds.push_back(f.text);
  j["predicates"] = preds;
  if (scene) j["scene"] = *scene;
  if (generator) {
    j["generate"] = {{"bowls", generator->bowls},
                     {"blocks", generator->blocks},
                     {"stacks", generator->stacks},
                     {"spacing", generator->spacing}};
  }
  if (!plan.empty()) j["plan"] = plan;
  return j;
}

Result<TaskFile> LoadTaskFile(const std::filesystem::path& file) {
  const std::string path = file.string();
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    if (!std::filesystem::exists(file)) {
      return MakeError(ErrorCode::kNotFound, "no such task file", path);
    }
    return MakeError(ErrorCode::kParse, std::string(e.description()),
                     fmt::format("{}:{}:{}", path, e.source().begin.line, e.source().begin.column));
  }
  IFL_TRY(KnownKeys(
      root, path, "the task file",
      {"name", "domain", "goal", "base", "scene", "budget", "twin", "predicates", "plan"}));
  TaskFile t;
  t.path = path;
  IFL_ASSIGN_OR_RETURN(t.name, StringKey(root, "name", path, true, &root));
  if (t.name.empty() || t.name.find_first_of(" /\t") != std::string::npos) {
    return std::unexpected(
        FileError(At(path, root.get("name")), "'name' must be one word (no spaces or '/')"));
  }
  if (domains::FindEntry(t.name) != nullptr) {
    return std::unexpected(
        FileError(At(path, root.get("name")),
                  fmt::format("'{}' is a catalog task; give the task file its own name", t.name)));
  }
  IFL_ASSIGN_OR_RETURN(t.domain, StringKey(root, "domain", path, true, &root));
  if (t.domain != "blocks" && t.domain != "ycb" && t.domain != "drawing") {
    return std::unexpected(
        FileError(At(path, root.get("domain")),
                  fmt::format("unknown domain '{}' (blocks, ycb, drawing)", t.domain)));
  }
  IFL_ASSIGN_OR_RETURN(t.goal, StringKey(root, "goal", path, true, &root));
  if (t.goal.find_first_not_of(" \t\n") == std::string::npos) {
    return std::unexpected(FileError(At(path, root.get("goal")), "'goal' is empty"));
  }
  IFL_ASSIGN_OR_RETURN(t.base, StringKey(root, "base", path, false, &root));
  if (t.base.empty()) t.base = DefaultBase(t.domain);
  const domains::CatalogEntry* base = domains::FindEntry(t.base);
  if (base == nullptr || base->info.domain != t.domain) {
    return std::unexpected(
        FileError(At(path, root.get("base")),
                  fmt::format("'{}' is not a {} task of the catalog", t.base, t.domain)));
  }
  t.budget = base->info.budget;
  if (const toml::node* b = root.get("budget")) {
    const toml::table* bt = b->as_table();
    if (bt == nullptr) return std::unexpected(FileError(At(path, b), "[budget] must be a table"));
    IFL_TRY(KnownKeys(*bt, path, "[budget]", {"samples", "max_env_steps"}));
    for (auto [key, target] : {std::pair{"samples", &t.budget.paper_samples},
                               {"max_env_steps", &t.budget.max_env_steps}}) {
      if (const toml::node* n = bt->get(key)) {
        std::optional<std::int64_t> v = n->value<std::int64_t>();
        if (!n->is_integer() || !v || *v < 1 || *v > 1000000) {
          return std::unexpected(FileError(
              At(path, n), fmt::format("'{}' must be an integer from 1 to 1000000", key)));
        }
        *target = int(*v);
      }
    }
    t.budget.protocol_samples = t.budget.paper_samples;
  }
  if (const toml::node* tw = root.get("twin")) {
    const toml::table* tt = tw->as_table();
    if (tt == nullptr) return std::unexpected(FileError(At(path, tw), "[twin] must be a table"));
    IFL_TRY(KnownKeys(*tt, path, "[twin]", {"stability_check"}));
    if (const toml::node* s = tt->get("stability_check")) {
      if (!s->is_boolean())
        return std::unexpected(FileError(At(path, s), "'stability_check' must be true or false"));
      t.stability_check = *s->value<bool>();
    }
  }
  IFL_ASSIGN_OR_RETURN(std::vector<std::string> preds, StringList(root, "predicates", path));
  if (const toml::array* pa = root["predicates"].as_array()) {
    for (std::size_t i = 0; i < preds.size(); ++i) {
      const toml::source_region& r = (*pa)[i].source();
      IFL_ASSIGN_OR_RETURN(
          constraints::Formula f,
          constraints::ParseFormula(preds[i], fmt::format("{}:{}", path, r.begin.line)));
      t.predicates.push_back(std::move(f));
    }
  }
  IFL_ASSIGN_OR_RETURN(t.plan, StringKey(root, "plan", path, false, &root));
  const std::filesystem::path dir = file.parent_path();
  if (!t.plan.empty() && std::filesystem::path(t.plan).is_relative())
    t.plan = (dir / t.plan).string();

  // The scene.
  const toml::node* sn = root.get("scene");
  if (sn == nullptr) {
    if (t.domain != "drawing") {
      return std::unexpected(
          FileError(At(path, &root), "missing [scene] (objects, file or generate)"));
    }
    return t;  // the catalog's seeded drawing scenes
  }
  const toml::table* st = sn->as_table();
  if (st == nullptr) return std::unexpected(FileError(At(path, sn), "[scene] must be a table"));
  IFL_TRY(KnownKeys(*st, path, "[scene]", {"objects", "obstacles", "file", "generate"}));
  const int sources = int(st->contains("objects") || st->contains("obstacles")) +
                      int(st->contains("file")) + int(st->contains("generate"));
  if (sources != 1) {
    return std::unexpected(FileError(
        At(path, sn), "give exactly one scene source: objects (or obstacles), file, or generate"));
  }
  const std::string scene_where = At(path, sn);
  if (const toml::node* f = st->get("file")) {
    if (!f->is_string()) return std::unexpected(FileError(At(path, f), "'file' must be a path"));
    std::filesystem::path p = *f->value<std::string>();
    if (p.is_relative()) p = dir / p;
    auto text = ReadFile(p);
    if (!text) return std::unexpected(text.error().WithContext(At(path, f)));
    IFL_ASSIGN_OR_RETURN(Json j, ParseJson(*text, p.string()));
    t.scene = std::move(j);
  } else if (const toml::node* g = st->get("generate")) {
    if (t.domain != "blocks")
      return std::unexpected(FileError(At(path, g), "scene.generate makes blocks scenes only"));
    const toml::table* gt = g->as_table();
    if (gt == nullptr)
      return std::unexpected(FileError(At(path, g), "[scene.generate] must be a table"));
    IFL_ASSIGN_OR_RETURN(SceneGenerator spec, GeneratorSpec(*gt, path));
    t.generator = std::move(spec);
  } else if (const toml::node* objs = st->get("objects")) {
    if (t.domain == "drawing")
      return std::unexpected(
          FileError(At(path, objs), "a drawing scene has obstacles, not objects"));
    const toml::array* a = objs->as_array();
    if (a == nullptr)
      return std::unexpected(FileError(
          At(path, objs), "scene.objects must be an array of tables ([[scene.objects]])"));
    Json list = Json::array();
    std::set<std::string> names;
    for (const toml::node& e : *a) {
      const toml::table* ot = e.as_table();
      if (ot == nullptr)
        return std::unexpected(FileError(At(path, &e), "each scene object is a table"));
      IFL_ASSIGN_OR_RETURN(Json o, ObjectJson(*ot, path));
      if (!names.insert(o["name"].get<std::string>()).second) {
        return std::unexpected(FileError(
            At(path, &e), fmt::format("duplicate object name '{}'", o["name"].get<std::string>())));
      }
      list.push_back(std::move(o));
    }
    t.scene = Json{{"objects", std::move(list)}};
  } else if (const toml::node* obs = st->get("obstacles")) {
    if (t.domain != "drawing")
      return std::unexpected(FileError(At(path, obs), "obstacles belong to drawing scenes"));
    const toml::array* a = obs->as_array();
    if (a == nullptr)
      return std::unexpected(FileError(
          At(path, obs), "scene.obstacles must be an array of tables ([[scene.obstacles]])"));
    Json list = Json::array();
    for (const toml::node& e : *a) {
      const toml::table* ot = e.as_table();
      if (ot == nullptr)
        return std::unexpected(FileError(At(path, &e), "each obstacle is a table"));
      IFL_ASSIGN_OR_RETURN(Json o, ObstacleJson(*ot, path));
      list.push_back(std::move(o));
    }
    t.scene = Json{{"domain", "drawing"}, {"obstacles", std::move(list)}};
  }
  // Validate a fixed scene now (a generated one when it is drawn).
  if (t.scene) {
    if (t.domain == "drawing") {
      IFL_ASSIGN_OR_RETURN(drawing::TurtleState s,
                           drawing::TurtleStateFromJson(*t.scene, scene_where));
      IFL_TRY(domains::ValidateDrawingScene(s, scene_where));
    } else {
      IFL_ASSIGN_OR_RETURN(sim::Scene s, domains::SceneFromJson(*t.scene, scene_where));
      IFL_TRY(domains::ValidateTabletopScene(s, scene_where));
    }
  } else if (t.generator) {
    IFL_ASSIGN_OR_RETURN(sim::Scene s, GenerateScene(*t.generator, 0));
    IFL_TRY(domains::ValidateTabletopScene(s, scene_where));
  }
  return t;
}

Result<std::unique_ptr<domains::TaskInstance>> MakeTaskFileInstance(
    const TaskFile& file, std::uint64_t seed, const domains::InstanceOptions& options,
    std::shared_ptr<llm::Provider> judge, const std::string& judge_spec) {
  const domains::CatalogEntry* base = domains::FindEntry(file.base);
  IFL_CHECK(base != nullptr, "task file {} names an unknown base {}", file.path, file.base);
  GoalOptions goal;
  goal.goal = file.goal;
  goal.name = file.name;
  goal.predicates = file.predicates;
  goal.judge = std::move(judge);
  goal.judge_spec = judge_spec;
  goal.judge_seed = seed;
  goal.budget = file.budget;
  std::unique_ptr<domains::TaskInstance> inner;
  if (file.domain == "drawing") {
    if (file.scene) {
      IFL_ASSIGN_OR_RETURN(inner, base->load(*file.scene, file.path, options));
    } else {
      IFL_ASSIGN_OR_RETURN(inner, base->instantiate(seed, options));
    }
  } else {
    IFL_CHECK(base->tabletop != nullptr, "base {} is not a tabletop task", file.base);
    auto task = std::make_shared<domains::Task>(*base->tabletop);
    task->name = file.name;
    task->goal = file.goal;
    task->budget = file.budget;
    task->twin_options.stability_check = file.stability_check;
    sim::Scene scene;
    if (file.scene) {
      IFL_ASSIGN_OR_RETURN(scene, domains::SceneFromJson(*file.scene, file.path));
    } else {
      IFL_ASSIGN_OR_RETURN(scene, GenerateScene(*file.generator, seed));
      IFL_TRY(domains::ValidateTabletopScene(
          scene, fmt::format("{}: scene for seed {}", file.path, seed)));
    }
    IFL_ASSIGN_OR_RETURN(inner, blocks::MakeTabletopInstance(*task, std::move(scene),
                                                             file.scene ? 0 : seed, options));
    goal.keep_alive = task;
  }
  return WithGoal(std::move(inner), std::move(goal));
}

}  // namespace ifl::methods
