// The physics twin of the Arrange-Blocks and Arrange-YCB tabletops (UR5e + Robotiq 2F-85 on
// MuJoCo) with the PRoC3S primitives: pick [x, y, z] and place [x, y, z] (protocol §2.8), and
// the object-named skills pick [object_name, grasp] and place [object_name, grasp, pose]
// (§3.4; grasp = RavenGrasp in the object frame, pose = the object's target centroid frame).
//
// TwinModel is immutable (one per scene, shared by every thread); Twin is the mutable state
// of one thread. Every sample starts from the complete initial state via Reset().
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/violation.h"
#include "sim/grasp_analysis.h"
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
  // Settling ends early once every free object moves slower than these for
  // `settle_rest_steps` consecutive physics steps.
  double rest_linear_speed = 0.005;  // m/s
  double rest_angular_speed = 0.05;  // rad/s
  int settle_rest_steps = 6;
  // A checker geom counts as colliding when MuJoCo's contact distance is below -this
  // (PyBullet's "distance <= 0" with a 0.1 mm tolerance against exactly touching faces).
  double collision_tolerance = 1e-4;  // m
  std::string log_prefix = "[Twin]";

  // The drift measure: |dp| + drift_rot_scale * angle (blocks 0.1; YCB 0.01).
  double drift_rot_scale = 0.1;
  // Blocks gripper: pads + palm bar; the YCB gripper (robotiq_2f_85_nobar) has pads only.
  bool palm_bar = true;
  // Object-named pick: the tip goes to object_pose * grasp shifted by this in world z
  // (protocol §3.4: -0.015). The place target has no such shift, so the object is released
  // this much above its target pose.
  double grasp_pick_offset = -0.015;  // m
  // Quasi-static lift test of object-named picks (docs/ycb.md).
  double grip_force = 20.0;           // N per pad (Robotiq 2F-85 minimum grip force)
  double pad_friction = 0.7;          // Coulomb coefficient, pad on object
  double min_torsion_radius = 0.002;  // m, soft-pad patch radius for a point-like contact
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
  std::optional<std::string> held;  // name of the attached object, if any

  const ObjectState* Find(const std::string& name) const {
    for (const auto& o : objects) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }
};

// Execution mode (the paper's "real" run of a found plan): the same primitives with full
// physics at every step, and optional seeded Gaussian actuation noise on place poses.
struct ExecutionOptions {
  double place_noise_stddev = 0.0;  // m, per axis x and y
  double joint_speed = 1.5;         // rad/s of the fastest joint while moving between waypoints
};

struct ExecutionResult {
  std::vector<std::vector<Violation>> step_violations;  // one entry per executed action
  WorldState final_state;
};

class Twin;
struct SettleResult;

// What a model's physics is for. This alone decides MuJoCo's constraint Jacobian
// (ConstraintJacobian; docs/twin.md, "Sparse Jacobian in planning"):
//   kPlanning:  the Twin that CCSP samples with. Sparse: a contact row spans only the dofs of
//               its one or two objects, so a settle step is cheaper than with the dense one.
//   kExecution: Execute and SettleState (the goal checks' settle). MuJoCo's default (dense
//               below 60 dofs), the physics the recorded transcripts were run with: the two
//               differ in round-off, and an execution that tumbles a block must replay bit for
//               bit.
enum class PhysicsUse { kPlanning, kExecution };
// The mjtJacobian (mjJAC_SPARSE, mjJAC_AUTO) of a model used for `use`.
int ConstraintJacobian(PhysicsUse use);

class TwinModel {
 public:
  // Execute runs on a copy with the kExecution Jacobian whatever `use` is; `use` decides the
  // physics of the Twins made on this model.
  static Result<std::shared_ptr<const TwinModel>> Build(const Scene& scene,
                                                        const TwinOptions& options = {},
                                                        PhysicsUse use = PhysicsUse::kPlanning);
  ~TwinModel();
  TwinModel(const TwinModel&) = delete;
  TwinModel& operator=(const TwinModel&) = delete;

  const Scene& scene() const { return scene_; }
  const TwinOptions& options() const { return options_; }
  const std::string& mjcf() const { return mjcf_; }  // the generated model, for debugging
  const mjModel_* model() const { return model_; }
  PhysicsUse use() const { return use_; }

