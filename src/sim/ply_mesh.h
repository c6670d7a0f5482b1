// Reading triangle meshes from PLY files (ASCII or binary little/big endian; the YCB
// `google_16k/nontextured.ply` layout) and cutting one into a few convex-hull pieces for
// MuJoCo 2.2, which collides every mesh geom as its convex hull.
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

// Cuts the mesh into `pieces` slabs of equal length along its longest horizontal (x or y)
// axis; each triangle goes to the slab of its centre, and each slab keeps the vertices of
// its triangles (neighbouring slabs share the vertices of the triangles along the cut).
// Slabs with fewer than 4 vertices or a flat bounding box are dropped.
std::vector<std::vector<Vec3>> SplitIntoPieces(const TriangleMesh& mesh, int pieces);

// Pieces by the aspect ratio of the horizontal footprint: 1 up to 1.4, then 2, 3, at most 4.
int AutomaticPieceCount(const TriangleMesh& mesh);

}  // namespace ifl::sim
