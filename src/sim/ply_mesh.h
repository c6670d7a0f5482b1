// Reading triangle meshes from PLY files (ASCII or binary little/big endian; the YCB
// `google_16k/nontextured.ply` layout); convex_decomposition.h cuts one into convex pieces.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/pose.h"

namespace ifl::sim {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // polygons are fanned into triangles
};

// Errors name the file and what is wrong (missing vertex/face elements, a bad index, a
// truncated body).
Result<TriangleMesh> ReadPly(const std::filesystem::path& path);

// Volumetric centroid (divergence theorem over the triangles); the vertex mean when the
// mesh encloses no volume.
Vec3 VolumeCentroid(const TriangleMesh& mesh);

}  // namespace ifl::sim
