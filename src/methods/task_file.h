// Task files: an own task in TOML (docs/own-tasks.md). A file names the task, its domain
// (blocks, ycb, drawing), the goal in words, the scene — inline objects, a scene JSON file, or
// a seeded generator spec — the budget, twin options and optional goal predicates in the
// constraint notation. Every error is one line located as "<file>:<line>:<column>".
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "constraints/evaluator.h"
#include "core/error.h"
#include "core/json.h"
#include "domains/task.h"
#include "domains/task_instance.h"
#include "methods/goal_instance.h"

namespace ifl::methods {

// [scene.generate]: bowls and blocks (colours) spread like the catalog's scenes, then the
// first blocks stacked into towers of the given heights.
struct SceneGenerator {
  std::vector<std::string> bowls;
  std::vector<std::string> blocks;
  std::vector<int> stacks;
  double spacing = 0.125;
};

struct TaskFile {
  std::string path;
  std::string name;
  std::string domain;  // blocks, ycb, drawing
  std::string goal;
  std::string base;  // the catalog task whose skills and program API the task uses
  // Exactly one scene source: `scene` (inline objects or a scene file, loaded and validated),
  // or `generator` (blocks only; drawn per seed); drawing without either uses the catalog's
  // seeded drawing scenes.
  std::optional<Json> scene;
  std::optional<SceneGenerator> generator;
  domains::Budget budget;
  bool stability_check = false;
  std::vector<constraints::Formula> predicates;
  std::string plan;  // optional: a hand-written plan file (relative paths resolved)

  // A short description for `tasks list` and `tasks show`.
  Json ToJson() const;
};

// Parses and validates the file: the keys, the scene (scene_validation.h), the predicates.
Result<TaskFile> LoadTaskFile(const std::filesystem::path& path);

// The instance of the task for `seed` (the seed draws a generated scene; a fixed scene ignores
// it). `judge` is the judge model for goals the predicates cannot decide (null: none).
Result<std::unique_ptr<domains::TaskInstance>> MakeTaskFileInstance(
    const TaskFile& file, std::uint64_t seed, const domains::InstanceOptions& options,
    std::shared_ptr<llm::Provider> judge, const std::string& judge_spec);

// The scene of a generator spec for `seed` (deterministic per seed).
Result<sim::Scene> GenerateScene(const SceneGenerator& spec, std::uint64_t seed);

}  // namespace ifl::methods
