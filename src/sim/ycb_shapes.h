// The one source of a YCB object's geometry: the primitive compound of the object table
// (ycb_objects.h) or, with a dataset folder (Scene::ycb_mesh_dir, --ycb-dir), the real mesh
// read from DIR/<id>_<name>/google_16k/nontextured.ply, re-centred on its volumetric centroid
// and cut into convex pieces (convex_decomposition.h). Extents, bounds, resting height and
// pieces all come from the same YcbShape, which the twin, the scene generators, the program
// API, the grasp sampler and the goal checks use.
//
// Meshes are read and decomposed once per process and file; the pieces (and bounds) are also
// cached on disk by the SHA-256 of the file's bytes, in YcbPieceCacheDir().
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "core/pose.h"
#include "sim/convex_decomposition.h"
#include "sim/scene.h"
#include "sim/ycb_objects.h"

namespace ifl::sim {

struct YcbShape {
  ObjectKind kind = ObjectKind::kBanana;
  Vec3 extents = Vec3::Zero();     // axis-aligned, x × y × z (m)
  Vec3 bounds_min = Vec3::Zero();  // about the centroid (the object frame)
  Vec3 bounds_max = Vec3::Zero();
  double com_height = 0.0;  // centroid above the lowest point = resting z of the object frame
  // Primitive compound (from the object table), or empty when the shape is a mesh.
  std::vector<YcbPiece> primitives;
  // Convex pieces of the mesh (hull vertices in the object frame), or empty.
  std::vector<std::vector<Vec3>> hulls;
  // Mesh shapes: the file, its SHA-256, whether the pieces came from the disk cache, and how
  // faithful they are.
  std::string file;
  std::string sha256;
  bool from_cache = false;
  DecompositionFidelity fidelity;

  bool from_mesh() const { return !hulls.empty(); }
  // World axis-aligned box of each piece at `pose` (lo, hi).
  std::vector<std::pair<Vec3, Vec3>> PieceBoxes(const Pose& pose) const;
  // The lowest z of the shape at `pose` (exact for boxes, spheres and hulls).
  double LowestPoint(const Pose& pose) const;
};

// The primitive compound's shape of a YCB kind.
std::shared_ptr<const YcbShape> PrimitiveYcbShape(ObjectKind kind);

// The shape of `kind` under `mesh_dir`, or the primitive one when `mesh_dir` is empty. Errors
// name the file (missing, not PLY, truncated, no volume).
Result<std::shared_ptr<const YcbShape>> LoadYcbShape(const std::string& mesh_dir, ObjectKind kind);

// The shape of a YCB object of `scene`, which must have been loaded before (TwinModel::Build
// does it for every object of its scene); IFL_CHECK-fails otherwise.
std::shared_ptr<const YcbShape> YcbShapeOf(const Scene& scene, ObjectKind kind);

// $IFL_YCB_PIECE_CACHE, else $XDG_CACHE_HOME/instructflow/ycb-pieces, else
// ~/.cache/instructflow/ycb-pieces.
std::filesystem::path YcbPieceCacheDir();

// Which geometry a scene's YCB objects use, for records: {"source": "primitives"} or
// {"source": "meshes", "dir", "objects": {category: {file, sha256, pieces, fidelity}}}.
Json YcbGeometryRecord(const Scene& scene);

}  // namespace ifl::sim
