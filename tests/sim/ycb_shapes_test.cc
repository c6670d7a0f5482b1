// The YCB geometry source: convex hulls (Qhull), the convex decomposition of the generated
// stand-in meshes (and of the real meshes where IFL_YCB_DIR points at a YCB folder) with its
// fidelity per object, and the mesh shapes' memory and disk caches.
#include "sim/ycb_shapes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sim/convex_decomposition.h"
#include "sim/convex_hull.h"
#include "sim/ycb_objects.h"
#include "ycb_standin_meshes.h"

namespace ifl::sim {
namespace {

using ::testing::HasSubstr;

std::vector<Vec3> CubeCorners(double a) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? a : 0, i & 2 ? a : 0, i & 4 ? a : 0);
  return p;
}

TEST(ConvexHullTest, CubeVolumePlanesAndInteriorPoints) {
  std::vector<Vec3> pts = CubeCorners(0.1);
  pts.emplace_back(0.05, 0.05, 0.05);  // interior: not a hull vertex
  const auto hull = ComputeHull(pts);
  ASSERT_TRUE(hull.has_value());
  EXPECT_NEAR(hull->volume, 1e-3, 1e-12);
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->triangles.size(), 12u);
  EXPECT_NEAR(hull->SignedDistance(Vec3(0.05, 0.05, 0.05)), -0.05, 1e-12);
  EXPECT_NEAR(hull->SignedDistance(Vec3(0.05, 0.05, 0.13)), 0.03, 1e-12);
  // Outward triangles: the divergence-theorem volume is positive.
  double v = 0;
  for (const auto& t : hull->triangles) {
    v += hull->vertices[t[0]].dot(hull->vertices[t[1]].cross(hull->vertices[t[2]])) / 6;
  }
  EXPECT_NEAR(v, 1e-3, 1e-12);
  EXPECT_FALSE(ComputeHull({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}));
}

TEST(ConvexHullTest, SimplifiedSphereStaysInsideWithinTolerance) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 40; ++k) {
      const double th = M_PI * (i + 0.5) / 40, ph = 2 * M_PI * k / 40;
      pts.emplace_back(0.05 * std::sin(th) * std::cos(ph), 0.05 * std::sin(th) * std::sin(ph),
                       0.05 * std::cos(th));
    }
  }
  const auto hull = ComputeHull(pts);
  ASSERT_TRUE(hull);
  const ConvexHull small = SimplifyHull(*hull, 400, 0.001);
  EXPECT_LT(small.vertices.size(), hull->vertices.size());
  EXPECT_LE(small.volume, hull->volume);
  for (const Vec3& v : hull->vertices) EXPECT_LE(small.SignedDistance(v), 0.001 + 1e-12);
  const ConvexHull capped = SimplifyHull(*hull, 30, 0.0);
  EXPECT_EQ(capped.vertices.size(), 30u);
}

// The decomposition of every stand-in: concave objects get several pieces, the union stays
// within a few percent of the mesh volume, and no mesh vertex sticks out by more than 2 mm.
void ExpectFaithful(ObjectKind kind, const TriangleMesh& mesh, const char* what) {
  const auto t0 = std::chrono::steady_clock::now();
  const ConvexDecomposition d = DecomposeConvex(mesh);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const DecompositionFidelity& f = d.fidelity;
  std::printf(
      "%s %-16s %zu tris: %d pieces, volume ratio %.3f (missed %.3f, extra %.3f), uncovered max "
      "%.2f mm mean %.3f mm, overfill max %.2f mm mean %.2f mm, %.0f ms\n",
      what, std::string(ObjectKindName(kind)).c_str(), mesh.triangles.size(), f.pieces,
      f.volume_ratio, f.missed_fraction, f.extra_fraction, 1e3 * f.uncovered_max,
      1e3 * f.uncovered_mean, 1e3 * f.overfill_max, 1e3 * f.overfill_mean, ms);
  EXPECT_EQ(f.pieces, static_cast<int>(d.pieces.size()));
  EXPECT_GT(f.volume_ratio, 0.9) << ObjectKindName(kind);
  EXPECT_LT(f.volume_ratio, 1.1) << ObjectKindName(kind);
  EXPECT_LT(f.uncovered_max, 0.002) << ObjectKindName(kind);
  for (const auto& p : d.pieces) EXPECT_LE(p.size(), 128u);
}

