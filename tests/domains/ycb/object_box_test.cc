// The boxes goal predicates see (domains::BoxOf): with real meshes simulated, a YCB object's box
// is its mesh's, not the primitive compound's; blocks and bowls are unchanged.
#include "domains/object_box.h"

#include <gtest/gtest.h>

#include "sim/ycb_shapes.h"
#include "ycb_standin_meshes.h"

namespace ifl::domains {
namespace {

TEST(ObjectBox, AYcbObjectOfAMeshSceneHasTheBoxOfItsMesh) {
  sim::Scene scene;
  scene.ycb_mesh_dir = ycb_standin::StandInDatasetDir();
  const Pose pose = Pose::FromXyzRpy(0.05, -0.5, 0.1, 0, 0, 0);
  for (sim::ObjectKind kind : {sim::ObjectKind::kBanana, sim::ObjectKind::kPowerDrill}) {
    auto shape = sim::LoadYcbShape(scene.ycb_mesh_dir, kind);
    ASSERT_TRUE(shape) << shape.error().ToString();
    ASSERT_TRUE((*shape)->from_mesh());
    const ObjectBox mesh = BoxOf(scene, kind, pose);
    const Vec3 expected_half = ((*shape)->bounds_max - (*shape)->bounds_min) / 2;
    const Vec3 expected_center = pose.position + ((*shape)->bounds_max + (*shape)->bounds_min) / 2;
    EXPECT_LT((mesh.half_extents - expected_half).cwiseAbs().maxCoeff(), 3e-3);
    EXPECT_LT((mesh.center - expected_center).cwiseAbs().maxCoeff(), 3e-3);
    // the primitive compound's box is another box: the predicates would judge another object
    const ObjectBox primitive = BoxOf(kind, pose);
    EXPECT_GT((mesh.half_extents - primitive.half_extents).cwiseAbs().maxCoeff() +
                  (mesh.center - primitive.center).cwiseAbs().maxCoeff(),
              1e-3);
  }
  for (sim::ObjectKind kind : {sim::ObjectKind::kBlock, sim::ObjectKind::kBowl}) {
    const ObjectBox a = BoxOf(scene, kind, pose), b = BoxOf(kind, pose);
    EXPECT_EQ(a.center, b.center);
    EXPECT_EQ(a.half_extents, b.half_extents);
  }
  // without meshes, the primitive box
  const ObjectBox a = BoxOf(sim::Scene{}, sim::ObjectKind::kBanana, pose);
  const ObjectBox b = BoxOf(sim::ObjectKind::kBanana, pose);
  EXPECT_EQ(a.center, b.center);
  EXPECT_EQ(a.half_extents, b.half_extents);
}

}  // namespace
}  // namespace ifl::domains
