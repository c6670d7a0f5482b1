// The domain-neutral view of one seeded scene of one task, for the methods and the benchmark:
// the text and program API shown to agents, a factory of plan simulators for CCSP threads,
// plan validation, and execution of a found plan with its goal check. Blocks and YCB wrap a
// tabletop Task (task.h); drawing has its own. Instances come from the catalog (task_catalog.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "core/json.h"
#include "core/rng.h"
#include "core/violation.h"
#include "domains/program_api.h"
#include "domains/task.h"
#include "sim/scene.h"
#include "sim/simulator.h"
#include "sim/twin.h"

namespace ifl::domains {

// The per-task facts every domain shares (a Task's first fields, without the tabletop parts).
struct TaskInfo {
  std::string name;                 // "star", "unstack"; the CLI's --task value
  std::string domain;               // "blocks", "drawing", "ycb"
  std::vector<std::string> suites;  // e.g. {"paper"}; the domain name is a suite too
  std::string goal;                 // the natural-language goal given to the planner
  Budget budget;
};

// Choices made when an instance is created (the benchmark's per-run configuration).
struct InstanceOptions {
  // Drawing: simulators are the embodied twin (UR5e reachability, the paper's runs) instead
  // of the planar one. Other domains ignore it.
  bool embodied = false;
  // Tabletop YCB: build YCB objects from the real meshes under this dataset folder
  // (<id>_<name>/google_16k/nontextured.ply) instead of primitive compounds. Empty: primitives.
  std::string ycb_mesh_dir = {};
};

// Execution of a found plan (the paper's "real" run after CCSP).
struct ExecutionRequest {
  double place_noise_stddev = 0.0;  // blocks: m on executed place x, y; drawing: ignored
  std::uint64_t seed = 0;  // the noise stream is Rng::Derive({seed, "exec"}): pass the episode seed
};

struct Outcome {
  std::vector<std::vector<Violation>> step_violations;  // one entry per executed action
  int executed_actions = 0;                             // min(plan size, budget.max_env_steps)
  Json final_state;  // blocks: {"objects": [{"name", "pose"}], "held"}; drawing: ToJson
  GoalResult goal;
  // Tabletop domains: the final world state (for the computed diagnostics); drawing: empty.
  std::optional<sim::WorldState> world_state;
};

class TaskInstance {
 public:
  virtual ~TaskInstance() = default;

  const TaskInfo& info() const { return info_; }
  std::uint64_t seed() const { return seed_; }  // 0 for an instance loaded from a scene file

  // The state text a model sees (RavenBelief(...) or TurtleState(...)), of the observed
  // state: the truth, or its noisy copy after WithObservationNoise.
  virtual std::string StateText() const = 0;
  // The program API (prelude + domain file) with the observed initial state.
  virtual ProgramApi MakeProgramApi() const = 0;
  // Tabletop domains (blocks, YCB): the observed scene, for the agents' exact spatial and
  // density reasoning and the failure diagnostics. Null for drawing.
  virtual const sim::Scene* ObservedTabletopScene() const { return nullptr; }
  // The true scene as JSON (the scene file format; LoadInstance reads it back).
  virtual OrderedJson SceneJson() const = 0;
  // The observed scene as JSON (equal to SceneJson() without observation noise).
  virtual OrderedJson ObservedSceneJson() const = 0;

  // A fresh simulator of the TRUE scene, already Reset(). Thread-safe: CCSP threads each call
  // it once. Blocks: sim::Twin over a shared model; drawing: the planar or embodied twin.
  virtual std::unique_ptr<sim::PlanSimulator> MakeSimulator() const = 0;
  // Skill names, arities and parameter types; errors are located as "<where>[i]".
  virtual Status ValidatePlan(const Plan& plan, std::string_view where) const = 0;
  // Executes the first budget.max_env_steps actions on the true scene and judges the goal.
  // Blocks: sim::Execute (full physics, seeded place noise); drawing: the lines are replayed
  // on the canvas (every line is drawn, violating or not, as the twin does).
  virtual Result<Outcome> Execute(const Plan& plan, const ExecutionRequest& request) const = 0;

  // A copy whose observed state (StateText, MakeProgramApi, ObservedSceneJson) has Gaussian
  // noise of `stddev` on every object's x and y (blocks/YCB: metres; drawing: canvas units,
  // obstacle centres), drawn from `rng`. Simulators and execution keep the truth.
  virtual std::unique_ptr<TaskInstance> WithObservationNoise(double stddev, Rng& rng) const = 0;

 protected:
  TaskInstance(TaskInfo info, std::uint64_t seed) : info_(std::move(info)), seed_(seed) {}
  TaskInstance(const TaskInstance&) = default;

 private:
  TaskInfo info_;
  std::uint64_t seed_ = 0;
};

}  // namespace ifl::domains
