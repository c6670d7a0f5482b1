// The physics twin of the Arrange-Blocks tabletop (UR5e + Robotiq 2F-85 on MuJoCo) with the
// PRoC3S primitives (protocol §2.8): pick [x, y, z] and place [x, y, z].
//
// TwinModel is immutable (one per scene, shared by every thread); Twin is the mutable state
// of one thread. Every sample starts from the complete initial state via Reset().
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/violation.h"
#include "sim/scene.h"
#include "sim/simulator.h"
#include "sim/ur5e.h"

struct mjModel_;
struct mjData_;

namespace ifl::sim {

struct TwinOptions {
  bool stability_check = false;   // on for Pyramid
  double drift_threshold = 0.04;  // m, "Unstable placement" above this
  double attach_radius = 0.025;   // m, object centre to tool tip when closing
  double hover_height = 0.15;     // m above the target (world z)
  double pick_offset = -0.005;    // tip z relative to the pick target
  double place_offset = 0.02;     // tip z relative to the place target
  double settle_max_time = 1.0;   // s of simulated time after a release
  std::string log_prefix = "[Twin]";
};

struct ObjectState {
  std::string name;
  Pose pose;
  Vec3 linear_velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

struct WorldState {
  std::vector<ObjectState> objects;  // in Scene order
  Joints joints = kHomeJoints;
  std::optional<std::string> held;   // name of the attached object, if any

  const ObjectState* Find(const std::string& name) const {
    for (const auto& o : objects) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }
};

class TwinModel {
 public:
  static Result<std::shared_ptr<const TwinModel>> Build(const Scene& scene,
                                                        const TwinOptions& options = {});
  ~TwinModel();
  TwinModel(const TwinModel&) = delete;
  TwinModel& operator=(const TwinModel&) = delete;

  const Scene& scene() const { return scene_; }
  const TwinOptions& options() const { return options_; }
  const std::string& mjcf() const { return mjcf_; }  // the generated model, for debugging
  const mjModel_* model() const { return model_; }

 private:
  TwinModel() = default;
  Scene scene_;
  TwinOptions options_;
  std::string mjcf_;
  mjModel_* model_ = nullptr;
};

class Twin final : public PlanSimulator {
 public:
  explicit Twin(std::shared_ptr<const TwinModel> model);
  ~Twin() override;
  Twin(const Twin&) = delete;
  Twin& operator=(const Twin&) = delete;

  void Reset() override;
  std::vector<Violation> Step(const Action& action, int index) override;
  WorldState State() const;

 private:
  std::shared_ptr<const TwinModel> model_;
  mjData_* data_ = nullptr;
};

// Execution mode (the paper's "real" run of a found plan): the same primitives with full
// physics at every step, and optional seeded Gaussian actuation noise on place poses.
struct ExecutionOptions {
  double place_noise_stddev = 0.0;  // m, per axis x and y
};

struct ExecutionResult {
  std::vector<std::vector<Violation>> step_violations;  // one entry per executed action
  WorldState final_state;
};

ExecutionResult Execute(const TwinModel& model, const Plan& plan, const ExecutionOptions& options,
                        Rng& rng);

}  // namespace ifl::sim