 private:
  friend class Twin;
  friend ExecutionResult Execute(const TwinModel& model, const Plan& plan,
                                 const ExecutionOptions& options, Rng& rng);
  friend Result<SettleResult> SettleState(const Scene& scene, const WorldState& state,
                                          const TwinOptions& options, double seconds);
  // Indices into the MuJoCo model, resolved once at build time.
  struct ObjectLayout {
    int body = -1;
    int qpos = -1;  // free joint address, -1 for fixed objects (bowls)
    int qvel = -1;
    int geom_begin = 0, geom_end = 0;  // [begin, end) geom ids
    bool movable = false;
    double mass = 0.0;
  };
  struct CheckerGeom {
    int geom = -1;
    const char* checker = "";  // "gripper finger" or "robot arm body"
  };
  TwinModel() = default;
  std::vector<ObjectLayout> layout_;
  std::vector<CheckerGeom> robot_geoms_;
  int mocap_wrist2_ = -1, mocap_wrist3_ = -1, mocap_gripper_ = -1;
  std::vector<double> qpos_init_;  // initial qpos (objects at their scene poses)
  // Mesh geoms (convex pieces of YCB meshes): the facet planes (n, d), inside n . x + d <= 0,
  // in the body frame, for the grasp test's ray sections; index by geom id, -1 = none.
  std::vector<int> geom_hull_;
  std::vector<std::vector<std::array<double, 4>>> hull_planes_;
  Scene scene_;
  TwinOptions options_;
  PhysicsUse use_ = PhysicsUse::kPlanning;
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
  // Closing the pads with the tip where pick [object, grasp] would put it (the object's
  // current pose * grasp, shifted by grasp_pick_offset): what the pick's grasp test decides.
  // IFL_CHECK-fails on an unknown name.
  GraspAnalysis AnalyzeGrasp(const std::string& object, const Pose& grasp);
  // AnalyzeGrasp(object, grasp).outcome == kHolds && !reaches_past_pad, cheaper: the checks
  // run cheapest first and stop at the first rejection (the grasp sampler's test).
  bool GraspHolds(const std::string& object, const Pose& grasp);

 private:
  friend ExecutionResult Execute(const TwinModel& model, const Plan& plan,
                                 const ExecutionOptions& options, Rng& rng);
  friend Result<SettleResult> SettleState(const Scene& scene, const WorldState& state,
                                          const TwinOptions& options, double seconds);
  struct Attachment {
    int object = -1;  // index into the scene's objects
    Pose tip_T_obj;
  };
  // Execution mode: `physics_model` is a private copy of the model whose robot geoms collide.
  Twin(std::shared_ptr<const TwinModel> model, mjModel_* physics_model);

  // One arm motion to a tip pose (IK from the current joints). False on IK failure, with a
  // violation appended.
  bool MoveTo(const Pose& tip, int index, std::vector<Violation>& out);
  void CollectCollisions(int index, std::vector<Violation>& out);
  void PlaceRobot(const Joints& q);  // mocap poses of the robot links + carried objects
  void Settle();
  double ObjectSpeedSq(int object, bool angular) const;
  Pose ObjectPose(int object) const;
  void SetObjectPose(int object, const Pose& pose);
  std::vector<Violation> Pick(const Vec3& target, int index);
  std::vector<Violation> Place(const Vec3& target, int index);
  std::vector<Violation> PickObject(int object, const Pose& grasp, int index);
  std::vector<Violation> PlaceObject(int object, const Pose& grasp, const Pose& pose, int index);
  std::vector<Violation> StepObjectSkill(const Action& action, int index);
  // Grasp test with the tip at `tip` (world), against the current state. With
  // `stop_at_rejection` only "holds and does not reach past a pad" is decided: the analysis
  // returns at the first failed check, so its outcome and fields are then partial.
  GraspAnalysis AnalyzeAt(int object, const Pose& tip, bool stop_at_rejection);
  // Release the held objects, settle, and judge the drift of the first one; false when the
  // placement was unstable (a violation is appended).
  bool ReleaseAndJudge(int index, std::vector<Violation>& out);
  int ObjectIndex(const std::string& name) const;

  std::shared_ptr<const TwinModel> model_;
  const mjModel_* m_ = nullptr;      // model_->model(), or the execution copy
  mjModel_* owned_model_ = nullptr;  // the execution copy, if any
  mjData_* data_ = nullptr;
  double exec_joint_speed_ = 0.0;  // execution mode only
  Joints joints_ = kHomeJoints;
  std::vector<Attachment> attachments_;
};

ExecutionResult Execute(const TwinModel& model, const Plan& plan, const ExecutionOptions& options,
                        Rng& rng);

// A state left to settle, for goal checks: the scene's free objects start at `state`'s poses
// (at rest; the robot is away and holds nothing) and physics runs until everything is at rest
// or `seconds` pass. Reports the settled state and every touching pair ("table" for the
// table plane), each pair once, in scene order.
struct SettleResult {
  WorldState state;
  std::vector<std::pair<std::string, std::string>> contacts;
  bool Touching(const std::string& a, const std::string& b) const;
};
Result<SettleResult> SettleState(const Scene& scene, const WorldState& state,
                                 const TwinOptions& options, double seconds = 1.0);

}  // namespace ifl::sim
