// Approximate convex decomposition of a closed triangle mesh for MuJoCo 2.2, which collides
// every mesh geom as its convex hull. No Debian package offers V-HACD or CoACD (Bullet's
// extras ship only the older HACD), so this is a documented simple method (docs/ycb.md):
// hierarchical axis-aligned cuts chosen on a voxel grid of the solid.
//
// 1. The solid is voxelised (cell centres inside the mesh by ray parity, `grid` cells along
//    the longest side).
// 2. A part is an axis-aligned box of cells, shrunk to the cells the mesh inside it touches;
//    its convex piece is the hull of the mesh inside the box (the vertices in it and the
//    points where mesh edges cross its faces). Its concavity is hull volume minus solid
//    volume (cuts are scored on the hulls of every k-th vertex, ~2000, plus the crossings).
// 3. While the summed concavity exceeds `concavity` x the mesh volume and there are fewer
//    than `max_pieces` parts, the most concave part is cut by the plane (every cell, at most 15
//    positions along each axis) that minimises the two halves' hull volumes; a cut that removes
//    less than 2 % of the part's hull volume is not made.
// 4. Each piece's hull is simplified to at most `max_hull_vertices` vertices, within
//    `hull_tolerance` of the exact hull (an inner approximation).
#pragma once

#include <vector>

#include "core/json.h"
#include "core/pose.h"
#include "sim/ply_mesh.h"

namespace ifl::sim {

struct DecompositionOptions {
  int max_pieces = 8;
  double concavity = 0.02;  // of the mesh volume, summed over the pieces
  int grid = 64;
  int max_hull_vertices = 128;
  double hull_tolerance = 0.0005;  // m
};

// How well the pieces stand for the mesh, measured on the voxel grid's cell centres (volumes)
// and on surface points (distances, m).
struct DecompositionFidelity {
  double mesh_volume = 0.0;      // m^3, of the mesh (divergence theorem)
  double volume_ratio = 0.0;     // union of the pieces / mesh, on the grid
  double missed_fraction = 0.0;  // mesh cells outside every piece / mesh cells
  double extra_fraction = 0.0;   // cells inside a piece but outside the mesh / mesh cells
  // Mesh vertices outside every piece: how far (max, mean over all vertices).
  double uncovered_max = 0.0, uncovered_mean = 0.0;
  // Piece facet centres outside the mesh: distance to the mesh surface (max, mean over those
  // outside).
  double overfill_max = 0.0, overfill_mean = 0.0;
  int pieces = 0;
  int grid_cells = 0;
};

struct ConvexDecomposition {
  std::vector<std::vector<Vec3>> pieces;  // hull vertices of each piece
  DecompositionFidelity fidelity;
};

ConvexDecomposition DecomposeConvex(const TriangleMesh& mesh,
                                    const DecompositionOptions& options = {});

Json ToJson(const DecompositionFidelity& f);
DecompositionFidelity FidelityFromJson(const Json& j);

}  // namespace ifl::sim