TEST(ConvexDecompositionTest, StandInsAreDecomposedFaithfully) {
  for (ObjectKind kind : YcbKinds()) {
    const TriangleMesh mesh = ycb_standin::StandInMesh(kind);
    EXPECT_GT(mesh.triangles.size(), 25000u);
    ExpectFaithful(kind, mesh, "stand-in");
  }
}
}  // namespace
}  // namespace ifl::sim
namespace ifl::sim {
namespace {

// Where IFL_YCB_DIR names the YCB folder, the same checks on the real meshes.
TEST(ConvexDecompositionTest, RealMeshesAreDecomposedFaithfullyWhenGiven) {
  const char* dir = std::getenv("IFL_YCB_DIR");
  if (dir == nullptr || *dir == '\0') GTEST_SKIP() << "IFL_YCB_DIR is not set";
  for (ObjectKind kind : YcbKinds()) {
    auto mesh = ReadPly(std::filesystem::path(dir) / std::string(YcbInfo(kind).folder) /
                        "google_16k" / "nontextured.ply");
    ASSERT_TRUE(mesh) << mesh.error().ToString();
    ExpectFaithful(kind, *mesh, "real");
  }
}

// A mesh is decomposed once: the pieces are cached on disk by the file's SHA-256, so the same
// file under another folder loads them from the cache, identically.
TEST(YcbShapeTest, PiecesAreCachedOnDiskByMeshHash) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("ifl_ycb_shape_cache_" + std::to_string(::getpid()));
  ::setenv("IFL_YCB_PIECE_CACHE", (root / "cache").c_str(), 1);
  ASSERT_TRUE(ycb_standin::WritePly(ycb_standin::StandInMesh(ObjectKind::kBanana),
                                    root / "a/011_banana/google_16k/nontextured.ply"));
  std::filesystem::create_directories(root / "b/011_banana/google_16k");
  std::filesystem::copy_file(root / "a/011_banana/google_16k/nontextured.ply",
                             root / "b/011_banana/google_16k/nontextured.ply");
  auto first = LoadYcbShape((root / "a").string(), ObjectKind::kBanana);
  ASSERT_TRUE(first) << first.error().ToString();
  EXPECT_FALSE((*first)->from_cache);
  EXPECT_TRUE((*first)->from_mesh());
  EXPECT_GE((*first)->hulls.size(), 3u) << "the curved bar needs several pieces";
  EXPECT_TRUE(std::filesystem::exists(root / "cache" / ((*first)->sha256 + "-v1.json")));
  // Read once per process: the same object again.
  auto again = LoadYcbShape((root / "a").string(), ObjectKind::kBanana);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->get(), first->get());
  auto second = LoadYcbShape((root / "b").string(), ObjectKind::kBanana);
  ASSERT_TRUE(second) << second.error().ToString();
  EXPECT_TRUE((*second)->from_cache);
  EXPECT_EQ((*second)->sha256, (*first)->sha256);
  ASSERT_EQ((*second)->hulls.size(), (*first)->hulls.size());
  for (std::size_t i = 0; i < (*first)->hulls.size(); ++i) {
    ASSERT_EQ((*second)->hulls[i].size(), (*first)->hulls[i].size());
    for (std::size_t k = 0; k < (*first)->hulls[i].size(); ++k) {
      EXPECT_EQ((*second)->hulls[i][k], (*first)->hulls[i][k]);
    }
  }
  EXPECT_EQ((*second)->com_height, (*first)->com_height);
  EXPECT_EQ((*second)->fidelity.volume_ratio, (*first)->fidelity.volume_ratio);
  // The resting height and bounds are the mesh's about its centroid.
  EXPECT_NEAR((*first)->extents.y(), YcbInfo(ObjectKind::kBanana).extents.y(), 1e-6);
  EXPECT_NEAR((*first)->LowestPoint(Pose::FromXyzRpy(0, 0, (*first)->com_height, 0, 0, 1.0)), 0.0,
              1e-9);
  // A damaged cache file is ignored (recomputed), not an error.
  {
    std::ofstream bad(root / "cache" / ((*first)->sha256 + "-v1.json"));
    bad << "{ not json";
  }
  std::filesystem::create_directories(root / "c/011_banana/google_16k");
  std::filesystem::copy_file(root / "a/011_banana/google_16k/nontextured.ply",
                             root / "c/011_banana/google_16k/nontextured.ply");
  auto third = LoadYcbShape((root / "c").string(), ObjectKind::kBanana);
  ASSERT_TRUE(third) << third.error().ToString();
  EXPECT_FALSE((*third)->from_cache);
  EXPECT_EQ((*third)->hulls.size(), (*first)->hulls.size());
  // Errors name the file.
  auto missing = LoadYcbShape((root / "none").string(), ObjectKind::kApple);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().ToString(), HasSubstr("013_apple/google_16k/nontextured.ply"));
  ::unsetenv("IFL_YCB_PIECE_CACHE");
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace ifl::sim
